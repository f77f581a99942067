"""Compiled clipping of simple polygons (numba): the occluded lane pieces without GEOS overlays.

A lane's occluded part is its area minus the ego's visible ring
(:func:`recognizer.occlusion.kernels.region_jit.visible_ring`). A GEOS overlay costs ~20-70 us per call whatever
the polygons' size (noding, graph building, validity), and the old path needed up to three per
lane (the region, the range disc, their union). Both polygons here are simple and without holes
(a lane area; the visible ring is star-shaped around the ego), so the difference is found by
Greiner-Hormann: the crossings of the two boundaries, each marked as entering or leaving the
other polygon, and the rings traced from crossing to crossing (the subject's walk inverted for
a difference; :func:`intersect_pairs` does intersections too). Greiner-Hormann is exact in
general position only, so any degeneracy (a vertex within ``EPS`` of the other boundary, a
crossing within ``EPS`` of a segment's end, collinear overlapping edges, an odd number of
crossings, an unexpected walk) returns :data:`FALLBACK` for the pair and the caller uses GEOS
(:meth:`recognizer.occlusion.detector.OcclusionResult.occluded_parts`). A simple polygon minus a simple
polygon that is not inside it has components without holes, so rings are the whole answer (a
clip inside the subject would be a hole: :data:`FALLBACK`).

Statuses per pair: :data:`EMPTY` (nothing left), :data:`SUBJECT` (all of the subject: for an
intersection it lies inside the clip, for a difference it misses it), :data:`CLIP` (an
intersection that is the whole clip polygon), :data:`RINGS` (the rings returned),
:data:`FALLBACK` (use GEOS). ``tests/recognizer/test_clip_jit.py`` compares both operations
with GEOS on known, random and recorded shapes.
"""

from __future__ import annotations

import numpy as np

from recognizer.occlusion.kernels.jit_cache import njit

EMPTY, SUBJECT, CLIP, RINGS, FALLBACK = 0, 1, 2, 3, 4
EPS = 1e-9  # relative position along a segment [-] closer than this to its end: degenerate


@njit(cache=True, nogil=True)
def _inside(px, py, xy, a, b):
    """Whether (px, py) [m] lies inside the ring ``xy[a:b]`` (crossing number; the point is off
    the boundary in general position)."""
    c = False
    j = b - 1
    for i in range(a, b):
        xi, yi, xj, yj = xy[i, 0], xy[i, 1], xy[j, 0], xy[j, 1]
        if (yi > py) != (yj > py):
            if px < xj + (py - yj) * (xi - xj) / (yi - yj):
                c = not c
        j = i
    return c


@njit(cache=True, nogil=True)
def _edge(xy, a, n, i):
    """Edge ``i`` of the ring ``xy[a:a+n]``: (x0, y0, x1, y1) [m] (the last edge closes the ring)."""
    i1 = a + i + 1 if i + 1 < n else a
    return xy[a + i, 0], xy[a + i, 1], xy[i1, 0], xy[i1, 1]


