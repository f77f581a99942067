"""Compiled kernels of the shadow region (numba; see :mod:`recognizer.occlusion.kernels.occlusion_jit`): the
rings of :func:`recognizer.occlusion.region.shadow_region`, built as
:func:`recognizer.occlusion.region.shadow_region_arrays` builds them (cut angles, the nearest
chord of each angle interval, one ring per run of covered intervals), and the visible ring
(:func:`visible_ring`, the same envelope against the range polygon). Its trigonometric
functions may differ from numpy's in the last bit, so the regions agree to ~1e-12 m, not
bit for bit (``tests/recognizer/test_occlusion_jit.py``).
"""

from __future__ import annotations

import numpy as np

from recognizer.occlusion.kernels.jit_cache import njit
from recognizer.occlusion.kernels.shadows import ARC_N, CULL_ANGLE, TWO_PI


@njit(cache=True, nogil=True)
def _wrap(x):
    """:func:`recognizer.occlusion.kernels.shadows.wrap_angle` of one angle [rad]."""
    return x + TWO_PI if x < 0 else x


@njit(cache=True, nogil=True)
def _cut_angles(v1, d, a1, span, radius):
    """:func:`recognizer.occlusion.region._cut_angles`: sorted distinct angles [rad] where the
    envelope of the chords ``v1 + t d`` may change."""
    n = len(v1)
    cuts = np.empty(2 * n + 2 + 2 * n + n * (n - 1) // 2)
    q = 0
    for j in range(n):
        cuts[q] = a1[j]
        cuts[q + 1] = _wrap(a1[j] + span[j] - TWO_PI)
        q += 2
    cuts[q], cuts[q + 1] = 0.0, TWO_PI
    q += 2
    r2 = radius ** 2
    for j in range(n):
        vx, vy, dx, dy = v1[j, 0], v1[j, 1], d[j, 0], d[j, 1]
        ex, ey = vx + dx, vy + dy
        if not (vx ** 2 + vy ** 2 > r2 or ex ** 2 + ey ** 2 > r2):
            continue  # both ends within range: no crossing with the circle
        A, B = dx * dx + dy * dy, 2 * (vx * dx + vy * dy)
        disc = np.sqrt(max(B * B - 4 * A * ((vx * vx + vy * vy) - r2), 0.0))
        for t in ((-B - disc) / (2 * A), (-B + disc) / (2 * A)):
            if 0 < t < 1:
                cuts[q] = _wrap(np.arctan2(vy + t * dy, vx + t * dx))
                q += 1
    for j in range(n):
        for k in range(j + 1, n):
            g = a1[k] - a1[j]
            g += TWO_PI if g < 0 else 0.0
            if not (g <= span[j] + 2 * CULL_ANGLE or TWO_PI - g <= span[k] + 2 * CULL_ANGLE):
                continue
            den = d[j, 0] * d[k, 1] - d[j, 1] * d[k, 0]
            wx, wy = v1[k, 0] - v1[j, 0], v1[k, 1] - v1[j, 1]
            if den == 0:
                continue
            t = (wx * d[k, 1] - wy * d[k, 0]) / den
            u = (wx * d[j, 1] - wy * d[j, 0]) / den
            if 0 < t < 1 and 0 < u < 1:
                cuts[q] = _wrap(np.arctan2(v1[j, 1] + t * d[j, 1], v1[j, 0] + t * d[j, 0]))
                q += 1
    return np.unique(cuts[:q])


@njit(cache=True, nogil=True)
def _envelope(v1, v2, radius):
    """:func:`recognizer.occlusion.region._envelope` over the angle intervals between the cut
    angles: (lo (K,), hi (K,) [rad], nearest chord of each or -1 (K,), its end points (K, 2, 2) [m])."""
    n = len(v1)
    d = v2 - v1
    nrm = np.empty((n, 2))
    c = np.empty(n)
    a1 = np.empty(n)
    span = np.empty(n)
    for j in range(n):
        nrm[j, 0], nrm[j, 1] = d[j, 1], -d[j, 0]
        c[j] = nrm[j, 0] * v1[j, 0] + nrm[j, 1] * v1[j, 1]
        a1[j] = _wrap(np.arctan2(v1[j, 1], v1[j, 0]))
        span[j] = _wrap(_wrap(np.arctan2(v2[j, 1], v2[j, 0])) - a1[j])
    theta = _cut_angles(v1, d, a1, span, radius)
    K = 0
    lo = np.empty(len(theta))
    hi = np.empty(len(theta))
    for q in range(len(theta) - 1):
        if theta[q + 1] - theta[q] > 1e-12:
            lo[K], hi[K] = theta[q], theta[q + 1]
            K += 1
    active = np.full(K, -1, np.int64)
    env = np.zeros((K, 2, 2))
    for q in range(K):
        mid = 0.5 * (lo[q] + hi[q])
        ux, uy = np.cos(mid), np.sin(mid)
        best, rho_best = -1, np.inf
        for j in range(n):
            if _wrap(mid - a1[j]) < span[j]:
                rho = c[j] / (ux * nrm[j, 0] + uy * nrm[j, 1])
                if rho < rho_best:
                    best, rho_best = j, rho
        if best >= 0 and rho_best < radius:
            active[q] = best
            for e, ang in ((0, lo[q]), (1, hi[q])):
                cx, cy = np.cos(ang), np.sin(ang)
                s = c[best] / (cx * nrm[best, 0] + cy * nrm[best, 1])
                env[q, e, 0], env[q, e, 1] = cx * s, cy * s
    return lo[:K], hi[:K], active, env


@njit(cache=True, nogil=True)
def region_rings(v1, v2, radius, ox, oy):
    """The rings of :func:`recognizer.occlusion.region.shadow_region` (the same construction):
    returns (kind, points (P, 2) [m], ring index (P,), runs): kind 0 = nothing occluded within
    range, 1 = all directions (``points`` is the hole of the range disc), 2 = ``runs``
    polygons (envelope outwards, the range circle back), offset by (``ox``, ``oy``) and without
    consecutive near-duplicate points (the last and first of a ring included)."""
    empty = (0, np.zeros((0, 2)), np.zeros(0, np.int64), 0)
    if len(v1) == 0:
        return empty
    lo, hi, active, env = _envelope(v1, v2, radius)
    K = len(lo)
    n_cov = 0
    first_gap = -1
    for q in range(K):
        if active[q] >= 0:
            n_cov += 1
        elif first_gap < 0:
            first_gap = q
    if n_cov == 0:
        return empty
    step = TWO_PI / ARC_N
    pts = np.empty((4 * K + ARC_N + 8, 2))  # env <= 2K, arcs <= ARC_N + 3 per run, runs <= K
    ring = np.empty(len(pts), np.int64)
    P = 0
    last = np.array([np.nan, np.nan, -1.0])
    if n_cov == K:  # every direction: the hole of the range disc
        for q in range(K):
            for e in range(2):
                P = _push(pts, ring, last, P, env[q, e, 0] + ox, env[q, e, 1] + oy, 0)
        P = _close(pts, 0, P)
        return 1, pts[:P], ring[:P], 1
    runs = 0
    q = 0
    while q < K:  # runs of covered intervals in the order starting at the first gap
        i = (first_gap + q) % K
        if active[i] < 0:
            q += 1
            continue
        q0 = q
        start = P
        while q < K and active[(first_gap + q) % K] >= 0:
            q += 1
        i0, i1 = (first_gap + q0) % K, (first_gap + q - 1) % K
        ts = lo[i0] + (TWO_PI if i0 < first_gap else 0.0)
        te = hi[i1] + (TWO_PI if i1 < first_gap else 0.0)
        for qq in range(q0, q):
            ii = (first_gap + qq) % K
            for e in range(2):
                P = _push(pts, ring, last, P, env[ii, e, 0] + ox, env[ii, e, 1] + oy, runs)
        P = _push(pts, ring, last, P, radius * np.cos(te) + ox, radius * np.sin(te) + oy, runs)
        k_top = int(np.floor((te - 1e-12) / step))
        k_bot = int(np.floor(ts / step)) + 1
        for kk in range(k_top, k_bot - 1, -1):
            ang = kk * step
            P = _push(pts, ring, last, P, radius * np.cos(ang) + ox, radius * np.sin(ang) + oy, runs)
        P = _push(pts, ring, last, P, radius * np.cos(ts) + ox, radius * np.sin(ts) + oy, runs)
        P = _close(pts, start, P)
        runs += 1
    return 2, pts[:P], ring[:P], runs


@njit(cache=True, nogil=True)
def _close(pts, start, P):
    """The end of the ring ``pts[start:P]`` without its last point when that lies within 1e-7 m of
    its first (closing the ring makes them one point; a near-duplicate there is a zero-length edge,
    which GEOS calls a self-intersection), keeping at least three points."""
    if P - start > 3 and np.hypot(pts[P - 1, 0] - pts[start, 0], pts[P - 1, 1] - pts[start, 1]) <= 1e-7:
        return P - 1
    return P


@njit(cache=True, nogil=True)
def _push(pts, ring, last, P, x, y, r):
    """Append (x, y) to ring ``r`` unless it lies within 1e-7 m of the previous candidate point
    of that ring (``last``: x, y, ring of the previous candidate, kept or not; as the array
    version compares consecutive points). The first point of a ring is always kept."""
    same = last[2] == r and np.hypot(x - last[0], y - last[1]) <= 1e-7
    last[0], last[1], last[2] = x, y, r
    if same:
        return P
    pts[P, 0], pts[P, 1] = x, y
    ring[P] = r
    return P + 1


@njit(cache=True, nogil=True)
def _chord_radius(ux, uy, e0x, e0y, e1x, e1y):
    """Distance [m] from the centre to the line through (e0, e1) along the unit direction (ux, uy)."""
    fx, fy = e1x - e0x, e1y - e0y
    return (e0x * fy - e0y * fx) / (ux * fy - uy * fx)


@njit(cache=True, nogil=True)
def visible_ring(v1, v2, radius, ox, oy):
    """The visible part of the range polygon, as one ring (P, 2) [m] (counter-clockwise, from
    angle 0, without the closing point), offset by (``ox``, ``oy``), and whether it passed the
    check of :func:`_star_shaped` (it is simple by construction; the check guards the clipper
    against a numerical surprise, and a ring that fails goes to GEOS): along each direction the
    nearer of the envelope of the chords (where a chord covers it) and the range polygon (the
    ``ARC_N``-gon of :attr:`recognizer.occlusion.detector.OcclusionResult.disc`). Its complement is the
    occluded region (in the shadows or beyond range), so a lane's occluded part is the lane
    minus this ring: the same set as the shadow region's part plus the part beyond the range
    polygon, without a union."""
    step = TWO_PI / ARC_N
    if len(v1):
        lo, hi, active, env = _envelope(v1, v2, radius)
    else:
        lo, hi = np.zeros(1), np.full(1, TWO_PI)
        active, env = np.full(1, -1, np.int64), np.zeros((1, 2, 2))
    K = len(lo)
    pts = np.empty((6 * K + 2 * ARC_N + 8, 2))
    ring = np.empty(len(pts), np.int64)
    last = np.array([np.nan, np.nan, -1.0])
    P = 0
    cuts = np.empty(ARC_N + 2)
    vert = np.empty((ARC_N + 1, 2))  # the polygon's vertices, once per call
    for k in range(ARC_N + 1):
        vert[k, 0], vert[k, 1] = radius * np.cos(k * step), radius * np.sin(k * step)
    for q in range(K):
        a0, a1 = lo[q], hi[q]
        m = 0  # the sub-interval ends: a0, the polygon's vertices strictly inside, a1
        cuts[m] = a0
        m += 1
        for kk in range(int(np.floor(a0 / step)) + 1, int(np.ceil(a1 / step))):
            if a0 < kk * step < a1:
                cuts[m] = kk * step
                m += 1
        cuts[m] = a1
        m += 1
        on = active[q] >= 0
        e0x, e0y, e1x, e1y = env[q, 0, 0], env[q, 0, 1], env[q, 1, 0], env[q, 1, 1]
        ubx, uby = np.cos(a0), np.sin(a0)
        for i in range(m - 1):
            al, be = cuts[i], cuts[i + 1]
            k = min(max(int(np.floor(0.5 * (al + be) / step)), 0), ARC_N - 1)  # the polygon's edge here
            vx, vy = vert[k, 0], vert[k, 1]
            ex, ey = vert[k + 1, 0] - vx, vert[k + 1, 1] - vy
            uax, uay = ubx, uby  # (this sub-interval starts where the last one ended)
            ubx, uby = np.cos(be), np.sin(be)
            pa = (vx * ey - vy * ex) / (uax * ey - uay * ex)  # the polygon along al and be
            pb = (vx * ey - vy * ex) / (ubx * ey - uby * ex)
            ca = _chord_radius(uax, uay, e0x, e0y, e1x, e1y) if on else np.inf
            cb = _chord_radius(ubx, uby, e0x, e0y, e1x, e1y) if on else np.inf
            if ca > pa:
                P = _push(pts, ring, last, P, pa * uax + ox, pa * uay + oy, 0)
            elif i == 0:  # the envelope's own end point
                P = _push(pts, ring, last, P, e0x + ox, e0y + oy, 0)
            else:
                P = _push(pts, ring, last, P, ca * uax + ox, ca * uay + oy, 0)
            if on and (ca - pa) * (cb - pb) < 0:  # the chord crosses the polygon's edge in between
                fx, fy = e1x - e0x, e1y - e0y
                t = ((vx - e0x) * ey - (vy - e0y) * ex) / (fx * ey - fy * ex)
                P = _push(pts, ring, last, P, e0x + t * fx + ox, e0y + t * fy + oy, 0)
            if i == m - 2:
                if cb > pb:
                    P = _push(pts, ring, last, P, pb * ubx + ox, pb * uby + oy, 0)
                else:
                    P = _push(pts, ring, last, P, e1x + ox, e1y + oy, 0)
    P = _close(pts, 0, P)
    return pts[:P], _star_shaped(pts[:P], ox, oy)


@njit(cache=True, nogil=True)
def _star_shaped(pts, ox, oy):
    """Whether the ring's points go once around (``ox``, ``oy``) counter-clockwise, their angles
    never decreasing and at most two at one angle (a radial step): then the ring is simple."""
    n = len(pts)
    if n < 3:
        return False
    total = 0.0
    same = 0
    prev = np.arctan2(pts[n - 1, 1] - oy, pts[n - 1, 0] - ox)
    for i in range(n):
        a = np.arctan2(pts[i, 1] - oy, pts[i, 0] - ox)
        d = a - prev
        if d < -np.pi:
            d += TWO_PI
        elif d > np.pi:
            d -= TWO_PI
        if d < -1e-12:
            return False
        if d <= 1e-12:
            same += 1
            if same > 1:
                return False
        else:
            same = 0
        total += d
        prev = a
    return abs(total - TWO_PI) < 1e-6


__all__ = ["region_rings", "visible_ring"]
