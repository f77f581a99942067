"""Velocity smoothing of a planned path (IGP2's velocity smoother, solved exactly).

The problem (OGRIT paper: v_max = the lane's speed limit, a_max = 5 m/s^2, dt = 0.1 s,
the sum of squares of the deviation from the desired velocities)::

    minimise   sum_k (v_k - v_ref_k)^2
    subject to v_0 = v0,  v_k <= min(v_ref_k, v_max_k),  |dv/dt| <= a_max

The reference solves it with IPOPT on windows of 10 steps of dt = 0.1 s (x_{k+1} =
x_k + v_k dt, |v_{k+1} - v_k| <= a_max dt). Here it is solved on the path's own points
(spacing 0.25 m), where |dv/dt| <= a_max is |v_k^2 - v_{k-1}^2| <= 2 a_max ds_k (the
continuous-time form of the reference's per-step bound a_max dt). The feasible set
is a lattice (closed under the pointwise maximum) and the objective decreases in
every v_k below v_ref_k, so the pointwise largest feasible profile is the exact
optimum: one backward pass (deceleration limit towards later bounds) and one forward
pass (acceleration limit from v0), each a cumulative minimum over
v^2 +- 2 a_max s (vectorised, O(n), deterministic, no solver).

When v0 is above what the deceleration limit allows (the vehicle is faster than the
plan wants near a curve), the result is the pointwise larger of that optimum (with
v_0 free) and the hardest braking curve from v0 (v^2 = v0^2 - 2 a_max s): still within
the acceleration limits, with v <= v_ref relaxed where needed, as in the reference's
fallbacks. The
reference's extra smoothness term (lambda = 10, sum of dv^2) and v_min = 1 are not used.
"""

from __future__ import annotations

import numpy as np

A_MAX = 5.0  # [m/s^2]
DT = 0.1  # [s] the reference's time step; a_max * DT is its per-step bound


def smooth_velocity(ds: np.ndarray, v_ref: np.ndarray, v0: float, *, a_max: float = A_MAX,
                    v_end: float | None = None) -> np.ndarray:
    """Smoothed velocities (n,) [m/s] at the path points.

    Args:
        ds: (n-1,) segment lengths [m].  v_ref: (n,) desired velocities [m/s], already
            capped by the speed limit.  v0: initial velocity [m/s] (fixed).
        a_max: acceleration limit [m/s^2].  v_end: if given, the final velocity is
            capped at it (used when filling occlusion gaps towards a seen state).
    """
    ub = np.maximum(np.asarray(v_ref, dtype=float), 0.0).copy()
    n = len(ub)
    if n == 0:
        return ub
    if v_end is not None:
        ub[-1] = min(ub[-1], max(v_end, 0.0))
    two_a = 2.0 * a_max
    cum = np.concatenate([[0.0], np.cumsum(np.asarray(ds, dtype=float))])  # S_k [m]
    # backward pass: v_k^2 <= min_{j >= k} (ub_j^2 + 2 a (S_j - S_k)) (able to brake for later bounds)
    sq = np.minimum.accumulate((ub * ub + two_a * cum)[::-1])[::-1] - two_a * cum
    # forward pass from the fixed v0: v_k^2 <= min(v0^2 + 2 a S_k, min_{1<=j<=k} (sq_j + 2 a (S_k - S_j)))
    v0 = max(float(v0), 0.0)
    head = np.concatenate([[v0 * v0], (sq - two_a * cum)[1:]])
    out_sq = np.minimum.accumulate(head) + two_a * cum
    out_sq[1:] = np.minimum(out_sq[1:], sq[1:])
    # too fast for the bounds: brake as hard as allowed until the profile is met (bound relaxed)
    out_sq = np.maximum(out_sq, v0 * v0 - two_a * cum)
    out = np.sqrt(np.maximum(out_sq, 0.0))
    out[0] = v0
    return out


__all__ = ["smooth_velocity", "A_MAX", "DT"]
