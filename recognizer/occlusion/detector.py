"""Occluded regions seen from an ego vehicle, and which vehicles they hide.

The paper's method (OGRIT, section "Occlusion Detection"): for each obstacle (a
building polygon or another vehicle's box) the two rays from the ego's centre to
the obstacle's vertices with the widest angle between them, ``v1`` and ``v2``,
bound the obstacle's *shadow*: the region beyond the chord ``v1 v2`` inside the
wedge of the two rays (the paper's polygon ``v1, v2, v4, v3`` with ``v3``, ``v4``
the rays extended). Everything farther than ``radius`` (100 m) from the ego is
occluded as well. A vehicle is hidden only if its whole box lies in the occluded
region; a vehicle partly visible counts as visible.

Implementation. Each shadow is stored by three half-planes (two rays and the
chord), so a shadow is convex and *closed outwards*: a point in it stays in it when
moved away from the ego along its ray, and so does the region beyond the range.
Hence a convex box is occluded iff its outline is, and the outline test is exact
(one compiled call per ego, :mod:`recognizer.occlusion.kernels.shadows_jit`, with the numpy reference in
:mod:`recognizer.occlusion.kernels.reference`): each edge of a box is clipped against the shadows (Cyrus-Beck,
giving a parameter interval per (edge, shadow)) and against the range circle, and
the edge is occluded iff these intervals cover ``[0, 1]``. A vehicle's own shadow
never hides it. Culling keeps the array pass fast in dense traffic without changing any
result: a box is clipped only against the shadows whose angular interval (seen
from the ego) overlaps its own and whose chord is not farther than the box, a box
wholly beyond range against none, and the shadows of nearer obstacles are tried
first (tests compare with the unculled pass on random scenes). Shapely is used
only to build the drawable region (lazily, on first use). The paper's speed trick
(skip obstacles already inside the shadows of nearer ones) is applied to the
region: an obstacle hidden by nearer obstacles casts a shadow contained in theirs,
so leaving it out does not change the result (a test checks this).

Ego inside an obstacle: that obstacle casts no shadow (its angular extent is
undefined). Obstacles wider than pi as seen from the ego are also skipped.

>>> import numpy as np
>>> det = OcclusionDetector([[(10, -2), (14, -2), (14, 2), (10, 2)]])
>>> res = det.occluded((0.0, 0.0), np.zeros((0, 4, 2)))
>>> bool(res.contains_points(np.array([[20.0, 0.0]]))[0]), bool(res.contains_points(np.array([[20.0, 5.0]]))[0])
(True, False)
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Sequence

import numpy as np
import shapely

from recognizer.occlusion.kernels import reference as occlusion_arrays, occlusion_jit, region_jit, shadows_jit
from recognizer.occlusion.region import shadow_region
from recognizer.occlusion.kernels import ARC_N, Shadows, boxes_occluded
from recognizer.errors import OgritSimError

OCCLUSION_RADIUS = 100.0  # [m] the ego sees nothing farther than this


class OcclusionError(OgritSimError, ValueError):
    """Bad input to the occlusion detector (malformed polygon, corners of the wrong shape, ...)."""


# --------------------------------------------------------------------------- result

@dataclass(frozen=True, eq=False)
class OcclusionResult:
    """The region occluded from one ego and the hidden flag of each vehicle box.

    ``hidden`` (m,): one flag per box given to :meth:`OcclusionDetector.occluded`.
    ``shadows``: the shadows that make up the region (relative to ``ego_xy``).
    ``region``: the union of the shadows within ``radius`` of the ego (a shapely geometry
    [m], built on first access); everything beyond ``radius`` is occluded too, which
    :meth:`contains_box`, :meth:`occluded_part` and :meth:`as_geometry` take into account.
    """

    ego_xy: tuple[float, float]
    radius: float
    hidden: np.ndarray
    shadows: Shadows

    @cached_property
    def disc(self) -> shapely.Polygon:
        """The visible range: a disc of ``radius`` around the ego (polygon inscribed in the circle)."""
        ang = np.arange(ARC_N) * (2 * np.pi / ARC_N)
        return shapely.Polygon(np.asarray(self.ego_xy) + self.radius * np.stack([np.cos(ang), np.sin(ang)], 1))

    @cached_property
    def region(self) -> shapely.Geometry:
        """Union of the shadows, clipped to the visible range [m] (built without boolean operations,
        see :func:`recognizer.occlusion.kernels.shadows.shadow_region`)."""
        return shadow_region(self.shadows, self.radius, self.ego_xy)

    @cached_property
    def visible_ring(self) -> np.ndarray | None:
        """The visible part of the range polygon :attr:`disc` as one ring (P, 2) [m] without the
        closing point (:func:`recognizer.occlusion.kernels.region_jit.visible_ring`): everything outside it is
        occluded. None without the compiled kernels, or when the ring fails its check."""
        if not occlusion_jit.AVAILABLE:
            return None
        pts, ok = region_jit.visible_ring(np.ascontiguousarray(self.shadows.v1, dtype=float),
                                          np.ascontiguousarray(self.shadows.v2, dtype=float),
                                          float(self.radius), float(self.ego_xy[0]), float(self.ego_xy[1]))
        return pts if ok else None

    def hidden_ids(self, ids) -> list[str]:
        """The ids (aligned with ``hidden``, e.g. ``frame.ids`` for :meth:`OcclusionDetector.for_frame`)
        of the hidden vehicles."""
        ids = np.asarray(ids, dtype=object)
        if len(ids) != len(self.hidden):
            raise OcclusionError(f"hidden_ids: {len(ids)} ids for {len(self.hidden)} boxes")
        return [str(v) for v in ids[self.hidden]]

    def contains_points(self, xy: np.ndarray) -> np.ndarray:
        """(n,) true where each point (n, 2) [m] is occluded (in a shadow or beyond range)."""
        p = np.asarray(xy, float).reshape(-1, 2) - np.asarray(self.ego_xy)
        outside = np.hypot(p[:, 0], p[:, 1]) > self.radius
        if not len(self.shadows):
            return outside
        w, c = self.shadows.half_planes()
        inside = np.all(np.einsum("pd,nkd->pnk", p, w) >= c[None] - 1e-12, axis=2).any(axis=1)
        return outside | inside

    def contains_box(self, corners: np.ndarray) -> np.ndarray:
        """(m,) true where the whole box (m, 4, 2) [m] (any convex polygon) is occluded."""
        corners = _check_corners(corners, "contains_box")
        rel = corners - np.asarray(self.ego_xy)[None, None, :]
        return boxes_occluded(rel, self.shadows, self.radius)

    def within_range(self, geom: shapely.Geometry) -> bool:
        """``geom``'s bounding box lies inside the visible range (so nothing of it is beyond range)."""
        return bool(self.boxes_within_range(np.asarray([geom.bounds], dtype=float))[0])

    def boxes_within_range(self, bounds: np.ndarray) -> np.ndarray:
        """(n,) whether each bounding box (n, 4) [m] (minx, miny, maxx, maxy) lies inside the range
        polygon: its farthest corner from the ego is within the polygon's inner radius."""
        ex, ey = self.ego_xy
        b = np.abs(bounds - (ex, ey, ex, ey))  # the farthest corner: the farther x and the farther y
        dx, dy = np.maximum(b[:, 0], b[:, 2]), np.maximum(b[:, 1], b[:, 3])
        return dx * dx + dy * dy <= (self.radius * np.cos(np.pi / ARC_N)) ** 2

    def touches(self, geom: shapely.Geometry) -> bool:
        """Cheap test: may ``geom`` have an occluded part (meets a shadow, or reaches beyond range)?"""
        if geom.is_empty:
            return False
        if not self.within_range(geom):
            return True
        region = self.region
        if region.is_empty:
            return False
        if not shapely.is_prepared(region):
            shapely.prepare(region)
        return bool(region.intersects(geom))

    def occluded_stretches(self, line_xy: np.ndarray) -> np.ndarray:
        """Occluded stretches of the polyline ``line_xy`` (k, 2) [m]: (m, 2) array of
        [start, end] distances along it [m], merged, in order (exact, no polygon operations)."""
        return self.occluded_stretches_many([line_xy])[0]

    def occluded_stretches_many(self, lines: Sequence[np.ndarray]) -> list[np.ndarray]:
        """:meth:`occluded_stretches` of several polylines in one pass (the compiled kernel
        :func:`recognizer.occlusion.kernels.occlusion_jit.stretches` when numba is there, else
        :meth:`occluded_stretches_arrays`)."""
        if not occlusion_jit.AVAILABLE:
            return self.occluded_stretches_arrays(lines)
        pts = [np.asarray(x, dtype=float).reshape(-1, 2) for x in lines]
        if not pts:
            return []
        starts = np.zeros(len(pts) + 1, np.int64)
        np.cumsum([len(p) for p in pts], out=starts[1:])
        w, c = self.shadows.half_planes()
        merged, bounds = occlusion_jit.stretches(np.concatenate(pts), starts, float(self.ego_xy[0]),
                                                 float(self.ego_xy[1]), w, c, float(self.radius))
        return [merged[bounds[i]:bounds[i + 1]] for i in range(len(pts))]

    def occluded_stretches_arrays(self, lines: Sequence[np.ndarray]) -> list[np.ndarray]:
        """:meth:`occluded_stretches` of several polylines in one vectorised pass (array operations,
        :func:`recognizer.occlusion.kernels.reference.occluded_stretches`)."""
        return occlusion_arrays.occluded_stretches(self.shadows, self.ego_xy, self.radius, lines)

    def occluded_parts(self, geoms: np.ndarray) -> np.ndarray:
        """:meth:`occluded_part` of each geometry of an array (n,), as shapely array operations: the
        part in the shadows, plus the part beyond range of those not wholly within it (an empty
        polygon for a geometry that meets neither)."""
        geoms = np.asarray(geoms, dtype=object)
        out = np.full(len(geoms), shapely.Polygon(), dtype=object)
        if not len(geoms):
            return out
        far = ~self.boxes_within_range(shapely.bounds(geoms))
        region = self.region
        if region.is_empty:
            near = far
            inside = np.full(int(near.sum()), shapely.Polygon(), dtype=object)
        else:
            if not shapely.is_prepared(region):
                shapely.prepare(region)
            near = far | shapely.intersects(region, geoms)
            inside = shapely.intersection(geoms[near], region)
        parts = inside.copy()
        f = far[near]
        if f.any():
            beyond = shapely.difference(geoms[near][f], self.disc)
            parts[f] = np.where(shapely.is_empty(inside[f]), beyond, shapely.union(inside[f], beyond))
        out[near] = parts
        return out

    def occluded_part(self, geom: shapely.Geometry) -> shapely.Geometry:
        """The occluded part of ``geom``: its part in the shadows plus its part beyond range."""
        if geom.is_empty:
            return geom
        x0, y0, x1, y1 = geom.bounds
        region = self.region
        if region.is_empty:
            inside = shapely.Polygon()
        else:
            inside = shapely.intersection(geom, shapely.clip_by_rect(region, x0, y0, x1, y1))
        if self.within_range(geom):
            return inside
        return shapely.union(inside, shapely.difference(geom, self.disc))

    def as_geometry(self, bounds: Sequence[float]) -> shapely.Geometry:
        """The whole occluded region within ``bounds`` (minx, miny, maxx, maxy) [m], for drawing."""
        box = shapely.box(*bounds)
        return self.occluded_part(box)


