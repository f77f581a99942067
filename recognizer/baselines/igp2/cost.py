"""IGP2's trajectory cost (R = -cost), with the reference's terms, limits and per-dataset weights.

Each term is computed up to the first point inside the goal (index ``g``)::

    time                  elapsed time at the goal point [s]
    q in {velocity, acceleration, jerk, angular_velocity, angular_acceleration, curvature}:
                          sum_k dt_k |clip(q_k, -L_q, L_q) / L_q|
    heading               sum_k dt_k ((unwrap h)_k mod 2 pi) / (2 pi)     (not clipped)

Derivatives are backward differences over the time steps (dt = segment length / mean
speed for planned parts, the sample intervals for observed parts); acceleration,
jerk, angular velocity, angular acceleration and curvature are zeroed where they
exceed 100, 1000, 10, 1000 and 1000, and every derived quantity is 0 where the speed
is <= VELOCITY_STOP (1 m/s, the reference's experiments). Curvature is
det(g', g'') / |g'|^3 with derivatives by point index.

Limits are the reference's inD maxima, except velocity, which is the speed limit (as
in its experiments, the recording's; here the highest speed limit of the map's car
lanes, ``InversePlanner.speed_limit``). Weights
(``WEIGHTS``): ``ind`` heading 1000 only, ``round`` time 0.01, acceleration 0.01,
heading 10, angular velocity 0.01 (the reference's dataset configs); ``opendd`` has no
config in the reference: its scenarios are roundabouts, so it uses ``round``'s;
``default`` is the reference Cost class's default (every weight 1).

:func:`resampled_difference` is the reference's dataset-experiment scheme: the two
trajectories resampled to a common number of points along their arc length and
compared term by term (always >= 0; the reward difference is its negative). Headings are
unwrapped before resampling, and the second profile is shifted by a multiple of 2 pi to
start within pi of the first (both start at the vehicle's first observed state): the
reference splines the raw heading in (-pi, pi], which jumps by 2 pi where a westbound
trajectory crosses +-pi, and two westbound profiles that start on either side of +-pi
would otherwise differ by almost 2 pi everywhere. A plan that turns a full circle more
(once round a ring) still differs by its extra turning.
"""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from recognizer.baselines.igp2.trajectory import IGP2Error, Trajectory, path_dt, unwrap

TERMS = ("time", "velocity", "acceleration", "jerk", "heading", "angular_velocity", "angular_acceleration",
         "curvature")
# LIMITS: each term's normaliser; _ZEROED_ABOVE: samples at least this large are zeroed (noise).
# Both in the term's unit: velocity [m/s], acceleration [m/s^2], jerk [m/s^3], heading [rad],
# angular velocity [rad/s], angular acceleration [rad/s^2], curvature [1/m]
LIMITS = MappingProxyType({"velocity": 19.214, "acceleration": 4.3442, "jerk": 125.63, "heading": 2 * np.pi,
                           "angular_velocity": 1.013, "angular_acceleration": 35.127, "curvature": 108.04})
_ZEROED_ABOVE = {"acceleration": 100.0, "jerk": 1000.0, "angular_velocity": 10.0, "angular_acceleration": 1000.0,
                 "curvature": 1000.0}
VELOCITY_STOP = 1.0  # [m/s]


def _w(**kw) -> MappingProxyType:
    return MappingProxyType({t: float(kw.get(t, 0.0)) for t in TERMS})


WEIGHTS = MappingProxyType({
    "ind": _w(heading=1000.0),
    "round": _w(time=0.01, acceleration=0.01, heading=10.0, angular_velocity=0.01),
    "opendd": _w(time=0.01, acceleration=0.01, heading=10.0, angular_velocity=0.01),
    "default": _w(**{t: 1.0 for t in TERMS}),
})


def dataset_weights(dataset: str, override=None) -> dict[str, float]:
    """Weights of ``dataset`` ('ind', 'round', 'opendd', 'default'), updated by ``override``."""
    if dataset not in WEIGHTS:
        raise IGP2Error(f"unknown dataset kind {dataset!r}; expected one of {sorted(WEIGHTS)}")
    w = dict(WEIGHTS[dataset])
    for k, v in (override or {}).items():
        if k not in w:
            raise IGP2Error(f"unknown cost term {k!r} in weights; expected one of {TERMS}")
        if not np.isfinite(v) or v < 0:
            raise IGP2Error(f"cost weight {k!r} must be finite and >= 0, got {v!r}")
        w[k] = float(v)
    return w


def _bdiff(q: np.ndarray, dt: np.ndarray) -> np.ndarray:
    out = np.zeros_like(q)
    if len(q) > 1:
        out[1:] = np.diff(q) / np.maximum(dt[1:], 1e-6)
    return out


