"""Occluded pieces of lanes, for the indicator features (:mod:`recognizer.features.extractor`).

The reference's rule: pieces of the occluded region over the relevant lanes, larger than
``MIN_OCCLUDED_AREA`` and within ``MAX_OCCLUDED_DIST``, that cover more than
``MIN_MIDLINE_OVERLAP`` of the relevant stretch of centreline. Computed fast, per ego:
each lane's occluded part is computed once per occlusion and shared by all targets (with the
compiled kernels: all the lanes an ego's queries need, minus its visible ring, in one call of
the clipper of :mod:`recognizer.occlusion.kernels.clip_jit`; else GEOS overlays with the region); the pieces of
a set of lanes are the lane pieces that touch (within ``PIECE_JOIN``). The occluded stretches
of the centrelines come from the shadows directly (:meth:`OcclusionResult.occluded_stretches`);
a stretch lies in the occluded part of its lane, so it is credited to the lane piece holding
its middle point.

- In front (:meth:`OccludedPieces.front_distance`): pieces of the union of the path lanes
  covering > 1 m of the midline in the ``FRONT_LOOKAHEAD`` metres ahead of the target;
  distance from the target. The area of a piece is the sum of its lane pieces' areas (path
  lanes follow one another, so they hardly overlap).
- Oncoming (:meth:`OccludedPieces.oncoming_distance`), as the reference: for each crossing,
  the lane pieces of its lanes covering > 1 m of the centrelines before its crossing point;
  those of all crossings are united, pieces of the union larger than ``MIN_OCCLUDED_AREA``
  kept (areas of the union: oncoming lanes of different crossings overlap), and the distance
  is from the nearest of all crossing points.

Departures from the authors' code, deliberate: the 60 m of path midline are counted from the
target (the reference cuts the midline at 60 m from its start, so a target 40 m along its
first lane looks only 20 m ahead), and the oncoming chains use their centrelines up to the
crossing point (the reference's 60 m cut keeps the upstream end of each >= 100 m chain).
"""

from __future__ import annotations

import numpy as np
import shapely

from recognizer.occlusion.kernels import occlusion_jit
from recognizer.map import Crossing, LaneGeometry
from recognizer.occlusion.piece_ops import (EMPTY, FRONT_LOOKAHEAD, MAX_OCCLUDED_DIST, MIN_MIDLINE_OVERLAP,  # noqa: F401
                                  MIN_OCCLUDED_AREA, PIECE_JOIN, Lines, distance_to, join, may_be_relevant,
                                  pieces_by_part, pieces_outside, relevant, summed_area, union_area)

