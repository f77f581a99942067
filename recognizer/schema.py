"""The feature schema shared by feature extraction, the tree learner, the models and z3.

Names follow the paper (snake_case). ``BASE_FEATURES`` is the paper's list of base
features; ``INDICATOR_FEATURES`` the indicators; ``POSSIBLY_MISSING`` maps each
possibly-missing base feature (the paper's set M, Sec. "Handling Missing Features":
roundabout-exit-number, speed, acceleration, heading-change-1-second, distance and
speed of the vehicle in front, distance and speed of the oncoming vehicle) to the
indicator that says it is missing (the paper's function ``ind``).

``roundabout_uturn`` and ``roundabout_slip_road`` are in B (never missing), as in
the paper, so GRIT may use them. The authors' dev branch also covers them by
``exit_number_missing``; that variant is :data:`POSSIBLY_MISSING_DEV` (not the
default: pass it as ``possibly_missing`` to the tree learner to get it).
"""

from __future__ import annotations

from types import MappingProxyType

BASE_FEATURES: tuple[str, ...] = (
    "speed",                    # [m/s]
    "acceleration",             # [m/s^2]
    "angle_in_lane",            # [rad]
    "angle_to_goal",            # [rad]
    "heading_change_1s",        # [rad]
    "in_correct_lane",          # binary
    "path_to_goal_length",      # [m]
    "junction_heading_change",  # [rad]
    "exit_number",              # integer
    "vehicle_in_front_dist",    # [m]
    "vehicle_in_front_speed",   # [m/s]
    "oncoming_vehicle_dist",    # [m]
    "oncoming_vehicle_speed",   # [m/s]
    "roundabout_uturn",         # binary
    "roundabout_slip_road",     # binary
)

INDICATOR_FEATURES: tuple[str, ...] = (
    "vehicle_in_front_missing",
    "oncoming_vehicle_missing",
    "exit_number_missing",
    "target_1s_occluded",
)

ALL_FEATURES: tuple[str, ...] = BASE_FEATURES + INDICATOR_FEATURES

OPTIONAL_FEATURES: tuple[str, ...] = ("vehicle_in_front_missing", "oncoming_vehicle_missing")
"""The features the online recognizer may leave uncomputed (NaN) when the model does not read
them for a goal (:meth:`~recognizer.models.base.GoalRecognitionModel.features_read`): the two
that need the ego's occluded lane pieces, the costly part of a query. A table holding such NaNs
names them in :attr:`~recognizer.samples.Samples.not_computed` and cannot be stored."""

POSSIBLY_MISSING = MappingProxyType({
    "exit_number": "exit_number_missing",
    "speed": "target_1s_occluded",
    "acceleration": "target_1s_occluded",
    "heading_change_1s": "target_1s_occluded",
    "vehicle_in_front_dist": "vehicle_in_front_missing",
    "vehicle_in_front_speed": "vehicle_in_front_missing",
    "oncoming_vehicle_dist": "oncoming_vehicle_missing",
    "oncoming_vehicle_speed": "oncoming_vehicle_missing",
})

# The authors' dev branch: the two derived roundabout binaries are covered by exit_number_missing.
POSSIBLY_MISSING_DEV = MappingProxyType({
    **POSSIBLY_MISSING,
    "roundabout_uturn": "exit_number_missing",
    "roundabout_slip_road": "exit_number_missing",
})

NEVER_MISSING: tuple[str, ...] = tuple(f for f in BASE_FEATURES if f not in POSSIBLY_MISSING)

FEATURE_KIND = MappingProxyType({
    **{f: "scalar" for f in BASE_FEATURES},
    "in_correct_lane": "binary",
    "roundabout_uturn": "binary",
    "roundabout_slip_road": "binary",
    "exit_number": "integer",
    **{f: "binary" for f in INDICATOR_FEATURES},
})

FEATURE_UNIT = MappingProxyType({
    "speed": "m/s", "acceleration": "m/s^2", "angle_in_lane": "rad", "angle_to_goal": "rad",
    "heading_change_1s": "rad", "path_to_goal_length": "m", "junction_heading_change": "rad",
    "vehicle_in_front_dist": "m", "vehicle_in_front_speed": "m/s",
    "oncoming_vehicle_dist": "m", "oncoming_vehicle_speed": "m/s",
})

# The goal types a scenario's goals may have (``recognizer.scenario`` re-exports this).
GOAL_TYPES: tuple[str, ...] = (
    "straight-on",
    "cross-road",
    "exit-left",
    "enter-left",
    "exit-right",
    "enter-right",
    "exit-roundabout",
    "u-turn",
)

# Values used when there is no such vehicle (as in the authors' code).
NO_VEHICLE_DIST = 100.0  # [m]
NO_VEHICLE_SPEED = 20.0  # [m/s]


def indicator_of(feature: str) -> str | None:
    """The indicator feature that says ``feature`` is missing, or None if it is never missing."""
    return POSSIBLY_MISSING.get(feature)
