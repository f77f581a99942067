"""GRIT: one decision tree per scenario goal and goal type, over the features that are never missing.

As GRIT and the authors' code do, a scenario goal that can have several goal types (e.g.
Heckstrasse's goal 0: enter-right or straight-on, depending on the approach) gets one tree per
type: the key is ``"scenario:goal_index:goal_type"``. ``ccp_alpha`` is one value or a dict
scenario -> value (default: the authors' values, :data:`GRIT_CCP_ALPHA`, else
:data:`GRIT_DEFAULT_CCP_ALPHA`), chosen per scenario on the validation recordings.
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from recognizer.models.base import ModelError, SearchSpace
from recognizer.models.registry import register_model
from recognizer.models.trees import TreeModel
from recognizer.samples import Samples
from recognizer.schema import NEVER_MISSING, POSSIBLY_MISSING

_LN2 = 0.6931471805599453  # [nats/bit] ln 2
GRIT_CCP_ALPHA: Mapping[str, float] = {
    "bendplatz": 0.00127 * _LN2, "frankenburg": 0.00616 * _LN2, "heckstrasse": 0.00298 * _LN2,
    "neuweiler": 0.001 * _LN2,
}
"""ccp_alpha of the authors' GRIT baseline per scenario, rescaled from their scikit-learn trees'
entropy in bits to ours in nats (x ln 2), so that each prunes the same trees."""
GRIT_DEFAULT_CCP_ALPHA = 0.001 * _LN2
"""ccp_alpha of GRIT in scenarios without an authors' value (0.001 in bits, in nats)."""
GRIT_GRID = (1e-2, 3e-3, 1e-3, 3e-4, 1e-4)
"""Candidate ccp_alpha values, chosen per scenario on the validation recordings."""


@register_model("grit")
class GRIT(TreeModel):
    """GRIT (see the module docstring)."""

    default_features = NEVER_MISSING
    restrict_missing = False

    def __init__(self, *, features: Sequence[str] | None = None, max_depth: int = 7, min_samples_leaf: int = 1,
                 alpha: float = 1.0, ccp_alpha: float | Mapping[str, float] | None = None,
                 lookahead: bool = True, balance_scenarios: bool = False,
                 priors: Mapping[str, Sequence[float]] | None = None):
        super().__init__(features=features, max_depth=max_depth, min_samples_leaf=min_samples_leaf, alpha=alpha,
                         ccp_alpha=ccp_alpha, lookahead=lookahead, balance_scenarios=balance_scenarios,
                         priors=priors)

    @classmethod
    def search_space(cls) -> SearchSpace:
        return SearchSpace(grid={"ccp_alpha": GRIT_GRID}, per_scenario=True, default={"ccp_alpha": None},
                           note="scenarios without validation samples use the authors' values")

    def validate_params(self) -> None:
        if self.ccp_alpha is not None and not isinstance(self.ccp_alpha, Mapping):
            super().validate_params()
        else:
            saved, self.ccp_alpha = self.ccp_alpha, {str(k): v for k, v in (self.ccp_alpha or {}).items()}
            try:
                super().validate_params()
            finally:
                self.ccp_alpha = saved
        bad = [f for f in self.feature_list if f in POSSIBLY_MISSING or f in POSSIBLY_MISSING.values()]
        if bad:
            raise ModelError(f"grit: features may be missing under occlusion, GRIT cannot use them: {bad}")

    def row_keys(self, samples: Samples) -> np.ndarray:
        sc = samples["scenario"].astype(str)
        gi = samples["goal_index"].astype(np.int64).astype(str)
        gt = samples["goal_type"].astype(str)
        return np.array([f"{a}:{b}:{c}" for a, b, c in zip(sc, gi, gt)], dtype=object)

    def key_for(self, goal_type: str, scenario: str | None = None, goal_index: int | None = None) -> str:
        if scenario is None or goal_index is None:
            raise ModelError(f"grit has one tree per goal of a scenario: goal {goal_type!r} needs a scenario "
                             "and a goal_index")
        return f"{scenario}:{int(goal_index)}:{goal_type}"

    def key_description(self, key: str) -> str:
        sc, gi, gt = key.split(":", 2)
        return f"goal {gi} ({gt}) of scenario {sc}"

    def ccp_alpha_for(self, key: str) -> float:
        sc = key.split(":", 1)[0]
        if self.ccp_alpha is None:
            return float(GRIT_CCP_ALPHA.get(sc, GRIT_DEFAULT_CCP_ALPHA))
        if isinstance(self.ccp_alpha, Mapping):
            return float(self.ccp_alpha.get(sc, GRIT_CCP_ALPHA.get(sc, GRIT_DEFAULT_CCP_ALPHA)))
        return float(self.ccp_alpha)
