"""OGRIT and OGRIT-Oracle: one occlusion-aware tree per goal type, shared across scenarios."""

from __future__ import annotations

from recognizer.models.base import SearchSpace
from recognizer.models.registry import register_model
from recognizer.models.trees import OGRIT_SHARED, TreeModel


@register_model("ogrit")
class OGRIT(TreeModel):
    """OGRIT: one occlusion-aware tree per goal type over every feature, shared across scenarios.

    ``features`` restricts the input features (e.g. ``("angle_to_goal",)``); a
    possibly-missing feature needs its indicator among them. A possibly-missing feature is
    used only below a node that split its indicator to false, and is masked at prediction
    time when its indicator is true.
    """


@register_model("ogrit_oracle")
class OGRITOracle(TreeModel):
    """OGRIT-Oracle: one tree per goal type that sees every feature's true value;
    indicators are ordinary features and nothing is masked. Uses OGRIT's chosen
    hyper-parameters when both are trained in one run (as in the paper)."""

    restrict_missing = False
    all_visible = True

    @classmethod
    def search_space(cls) -> SearchSpace:
        return OGRIT_SHARED