@njit(cache=True, nogil=True)
def _crossings(sxy, a, n, cxy, c0, m, box, sbox):
    """The proper crossings of ring ``sxy[a:a+n]`` with ring ``cxy[c0:c0+m]``: (count, or -1 when
    degenerate or more than ``n + m`` (left to GEOS); (K, 5) rows of subject edge, its parameter,
    clip edge, its parameter, and the point's x; (K,) y). ``box``, ``sbox``: the clip ring's and
    the subject ring's bounding boxes (only the edges of one that meet the other's box are
    tested). No buffer grows here or in :func:`intersect_pairs` (numba compiles growing arrays
    slowly): the bounds are fixed in advance and a pair that would pass them falls back."""
    cand = np.empty(m, np.int64)  # the clip edges that meet the subject's box, with their boxes
    cb = np.empty((m, 4))
    nc = 0
    for j in range(m):
        cx, cy, dx, dy = _edge(cxy, c0, m, j)
        lo_x, hi_x, lo_y, hi_y = min(cx, dx), max(cx, dx), min(cy, dy), max(cy, dy)
        if hi_x < sbox[0] or lo_x > sbox[2] or hi_y < sbox[1] or lo_y > sbox[3]:
            continue
        cand[nc] = j
        cb[nc, 0], cb[nc, 1], cb[nc, 2], cb[nc, 3] = lo_x, lo_y, hi_x, hi_y
        nc += 1
    cap = n + m
    rows = np.empty((cap, 5))
    ys = np.empty(cap)
    K = 0
    if nc == 0:
        return K, rows, ys
    for i in range(n):
        ax, ay, bx, by = _edge(sxy, a, n, i)
        lo_x, hi_x, lo_y, hi_y = min(ax, bx), max(ax, bx), min(ay, by), max(ay, by)
        if hi_x < box[0] or lo_x > box[2] or hi_y < box[1] or lo_y > box[3]:
            continue
        rx, ry = bx - ax, by - ay
        lr = np.hypot(rx, ry)
        for jj in range(nc):
            if hi_x < cb[jj, 0] or lo_x > cb[jj, 2] or hi_y < cb[jj, 1] or lo_y > cb[jj, 3]:
                continue
            j = cand[jj]
            cx, cy, dx, dy = _edge(cxy, c0, m, j)
            sx, sy = dx - cx, dy - cy
            den = rx * sy - ry * sx
            qx, qy = cx - ax, cy - ay
            ls = np.hypot(sx, sy)
            if abs(den) <= 1e-12 * lr * ls:  # parallel: touching boxes and collinear is degenerate
                if abs(qx * ry - qy * rx) <= EPS * lr * (lr + ls + 1.0):
                    return -1, rows, ys
                continue
            t = (qx * sy - qy * sx) / den
            u = (qx * ry - qy * rx) / den
            if t < -EPS or t > 1.0 + EPS or u < -EPS or u > 1.0 + EPS:
                continue
            if t <= EPS or t >= 1.0 - EPS or u <= EPS or u >= 1.0 - EPS:
                return -1, rows, ys
            if K == cap:
                return -1, rows, ys
            rows[K, 0], rows[K, 1], rows[K, 2], rows[K, 3] = i, t, j, u
            rows[K, 4] = ax + t * rx
            ys[K] = ay + t * ry
            K += 1
    return K, rows, ys


@njit(cache=True, nogil=True)
def _lists(xy, a, n, rows, ys, K, edge_col, par_col):
    """One polygon's Greiner-Hormann list: its vertices with the crossings inserted in order
    along each edge: (x, y (n+K,), crossing index or -1 (n+K,), position of each crossing (K,))."""
    key = np.empty(K)
    order = np.empty(K, np.int64)
    for k in range(K):  # insertion sort by edge + parameter (which lies in (0, 1)): K is small
        key[k] = rows[k, edge_col] + rows[k, par_col]
        q = k
        while q > 0 and key[order[q - 1]] > key[k]:
            order[q] = order[q - 1]
            q -= 1
        order[q] = k
    N = n + K
    x = np.empty(N)
    y = np.empty(N)
    cross = np.full(N, -1, np.int64)
    pos = np.empty(K, np.int64)
    L = 0
    q = 0
    for i in range(n):
        x[L], y[L] = xy[a + i, 0], xy[a + i, 1]
        L += 1
        while q < K and int(rows[order[q], edge_col]) == i:
            k = order[q]
            x[L], y[L] = rows[k, 4], ys[k]
            cross[L] = k
            pos[k] = L
            L += 1
            q += 1
    return x, y, cross, pos


@njit(cache=True, nogil=True)
def _entries(cross, inside_first):
    """(N,) whether the boundary enters the other polygon at each crossing of a list (it
    alternates, starting from whether the first vertex is inside)."""
    entry = np.zeros(len(cross), np.bool_)
    ins = inside_first
    for p in range(len(cross)):
        if cross[p] >= 0:
            entry[p] = not ins
            ins = not ins
    return entry


