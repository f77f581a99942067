"""Geometry kernels of the road map: polyline projection and a grid index over all
lane-centreline segments for vectorised nearest-lane queries (numpy only; shapely for
simplifying shapes and as a fallback for large search radii).

Used by :mod:`recognizer.map.road_map`; units are metres and radians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from recognizer.angles import angle_diff

@dataclass(frozen=True, eq=False)
class ShapeData:
    """Pre-computed segments of one polyline: starts ``a`` (k, 2), unit directions
    ``u`` (k, 2), lengths ``seg`` (k,), cumulative start distances ``s0`` (k,) [m],
    headings ``hd`` (k,) [rad]."""

    a: np.ndarray
    u: np.ndarray
    seg: np.ndarray
    s0: np.ndarray
    hd: np.ndarray
    length: float

    @classmethod
    def of(cls, shape: np.ndarray) -> "ShapeData":
        d = np.diff(shape, axis=0)
        seg = np.hypot(d[:, 0], d[:, 1])
        keep = seg > 1e-9
        if not keep.any():
            keep[0] = True
            seg[0], d[0] = 1e-9, (1e-9, 0.0)
        a, d, seg = shape[:-1][keep], d[keep], seg[keep]
        s0 = np.concatenate(([0.0], np.cumsum(seg)[:-1]))
        return cls(a, d / seg[:, None], seg, s0, np.arctan2(d[:, 1], d[:, 0]), float(seg.sum()))


def project_polyline(sd: ShapeData, p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Closest point of each p (n, 2) on the polyline: (s [m], signed lateral [m, + = left], heading [rad])."""
    rel = p[:, None, :] - sd.a[None, :, :]                                  # (n, k, 2)
    t = np.clip((rel * sd.u[None]).sum(-1), 0.0, sd.seg[None])              # (n, k)
    closest = sd.a[None] + t[..., None] * sd.u[None]
    dist = np.hypot(p[:, None, 0] - closest[..., 0], p[:, None, 1] - closest[..., 1])
    k = dist.argmin(axis=1)
    rows = np.arange(len(p))
    cross = sd.u[k, 0] * rel[rows, k, 1] - sd.u[k, 1] * rel[rows, k, 0]
    lateral = np.where(cross >= 0, 1.0, -1.0) * dist[rows, k]
    return sd.s0[k] + t[rows, k], lateral, sd.hd[k]


def project_point(sd: ShapeData, p: np.ndarray) -> tuple[float, float, float]:
    """:func:`project_polyline` for one point (2,), with fewer array operations."""
    rel = p - sd.a
    t = np.minimum(np.maximum(np.einsum('ij,ij->i', rel, sd.u), 0.0), sd.seg)
    off = rel - t[:, None] * sd.u
    d2 = (off * off).sum(1)
    k = int(d2.argmin())
    cross = sd.u[k, 0] * rel[k, 1] - sd.u[k, 1] * rel[k, 0]
    dist = math.sqrt(d2[k])
    return float(sd.s0[k] + t[k]), dist if cross >= 0 else -dist, float(sd.hd[k])


