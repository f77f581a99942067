"""The observed part of a target's trajectory, with occlusion gaps filled by the planner.

IGP2 (Albrecht et al. 2021, as the OGRIT paper describes it) imputes a section the ego
did not see with the optimal plan between the states around it. Here, for every gap
(visible sample i, hidden samples, visible sample j): A* from state i to state j's
position (within the goal radius, ending on the lane located at state j), velocities
smoothed from v_i and capped at v_j at the end; the plan's points replace the hidden
samples. When no plan exists (e.g. the vehicle left the network) the gap is bridged by
linear interpolation in time between i and j, and counted in ``fallbacks``.
Samples before the first visible one are dropped; the current state is the last
visible sample. (The reference code itself never fills gaps: it restarts the history.)
"""

from __future__ import annotations

import numpy as np

from recognizer.baselines.igp2.planner import NoPlan, Planner, Target
from recognizer.baselines.igp2.smoothing import smooth_velocity
from recognizer.baselines.igp2.trajectory import ObservedTrajectory, Trajectory
from recognizer.map import RoadMap

FIT_END_SLACK = 1e-3  # [m] a projection this close to a lane's end is clamped there: the pose is past that end


def pose_lanes(road_map: RoadMap, x: float, y: float, heading: float) -> tuple[list[str], list[str]]:
    """The car lanes a pose (x, y [m], heading [rad]) fits, and the lanes near it, both nearest first.

    Near: within 3 m and pi/4 of the pose (the goal generator's rule). Fits: a near lane whose
    extent contains the point (its projection falls strictly inside the lane, not clamped to an
    end, and within half the lane's width of the centreline). Where lanes overlap (a roundabout
    ring lane and the exit connector leaving it, the connectors fanning out of a junction entry)
    the pose fits several; a vehicle still before a junction fits none of the connectors that start
    at its stop line, though they are near."""
    near = road_map.nearest_lanes(np.array([[x, y]]), np.array([heading]))[0]
    fit = []
    for lane_id in near:
        s, lat, _ = road_map.project(lane_id, (x, y))
        lane = road_map.lane(lane_id)
        if FIT_END_SLACK < s < lane.length - FIT_END_SLACK and abs(lat) <= 0.5 * lane.width:
            fit.append(lane_id)
    return fit, near


def start_lanes(road_map: RoadMap, x: float, y: float, heading: float) -> list[str]:
    """The lanes a plan from this pose starts on (A* starts from all of them at once): the lanes
    the pose fits (:func:`pose_lanes`), or the nearest near lane alone when it fits none (exactly
    between two lanes' ends, or wider off a centreline than half the lane); empty off the network.
    A lane that is near but not fitted is never a start: planning from it would move the vehicle
    onto it (into a junction connector ahead of it, or the neighbouring connector of a fan)."""
    fit, near = pose_lanes(road_map, x, y, heading)
    return fit or near[:1]


def plan_between(planner: Planner, state_a, state_b, radius: float, a_max: float,
                 timing: dict) -> Trajectory | None:
    """Smoothed plan from pose ``state_a`` (x, y, heading, speed) to ``state_b``'s position,
    ending at most at ``state_b``'s speed; None when no plan exists."""
    import time

    rm = planner.road_map
    t0 = time.perf_counter()
    ends = start_lanes(rm, *state_b[:3])
    plan = None
    if ends:
        starts = start_lanes(rm, *state_a[:3])
        try:  # from every lane the first pose fits at once (the fastest plan wins), to the lane of the second
            plan = planner.plan(starts, state_a[:2], state_a[3], Target(state_b[:2], ends[0], radius))
        except NoPlan:
            pass
    t1 = time.perf_counter()
    timing["planning"] += t1 - t0
    if plan is None:
        return None
    xy = plan.xy
    v = smooth_velocity(np.hypot(*np.diff(xy, axis=0).T), plan.v_ref, state_a[3], a_max=a_max, v_end=state_b[3])
    traj = Trajectory.from_path(xy, v)
    timing["smoothing"] += time.perf_counter() - t1
    return traj


def observed_trajectory(planner: Planner, track: ObservedTrajectory, radius: float, a_max: float,
                        timing: dict, cache: dict | None = None) -> tuple[Trajectory, int]:
    """The observed part (first to last visible sample) as a :class:`Trajectory`, gaps
    filled; returns it and the number of gaps bridged by interpolation."""
    first, last = track.first_visible, track.last_visible
    t = track.times
    xy_all = np.stack([track.x, track.y], axis=1)
    parts: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
    fallbacks = 0
    dt_in = 0.0  # time step into the first sample of the next visible run [s]
    k = first
    for i, j in track.gaps() + [(last, None)]:
        run = slice(k, i + 1)  # visible samples k..i
        dts = np.concatenate([[dt_in], np.diff(t[run])])
        parts.append((xy_all[run], track.speed[run], track.heading[run], dts))
        if j is None:
            break
        key = (float(t[i]), float(t[j])) + track.state(i) + track.state(j)
        fill = cache.get(key) if cache is not None else None
        if fill is None:
            fill = _fill(planner, track, i, j, radius, a_max, timing)
            if cache is not None:
                cache[key] = fill
        pts, vel, hd, dts, dt_in, fell_back = fill
        fallbacks += fell_back
        parts.append((pts, vel, hd, dts))
        k = j
    xy, v, h, dt = (np.concatenate([p[c] for p in parts]) for c in range(4))
    return Trajectory(xy, v, h, dt), fallbacks


def _fill(planner: Planner, track: ObservedTrajectory, i: int, j: int, radius: float, a_max: float,
          timing: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, float, int]:
    """Points strictly between samples i and j (the plan without its first point), their
    velocities, headings and time steps, the time step into sample j [s], and 1 when
    interpolation was used (else 0)."""
    traj = plan_between(planner, track.state(i), track.state(j), radius, a_max, timing)
    if traj is not None and len(traj) >= 2:
        b = track.state(j)
        ds = float(np.hypot(b[0] - traj.xy[-1, 0], b[1] - traj.xy[-1, 1]))
        dt_next = ds / max(0.5 * (traj.velocity[-1] + b[3]), 0.05)
        return traj.xy[1:], traj.velocity[1:], traj.heading[1:], traj.dt[1:], dt_next, 0
    t = track.times
    w = (t[i + 1:j] - t[i]) / (t[j] - t[i])
    a, b = np.array(track.state(i)), np.array(track.state(j))
    xy = a[:2] + w[:, None] * (b[:2] - a[:2])
    v = a[3] + w * (b[3] - a[3])
    h = np.full(len(w), np.arctan2(b[1] - a[1], b[0] - a[0]) if np.hypot(*(b[:2] - a[:2])) > 1e-6 else a[2])
    dts = np.diff(t[i:j])
    return xy, v, h, dts, float(t[j] - t[j - 1]), 1


__all__ = ["observed_trajectory", "plan_between", "pose_lanes", "start_lanes"]
