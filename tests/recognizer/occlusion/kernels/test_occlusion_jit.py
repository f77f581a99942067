"""The compiled occlusion kernels (numba) give the array kernels' results: hidden flags and
skipped shadows identical, the same occluded stretches, the same region (to rounding of the
trigonometric functions), on random scenes and without numba (``AVAILABLE`` False)."""

import numpy as np
import pytest
import shapely

from recognizer.occlusion.kernels import occlusion_jit
from recognizer.occlusion.detector import OcclusionDetector, OcclusionResult
from recognizer.occlusion.region import shadow_region, shadow_region_arrays

from tests.recognizer.occlusion.test_occlusion import _random_scene

pytestmark = pytest.mark.skipif(not occlusion_jit.AVAILABLE,
                                reason="no compiled kernels (numba missing or OGRIT_SIM_NO_JIT set)")


def _both(monkeypatch, fn):
    """fn() with the compiled kernels, then with the array kernels."""
    fast = fn()
    monkeypatch.setattr(occlusion_jit, "AVAILABLE", False)
    slow = fn()
    monkeypatch.setattr(occlusion_jit, "AVAILABLE", True)
    return fast, slow


@pytest.mark.parametrize("seed", range(30))
def test_compiled_occlusion_equals_the_array_kernels(seed, monkeypatch):
    rng = np.random.default_rng(3000 + seed)
    radius = float(rng.choice([30.0, 60.0, 100.0]))
    ego, corners, buildings, casts = _random_scene(rng, radius)
    det = OcclusionDetector(buildings, radius=radius)
    fast, slow = _both(monkeypatch, lambda: det.occluded(ego, corners, casts_shadow=casts))
    assert 0 < fast.hidden.sum() < len(fast.hidden)
    np.testing.assert_array_equal(fast.hidden, slow.hidden)
    _same_shadows(fast, slow)
    lines = [ego + np.cumsum(rng.normal(0, radius / 8, (int(rng.integers(2, 30)), 2)), axis=0)
             + rng.uniform(-radius, radius, 2) for _ in range(20)] + [np.array([ego, ego]), np.zeros((1, 2))]
    got, ref = _both(monkeypatch, lambda: fast.occluded_stretches_many(lines))
    assert any(len(g) for g in got) and any(not len(g) for g in got)
    for g, r in zip(got, ref):
        np.testing.assert_array_equal(g, r)
    a, b = shadow_region(fast.shadows, radius, ego), shadow_region_arrays(fast.shadows, radius, ego)
    assert a.is_valid and not a.is_empty
    assert a.geom_type in ("Polygon", "MultiPolygon")  # (the array version's make_valid may add a line)
    assert shapely.area(shapely.symmetric_difference(a, b)) < 1e-9 * max(1.0, b.area)


def _same_shadows(fast: OcclusionResult, slow: OcclusionResult) -> None:
    """The same shadows (kept, in order, with their owners) and the same half-planes."""
    np.testing.assert_array_equal(fast.shadows.owner, slow.shadows.owner)  # the same shadows skipped
    np.testing.assert_array_equal(fast.shadows.v1, slow.shadows.v1)
    np.testing.assert_array_equal(fast.shadows.v2, slow.shadows.v2)
    for a, b in zip(fast.shadows.half_planes(), slow.shadows.half_planes()):
        np.testing.assert_array_equal(a, b)


