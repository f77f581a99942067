"""The occlusion pass by numpy array operations: the reference of the compiled kernels
(:mod:`recognizer.occlusion.kernels.shadows_jit`, :mod:`recognizer.occlusion.kernels.occlusion_jit`) and the path taken without
numba. :class:`recognizer.occlusion.detector.OcclusionDetector` and
:class:`~recognizer.occlusion.detector.OcclusionResult` call these; the rules are in
:mod:`recognizer.occlusion.detector`'s docstring.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
import shapely

from recognizer.occlusion.kernels.shadows import (CULL_MIN_PAIRS, CULL_REL, Shadows, arcs, box_edges, box_extent, box_pair_intervals,
                                boxes_contain_origin, chord_distance, may_meet, outside_intervals, pairs_covered,
                                segment_pairs, shadow_pairs)


def occlusion_pass(det, ego: np.ndarray, corners: np.ndarray, obst: np.ndarray, skip: bool) -> tuple[np.ndarray, Shadows]:
    """Detector ``det``'s pass from ``ego`` [m] over the boxes ``corners`` (m, k, 2) [m] (``obst``:
    which cast shadows) by array operations: (hidden (m,), the shadows, without the skipped ones
    when ``skip``); the reference of :func:`recognizer.occlusion.kernels.shadows_jit.occlusion_pass`."""
    rel = corners - ego[None, None, :]
    b_sh = building_shadows(det, ego)
    dist = np.hypot(rel[..., 0], rel[..., 1]).min(axis=1, initial=np.inf)
    v1, v2, ok = shadow_pairs(rel)
    ok &= ~boxes_contain_origin(rel)
    idx = np.flatnonzero(ok & obst & (dist < det.radius))
    all_sh = Shadows(np.vstack([b_sh.v1, v1[idx]]), np.vstack([b_sh.v2, v2[idx]]),
                     np.concatenate([b_sh.owner, idx]).astype(int))
    hidden, skipped = hidden_and_skipped(rel, all_sh, dist, (v1, v2, ok), det.radius)
    return hidden, (all_sh.select(~skipped) if skip else all_sh)


def building_shadows(det, ego: np.ndarray) -> Shadows:
    """The shadows of detector ``det``'s buildings near enough to ``ego`` [m] (none of a building the ego is in)."""
    if not len(det._building_verts):
        z = np.zeros((0, 2))
        return Shadows(z, z, np.zeros(0, int))
    near = np.hypot(*(det._building_centre - ego).T) - det._building_far < det.radius
    inside = shapely.contains_xy(det._building_geoms, ego[0], ego[1])
    v1, v2, ok = shadow_pairs(det._building_verts - ego)
    keep = ok & near & ~inside
    return Shadows(v1[keep], v2[keep], np.full(int(keep.sum()), -1))


