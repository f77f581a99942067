"""Per-vehicle trajectories from a Frame stream, true goals and fractions completed.

The true goal of a vehicle follows the authors' code: walking along its trajectory,
the scenario goals are listed in the order in which they are first *reached*; the
true goal is the last one of that list (ties at one point go to the higher goal index)
and the trajectory is cut where it is first reached. A goal is reached when the
trajectory passes within ``goal_threshold`` [m] of its point (the authors' rule) or
crosses its *gate* (see :func:`goal_gates`): the cross-section of the goal's road
through the goal point, crossed in the road's direction. The gate matters on roads
with several lanes and where a turning path passes a few metres from the goal point
(in the authors' data the goal points were placed on the recorded paths; in SUMO the
turning curves are netconvert's); without a road map only the circle is used. Vehicles reaching no goal have no true goal and are not targets. Only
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


@dataclass(frozen=True)
class GoalGate:
    """The cross-section of a goal's road: segment ``a``-``b`` [m], crossed along ``direction``."""

    a: np.ndarray
    b: np.ndarray
    direction: np.ndarray  # unit vector of the road's driving direction at the goal


GATE_MAX_DIST = 3.0  # [m] a goal farther than this from every plain road lane gets no gate
GATE_MARGIN = 1.0  # [m] beyond the road's outer lane edges
GATE_MAX_ANGLE = np.pi / 3  # [rad] a crossing counts when the motion is this close to the road direction


def goal_gates(road_map, scenario) -> list[GoalGate | None]:
    """One gate per scenario goal: the cross-section, through the goal point, of the nearest
    plain road edge (not junction-internal, not a roundabout ring) within ``GATE_MAX_DIST``,
    preferring edges that leave a junction, spanning all its lanes plus ``GATE_MARGIN``;
    None where there is no such edge."""
    gates: list[GoalGate | None] = []
    for g in scenario.goals:
        p = np.array([g.x, g.y], dtype=float)
        cands = [lid for lid in road_map.nearest_lanes(p[None], None, max_dist=GATE_MAX_DIST)[0]
                 if not road_map.lane(lid).is_internal and not road_map.in_roundabout(lid)]
        if not cands:
            gates.append(None)
            continue
        # a goal is where vehicles leave: prefer a lane that comes out of a junction
        leaving = [lid for lid in cands if any(road_map.lane(q).is_internal for q in road_map.predecessors(lid))]
        lane = (leaving or cands)[0]
        _, _, heading = road_map.project(lane, p)
        d = np.array([np.cos(heading), np.sin(heading)])
        n = np.array([-d[1], d[0]])
        lo, hi = -scenario.goal_threshold, scenario.goal_threshold
        for lid in road_map.edge_lanes(road_map.lane(lane).edge):
            s, _, _ = road_map.project(lid, p)
            q = np.asarray(road_map.point_at(lid, s))
            t, w = float(np.dot(q - p, n)), road_map.lane(lid).width
            lo, hi = min(lo, t - w / 2 - GATE_MARGIN), max(hi, t + w / 2 + GATE_MARGIN)
        gates.append(GoalGate(p + lo * n, p + hi * n, d))
    return gates


def _gate_crossings(xy: np.ndarray, gate: GoalGate) -> np.ndarray:
    """(n,) true at index k+1 when the step xy[k] -> xy[k+1] crosses the gate along its direction."""
    out = np.zeros(len(xy), bool)
    if len(xy) < 2:
        return out
    p, r = xy[:-1], xy[1:] - xy[:-1]
    q, sg = gate.a, gate.b - gate.a
    cross = lambda u, v: u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]  # noqa: E731
    den = cross(r, sg)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = cross(q - p, sg) / den
        u = cross(q - p, r) / den
    step = np.hypot(r[:, 0], r[:, 1])
    along = (r @ gate.direction) > np.cos(GATE_MAX_ANGLE) * step
    out[1:] = (den != 0) & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1) & along
    return out


def true_goal(times: np.ndarray, xy: np.ndarray, goal_points: np.ndarray, threshold: float,
              gates: list[GoalGate | None] | None = None) -> TrueGoal | None:
    """True goal of one trajectory (see the module docstring), or None if it reaches no goal.

    ``times`` (n,) [s], ``xy`` (n, 2) [m], ``goal_points`` (g, 2) [m], ``threshold`` [m],
    ``gates``: optional per-goal :class:`GoalGate` (from :func:`goal_gates`).
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    goals = np.asarray(goal_points, dtype=float).reshape(-1, 2)
    if not len(xy) or not len(goals):
        return None
    d = np.hypot(xy[:, None, 0] - goals[None, :, 0], xy[:, None, 1] - goals[None, :, 1])
    near = d < threshold
    for k, gate in enumerate(gates or ()):
        if gate is not None:
            near[:, k] |= _gate_crossings(xy, gate)
    reached = near.any(axis=0)
    if not reached.any():
        return None
    first_idx = np.where(reached, near.argmax(axis=0), -1)
    last = first_idx.max()
    goal = int(np.flatnonzero(first_idx == last)[-1])
    return TrueGoal(goal, float(times[last]), float(times[0]))


def true_goals(tracks: dict[str, Track], goal_points: np.ndarray, threshold: float,
               gates: list[GoalGate | None] | None = None) -> dict[str, TrueGoal]:
    """True goals of every target track (car / truck_bus, not parked) that reaches a goal."""
    out = {}
    for vid, tr in tracks.items():
        if tr.cls not in TARGET_CLASSES or tr.is_parked:
            continue
        g = true_goal(tr.times, tr.xy, goal_points, threshold, gates)
        if g is not None:
            out[vid] = g
    return out
