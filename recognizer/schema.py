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

**As seen.** The stored value of a base feature is its ground truth, whatever the ego sees
(the indicators say when it is missing). Beside each possibly-missing feature ``f`` an extracted
table also holds ``seen_f`` (:data:`SEEN_FEATURES`, :func:`seen_name`): the value as the ego sees
it, what a recognizer that ignores occlusion would compute (the ``grit_unaware`` model reads
them). A vehicle the ego does not see is simply absent:

==========================  ======================================================================
seen_vehicle_in_front_*     the nearest vehicle ahead *that the ego sees* (the true one when it is
                            visible); ``NO_VEHICLE_DIST`` / ``NO_VEHICLE_SPEED`` when none is seen
seen_oncoming_vehicle_*     the same for the oncoming vehicle
seen_exit_number            judged from the target's first state *visible to the ego* (0 when it
                            entered the ring unseen: what ``exit_number_missing`` tests)
seen_heading_change_1s      the true value when the ego saw the target 1 s ago, else 0 (the value
                            for a target observed less than 1 s)
seen_speed, seen_acceleration  the true values (the target is visible now: a query exists only then)
==========================  ======================================================================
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

SEEN_PREFIX = "seen_"
SEEN_FEATURES: tuple[str, ...] = tuple(SEEN_PREFIX + f for f in BASE_FEATURES if f in POSSIBLY_MISSING)
"""The as-seen columns (module docstring), one per possibly-missing feature, in ``BASE_FEATURES`` order."""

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


def seen_name(feature: str) -> str:
    """The as-seen column of a possibly-missing ``feature`` (``"seen_" + feature``); KeyError for others."""
    if feature not in POSSIBLY_MISSING:
        raise KeyError(f"{feature!r} is never missing: it has no as-seen column")
    return SEEN_PREFIX + feature


def indicator_of(feature: str) -> str | None:
    """The indicator feature that says ``feature`` is missing, or None if it is never missing."""
    return POSSIBLY_MISSING.get(feature)
