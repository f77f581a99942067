"""A user's own goal recognizer in about 20 lines: one file, one decorator (README, "Your own model")."""

import numpy as np

from recognizer.models import GoalRecognitionModel, register_model


@register_model("heading_only")
class HeadingOnly(GoalRecognitionModel):
    """L(o|g) = exp(-|angle_to_goal| / s): the goal the target points at is likely; s [rad] is
    learned as the mean |angle_to_goal| of the true goals in training."""

    def fit(self, samples, *, valid=None):
        self.validate_params()
        angle = np.abs(samples["angle_to_goal"][samples["label"]])
        self.scale_ = float(angle.mean()) + 1e-3 if len(angle) else 1.0
        return self

    def likelihood(self, samples, context=None):
        self.check_is_fitted()
        return np.exp(-np.abs(samples["angle_to_goal"]) / self.scale_)

    def _state(self):
        return {"scale": self.scale_}

    def _set_state(self, state, source):
        self.scale_ = float(state["scale"])