class OccludedPieces:
    """Per-occlusion caches of occluded lane pieces and centreline stretches on one map."""

    def __init__(self, geometry: LaneGeometry):
        self.geometry = geometry
        self.road_map = geometry.road_map
        self._occlusion = None  # the occlusion the cache below belongs to
        self._cache: dict = {}
        self._crossing_points: dict[tuple[int, ...], np.ndarray] = {}  # static (crossings live in the map's caches)

    def use(self, occlusion) -> None:
        if occlusion is not self._occlusion:
            self._occlusion, self._cache = occlusion, {}

    # ------------------------------------------------------------------ the two distances
    def front_distance(self, occlusion, xy: tuple[float, float], lane_path: tuple[str, ...],
                       s0: float) -> float | None:
        """Distance [m] from ``xy`` (the target) to the nearest relevant occluded piece of the
        path lanes ahead of ``s0`` [m along the midline]; None when none is within
        ``MAX_OCCLUDED_DIST``."""
        lines = self.front_lines(occlusion, lane_path, s0)
        if not may_be_relevant(lines):
            return None
        key = ("big", lane_path)
        hit = self._cache.get(key)
        if hit is None:
            pieces, comp = self.components(occlusion, lane_path)
            big = summed_area(pieces, comp)[comp] > MIN_OCCLUDED_AREA
            hit = self._cache[key] = (pieces[big], comp[big])
        if not len(hit[0]):
            return None
        d = shapely.distance(hit[0], shapely.points(xy))
        if not d.min() <= MAX_OCCLUDED_DIST:  # no piece near enough, relevant or not
            return None
        keep = relevant(hit[0], hit[1], lines)
        return float(d[keep].min()) if keep.any() and d[keep].min() <= MAX_OCCLUDED_DIST else None

    def front_lines(self, occlusion, lane_path: tuple[str, ...], s0: float) -> list:
        """The occluded stretches of the path lanes' centrelines in the ``FRONT_LOOKAHEAD`` metres
        ahead of ``s0`` [m along the midline], as [(centreline, vertex distances, stretches (m, 2)
        [m along the lane])] (cached per occlusion, path and ``s0``)."""
        self.use(occlusion)
        key = ("lines", lane_path, s0)
        lines = self._cache.get(key)
        if lines is not None:
            return lines
        info = self.geometry.path(lane_path)
        s1 = s0 + FRONT_LOOKAHEAD
        lines = Lines()
        for lid in info.lanes_between(s0, s1):
            st_l = self.lane_stretches(occlusion, lid)
            if not len(st_l):
                continue
            off = info.lane_offset[lid]
            mids = self._midpoints(lid, st_l, s0 - off, s1 - off)
            if mids is not None:
                lines.append(mids)
        lines.total = sum(float(ln.sum()) for _, _, ln in lines)
        self._cache[key] = lines
        return lines

    def _midpoints(self, lane_id: str, st: np.ndarray, lo: float | None = None, hi: float | None = None):
        """(x (m,), y (m,) [m], length (m,) [m]) of the middle points of a lane's occluded
        stretches ``st`` clipped to [lo, hi] [m along the lane] (no clipping without bounds);
        None when none is left. Cached per occlusion, lane and bounds (goals share lanes)."""
        key = ("mid", lane_id, lo, hi)
        hit = self._cache.get(key, False)
        if hit is not False:
            return hit
        hit = None
        if occlusion_jit.AVAILABLE:
            xs, ys = self._lane_xy(lane_id)
            x, y, ln = occlusion_jit.midpoints(st, -np.inf if lo is None else float(lo),
                                               np.inf if hi is None else float(hi), lo is not None,
                                               self.geometry.lane_cum(lane_id), xs, ys)
            hit = (x, y, ln) if len(ln) else None
        else:
            if lo is not None:
                st = np.clip(st, lo, hi)
                st = st[st[:, 1] - st[:, 0] > 1e-9]
            if len(st):
                xy, cum = self.road_map.lane(lane_id).shape, self.geometry.lane_cum(lane_id)
                mid = (st[:, 0] + st[:, 1]) / 2.0
                hit = (np.interp(mid, cum, xy[:, 0]), np.interp(mid, cum, xy[:, 1]), st[:, 1] - st[:, 0])
        self._cache[key] = hit
        return hit

    def _lane_xy(self, lane_id: str) -> tuple[np.ndarray, np.ndarray]:
        """The lane's centreline x and y (contiguous copies, static: cached per map)."""
        cache = self.road_map.memo("centreline_xy")
        hit = cache.get(lane_id)
        if hit is None:
            xy = self.road_map.lane(lane_id).shape
            hit = cache[lane_id] = (np.ascontiguousarray(xy[:, 0]), np.ascontiguousarray(xy[:, 1]))
        return hit

    def oncoming_distance(self, occlusion, crossings: tuple[Crossing, ...]) -> float | None:
        """Distance [m] from the nearest crossing point to the nearest relevant occluded piece
        on the oncoming lanes; None when none is within ``MAX_OCCLUDED_DIST``."""
        if not crossings:
            return None
        self.use(occlusion)
        key = ("oncoming", tuple(id(c) for c in crossings))
        if key in self._cache:
            return self._cache[key]
        relevant = [p for c in crossings for p in self._relevant_on(occlusion, c)]
        d = None
        if relevant:
            pieces = np.array(list({id(p): p for p in relevant}.values()), dtype=object)  # a lane may be in 2 chains
            comp = join(pieces)
            big = union_area(pieces, comp) > MIN_OCCLUDED_AREA
            d = distance_to(pieces[big], self._points(crossings))
        self._cache[key] = d
        return d

    def _points(self, crossings: tuple[Crossing, ...]) -> np.ndarray:
        """The crossing points (k,) as shapely points [m] (static: cached per map)."""
        key = tuple(id(c) for c in crossings)
        hit = self._crossing_points.get(key)
        if hit is None:
            hit = self._crossing_points[key] = shapely.points(np.array([c.point for c in crossings], float))
        return hit

    def _relevant_on(self, occlusion, c: Crossing) -> np.ndarray:
        """Lane pieces of the crossing's lanes covering > 1 m of their centrelines before its
        crossing point (any area; cached per crossing)."""
        key = ("crossing", id(c))
        hit = self._cache.get(key)
        if hit is None:
            lines = self.crossing_lines(occlusion, c)
            hit = np.zeros(0, dtype=object)
            if may_be_relevant(lines):
                pieces, comp = self.components(occlusion, tuple(c.offsets))
                hit = pieces[relevant(pieces, comp, lines)]
            self._cache[key] = hit
        return hit

    def crossing_lines(self, occlusion, c: Crossing) -> list:
        """The occluded stretches of the crossing's lanes' centrelines (on its junction lanes only
        up to the crossing point), as :meth:`front_lines` gives them (cached per occlusion)."""
        self.use(occlusion)
        key = ("crossing_lines", id(c))
        lines = self._cache.get(key)
        if lines is None:
            lines = Lines()
            for lid, off in c.offsets.items():
                st_l = self.lane_stretches(occlusion, lid)
                if not len(st_l):
                    continue
                clip = self.road_map.lane(lid).is_internal and lid in c.via  # only up to the crossing point
                mids = self._midpoints(lid, st_l, 0.0, max(off, 0.0)) if clip else self._midpoints(lid, st_l)
                if mids is not None:
                    lines.append(mids)
            lines.total = sum(float(ln.sum()) for _, _, ln in lines)
            self._cache[key] = lines
        return lines

    # ------------------------------------------------------------------ lane pieces
    def prefetch(self, occlusion, lanes) -> None:
        """Compute the occluded stretches of ``lanes`` in one batch (the lanes a set of queries
        will look at); :meth:`lane_stretches` then finds them cached."""
        self.use(occlusion)
        every = self._cache.setdefault("stretches", {})
        todo = [lid for lid in dict.fromkeys(lanes) if lid not in every]
        if todo:
            rm = self.road_map
            every.update(zip(todo, occlusion.occluded_stretches_many([rm.lane(lid).shape for lid in todo])))

    def lane_stretches(self, occlusion, lane_id: str) -> np.ndarray:
        """Occluded stretches (m, 2) [m along the lane] of a lane's centreline; computed for every
        driving lane at once, once per occlusion (or for the lanes given to :meth:`prefetch`)."""
        self.use(occlusion)
        every = self._cache.get("stretches")
        if every is None:
            rm = self.road_map
            lanes = self.geometry.driving_lanes
            found = occlusion.occluded_stretches_many([rm.lane(lid).shape for lid in lanes])
            every = self._cache["stretches"] = dict(zip(lanes, found))
        hit = every.get(lane_id)
        if hit is None:
            hit = every[lane_id] = occlusion.occluded_stretches(self.road_map.lane(lane_id).shape)
        return hit

    def lane_pieces(self, occlusion, lanes: tuple[str, ...]) -> list[np.ndarray]:
        """Occluded parts of each lane's area (cached per occlusion: shared by all targets of an
        ego); lanes that miss the occluded region are skipped without a polygon operation."""
        self.use(occlusion)
        cache = self._cache.setdefault("pieces", {})
        todo = [lid for lid in dict.fromkeys(lanes) if lid not in cache]
        if todo:
            cache.update(zip(todo, self._occluded_lane_parts(occlusion, todo)))
        return [cache[lid] for lid in lanes]

    def _occluded_lane_parts(self, occlusion, lanes: list[str]) -> list[np.ndarray]:
        """The parts (each an array of polygons) of the occluded part of each lane's area: in the
        shadows, plus beyond range. With the compiled kernels: each lane minus the visible ring, in
        one call (:func:`~recognizer.occlusion.piece_ops.pieces_outside`; GEOS for the lanes it leaves).
        Else, all lanes within range and a region of several polygons: by polygon
        (:func:`~recognizer.occlusion.piece_ops.pieces_by_part`); else
        :meth:`OcclusionResult.occluded_parts`, in one batch."""
        polys = np.empty(len(lanes), dtype=object)
        polys[:] = [self.geometry.lane_polygon(lid) for lid in lanes]
        visible = occlusion.visible_ring
        if visible is not None:
            out = pieces_outside(polys, [self.geometry.lane_ring(lid) for lid in lanes], visible)
            todo = [i for i, p in enumerate(out) if p is None]  # left to GEOS
        else:
            out, todo = [EMPTY] * len(lanes), list(range(len(lanes)))
            lane_bounds = shapely.bounds(polys)
            region = occlusion.region
            if region.geom_type == "MultiPolygon" and occlusion.boxes_within_range(lane_bounds).all():
                return pieces_by_part(polys, lane_bounds, region)
        if todo:
            parts = occlusion.occluded_parts(polys[todo])
            full = ~shapely.is_empty(parts)
            pieces, owner = shapely.get_parts(parts[full], return_index=True)
            bounds = np.searchsorted(owner, np.arange(int(full.sum()) + 1))
            for k, j in enumerate(np.flatnonzero(full)):
                out[todo[j]] = pieces[bounds[k]:bounds[k + 1]]
            for j in np.flatnonzero(~full):
                out[todo[j]] = EMPTY
        return out

    def components(self, occlusion, lanes: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
        """Occluded pieces of the union of ``lanes``: (lane pieces (n,), component of each (n,)).
        Lane pieces closer than ``PIECE_JOIN`` belong to one piece of the union (lanes of a network
        join with gaps of up to ~0.15 m)."""
        self.use(occlusion)
        key = ("union", lanes)
        hit = self._cache.get(key)
        if hit is None:
            parts = self.lane_pieces(occlusion, tuple(dict.fromkeys(lanes)))
            pieces = np.concatenate(parts) if parts else np.zeros(0, object)
            hit = self._cache[key] = (pieces, join(pieces))
        return hit


__all__ = ["FRONT_LOOKAHEAD", "MAX_OCCLUDED_DIST", "MIN_MIDLINE_OVERLAP", "MIN_OCCLUDED_AREA", "OccludedPieces",
           "PIECE_JOIN", "may_be_relevant"]
