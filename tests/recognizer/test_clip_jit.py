"""The compiled polygon intersection (:mod:`recognizer.clip_jit`) and the lane pieces it gives
(:func:`recognizer.piece_ops.pieces_by_part`), against GEOS."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from recognizer import clip_jit, occlusion_jit
from recognizer.piece_ops import pieces_by_part, pieces_by_part_geos


def _pack(*rings):
    xy = [np.asarray(r, float) for r in rings]
    off = np.concatenate([[0], np.cumsum([len(r) for r in xy])]).astype(np.int64)
    return np.ascontiguousarray(np.concatenate(xy)), off


def _clip(subject, clip):
    """(status, [ring polygons]) of one pair."""
    sxy, so = _pack(subject)
    cxy, co = _pack(clip)
    z = np.zeros(1, np.int64)
    status, pts, ring_off, pair_of = clip_jit.intersect_pairs(sxy, so, cxy, co, z, z)
    assert len(ring_off) == len(pair_of) + 1 and ring_off[-1] == len(pts)
    polys = list(shapely.from_ragged_array(shapely.GeometryType.POLYGON, pts, (ring_off, np.arange(len(pair_of) + 1))))
    assert all(np.array_equal(p.exterior.coords[0], p.exterior.coords[-1]) for p in polys)
    return int(status[0]), polys


SQUARE = [(0, 0), (2, 0), (2, 2), (0, 2)]


def test_two_squares_meet_in_the_unit_square():
    status, rings = _clip(SQUARE, [(1, 1), (3, 1), (3, 3), (1, 3)])
    assert status == clip_jit.RINGS and len(rings) == 1
    assert rings[0].area == pytest.approx(1.0, abs=1e-12)
    assert rings[0].equals(shapely.box(1, 1, 2, 2))


def test_a_bar_across_a_u_gives_two_pieces_in_either_orientation():
    u = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
    bar = [(-1, 1.5), (4, 1.5), (4, 2.5), (-1, 2.5)]
    for subject, clip in ((u, bar), (u[::-1], bar), (bar, u), (u, bar[::-1])):
        status, rings = _clip(subject, clip)
        assert status == clip_jit.RINGS
        assert sorted(round(r.area, 12) for r in rings) == [1.0, 1.0]
        assert shapely.union_all(rings).equals(shapely.intersection(shapely.Polygon(u), shapely.Polygon(bar)))


def test_containment_and_disjoint_boxes_that_overlap():
    inner = [(0.5, 0.5), (1.5, 0.5), (1.5, 1.5), (0.5, 1.5)]
    assert _clip(inner, SQUARE)[0] == clip_jit.SUBJECT
    assert _clip(SQUARE, inner)[0] == clip_jit.CLIP
    ell = [(0, 0), (3, 0), (3, 1), (1, 1), (1, 3), (0, 3)]  # its box holds the square below, not it
    assert _clip(ell, [(2, 2), (2.8, 2), (2.8, 2.8), (2, 2.8)]) == (clip_jit.EMPTY, [])


def test_degenerate_pairs_are_left_to_geos():
    assert _clip(SQUARE, [(2, 0), (4, 0), (4, 2), (2, 2)])[0] == clip_jit.FALLBACK  # a shared edge
    assert _clip(SQUARE, [(1, 2), (2, 3), (1, 4), (0, 3)])[0] == clip_jit.FALLBACK  # a vertex on an edge
    assert _clip(SQUARE, [(1, 1), (3, 1), (3, 3), (2, 2)])[0] == clip_jit.FALLBACK  # through a vertex


def _star(rng, n, r0, r1):
    a = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(r0, r1, n)
    return np.stack([r * np.cos(a), r * np.sin(a)], 1)


@pytest.mark.parametrize("seed", range(4))
def test_random_lanes_and_star_shaped_regions_agree_with_geos(seed):
    """Buffered random polylines (lane areas, non-convex) against random star-shaped polygons
    (the shape of a region's polygons): the same pieces as GEOS's overlay, to 1e-9 m^2."""
    rng = np.random.default_rng(seed)
    cases = rings = 0
    for _ in range(150):
        line = np.cumsum(rng.normal(0, 6, (rng.integers(2, 7), 2)), axis=0)
        lane = shapely.buffer(shapely.LineString(line), rng.uniform(1, 2.5), cap_style="flat")
        if lane.geom_type != "Polygon" or lane.interiors:
            continue
        clip = _star(rng, int(rng.integers(3, 40)), 3.0, 25.0)
        clip_poly = shapely.Polygon(clip)
        if not clip_poly.is_valid:
            continue
        status, got = _clip(shapely.get_coordinates(lane.exterior)[:-1], clip)
        want = shapely.intersection(lane, clip_poly)
        if status == clip_jit.FALLBACK:
            continue
        mine = {clip_jit.EMPTY: shapely.Polygon(), clip_jit.SUBJECT: lane, clip_jit.CLIP: clip_poly}.get(
            status, shapely.multipolygons(got) if got else shapely.Polygon())
        assert all(g.is_valid for g in got)
        assert shapely.area(shapely.symmetric_difference(want, mine)) < 1e-9
        assert len(got) == (len(shapely.get_parts(want)) if status == clip_jit.RINGS else 0)
        cases += 1
        rings += len(got)
    assert cases > 100 and rings > 100


@pytest.mark.skipif(not occlusion_jit.AVAILABLE, reason="numba is not installed")
@pytest.mark.sumo
def test_lane_pieces_equal_geos_on_sumo_frames(heck_traffic):
    """Every ego of SUMO frames at Heckstrasse: the lanes within range cut by the occluded
    region, compiled and by GEOS, give the same pieces (areas to 1e-9 m^2, same count, each
    compiled piece equal to a GEOS one)."""
    from recognizer.lanegeom import LaneGeometry
    from recognizer.occlusion import OcclusionDetector

    sc, road_map, frames = heck_traffic
    det = OcclusionDetector.from_scenario(sc)
    geo = LaneGeometry.of(road_map)
    polys = np.array([geo.lane_polygon(lid) for lid in geo.driving_lanes], dtype=object)
    rings = [geo.lane_ring(lid) for lid in geo.driving_lanes]
    bounds = shapely.bounds(polys)
    pieces = 0
    for f in frames[200::150]:
        for ego in f.ids[::2]:
            occ = det.for_frame(f, ego)
            if occ.region.is_empty or occ.region.geom_type not in ("Polygon", "MultiPolygon"):
                continue
            near = np.flatnonzero(occ.boxes_within_range(bounds))
            fast = pieces_by_part(polys[near], bounds[near], occ.region, [rings[i] for i in near], occ.region_rings)
            slow = pieces_by_part_geos(polys[near], bounds[near], occ.region)
            for a, b in zip(fast, slow):
                assert len(a) == len(b)
                if len(a):
                    np.testing.assert_allclose(np.sort(shapely.area(a)), np.sort(shapely.area(b)), atol=1e-9)
                    assert shapely.area(shapely.symmetric_difference(shapely.union_all(a), shapely.union_all(b))) < 1e-9
                    pieces += len(a)
    assert pieces > 100


def test_a_lane_with_a_hole_and_a_region_of_two_polygons_take_geos_for_that_lane():
    """A lane that loops on itself (its area has a hole) goes to GEOS; its neighbours do not."""
    looped = shapely.Polygon([(0, 0), (10, 0), (10, 10), (0, 10)], [[(3, 3), (7, 3), (7, 7), (3, 7)]])
    plain = shapely.box(20.0, 0.3, 30.0, 3.7)
    region = shapely.MultiPolygon([shapely.box(5.2, -1.1, 25.1, 5.3), shapely.box(-5.3, 8.2, 2.1, 12.4)])
    polys = np.array([looped, plain], dtype=object)
    rings = [None, np.ascontiguousarray(shapely.get_coordinates(plain.exterior)[:-1])]
    fast = pieces_by_part(polys, shapely.bounds(polys), region, rings)
    slow = pieces_by_part_geos(polys, shapely.bounds(polys), region)
    assert [len(a) for a in fast] == [len(b) for b in slow] == [2, 1]
    for a, b in zip(fast, slow):
        assert shapely.union_all(a).equals(shapely.union_all(b))
    assert shapely.area(fast[0]).sum() == pytest.approx(4.8 * 5.3 - 1.8 * 2.3 + 2.1 * 1.8, abs=1e-9)