# --------------------------------------------------------------------------- detector

def _check_corners(corners, what: str) -> np.ndarray:
    c = np.asarray(corners, dtype=float)
    if c.size == 0:
        return np.zeros((0, 4, 2))
    if c.ndim != 3 or c.shape[2] != 2 or c.shape[1] < 3:
        raise OcclusionError(f"{what}: expected corners of shape (m, 4, 2), got {c.shape}")
    if not np.all(np.isfinite(c)):
        bad = int(np.flatnonzero(~np.isfinite(c).all(axis=(1, 2)))[0])
        raise OcclusionError(f"{what}: box {bad} has a non-finite corner")
    return c


class OcclusionDetector:
    """Occlusion detection for one scene: static buildings plus the vehicles of a frame.

    Args:
        buildings: building polygons, each a sequence of (x, y) [m] (e.g. ``scenario.buildings``).
        radius: sensor range [m]; everything farther from the ego is occluded.
        vehicles_occlude: False: vehicles cast no shadow (only the buildings and the range
            hide anything), in :meth:`occluded` and :meth:`for_frame` alike, compiled or not
            (the closed loop's occlusion levels ``buildings`` and ``none``).
    """

    def __init__(self, buildings: Sequence[Sequence[Sequence[float]]] = (), *, radius: float = OCCLUSION_RADIUS,
                 vehicles_occlude: bool = True):
        if not radius > 0:
            raise OcclusionError(f"radius must be positive, got {radius!r}")
        self.radius = float(radius)
        self.vehicles_occlude = bool(vehicles_occlude)
        polys = []
        for i, poly in enumerate(buildings):
            p = np.asarray(poly, dtype=float)
            if p.ndim != 2 or p.shape[1] != 2 or len(p) < 3 or not np.all(np.isfinite(p)):
                raise OcclusionError(f"building {i}: expected a polygon of >= 3 finite (x, y) points, got {poly!r}")
            polys.append(p)
        kmax = max((len(p) for p in polys), default=3)
        # pad with the last vertex: repeated vertices change neither the widest pair nor containment
        self._building_verts = np.array([np.vstack([p, np.repeat(p[-1:], kmax - len(p), axis=0)]) for p in polys]
                                        ).reshape(len(polys), kmax, 2)
        self._building_geoms = np.array([shapely.Polygon(p) for p in polys] + [None], dtype=object)[:-1]
        shapely.prepare(self._building_geoms)
        self._building_far = (np.hypot(*(self._building_verts - self._building_verts.mean(axis=1, keepdims=True)
                                          ).transpose(2, 0, 1)).max(axis=1) if polys else np.zeros(0))
        self._building_centre = self._building_verts.mean(axis=1) if polys else np.zeros((0, 2))

    @classmethod
    def from_scenario(cls, scenario, *, radius: float = OCCLUSION_RADIUS) -> "OcclusionDetector":
        """Detector with the scenario's buildings (``scenario.buildings``)."""
        return cls(scenario.buildings, radius=radius)

    @property
    def buildings(self) -> np.ndarray:
        """Building polygons as shapely geometries."""
        return self._building_geoms

    def occluded(self, ego_xy: Sequence[float], obstacles_corners: np.ndarray, *, skip: bool = True,
                 casts_shadow: np.ndarray | None = None) -> OcclusionResult:
        """Occluded region from ``ego_xy`` [m] and the hidden flag of each box.

        Args:
            ego_xy: the ego's centre [m] (the viewpoint).
            obstacles_corners: (m, 4, 2) [m] boxes of the other vehicles (not the ego's own box).
            skip: leave out shadows of obstacles already hidden by nearer ones (same result, faster).
            casts_shadow: (m,) bool, which boxes are obstacles (default all); e.g. pedestrians
                get a hidden flag but cast no shadow.
        Returns:
            :class:`OcclusionResult` with ``hidden`` (m,).
        """
        ego = np.asarray(ego_xy, dtype=float).reshape(-1)
        if ego.shape != (2,) or not np.all(np.isfinite(ego)):
            raise OcclusionError(f"ego_xy must be a finite point (x, y), got {ego_xy!r}")
        corners = _check_corners(obstacles_corners, "occluded")
        m = len(corners)
        obst = np.ones(m, bool) if casts_shadow is None else np.asarray(casts_shadow, bool).reshape(-1)
        if len(obst) != m:
            raise OcclusionError(f"casts_shadow has {len(obst)} entries for {m} boxes")
        if not self.vehicles_occlude:
            obst = np.zeros(m, bool)
        if occlusion_jit.AVAILABLE and m:
            return self._compiled_pass(ego, corners, -1, obst, skip)
        hidden, shadows = occlusion_arrays.occlusion_pass(self, ego, corners, obst, skip)
        return OcclusionResult((float(ego[0]), float(ego[1])), self.radius, hidden, shadows)

    def _compiled_pass(self, ego: np.ndarray, corners: np.ndarray, ego_row: int, obst: np.ndarray,
                       skip: bool) -> OcclusionResult:
        """The pass in one compiled call (:func:`recognizer.occlusion.kernels.shadows_jit.occlusion_pass`): boxes
        ``corners`` (m, k, 2) [m] but row ``ego_row`` (-1: none); shadow owners are rows of ``corners``."""
        nb = len(self._building_verts)
        inside = (shapely.contains_xy(self._building_geoms, ego[0], ego[1]) if nb else np.zeros(0, bool))
        bverts = self._building_verts if nb else np.zeros((0, 3, 2))
        hidden, v1, v2, owner, w, c = shadows_jit.occlusion_pass(
            np.ascontiguousarray(corners, dtype=float), int(ego_row), np.ascontiguousarray(obst, dtype=np.bool_),
            float(ego[0]), float(ego[1]), bverts, self._building_centre.reshape(-1, 2), self._building_far,
            np.ascontiguousarray(inside, dtype=np.bool_), self.radius, bool(skip))
        return OcclusionResult((float(ego[0]), float(ego[1])), self.radius, hidden,
                               Shadows.with_half_planes(v1, v2, owner, w, c))

    def for_frame(self, frame, ego_id: str, *, skip: bool = True) -> OcclusionResult:
        """Occlusion for ``ego_id`` in a :class:`recognizer.frame.Frame`.

        Every vehicle but the ego gets a hidden flag (``hidden`` has one entry per frame row;
        the ego's own entry is False); pedestrians are not obstacles; parked vehicles are (unless
        ``vehicles_occlude`` is False: then no vehicle is).
        """
        try:
            e = frame.index(ego_id)
        except KeyError:
            raise OcclusionError(f"ego {ego_id!r} is not in the frame at t={frame.time}") from None
        corners = frame.corners()
        obst = (frame.cls != "pedestrian") & self.vehicles_occlude
        if occlusion_jit.AVAILABLE:
            return self._compiled_pass(np.array([frame.x[e], frame.y[e]], dtype=float), corners, e, obst, skip)
        others = np.ones(len(frame), bool)
        others[e] = False
        res = self.occluded((frame.x[e], frame.y[e]), corners[others], skip=skip, casts_shadow=obst[others])
        hidden = np.zeros(len(frame), bool)
        hidden[others] = res.hidden
        # re-index shadow owners to frame rows
        rows = np.flatnonzero(others)
        own = res.shadows.owner
        owner = np.full(len(own), -1, dtype=np.int64)  # -1: a building's shadow
        m = own >= 0
        owner[m] = rows[own[m]]
        return OcclusionResult(res.ego_xy, res.radius, hidden, res.shadows.with_owner(owner))
