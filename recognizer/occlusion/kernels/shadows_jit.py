"""The whole occlusion pass of one ego in one compiled call (numba), with the array code of
:meth:`recognizer.occlusion.detector.OcclusionDetector.occluded` as its reference.

One ego's pass in numpy makes ~40 small array calls (building shadows, each box's widest
vertex pair, the origin test, the nearest corners, the half-planes, the selection), ~5 us each:
more than the coverage kernel itself. :func:`occlusion_pass` does the same arithmetic in
float64 and in the same order in one call: the shadows of the buildings near enough, those of
the boxes (not the ego's own, not the ones that cast none), the hidden flags and skipped shadows
(:func:`recognizer.occlusion.kernels.occlusion_jit.hidden_and_skipped`), and the half-planes of the shadows kept.
``tests/recognizer/test_occlusion_jit.py`` compares it with the array path on random and
recorded scenes.
"""

from __future__ import annotations

import math

import numpy as np

from recognizer.occlusion.kernels.jit_cache import njit
from recognizer.occlusion.kernels.occlusion_jit import hidden_and_skipped


@njit(cache=True, nogil=True)
def _widest_pair(verts, i):
    """(i1, i2, ok) of polygon ``i`` of ``verts`` (n, k, 2) [m, ego at origin]: the vertices of
    least and greatest angle about the direction of the vertices' mean, and whether the angular
    extent lies in (0, pi) with no vertex at the origin (:func:`recognizer.occlusion.kernels.shadows.shadow_pairs`:
    the first index on ties, as ``argmin`` / ``argmax``)."""
    k = verts.shape[1]
    cx, cy = 0.0, 0.0
    for j in range(k):
        cx += verts[i, j, 0]
        cy += verts[i, j, 1]
    base = math.atan2(cy / k, cx / k)
    amin, amax = np.inf, -np.inf
    i1, i2 = 0, 0
    away = True
    for j in range(k):
        x, y = verts[i, j, 0], verts[i, j, 1]
        a = math.atan2(y, x) - base
        a = (a + np.pi) % (2 * np.pi) - np.pi
        if a < amin:
            amin, i1 = a, j
        if a > amax:
            amax, i2 = a, j
        if not math.hypot(x, y) > 1e-9:
            away = False
    span = amax - amin
    return i1, i2, (span > 1e-12) and (span < np.pi - 1e-6) and away


@njit(cache=True, nogil=True)
def _contains_origin(rel, i):
    """Whether convex polygon ``i`` of ``rel`` (m, k, 2), CCW or CW, contains the origin
    (:func:`recognizer.occlusion.kernels.shadows.boxes_contain_origin`)."""
    k = rel.shape[1]
    pos, neg = True, True
    for e in range(k):
        nx = (e + 1) % k
        cr = rel[i, e, 0] * rel[i, nx, 1] - rel[i, e, 1] * rel[i, nx, 0]
        pos &= cr >= 0
        neg &= cr <= 0
    return pos or neg


@njit(cache=True, nogil=True)
def occlusion_pass(corners, ego_row, obstacle, ex, ey, bverts, bcentre, bfar, binside, radius, skip):
    """One ego's occlusion (:meth:`recognizer.occlusion.detector.OcclusionDetector.occluded`) compiled.

    Args:
        corners: (m, k, 2) [m] the boxes of a frame; row ``ego_row`` is the ego's own box and is
            left out (``-1``: none is).
        obstacle: (m,) which boxes cast a shadow.
        ex, ey: the ego's centre [m].
        bverts: (nb, kb, 2) [m] building polygons (padded with their last vertex), ``bcentre``
            (nb, 2) [m] their vertices' mean, ``bfar`` (nb,) [m] their farthest vertex from it,
            ``binside`` (nb,) whether the ego is inside.
        radius: the range [m]. skip: leave out the shadows the greedy rule skips.
    Returns:
        (hidden (m,) with False at ``ego_row``; v1, v2 (s, 2) [m, ego at origin]; owner (s,) the
        row of the box casting each shadow, -1 for a building; w (s, 3, 2), c (s, 3) their
        half-planes), buildings' shadows first, then the boxes' in row order.
    """
    m, k = corners.shape[0], corners.shape[1]
    rows = np.empty(m, np.int64)  # the boxes other than the ego's, as frame rows
    n = 0
    for r in range(m):
        if r != ego_row:
            rows[n] = r
            n += 1
    rel = np.empty((n, k, 2))
    dist = np.empty(n)
    for q in range(n):
        d = np.inf
        for j in range(k):
            x = corners[rows[q], j, 0] - ex
            y = corners[rows[q], j, 1] - ey
            rel[q, j, 0], rel[q, j, 1] = x, y
            d = min(d, math.hypot(x, y))
        dist[q] = d
    nb, kb = bverts.shape[0], bverts.shape[1]
    cap = nb + n
    v1, v2 = np.empty((cap, 2)), np.empty((cap, 2))
    owner = np.empty(cap, np.int64)
    s = 0
    brel = np.empty((1, kb, 2))
    for b in range(nb):
        if not (math.hypot(bcentre[b, 0] - ex, bcentre[b, 1] - ey) - bfar[b] < radius) or binside[b]:
            continue
        for j in range(kb):
            brel[0, j, 0], brel[0, j, 1] = bverts[b, j, 0] - ex, bverts[b, j, 1] - ey
        i1, i2, ok = _widest_pair(brel, 0)
        if ok:
            v1[s, 0], v1[s, 1] = brel[0, i1, 0], brel[0, i1, 1]
            v2[s, 0], v2[s, 1] = brel[0, i2, 0], brel[0, i2, 1]
            owner[s] = -1
            s += 1
    for q in range(n):
        if not (obstacle[rows[q]] and dist[q] < radius):
            continue
        i1, i2, ok = _widest_pair(rel, q)
        if ok and not _contains_origin(rel, q):
            v1[s, 0], v1[s, 1] = rel[q, i1, 0], rel[q, i1, 1]
            v2[s, 0], v2[s, 1] = rel[q, i2, 0], rel[q, i2, 1]
            owner[s] = q
            s += 1
    w = np.zeros((s, 3, 2))
    c = np.zeros((s, 3))
    for j in range(s):
        w[j, 0, 0], w[j, 0, 1] = -v1[j, 1], v1[j, 0]
        w[j, 1, 0], w[j, 1, 1] = v2[j, 1], -v2[j, 0]
        dx, dy = v2[j, 0] - v1[j, 0], v2[j, 1] - v1[j, 1]
        w[j, 2, 0], w[j, 2, 1] = dy, -dx
        c[j, 2] = dy * v1[j, 0] + -dx * v1[j, 1]
    hid, skipped = hidden_and_skipped(rel, w, c, owner[:s], dist, radius)
    hidden = np.zeros(m, np.bool_)
    for q in range(n):
        hidden[rows[q]] = hid[q]
    keep = np.empty(s, np.int64)
    t = 0
    for j in range(s):
        if not (skip and skipped[j]):
            keep[t] = j
            t += 1
    keep = keep[:t]
    out_owner = np.empty(t, np.int64)
    for q in range(t):
        o = owner[keep[q]]
        out_owner[q] = rows[o] if o >= 0 else -1
    return hidden, v1[keep], v2[keep], out_owner, w[keep], c[keep]


__all__ = ["occlusion_pass"]