@pytest.mark.sumo
def test_compiled_pass_equals_the_array_pass_on_sumo_frames(heck_traffic, monkeypatch):
    """Every ego of SUMO frames at Heckstrasse, with the buildings and a pedestrian (no shadow)
    and an ego standing in a building (that building casts none): the one compiled call
    (:func:`recognizer.occlusion.kernels.shadows_jit.occlusion_pass`) gives the array pass's flags and shadows."""
    import dataclasses

    sc, _, frames = heck_traffic
    det = OcclusionDetector.from_scenario(sc)
    inside = np.asarray(sc.buildings[0], float).mean(axis=0)
    checked = hidden = 0
    assert shapely.contains_xy(det.buildings[0], *inside)
    for f in frames[200::100]:
        cls = f.cls.copy()
        cls[len(cls) // 2] = "pedestrian"
        x = f.x.copy()
        x[0], y = inside[0], f.y.copy()
        y[0] = inside[1]
        f = dataclasses.replace(f, cls=cls, x=x, y=y)
        for ego in f.ids:
            fast, slow = _both(monkeypatch, lambda: det.for_frame(f, ego))
            np.testing.assert_array_equal(fast.hidden, slow.hidden)
            _same_shadows(fast, slow)
            assert fast.ego_xy == slow.ego_xy
            checked += 1
            hidden += int(fast.hidden.sum())
    assert checked > 50 and hidden > 0
    alone = f.subset(np.array([0]))  # only the ego: the buildings' shadows, no flag to set
    fast, slow = _both(monkeypatch, lambda: det.for_frame(alone, str(alone.ids[0])))
    assert fast.hidden.tolist() == [False]
    _same_shadows(fast, slow)


def _sector(r0: float, r1: float, a0: float, a1: float) -> np.ndarray:
    return np.array([[r * np.cos(a), r * np.sin(a)] for r, a in ((r0, a0), (r0, a1), (r1, a1), (r1, a0))])


def test_region_cases_nothing_everything_and_a_run_across_the_turn():
    def shadows_of(boxes):
        return OcclusionDetector().occluded((0.0, 0.0), np.asarray(boxes, float).reshape(-1, 4, 2)).shadows

    assert shadow_region(shadows_of([]), 100.0).is_empty
    # overlapping sectors all around: occluded in every direction beyond ~10 m (a disc with a hole)
    full = shadows_of([_sector(10, 12, t, t + 1.2) for t in np.arange(0, 2 * np.pi, 1.0)])
    a, b = shadow_region(full, 100.0), shadow_region_arrays(full, 100.0)
    assert a.geom_type == "Polygon" and len(a.interiors) == 1 and abs(a.area - b.area) < 1e-9 * b.area
    behind = shadows_of([_sector(10, 12, np.pi - 0.2, np.pi + 0.2)])  # straddles +-pi
    a, b = shadow_region(behind, 50.0, (3.0, 4.0)), shadow_region_arrays(behind, 50.0, (3.0, 4.0))
    assert a.geom_type == "Polygon" and abs(a.area - b.area) < 1e-9 * b.area
    assert a.contains(shapely.Point(3.0 - 30.0, 4.0)) and not a.contains(shapely.Point(3.0 + 30.0, 4.0))


def test_recognizer_without_numba_gives_the_same_flags(monkeypatch):
    rng = np.random.default_rng(7)
    ego, corners, buildings, casts = _random_scene(rng, 100.0)
    det = OcclusionDetector(buildings)
    res = det.occluded(ego, corners, casts_shadow=casts)
    monkeypatch.setattr(occlusion_jit, "AVAILABLE", False)
    again = det.occluded(ego, corners, casts_shadow=casts)
    np.testing.assert_array_equal(res.hidden, again.hidden)
    assert isinstance(again, OcclusionResult)


@pytest.mark.parametrize("seed", range(5))
def test_compiled_join_gives_the_array_joins_labels(seed):
    from recognizer.occlusion.piece_ops import join as _join, join_arrays as _join_arrays

    rng = np.random.default_rng(4000 + seed)
    n = int(rng.integers(12, 40))
    x, y = rng.uniform(0, 20, n), rng.uniform(0, 6, n)
    pieces = shapely.box(x, y, x + rng.uniform(0.2, 3, n), y + rng.uniform(0.2, 3, n))
    labels = _join(pieces)
    np.testing.assert_array_equal(labels, _join_arrays(pieces))  # the same labels, not only the same groups
    assert 1 < len(set(labels.tolist())) < n


def test_compiled_midpoints_equal_the_array_version(monkeypatch):
    from recognizer.map.lane_geometry import LaneGeometry
    from recognizer.map.road_map import RoadMap
    from recognizer.occlusion.lane_pieces import OccludedPieces
    from recognizer.scenario import load_scenario

    geo = LaneGeometry.of(RoadMap.from_scenario(load_scenario("bendplatz")))
    rng = np.random.default_rng(9)
    for lid in geo.driving_lanes[:40]:
        length = float(geo.lane_cum(lid)[-1])
        st = np.sort(rng.uniform(0, length, (3, 2)), axis=1)
        for lo, hi in ((None, None), (0.2 * length, 0.7 * length), (st[0, 1], st[0, 1] + 1e-12)):
            fast, slow = _both(monkeypatch, lambda: OccludedPieces(geo)._midpoints(lid, st, lo, hi))
            assert (fast is None) == (slow is None)
            for a, b in zip(fast or (), slow or ()):
                np.testing.assert_array_equal(a, b)


def test_rings_are_valid_where_shadows_cross_the_range_circle():
    """A run of shadowed directions that starts where a chord crosses the range circle ends with
    the circle's point at that angle, within ~1e-14 m of its first point: kept, that is a
    zero-length edge (GEOS: self-intersection, and a make_valid per region for half of such
    scenes). Both constructions drop it: the rings are valid polygons as built, and the regions
    agree."""
    from recognizer.occlusion.kernels import region_jit

    rng = np.random.default_rng(0)
    checked = 0
    for _ in range(200):
        ang, r, h = rng.uniform(0, 2 * np.pi, 6), rng.uniform(25, 35, 6), rng.uniform(0, np.pi, 6)
        length, width = rng.uniform(4, 20, 6), rng.uniform(1, 3, 6)
        boxes = []
        for a, rr, hh, ln, w in zip(ang, r, h, length, width):
            cx, cy, c, s = rr * np.cos(a), rr * np.sin(a), np.cos(hh), np.sin(hh)
            boxes.append([(cx + dx * c - dy * s, cy + dx * s + dy * c)
                          for dx, dy in ((-ln / 2, -w / 2), (ln / 2, -w / 2),
                                         (ln / 2, w / 2), (-ln / 2, w / 2))])
        sh = OcclusionDetector(radius=30.0).occluded((0.0, 0.0), np.array(boxes)).shadows
        kind, pts, ring, _ = region_jit.region_rings(np.ascontiguousarray(sh.v1), np.ascontiguousarray(sh.v2),
                                                     30.0, 0.0, 0.0)
        assert kind == 2
        assert shapely.is_valid(shapely.polygons(shapely.linearrings(pts, indices=ring))).all()
        a, b = shadow_region(sh, 30.0), shadow_region_arrays(sh, 30.0)
        assert a.is_valid and b.is_valid
        assert shapely.area(shapely.symmetric_difference(a, b)) < 1e-9 * max(1.0, b.area)
        checked += 1
    assert checked == 200
