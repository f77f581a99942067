"""Per-vehicle trajectories from a Frame stream, true goals and fractions completed.

The true goal of a vehicle follows the authors' code: walking along its trajectory,
the scenario goals are listed in the order in which they are first passed within
``goal_threshold`` [m]; the true goal is the last one of that list (ties at one
point go to the higher goal index) and the trajectory is cut where it is first
reached. Vehicles reaching no goal have no true goal and are not targets. Only
``car`` and ``truck_bus`` vehicles are targets; parked vehicles (class ``parked``, or
a vehicle whose box centre never moves more than ``PARKED_MOTION`` [m]) are
obstacles only.

The fraction of trajectory completed at time t is ``(t - first_time) /
(goal_time - first_time)``, where ``first_time`` is the vehicle's first appearance
in the recording.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

import numpy as np

from recognizer.frame import TARGET_CLASSES, Frame

PARKED_MOTION = 1.0  # [m] a vehicle whose positions all lie within this of its first one is parked


@dataclass(frozen=True, eq=False)
class Track:
    """One vehicle's states over the recording, sorted by time.

    Attributes: ``times`` [s], ``xy`` (n, 2) [m], ``cls`` (most frequent class).
    """

    vehicle_id: str
    cls: str
    times: np.ndarray
    xy: np.ndarray

    @property
    def first_time(self) -> float:
        return float(self.times[0])

    @property
    def last_time(self) -> float:
        return float(self.times[-1])

    @property
    def lifetime(self) -> float:
        """[s] time between the first and the last state."""
        return self.last_time - self.first_time

    @property
    def is_parked(self) -> bool:
        if self.cls == "parked":
            return True
        return bool(np.all(np.hypot(*(self.xy - self.xy[0]).T) < PARKED_MOTION))


@dataclass(frozen=True)
class TrueGoal:
    """The true goal of a target: scenario goal index, the time it is first reached [s],
    and the target's first time in the recording [s]."""

    goal_index: int
    goal_time: float
    first_time: float

    def fraction(self, t: float | np.ndarray) -> float | np.ndarray:
        """Fraction of the trajectory completed at time ``t`` [s], clipped to [0, 1]."""
        span = self.goal_time - self.first_time
        if span <= 0:
            return np.ones_like(np.asarray(t, dtype=float))
        return np.clip((np.asarray(t, dtype=float) - self.first_time) / span, 0.0, 1.0)


def collect_tracks(frames: Iterable[Frame]) -> dict[str, Track]:
    """Group the states of every vehicle over all ``frames`` into :class:`Track` s."""
    ids, times, xs, ys, classes = [], [], [], [], []
    for f in frames:
        if not len(f):
            continue
        ids.append(np.asarray(f.ids).astype(str))
        times.append(np.full(len(f), float(f.time)))
        xs.append(np.asarray(f.x, dtype=float))
        ys.append(np.asarray(f.y, dtype=float))
        classes.append(np.asarray(f.cls).astype(str))
    if not ids:
        return {}
    ids_a, t_a = np.concatenate(ids), np.concatenate(times)
    xy_a = np.column_stack([np.concatenate(xs), np.concatenate(ys)])
    cls_a = np.concatenate(classes)
    order = np.lexsort((t_a, ids_a))
    ids_a, t_a, xy_a, cls_a = ids_a[order], t_a[order], xy_a[order], cls_a[order]
    uniq, start = np.unique(ids_a, return_index=True)
    bounds = np.append(start, len(ids_a))
    tracks = {}
    for k, vid in enumerate(uniq):
        sl = slice(bounds[k], bounds[k + 1])
        values, counts = np.unique(cls_a[sl], return_counts=True)
        tracks[str(vid)] = Track(str(vid), str(values[np.argmax(counts)]), t_a[sl], xy_a[sl])
    return tracks


def true_goal(times: np.ndarray, xy: np.ndarray, goal_points: np.ndarray, threshold: float) -> TrueGoal | None:
    """True goal of one trajectory (see the module docstring), or None if it reaches no goal.

    ``times`` (n,) [s], ``xy`` (n, 2) [m], ``goal_points`` (g, 2) [m], ``threshold`` [m].
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    goals = np.asarray(goal_points, dtype=float).reshape(-1, 2)
    if not len(xy) or not len(goals):
        return None
    d = np.hypot(xy[:, None, 0] - goals[None, :, 0], xy[:, None, 1] - goals[None, :, 1])
    near = d < threshold
    reached = near.any(axis=0)
    if not reached.any():
        return None
    first_idx = np.where(reached, near.argmax(axis=0), -1)
    last = first_idx.max()
    goal = int(np.flatnonzero(first_idx == last)[-1])
    return TrueGoal(goal, float(times[last]), float(times[0]))


def true_goals(tracks: dict[str, Track], goal_points: np.ndarray, threshold: float) -> dict[str, TrueGoal]:
    """True goals of every target track (car / truck_bus, not parked) that reaches a goal."""
    out = {}
    for vid, tr in tracks.items():
        if tr.cls not in TARGET_CLASSES or tr.is_parked:
            continue
        g = true_goal(tr.times, tr.xy, goal_points, threshold)
        if g is not None:
            out[vid] = g
    return out