def hidden_and_skipped(rel: np.ndarray, shadows: Shadows, dist: np.ndarray, extent: tuple,
                       radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Hidden flag of each box (m, k, 2) [m, ego at origin] (covered by the shadows of all
    *other* obstacles and the range), and which shadows the paper's greedy rule skips: the
    shadow of a box covered by the shadows of strictly nearer obstacles (``dist``: each box's
    nearest corner [m]; buildings count as nearest), which leaves the region unchanged.

    Same result as clipping every edge against every shadow, but culled (``extent``: the
    boxes' widest vertex pairs and whether they bound the box, see
    :func:`recognizer.occlusion.kernels.shadows.box_extent`): a box wholly beyond range is clipped against no
    shadow, any other only against the shadows that :func:`recognizer.occlusion.kernels.shadows.may_meet` it;
    the nearer shadows are tried first (a box they cover is hidden, and its shadow skipped),
    all of them only for the boxes left."""
    m, k = rel.shape[:2]
    if m == 0:
        return np.zeros(0, bool), np.zeros(len(shadows), bool)
    olo, ohi = (x.reshape(m, k, 2) for x in outside_intervals(*box_edges(rel), radius))
    meet = shadows.owner[None, :] != np.arange(m)[:, None]
    if m * len(shadows) > CULL_MIN_PAIRS:  # (culling costs more than it saves on small scenes)
        start, span, near, far = box_extent(rel, *extent)
        meet &= may_meet(start, span, far, *arcs(shadows.v1, shadows.v2), chord_distance(shadows.v1, shadows.v2))
        meet &= (near <= radius * (1 + CULL_REL))[:, None]
    rows, cols = np.nonzero(meet)
    lo, hi = box_pair_intervals(rel, rows, cols, *shadows.half_planes())
    owner = np.maximum(shadows.owner, 0)
    nearer = np.where(shadows.owner >= 0, dist[owner], -np.inf)[cols] < dist[rows]
    hidden = pairs_covered(rows[nearer], lo[nearer], hi[nearer], olo, ohi)  # covered by nearer ones
    skipped = (shadows.owner >= 0) & hidden[owner]
    rest = np.zeros(m, bool)
    rest[rows[~nearer]] = True   # only boxes with farther shadows to try
    rest &= ~hidden
    if rest.any():
        sel = rest[rows]
        renum = np.cumsum(rest) - 1
        hidden[rest] = pairs_covered(renum[rows[sel]], lo[sel], hi[sel], olo[rest], ohi[rest])
    return hidden, skipped


def occluded_stretches(shadows: Shadows, ego_xy, radius: float, lines: Sequence[np.ndarray]) -> list[np.ndarray]:
    """Occluded stretches (m, 2) [m along each] of polylines ``lines`` (k, 2) [m] seen from ``ego_xy`` [m]
    with ``shadows`` and range ``radius`` [m], in one vectorised pass (the reference of
    :func:`recognizer.occlusion.kernels.occlusion_jit.stretches`)."""
    pts = [np.asarray(x, dtype=float).reshape(-1, 2) for x in lines]
    keep = [len(p) >= 2 for p in pts]
    segs = [p[1:] - p[:-1] for p, k in zip(pts, keep) if k]
    if not segs:
        return [np.zeros((0, 2)) for _ in pts]
    a = np.concatenate([p[:-1] for p, k in zip(pts, keep) if k]) - np.asarray(ego_xy)
    b = np.concatenate(segs)
    seg = np.hypot(b[:, 0], b[:, 1])
    owner = np.repeat(np.arange(len(segs)), [len(x) for x in segs])
    cum = np.cumsum(seg)
    first = np.concatenate([[0], np.cumsum([len(x) for x in segs])[:-1]])
    s0 = cum - seg - np.repeat(cum[first] - seg[first], [len(x) for x in segs])  # start of each segment
    lo, hi = outside_intervals(a, b, radius)
    rows, cols = np.nonzero(hi > lo)
    lo, hi = lo[rows, cols], hi[rows, cols]
    if len(shadows):  # only the pairs that may meet (the rest give empty intervals)
        pr, _, plo, phi = segment_pairs(a, b, shadows, radius)
        ok = phi > plo
        rows, lo, hi = np.concatenate([rows, pr[ok]]), np.concatenate([lo, plo[ok]]), np.concatenate([hi, phi[ok]])
    start = s0[rows] + lo * seg[rows]
    end = s0[rows] + hi * seg[rows]
    grp = owner[rows]
    out = [np.zeros((0, 2)) for _ in segs]
    if len(start):
        big = float(cum[-1]) + 1.0  # shift each line past the previous so one sweep merges all
        order = np.lexsort((start, grp))
        start, end, grp = start[order] + grp[order] * big, end[order] + grp[order] * big, grp[order]
        reach = np.maximum.accumulate(end)
        new = np.concatenate([[True], (start[1:] > reach[:-1] + 1e-9) | (grp[1:] != grp[:-1])])
        idx = np.flatnonzero(new)
        merged = np.stack([start[idx], np.maximum.reduceat(end, idx)], axis=1) - (grp[idx] * big)[:, None]
        bounds = np.searchsorted(grp[idx], np.arange(len(segs) + 1))
        out = [merged[bounds[i]:bounds[i + 1]] for i in range(len(segs))]
    it = iter(out)
    return [next(it) if k else np.zeros((0, 2)) for k in keep]


__all__ = ["building_shadows", "hidden_and_skipped", "occluded_stretches", "occlusion_pass"]
