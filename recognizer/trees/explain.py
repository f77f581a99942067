"""Words for tree decisions: what :meth:`recognizer.models.trees.TreeModel.explain` says.

:func:`describe_condition` turns one tree test into a phrase in the paper's feature
spelling (binary features as true/false with what an indicator means, integer
bounds, signed angles [rad] as left/right, units for scalars); :func:`describe_path`
lists the phrases along a row's decision path with the edge weights.

>>> describe_condition("exit_number", 2.5, True)
'exit-number >= 3'
"""

from __future__ import annotations

from typing import Mapping

import numpy as np

from recognizer.schema import FEATURE_KIND, FEATURE_UNIT
from recognizer.trees.learner import OcclusionAwareTree

INDICATOR_MEANING: Mapping[str, tuple[str, str]] = {  # indicator -> (when true, when false)
    "vehicle_in_front_missing": ("the area ahead is occluded", "the area ahead is visible"),
    "oncoming_vehicle_missing": ("the oncoming lanes are occluded", "the oncoming lanes are visible"),
    "exit_number_missing": ("the target's roundabout entry was not seen", "the target's roundabout entry was seen"),
    "target_1s_occluded": ("the target was occluded now or 1 s ago", "the target was visible now and 1 s ago"),
}


def feature_label(feature: str) -> str:
    """The paper's spelling of a feature name: ``in_correct_lane`` -> ``in-correct-lane``."""
    return feature.replace("_", "-")


def describe_condition(feature: str, threshold: float, greater: bool) -> str:
    """Words for the test ``x > threshold`` (``greater``) or ``x <= threshold`` on ``feature``.

    Binary features read "is true/false" (indicators add what that means), the exit
    number is an integer bound, signed angles [rad] say left (positive, CCW) or right.
    """
    name, thr = feature_label(feature), float(threshold)
    kind = FEATURE_KIND.get(feature, "scalar")
    if kind == "binary" and 0.0 <= thr < 1.0:
        text = f"{name} is {'true' if greater else 'false'}"
        if feature in INDICATOR_MEANING:
            text += f" ({INDICATOR_MEANING[feature][0 if greater else 1]})"
        return text
    if kind == "integer":
        k = int(np.floor(thr))
        return f"{name} >= {k + 1}" if greater else f"{name} <= {k}"
    unit = FEATURE_UNIT.get(feature, "")
    if unit == "rad":
        side, mag = ("left", thr) if thr >= 0 else ("right", -thr)
        if greater == (thr >= 0):  # further to that side than the threshold
            return f"{name} {'>' if greater else '>='} {mag:.4g} rad to the {side}"
        return f"{name} is {'not more' if not greater else 'less'} than {mag:.4g} rad to the {side}"
    suffix = f" {unit}" if unit else ""
    return f"{name} {'>' if greater else '<='} {thr:.4g}{suffix}"


def describe_path(tree: OcclusionAwareTree, x: np.ndarray) -> list[str]:
    """One phrase per decision on the path of row ``x`` (n_features,): condition and edge weight."""
    return [f"{describe_condition(step.feature, step.threshold, step.went_right)} "
            f"(weight {step.edge_weight:.3g})" for step in tree.decision_path(x)]
