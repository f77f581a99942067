"""The compiled polygon clipper (:mod:`recognizer.occlusion.kernels.clip_jit`), the visible ring
(:func:`recognizer.occlusion.kernels.region_jit.visible_ring`) and the occluded lane pieces they give
(:func:`recognizer.occlusion.piece_ops.pieces_outside`), against GEOS."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from recognizer.occlusion.kernels import clip_jit, occlusion_jit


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


def _difference(subject, clip):
    """(status, [ring polygons]) of subject minus clip."""
    sxy, so = _pack(subject)
    status, pts, ring_off, lane_of = clip_jit.difference_each(sxy, so, np.ascontiguousarray(clip, dtype=float))
    polys = list(shapely.from_ragged_array(shapely.GeometryType.POLYGON, pts, (ring_off, np.arange(len(lane_of) + 1))))
    return int(status[0]), polys


def test_difference_of_known_shapes():
    status, rings = _difference(SQUARE, [(1, 1), (3, 1), (3, 3), (1, 3)])  # an L is left
    assert status == clip_jit.RINGS and len(rings) == 1 and rings[0].area == pytest.approx(3.0, abs=1e-12)
    assert rings[0].equals(shapely.Polygon(SQUARE).difference(shapely.box(1, 1, 3, 3)))
    bar = [(-1, 0.5), (4, 0.5), (4, 1.5), (-1, 1.5)]  # a bar across the square leaves two strips
    status, rings = _difference(SQUARE, bar)
    assert status == clip_jit.RINGS and sorted(round(r.area, 12) for r in rings) == [1.0, 1.0]
    assert _difference([(0.5, 0.5), (1.5, 0.5), (1.5, 1.5), (0.5, 1.5)], SQUARE)[0] == clip_jit.EMPTY
    assert _difference(SQUARE, [(5, 5), (6, 5), (6, 6), (5, 6)])[0] == clip_jit.SUBJECT  # boxes apart
    assert _difference(SQUARE, [(0.5, 0.5), (1.5, 0.5), (1.5, 1.5)])[0] == clip_jit.FALLBACK  # a hole


@pytest.mark.parametrize("seed", range(3))
def test_random_lanes_minus_star_shaped_rings_agree_with_geos(seed):
    rng = np.random.default_rng(100 + seed)
    cases = rings = 0
    for _ in range(150):
        line = np.cumsum(rng.normal(0, 8, (rng.integers(2, 7), 2)), axis=0)
        lane = shapely.buffer(shapely.LineString(line), rng.uniform(1, 2.5), cap_style="flat")
        star = _star(rng, int(rng.integers(3, 60)), 3.0, 25.0)
        if lane.geom_type != "Polygon" or lane.interiors or not shapely.Polygon(star).is_valid:
            continue
        status, got = _difference(shapely.get_coordinates(lane.exterior)[:-1], star)
        if status == clip_jit.FALLBACK:
            continue
        want = shapely.difference(lane, shapely.Polygon(star))
        mine = shapely.multipolygons(got) if status == clip_jit.RINGS else \
            (lane if status == clip_jit.SUBJECT else shapely.Polygon())
        assert shapely.area(shapely.symmetric_difference(want, mine)) < 1e-9
        n_want = int((~shapely.is_empty(shapely.get_parts(want))).sum())
        assert n_want == (len(got) if status == clip_jit.RINGS else int(status == clip_jit.SUBJECT))
        cases += 1
        rings += len(got)
    assert cases > 100 and rings > 100


@pytest.mark.skipif(not occlusion_jit.AVAILABLE, reason="numba is not installed")
@pytest.mark.parametrize("seed", range(4))
def test_visible_ring_is_the_range_polygon_minus_the_region(seed):
    """The visible ring (:func:`recognizer.occlusion.kernels.region_jit.visible_ring`) on random scenes (boxes across
    the range circle, buildings, the wrap-around at +-pi): valid, passes its check, and is the
    range polygon minus the shadow region, to 1e-9 m^2."""
    from recognizer.occlusion.detector import OcclusionDetector
    from tests.recognizer.occlusion.test_occlusion import _random_scene

    for k in range(25):
        rng = np.random.default_rng(1000 * seed + k)
        radius = float(rng.choice([30.0, 100.0]))
        ego, corners, buildings, casts = _random_scene(rng, radius)
        res = OcclusionDetector(buildings, radius=radius).occluded(ego, corners, casts_shadow=casts)
        ring = res.visible_ring
        assert ring is not None
        vis = shapely.Polygon(ring)
        assert vis.is_valid
        want = res.disc if res.region.is_empty else shapely.difference(res.disc, res.region)
        assert shapely.area(shapely.symmetric_difference(vis, want)) < 1e-9


@pytest.mark.skipif(not occlusion_jit.AVAILABLE, reason="numba is not installed")
def test_visible_ring_without_shadows_is_the_range_polygon_and_its_check_refuses_a_fold():
    from recognizer.occlusion.kernels import region_jit
    from recognizer.occlusion.detector import OcclusionDetector

    res = OcclusionDetector([]).occluded((3.0, 4.0), np.zeros((0, 4, 2)))
    assert shapely.Polygon(res.visible_ring).equals_exact(res.disc.normalize(), 1e-9) or \
        shapely.area(shapely.symmetric_difference(shapely.Polygon(res.visible_ring), res.disc)) < 1e-9
    ring = np.array([[1.0, 0.0], [0.0, 1.0], [0.5, 0.2], [-1.0, 0.0], [0.0, -1.0]])  # goes back at (0.5, 0.2)
    assert not region_jit._star_shaped(ring, 0.0, 0.0)
    assert region_jit._star_shaped(np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]]), 0.0, 0.0)


@pytest.mark.skipif(not occlusion_jit.AVAILABLE, reason="numba is not installed")
@pytest.mark.sumo
def test_compiled_lane_pieces_equal_geos_on_sumo_frames(heck_traffic, monkeypatch):
    """Every driving lane, for egos of SUMO frames at Heckstrasse (lanes in the shadows, across the
    range circle and beyond it): the occluded pieces by the compiled clipper equal GEOS's (the
    path without the visible ring): the same count per lane, areas to 1e-9 m^2, the same union."""
    from recognizer.map.lane_geometry import LaneGeometry
    from recognizer.occlusion.lane_pieces import OccludedPieces
    from recognizer.occlusion.detector import OcclusionDetector, OcclusionResult

    sc, road_map, frames = heck_traffic
    det = OcclusionDetector.from_scenario(sc)
    geo = LaneGeometry.of(road_map)
    lanes = list(geo.driving_lanes)
    pieces = far = 0
    for f in frames[200::150]:
        for ego in f.ids[::3]:
            occ = det.for_frame(f, ego)
            fast = OccludedPieces(geo)._occluded_lane_parts(occ, lanes)
            with monkeypatch.context() as m:
                m.setattr(OcclusionResult, "visible_ring", None)
                slow = OccludedPieces(geo)._occluded_lane_parts(occ, lanes)
            polys = np.array([geo.lane_polygon(lid) for lid in lanes], dtype=object)
            far += int((~occ.boxes_within_range(shapely.bounds(polys))).sum())
            for a, b in zip(fast, slow):
                assert len(a) == len(b)
                if len(a):
                    np.testing.assert_allclose(np.sort(shapely.area(a)), np.sort(shapely.area(b)), atol=1e-9)
                    assert shapely.area(shapely.symmetric_difference(shapely.union_all(a), shapely.union_all(b))) < 1e-9
                    pieces += len(a)
    assert pieces > 150 and far > 20


def test_a_lane_with_a_hole_is_left_to_geos():
    """A lane that loops on itself (its area has a hole) has no ring for the clipper: None, so the
    caller uses GEOS; its neighbour is clipped."""
    from recognizer.occlusion.piece_ops import pieces_outside

    looped = shapely.Polygon([(0, 0), (10, 0), (10, 10), (0, 10)], [[(3, 3), (7, 3), (7, 7), (3, 7)]])
    plain = shapely.box(20.0, 0.3, 30.0, 3.7)
    visible = np.array([[-50.0, -50.0], [25.1, -50.0], [25.1, 50.0], [-50.0, 50.0]])
    polys = np.array([looped, plain], dtype=object)
    got = pieces_outside(polys, [None, np.ascontiguousarray(shapely.get_coordinates(plain.exterior)[:-1])], visible)
    assert got[0] is None
    assert len(got[1]) == 1 and got[1][0].area == pytest.approx(4.9 * 3.4, abs=1e-9)


@pytest.mark.skipif(not occlusion_jit.AVAILABLE, reason="numba is not installed")
def test_an_ego_boxed_in_on_all_sides_sees_only_the_space_between_the_boxes():
    """Four trucks around the ego cover every direction: the visible ring is the small space
    inside them (the region is the range disc with that hole), and a lane through it keeps only
    its part outside the ring."""
    from recognizer.occlusion.detector import OcclusionDetector
    from recognizer.occlusion.piece_ops import pieces_outside

    def box(cx, cy, w, h):
        return [(cx - w, cy - h), (cx + w, cy - h), (cx + w, cy + h), (cx - w, cy + h)]

    trucks = np.array([box(0, 6, 8, 1), box(0, -6, 8, 1), box(6, 0, 1, 8), box(-6, 0, 1, 8)], float)
    res = OcclusionDetector([]).occluded((0.0, 0.0), trucks)
    ring = res.visible_ring
    vis = shapely.Polygon(ring)
    assert vis.is_valid and vis.area < 12 * 12
    assert shapely.area(shapely.symmetric_difference(vis, shapely.difference(res.disc, res.region))) < 1e-9
    lane = shapely.box(-50.0, -1.5, 50.0, 1.5)
    polys = np.array([lane], dtype=object)
    got = pieces_outside(polys, [np.ascontiguousarray(shapely.get_coordinates(lane.exterior)[:-1])], ring)[0]
    want = shapely.difference(lane, vis)
    assert len(got) == 2 and shapely.area(shapely.symmetric_difference(shapely.union_all(got), want)) < 1e-9