@njit(cache=True, nogil=True)
def intersect_pairs(sxy, s_off, cxy, c_off, ps, pc, difference=False):
    """Intersect subject ring ``ps[k]`` with clip ring ``pc[k]`` for every pair k (``difference``:
    the subject minus the clip instead; the subject then walks its boundary outside the clip, and
    a clip inside the subject, which would be a hole, is :data:`FALLBACK`). Rings are
    ``sxy[s_off[i]:s_off[i+1]]`` (and the same for the clips), simple, without holes and
    without the closing point [m]; a pair with a ring of fewer than 3 points is
    :data:`FALLBACK`. Returns (status (P,), points (Q, 2) [m] of the closed result rings, ring
    offsets (R+1,) into them, pair of each ring (R,)); see the module docstring for the
    statuses. The rings are as :func:`shapely.from_ragged_array` takes them."""
    P = len(ps)
    status = np.zeros(P, np.int8)
    cap = 0  # per pair at most 4 (n + m) points (K <= n + m crossings) and (n + m) / 2 rings
    for k in range(P):
        cap += 4 * ((s_off[ps[k] + 1] - s_off[ps[k]]) + (c_off[pc[k] + 1] - c_off[pc[k]])) + 8
    out = np.empty((cap, 2))
    ring_off = np.zeros(cap // 8 + P + 2, np.int64)
    pair_of = np.empty(cap // 8 + P + 1, np.int64)
    Q = 0
    R = 0
    box = np.empty(4)
    sbox = np.empty(4)
    for k in range(P):
        a, b = s_off[ps[k]], s_off[ps[k] + 1]
        c0, c1 = c_off[pc[k]], c_off[pc[k] + 1]
        n, m = b - a, c1 - c0
        if n < 3 or m < 3:  # not a ring the clipper takes
            status[k] = FALLBACK
            continue
        box[0], box[1] = cxy[c0:c1, 0].min(), cxy[c0:c1, 1].min()
        box[2], box[3] = cxy[c0:c1, 0].max(), cxy[c0:c1, 1].max()
        sbox[0], sbox[1] = sxy[a:b, 0].min(), sxy[a:b, 1].min()
        sbox[2], sbox[3] = sxy[a:b, 0].max(), sxy[a:b, 1].max()
        K, rows, ys = _crossings(sxy, a, n, cxy, c0, m, box, sbox)
        if K < 0 or K % 2 == 1:
            status[k] = FALLBACK
            continue
        if K == 0:
            s_in = _inside(sxy[a, 0], sxy[a, 1], cxy, c0, c1)
            c_in = not s_in and _inside(cxy[c0, 0], cxy[c0, 1], sxy, a, b)
            if difference:
                status[k] = EMPTY if s_in else (FALLBACK if c_in else SUBJECT)
            else:
                status[k] = SUBJECT if s_in else (CLIP if c_in else EMPTY)
            continue
        sx, sy, s_cross, s_pos = _lists(sxy, a, n, rows, ys, K, 0, 1)
        cx, cy, c_cross, c_pos = _lists(cxy, c0, m, rows, ys, K, 2, 3)
        s_entry = _entries(s_cross, _inside(sxy[a, 0], sxy[a, 1], cxy, c0, c1) != difference)
        c_entry = _entries(c_cross, _inside(cxy[c0, 0], cxy[c0, 1], sxy, a, b))
        NS, NC = n + K, m + K
        limit = Q + 4 * (n + m) + 8  # this pair's share of the buffers
        visited = np.zeros(K, np.bool_)
        q_pair, r_pair = Q, R
        bad = False
        for k0 in range(K):
            if visited[k0]:
                continue
            start = Q
            if Q >= limit or R >= len(pair_of):
                bad = True
                break
            lst, p = 0, s_pos[k0]
            out[Q, 0], out[Q, 1] = sx[p], sy[p]
            Q += 1
            steps = 0
            while True:
                visited[s_cross[p] if lst == 0 else c_cross[p]] = True
                fwd = s_entry[p] if lst == 0 else c_entry[p]
                N = NS if lst == 0 else NC
                while True:
                    p = (p + 1) % N if fwd else (p - 1) % N
                    steps += 1
                    if Q >= limit:
                        break
                    out[Q, 0] = sx[p] if lst == 0 else cx[p]
                    out[Q, 1] = sy[p] if lst == 0 else cy[p]
                    Q += 1
                    if (s_cross[p] if lst == 0 else c_cross[p]) >= 0 or steps > NS + NC + 2:
                        break
                kk = s_cross[p] if lst == 0 else c_cross[p]
                if kk < 0 or Q >= limit:
                    bad = True
                    break
                visited[kk] = True
                if lst == 0:
                    p, lst = c_pos[kk], 1
                else:
                    p, lst = s_pos[kk], 0
                if kk == k0:
                    break
            if bad:
                break
            if Q - start < 4:  # (the last point is the first again: the crossing, from the other list)
                bad = True
                break
            pair_of[R] = k
            R += 1
            ring_off[R] = Q
        if bad:  # an unexpected walk: drop this pair's rings and let GEOS do it
            Q, R = q_pair, r_pair
            status[k] = FALLBACK
        else:
            status[k] = RINGS
    return status, out[:Q], ring_off[:R + 1], pair_of[:R]


@njit(cache=True, nogil=True)
def ring_boxes(xy, off):
    """(n, 4) bounding boxes (minx, miny, maxx, maxy) [m] of the rings ``xy[off[i]:off[i+1]]``;
    NaN for a ring of fewer than 3 points (it meets nothing)."""
    n = len(off) - 1
    out = np.full((n, 4), np.nan)
    for i in range(n):
        a, b = off[i], off[i + 1]
        if b - a < 3:
            continue
        out[i, 0], out[i, 1] = xy[a:b, 0].min(), xy[a:b, 1].min()
        out[i, 2], out[i, 3] = xy[a:b, 0].max(), xy[a:b, 1].max()
    return out


@njit(cache=True, nogil=True)
def difference_each(sxy, s_off, cxy):
    """Each subject ring minus the one clip ring ``cxy`` (m, 2) [m] (simple, without the closing
    point): (status (n,), points, ring offsets, subject of each ring), as
    :func:`intersect_pairs` gives them with ``difference``; a subject whose box misses the clip's
    is :data:`SUBJECT` (all of it is left)."""
    sb = ring_boxes(sxy, s_off)
    c_off = np.array([0, len(cxy)], np.int64)
    cb = ring_boxes(cxy, c_off)
    n = len(sb)
    ps = np.empty(n, np.int64)
    P = 0
    for i in range(n):
        if sb[i, 0] <= cb[0, 2] and sb[i, 2] >= cb[0, 0] and sb[i, 1] <= cb[0, 3] and sb[i, 3] >= cb[0, 1]:
            ps[P] = i
            P += 1
    status_p, out, ring_off, pair_of = intersect_pairs(sxy, s_off, cxy, c_off, ps[:P], np.zeros(P, np.int64), True)
    status = np.full(n, SUBJECT, np.int8)
    for i in range(n):
        if not sb[i, 0] == sb[i, 0]:  # a ring of fewer than 3 points
            status[i] = FALLBACK
    for k in range(P):
        status[ps[k]] = status_p[k]
    for r in range(len(pair_of)):
        pair_of[r] = ps[pair_of[r]]
    return status, out, ring_off, pair_of


__all__ = ["CLIP", "EMPTY", "EPS", "FALLBACK", "RINGS", "SUBJECT", "difference_each", "intersect_pairs",
           "ring_boxes"]