def derivatives(traj: Trajectory) -> dict[str, np.ndarray]:
    """Per-point acceleration, jerk, angular velocity/acceleration and curvature (zeroed as documented)."""
    dt, v = traj.dt, traj.velocity
    heading = unwrap(traj.heading)
    out = {"acceleration": _bdiff(v, dt)}
    out["jerk"] = _bdiff(out["acceleration"], dt)
    out["angular_velocity"] = _bdiff(heading, dt)
    out["angular_acceleration"] = _bdiff(out["angular_velocity"], dt)
    if len(traj) >= 3:
        d1 = np.gradient(traj.xy, axis=0)
        d2 = np.gradient(d1, axis=0)
        with np.errstate(divide="ignore", invalid="ignore"):
            kappa = (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.hypot(d1[:, 0], d1[:, 1]) ** 3
        out["curvature"] = np.nan_to_num(kappa, nan=0.0, posinf=0.0, neginf=0.0)
    else:
        out["curvature"] = np.zeros(len(traj))
    stopped = v <= VELOCITY_STOP
    for k, q in out.items():
        q[(np.abs(q) >= _ZEROED_ABOVE[k]) | stopped] = 0.0
    return out


def goal_index(xy: np.ndarray, goal, radius: float) -> int | None:
    """First index of a point within ``radius`` [m] of ``goal``, or None."""
    d = np.hypot(xy[:, 0] - goal[0], xy[:, 1] - goal[1])
    hit = np.flatnonzero(d <= radius)
    return int(hit[0]) if len(hit) else None


def cost_terms(traj: Trajectory, end: int, velocity_limit: float) -> dict[str, float]:
    """The unweighted terms of ``traj`` up to index ``end`` (inclusive)."""
    n = end + 1
    dt = traj.dt[:n]
    der = derivatives(Trajectory(traj.xy[:n], traj.velocity[:n], traj.heading[:n], dt))
    terms = {"time": float(dt.sum())}
    lim_v = float(velocity_limit)
    terms["velocity"] = float(dt @ (np.clip(traj.velocity[:n], 0.0, lim_v) / lim_v))
    for k in ("acceleration", "jerk", "angular_velocity", "angular_acceleration", "curvature"):
        lim = LIMITS[k]
        terms[k] = float(dt @ np.abs(np.clip(der[k], -lim, lim) / lim))
    h = np.mod(unwrap(traj.heading[:n]), 2 * np.pi) / LIMITS["heading"]
    terms["heading"] = float(dt @ h)
    return {k: terms[k] for k in TERMS}


def _resample(traj: Trajectory, end: int, n: int) -> Trajectory:
    """The first ``end`` points (the goal point excluded, as the reference), stopped points
    removed (unless nearly all are), resampled to ``n`` points equally spaced in arc length."""
    xy, v, h = traj.xy[:end], traj.velocity[:end], unwrap(traj.heading[:end])
    moving = v > VELOCITY_STOP
    if 0 < (~moving).sum() < len(v) - 1:
        xy, v, h = xy[moving], v[moving], h[moving]
    u = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
    u_new = np.linspace(0.0, u[-1], n)
    new_xy = np.stack([np.interp(u_new, u, xy[:, 0]), np.interp(u_new, u, xy[:, 1])], axis=1)
    new_v = np.interp(u_new, u, v)
    return Trajectory(new_xy, new_v, np.interp(u_new, u, h), path_dt(new_xy, new_v))


def _aligned(h: np.ndarray, start: float) -> np.ndarray:
    """An unwrapped heading profile [rad] shifted by a multiple of 2 pi to start within pi of ``start``."""
    return h + 2 * np.pi * np.round((start - h[0]) / (2 * np.pi))


def resampled_difference(traj1: Trajectory, end1: int, traj2: Trajectory, end2: int,
                         velocity_limit: float) -> dict[str, float]:
    """The reference's ``cost_difference_resampled`` terms (unweighted): both trajectories
    cut before their goal index, resampled to the shorter length in arc length (linear
    interpolation; the reference fits an interpolating spline, s = 0), then
    |duration difference| and the mean absolute difference of each normalised quantity."""
    n = min(end1, end2)
    if n < 2:
        return {k: 0.0 for k in TERMS}
    a, b = _resample(traj1, end1, n), _resample(traj2, end2, n)
    da, db = derivatives(a), derivatives(b)
    lim_v = float(velocity_limit)
    out = {"time": abs(a.duration - b.duration),
           "velocity": float(np.mean(np.abs(np.clip(a.velocity, 0, lim_v) - np.clip(b.velocity, 0, lim_v)) / lim_v)),
           "heading": float(np.mean(np.abs(a.heading - _aligned(b.heading, a.heading[0]))) / LIMITS["heading"])}
    for k in ("acceleration", "jerk", "angular_velocity", "angular_acceleration", "curvature"):
        lim = LIMITS[k]
        out[k] = float(np.mean(np.abs(np.clip(da[k], -lim, lim) - np.clip(db[k], -lim, lim))) / lim)
    return {k: out[k] for k in TERMS}


def total_cost(terms: dict[str, float], weights: dict[str, float]) -> float:
    """sum_w w * term."""
    return float(sum(weights[k] * terms[k] for k in TERMS))


__all__ = ["TERMS", "LIMITS", "WEIGHTS", "VELOCITY_STOP", "dataset_weights", "derivatives", "goal_index", "cost_terms",
           "resampled_difference", "total_cost"]
