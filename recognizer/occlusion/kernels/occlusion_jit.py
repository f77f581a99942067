"""Compiled kernels of the occlusion detector (numba), with the array kernels of
:mod:`recognizer.occlusion.kernels.shadows` as their reference.

The vectorised numpy kernels pay ~5 us per array call, and one ego's occlusion pass makes
hundreds of them on a small scene; these loops do the same arithmetic (the same Cyrus-Beck
clipping, range intervals and coverage sweep, in float64 and in the same order) with no call
overhead and no culling (the shadow region's kernels are in :mod:`recognizer.occlusion.kernels.region_jit`) (culling only skips pairs whose intervals are empty, so the results
are the same; ``tests/recognizer/test_occlusion_jit.py`` compares the two on random and
recorded scenes).

Without numba (``import numba`` fails) or with ``OGRIT_SIM_NO_JIT=1`` in the environment,
:data:`AVAILABLE` is False and the detector uses the array kernels. Compiled code is cached
next to this file (``__pycache__``) or in the user's cache folder, so only the first run on a machine
compiles (~30 s); on a read-only install in a private temporary folder
(:mod:`recognizer.occlusion.kernels.jit_cache`).
"""

from __future__ import annotations

import numpy as np

from recognizer.occlusion.kernels.shadows import EPS

from recognizer.occlusion.kernels.jit_cache import AVAILABLE, njit  # noqa: F401  (njit: read-only installs too)


@njit(cache=True, nogil=True)
def _outside(ax, ay, bx, by, radius, out_lo, out_hi):
    """The (at most two) parts of segment ``a + t b`` beyond ``radius``, as
    :func:`recognizer.occlusion.kernels.shadows.outside_intervals` gives them, into ``out_lo``/``out_hi`` (2,)."""
    A = bx * bx + by * by
    B = 2 * (ax * bx + ay * by)
    C = ax * ax + ay * ay - radius ** 2
    disc = B * B - 4 * A * C
    sq = np.sqrt(max(disc, 0.0))
    t1 = (-B - sq) / (2 * A) if A > 0 else -np.inf
    t2 = (-B + sq) / (2 * A) if A > 0 else np.inf
    never_inside = (disc <= 0) or (A == 0 and C >= 0)
    out_lo[0], out_hi[0], out_lo[1], out_hi[1] = np.inf, -np.inf, np.inf, -np.inf
    if t1 >= 0 and not never_inside:
        out_lo[0], out_hi[0] = 0.0, min(t1, 1.0)
    if t2 <= 1 and not never_inside:
        out_lo[1], out_hi[1] = max(t2, 0.0), 1.0
    if never_inside and C >= 0:
        out_lo[0], out_hi[0] = 0.0, 1.0


@njit(cache=True, nogil=True)
def _clip(ax, ay, bx, by, w, c, j):
    """Cyrus-Beck interval (lo, hi) of segment ``a + t b``, t in [0, 1], inside shadow ``j``
    (half-planes ``w`` (n, 3, 2), ``c`` (n, 3)); (inf, -inf) when empty
    (:func:`recognizer.occlusion.kernels.shadows.pair_intervals`)."""
    lo, hi, bad = 0.0, 1.0, False
    for k in range(3):
        wx, wy = w[j, k, 0], w[j, k, 1]
        num = ax * wx + ay * wy
        if k == 2:
            num -= c[j, k]
        nden = bx * -wx + by * -wy
        if nden < 0:
            lo = max(lo, num / nden)
        elif nden > 0:
            hi = min(hi, num / nden)
        elif num < 0:
            bad = True
    if bad or lo > hi:
        return np.inf, -np.inf
    return lo, hi


@njit(cache=True, nogil=True)
def _covered(lo, hi, n):
    """Whether the first ``n`` intervals cover [0, 1] up to gaps of ``EPS``
    (:func:`recognizer.occlusion.kernels.shadows.covered`; empty intervals are never stored)."""
    if n == 0:
        return False
    order = np.argsort(lo[:n])
    before, reach = 0.0, -np.inf
    for q in range(n):
        i = order[q]
        if lo[i] > before + EPS and before < 1.0 - EPS:
            return False
        reach = max(reach, hi[i])
        before = max(reach, 0.0)
    return reach >= 1.0 - EPS