class PackedShapes:
    """The :class:`ShapeData` of several polylines as one set of arrays, to project many points,
    each on its own polyline, in one vectorised pass (:meth:`project_each`)."""

    def __init__(self, shapes: list[ShapeData]):
        self.count = np.array([len(sd.seg) for sd in shapes], dtype=np.int64)
        self.start = np.concatenate(([0], np.cumsum(self.count)[:-1])).astype(np.int64)
        self.a = np.concatenate([sd.a for sd in shapes])
        self.u = np.concatenate([sd.u for sd in shapes])
        self.seg = np.concatenate([sd.seg for sd in shapes])
        self.s0 = np.concatenate([sd.s0 for sd in shapes])

    def project_each(self, which: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(s [m], signed lateral [m, + = left]) of the closest point of each p (n, 2) on polyline
        ``which`` (n,) (indices into the packed list): :func:`project_polyline`'s numbers."""
        which = np.asarray(which, dtype=np.int64)
        n = len(which)
        if not n:
            return np.zeros(0), np.zeros(0)
        count = self.count[which]
        pt = np.repeat(np.arange(n), count)
        first = np.repeat(np.cumsum(count) - count, count)
        seg = np.repeat(self.start[which], count) + (np.arange(len(pt)) - first)
        rel = p[pt] - self.a[seg]
        u = self.u[seg]
        t = np.clip((rel * u).sum(-1), 0.0, self.seg[seg])
        closest = self.a[seg] + t[:, None] * u
        dist = np.hypot(p[pt, 0] - closest[:, 0], p[pt, 1] - closest[:, 1])
        best = np.minimum.reduceat(dist, np.cumsum(count) - count)
        # the first segment at each point's minimum, as argmin picks it
        at_min = np.flatnonzero(dist == best[pt])
        k = at_min[np.concatenate(([True], pt[at_min][1:] != pt[at_min][:-1]))]
        cross = u[k, 0] * rel[k, 1] - u[k, 1] * rel[k, 0]
        return self.s0[seg[k]] + t[k], np.where(cross >= 0, 1.0, -1.0) * dist[k]


def segment_at(sd: ShapeData, s: float) -> tuple[int, float]:
    s = min(max(float(s), 0.0), sd.length)
    k = int(np.searchsorted(sd.s0, s, side="right") - 1)
    k = min(max(k, 0), len(sd.seg) - 1)
    return k, s - sd.s0[k]


def point_along(sd: ShapeData, s: float) -> np.ndarray:
    k, r = segment_at(sd, s)
    return sd.a[k] + min(r, sd.seg[k]) * sd.u[k]


def heading_along(sd: ShapeData, s: float) -> float:
    return float(sd.hd[segment_at(sd, s)[0]])


INDEX_TOLERANCE = 0.05  # [m] lane shapes are simplified by this much for the nearest-lane index


def simplified(shape: np.ndarray) -> np.ndarray:
    """``shape`` with points dropped while it stays within INDEX_TOLERANCE [m] (fewer segments to search)."""
    import shapely

    out = np.asarray(shapely.simplify(shapely.LineString(shape), INDEX_TOLERANCE).coords)[:, :2]
    return out if len(out) >= 2 else shape[[0, -1]]


class SegmentIndex:
    """All lane centrelines as one array of segments, bucketed in a uniform grid.

    Each grid cell (``cell`` [m] square) lists the segments that come within ``margin``
    [m] of it, so a radius query up to ``margin`` only measures those (vectorised over
    all query points); larger radii fall back to an STRtree.
    """

    def __init__(self, shapes: list[np.ndarray], cell: float = 2.0, margin: float = 3.0):
        a = np.concatenate([s[:-1] for s in shapes])
        b = np.concatenate([s[1:] for s in shapes])
        self.lane = np.concatenate([np.full(len(s) - 1, i) for i, s in enumerate(shapes)])
        d = b - a
        self.a, self.b, self.d = a, b, d
        self.len2 = np.maximum((d * d).sum(1), 1e-18)
        self.heading = np.arctan2(d[:, 1], d[:, 0])
        allp = np.concatenate(shapes)
        self.bounds = (*allp.min(0), *allp.max(0))
        self.cell, self.margin = cell, margin
        self.origin = allp.min(0) - margin
        self.shape = (np.ceil((allp.max(0) + margin - self.origin) / cell).astype(int) + 1)
        lo = np.floor((np.minimum(a, b) - margin - self.origin) / cell).astype(int)
        hi = np.floor((np.maximum(a, b) + margin - self.origin) / cell).astype(int)
        keys, segs = [], []
        for i in range(len(a)):
            gx, gy = np.meshgrid(np.arange(lo[i, 0], hi[i, 0] + 1), np.arange(lo[i, 1], hi[i, 1] + 1))
            k = (gx * self.shape[1] + gy).ravel()
            keys.append(k)
            segs.append(np.full(len(k), i))
        keys, segs = np.concatenate(keys), np.concatenate(segs)
        order = np.argsort(keys, kind="stable")
        self.cell_segments = segs[order]
        n_cells = int(self.shape[0] * self.shape[1])
        counts = np.bincount(keys, minlength=n_cells)
        self.cell_start = np.concatenate(([0], np.cumsum(counts)[:-1]))
        self.cell_count = counts
        self._tree = None

    def _candidates(self, xy: np.ndarray, max_dist: float) -> tuple[np.ndarray, np.ndarray]:
        """(point index, segment index) pairs that may lie within ``max_dist`` [m]."""
        if max_dist > self.margin:
            import shapely

            if self._tree is None:
                self._tree = shapely.STRtree(shapely.linestrings(np.stack([self.a, self.b], axis=1)))
            return self._tree.query(shapely.points(xy), predicate="dwithin", distance=max_dist)
        g = np.floor((xy - self.origin) / self.cell).astype(int)
        inside = (g >= 0).all(1) & (g < self.shape).all(1)
        key = np.where(inside, g[:, 0] * self.shape[1] + g[:, 1], 0)
        count = np.where(inside, self.cell_count[key], 0)
        start = self.cell_start[key]
        total = int(count.sum())
        pts = np.repeat(np.arange(len(xy)), count)
        offset = np.arange(total) - np.repeat(np.cumsum(count) - count, count)
        return pts, self.cell_segments[np.repeat(start, count) + offset]

    def _dist(self, p: np.ndarray, seg: np.ndarray) -> np.ndarray:
        rel = p - self.a[seg]
        t = np.clip((rel * self.d[seg]).sum(1) / self.len2[seg], 0.0, 1.0)
        off = rel - t[:, None] * self.d[seg]
        return np.hypot(off[:, 0], off[:, 1])

    def nearest(self, xy, heading, max_dist, max_angle, seg_mask):
        """(point index, lane index, distance, angle error) of every lane within range,
        one row per (point, lane), sorted by point then distance. ``seg_mask``: segments
        that may be returned (None: all)."""
        pi_, seg = self._candidates(xy, max_dist)
        if seg_mask is not None:
            keep = seg_mask[seg]
            pi_, seg = pi_[keep], seg[keep]
        dist = self._dist(xy[pi_], seg)
        near = dist <= max_dist
        pi_, seg, dist = pi_[near], seg[near], dist[near]
        err = np.zeros_like(dist)
        if heading is not None:
            err = np.abs(angle_diff(heading[pi_], self.heading[seg]))
        lane = self.lane[seg]
        key = pi_.astype(np.int64) * (int(self.lane.max()) + 1) + lane
        order = np.lexsort((err, dist, key))               # best segment of each (point, lane) first
        key, pi_, lane, dist, err = key[order], pi_[order], lane[order], dist[order], err[order]
        first = np.ones(len(key), dtype=bool)
        first[1:] = key[1:] != key[:-1]
        ok = first & (err <= max_angle)
        pi_, lane, dist, err = pi_[ok], lane[ok], dist[ok], err[ok]
        order = np.lexsort((err, dist, pi_))
        return pi_[order], lane[order], dist[order], err[order]

    def min_distance(self, p: np.ndarray, seg_mask) -> float:
        seg = np.flatnonzero(seg_mask) if seg_mask is not None else np.arange(len(self.lane))
        return float(self._dist(p[None, :], seg).min()) if len(seg) else math.inf