@njit(cache=True, nogil=True)
def _box_covered(rel, i, w, c, use, radius, lo, hi):
    """Whether every edge of box ``i`` of ``rel`` (m, k, 2) is covered by the shadows where
    ``use`` (n,) and its parts beyond ``radius``."""
    k = rel.shape[1]
    out_lo, out_hi = np.empty(2), np.empty(2)
    for e in range(k):
        ax, ay = rel[i, e, 0], rel[i, e, 1]
        nx = (e + 1) % k
        bx, by = rel[i, nx, 0] - ax, rel[i, nx, 1] - ay
        cnt = 0
        _outside(ax, ay, bx, by, radius, out_lo, out_hi)
        for q in range(2):
            if out_lo[q] <= out_hi[q]:
                lo[cnt], hi[cnt] = out_lo[q], out_hi[q]
                cnt += 1
        for j in range(len(use)):
            if use[j]:
                a, b = _clip(ax, ay, bx, by, w, c, j)
                if a <= b:
                    lo[cnt], hi[cnt] = a, b
                    cnt += 1
        if not _covered(lo, hi, cnt):
            return False
    return True


@njit(cache=True, nogil=True)
def hidden_and_skipped(rel, w, c, owner, dist, radius):
    """:func:`recognizer.occlusion.kernels.reference.hidden_and_skipped` compiled: boxes ``rel``
    (m, k, 2) [m, ego at origin], shadows by their half-planes ``w`` (n, 3, 2), ``c`` (n, 3) and
    ``owner`` (n,) (-1: a building), ``dist`` (m,) each box's nearest corner [m]. Returns
    (hidden (m,), skipped (n,)): hidden = covered by the shadows of the other obstacles and the
    range; a shadow is skipped when its box is covered by strictly nearer obstacles' shadows."""
    m, n = rel.shape[0], len(owner)
    hidden = np.zeros(m, np.bool_)
    by_nearer = np.zeros(m, np.bool_)
    lo, hi = np.empty(n + 2), np.empty(n + 2)
    use = np.zeros(n, np.bool_)
    for i in range(m):
        farther = False
        for j in range(n):
            o = owner[j]
            use[j] = o < 0 or (o != i and dist[o] < dist[i])
            farther |= o >= 0 and o != i and not use[j]
        by_nearer[i] = _box_covered(rel, i, w, c, use, radius, lo, hi)
        if by_nearer[i] or not farther:
            hidden[i] = by_nearer[i]
            continue
        for j in range(n):
            use[j] = owner[j] != i
        hidden[i] = _box_covered(rel, i, w, c, use, radius, lo, hi)
    skipped = np.zeros(n, np.bool_)
    for j in range(n):
        skipped[j] = owner[j] >= 0 and by_nearer[owner[j]]
    return hidden, skipped


# --------------------------------------------------------------------------- polylines

@njit(cache=True, nogil=True)
def stretches(pts, starts, ex, ey, w, c, radius):
    """:meth:`recognizer.occlusion.detector.OcclusionResult.occluded_stretches_many` compiled: the polylines
    are ``pts[starts[i]:starts[i + 1]]`` (N, 2) [m]; the ego is at (``ex``, ``ey``), the shadows
    are given by their half-planes ``w``, ``c`` (relative to the ego). Returns (merged (M, 2)
    [m along each line], bounds (L + 1,)): line ``i``'s stretches are ``merged[bounds[i]:bounds[i + 1]]``,
    computed with the same sums as the array version (global running length, lines shifted
    past each other for one merge sweep)."""
    L = len(starts) - 1
    n_seg = 0
    for i in range(L):
        n_seg += max(starts[i + 1] - starts[i] - 1, 0)
    ax, ay = np.empty(n_seg), np.empty(n_seg)
    bx, by = np.empty(n_seg), np.empty(n_seg)
    seg, cum = np.empty(n_seg), np.empty(n_seg)
    owner = np.empty(n_seg, np.int64)
    first = np.empty(L, np.int64)
    q, total = 0, 0.0
    for i in range(L):
        first[i] = q
        for k in range(starts[i], starts[i + 1] - 1):
            ax[q], ay[q] = pts[k, 0] - ex, pts[k, 1] - ey
            bx[q], by[q] = pts[k + 1, 0] - pts[k, 0], pts[k + 1, 1] - pts[k, 1]
            seg[q] = np.hypot(bx[q], by[q])
            total += seg[q]
            cum[q] = total
            owner[q] = i
            q += 1
    n_sh = len(c)
    cap = n_seg * (n_sh + 2)
    st, en = np.empty(cap), np.empty(cap)
    grp = np.empty(cap, np.int64)
    out_lo, out_hi = np.empty(2), np.empty(2)
    P = 0
    for q in range(n_seg):
        f = first[owner[q]]
        s0 = cum[q] - seg[q] - (cum[f] - seg[f])
        _outside(ax[q], ay[q], bx[q], by[q], radius, out_lo, out_hi)
        for r in range(2):
            if out_hi[r] > out_lo[r]:
                st[P], en[P], grp[P] = s0 + out_lo[r] * seg[q], s0 + out_hi[r] * seg[q], owner[q]
                P += 1
        for j in range(n_sh):
            lo, hi = _clip(ax[q], ay[q], bx[q], by[q], w, c, j)
            if hi > lo:
                st[P], en[P], grp[P] = s0 + lo * seg[q], s0 + hi * seg[q], owner[q]
                P += 1
    bounds = np.zeros(L + 1, np.int64)
    merged = np.empty((P, 2))
    if P == 0:
        return merged, bounds
    big = (cum[n_seg - 1] if n_seg else 0.0) + 1.0
    order = np.argsort(st[:P], kind="mergesort")
    order = order[np.argsort(grp[order], kind="mergesort")]  # by line, then start
    M = 0
    reach = -np.inf
    prev_g = -1
    run_g = np.empty(P, np.int64)
    for t in range(P):
        p = order[t]
        g = grp[p]
        s_shift, e_shift = st[p] + g * big, en[p] + g * big
        if t == 0 or s_shift > reach + 1e-9 or g != prev_g:
            merged[M, 0], merged[M, 1], run_g[M] = s_shift, e_shift, g
            M += 1
        else:
            merged[M - 1, 1] = max(merged[M - 1, 1], e_shift)
        reach = max(reach, e_shift)
        prev_g = g
    for r in range(M):
        merged[r, 0] -= run_g[r] * big
        merged[r, 1] -= run_g[r] * big
        bounds[run_g[r] + 1] += 1
    for i in range(L):
        bounds[i + 1] += bounds[i]
    return merged[:M], bounds


@njit(cache=True, nogil=True)
def midpoints(st, lo, hi, clip, cum, xs, ys):
    """Middle points (x, y) [m] and lengths [m] of a lane's occluded stretches ``st`` (m, 2) [m
    along the lane], with ``clip`` first clipped to [``lo``, ``hi``] and those left shorter than
    1e-9 m dropped (:meth:`recognizer.occlusion.lane_pieces.OccludedPieces._midpoints`; the centreline
    is ``xs``, ``ys`` at distances ``cum``)."""
    m = len(st)
    a, b = np.empty(m), np.empty(m)
    k = 0
    for i in range(m):
        s0, s1 = st[i, 0], st[i, 1]
        if clip:
            s0, s1 = min(max(s0, lo), hi), min(max(s1, lo), hi)
            if not s1 - s0 > 1e-9:
                continue
        a[k], b[k] = s0, s1
        k += 1
    mid = (a[:k] + b[:k]) / 2.0
    return np.interp(mid, cum, xs), np.interp(mid, cum, ys), b[:k] - a[:k]


# --------------------------------------------------------------------------- joining pieces

@njit(cache=True, nogil=True)
def close_boxes(b, tol):
    """The pairs (i < j, row-major order) of bounding boxes ``b`` (n, 4) [m] closer than ``tol``
    [m] (:func:`recognizer.occlusion.piece_ops.join`'s pre-filter, the same arithmetic)."""
    n = len(b)
    ii = np.empty(n * (n - 1) // 2, np.int64)
    jj = np.empty(n * (n - 1) // 2, np.int64)
    lim = tol * tol * (1 + 1e-9)
    q = 0
    for i in range(n):
        for j in range(i + 1, n):
            gx = max(max(b[i, 0] - b[j, 2], b[j, 0] - b[i, 2]), 0.0)
            gy = max(max(b[i, 1] - b[j, 3], b[j, 1] - b[i, 3]), 0.0)
            if gx * gx + gy * gy <= lim:
                ii[q], jj[q] = i, j
                q += 1
    return ii[:q], jj[:q]


@njit(cache=True, nogil=True)
def join_labels(n, ii, jj):
    """Component label of each of ``n`` items joined by the pairs (``ii``, ``jj``), taken in order:
    a pair of different labels turns every item of the second label into the first (the labels
    :func:`recognizer.occlusion.piece_ops.join` gives)."""
    labels = np.arange(n)
    for p in range(len(ii)):
        ci, cj = labels[ii[p]], labels[jj[p]]
        if ci != cj:
            for k in range(n):
                if labels[k] == cj:
                    labels[k] = ci
    return labels


__all__ = ["AVAILABLE", "close_boxes", "midpoints", "hidden_and_skipped", "join_labels", "njit", "stretches"]
