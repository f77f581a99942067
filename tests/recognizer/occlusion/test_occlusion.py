"""Occlusion detection: known geometries, the hidden-vehicle rule, range, and the skip rule."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely

from recognizer.frame import Frame
from recognizer.occlusion.detector import OcclusionDetector, OcclusionError

SQUARE = [(10.0, -2.0), (14.0, -2.0), (14.0, 2.0), (10.0, 2.0)]  # a 4 m building straight ahead


def box(x: float, y: float, length: float = 4.0, width: float = 2.0, heading: float = 0.0) -> np.ndarray:
    """Corners (4, 2) of a box centred at (x, y) [m]."""
    c, s = math.cos(heading), math.sin(heading)
    local = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], float) * [length / 2, width / 2]
    return np.array([[x + c * u - s * v, y + s * u + c * v] for u, v in local])


def random_boxes(rng: np.random.Generator, n: int) -> np.ndarray:
    xy = rng.uniform(-60, 60, size=(n, 2))
    h = rng.uniform(-np.pi, np.pi, n)
    return np.stack([box(x, y, 4.5, 1.8, a) for (x, y), a in zip(xy, h)])


def test_square_building_shadow_vertices_and_points():
    det = OcclusionDetector([SQUARE])
    res = det.occluded((0.0, 0.0), np.zeros((0, 4, 2)))
    assert len(res.shadows) == 1
    # the widest pair seen from the origin is the near face (10, -2), (10, 2)
    np.testing.assert_allclose(res.shadows.v1[0], (10.0, -2.0))
    np.testing.assert_allclose(res.shadows.v2[0], (10.0, 2.0))
    pts = np.array([[20.0, 0.0], [50.0, 9.9], [12.0, 0.0], [20.0, 5.0], [50.0, 10.5], [5.0, 0.0], [-20.0, 0.0]])
    np.testing.assert_array_equal(res.contains_points(pts), [True, True, True, False, False, False, False])


def test_square_building_region_area_is_the_wedge_within_range():
    res = OcclusionDetector([SQUARE]).occluded((3.0, 1.0), np.zeros((0, 4, 2)))
    # same scene shifted: ego at (3, 1), building relative (7..11, -3..1)
    half_lo, half_hi = math.atan2(-3, 7), math.atan2(1, 7)
    sector = 0.5 * 100.0 ** 2 * (half_hi - half_lo)
    triangle = 0.5 * 7 * 4  # ego and the near face
    assert res.region.area == pytest.approx(sector - triangle, rel=2e-3)
    assert res.region.contains(shapely.Point(60.0, 0.0))
    assert not res.region.contains(shapely.Point(60.0, 20.0))


def test_vehicle_fully_behind_is_hidden_partly_visible_is_visible():
    det = OcclusionDetector([SQUARE])
    cars = np.stack([box(30.0, 0.0), box(30.0, 5.0), box(30.0, 6.5)])  # behind, half out, fully out
    res = det.occluded((0.0, 0.0), cars)
    # wedge half-width at x=28..32 is 5.6..6.4 m: the second car (y 4..6) reaches out of the
    # wedge at its near end only; that part is visible, so it counts as visible
    np.testing.assert_array_equal(res.hidden, [True, False, False])
    assert not res.contains_box(cars[1:2])[0]
    assert res.contains_box(cars[:1])[0]


def test_everything_beyond_range_is_occluded():
    det = OcclusionDetector([], radius=100.0)
    cars = np.stack([box(150.0, 0.0), box(0.0, -101.5), box(100.5, 0.0), box(0.0, 90.0)])
    res = det.occluded((0.0, 0.0), cars)
    # the third box straddles the 100 m circle (x 98.5..102.5): its near part is visible
    np.testing.assert_array_equal(res.hidden, [True, True, False, False])
    assert det.occluded((0.0, 0.0), np.zeros((0, 4, 2))).region.is_empty
    assert res.as_geometry((-200, -200, 200, 200)).contains(shapely.Point(150.0, 0.0))
    assert not res.as_geometry((-200, -200, 200, 200)).contains(shapely.Point(50.0, 0.0))
    np.testing.assert_array_equal(res.contains_points(np.array([[-100.1, 0.0], [-99.9, 0.0]])), [True, False])


def test_vehicle_hidden_behind_another_vehicle():
    truck = box(10.0, 0.0, length=10.0, width=3.0, heading=math.pi / 2)  # broadside, 10 m wide
    car = box(30.0, 0.0, 4.5, 1.8)
    res = OcclusionDetector([]).occluded((0.0, 0.0), np.stack([truck, car]))
    # the truck is not hidden by its own shadow; the car is
    np.testing.assert_array_equal(res.hidden, [False, True])


def test_hidden_by_two_overlapping_shadows_but_neither_alone():
    b1 = box(10.0, 1.0, length=2.0, width=2.4)   # covers y ~ -0.2..2.2 at x=10
    b2 = box(10.0, -1.0, length=2.0, width=2.4)  # covers y ~ -2.2..0.2
    car = box(30.0, 0.0, 2.0, 5.0)               # needs both shadows
    res = OcclusionDetector([]).occluded((0.0, 0.0), np.stack([b1, b2, car]))
    assert res.hidden[2]
    res1 = OcclusionDetector([]).occluded((0.0, 0.0), np.stack([b1, car]))
    assert not res1.hidden[1]


def _brute_force_hidden(ego, obstacles, res) -> np.ndarray:
    """Reference rule with shapely: box covered by the union of the others' shadow quads plus
    everything beyond range."""
    ego = np.asarray(ego)
    out = []
    far = shapely.box(-1e4, -1e4, 1e4, 1e4).difference(shapely.Point(ego).buffer(res.radius, quad_segs=128))
    for i, corners in enumerate(obstacles):
        sel = res.shadows.owner != i
        quads = []
        for a, b in zip(res.shadows.v1[sel] + ego, res.shadows.v2[sel] + ego):
            ua, ub = (a - ego) / np.linalg.norm(a - ego), (b - ego) / np.linalg.norm(b - ego)
            quads.append(shapely.Polygon([a, b, ego + ub * 1e4, ego + ua * 1e4]))
        occl = shapely.union_all(quads + [far])
        out.append(occl.buffer(1e-6).covers(shapely.Polygon(corners)))
    return np.array(out)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_matches_brute_force_shapely_and_skip_rule_changes_nothing(seed):
    rng = np.random.default_rng(seed)
    det = OcclusionDetector([SQUARE, [(-30, 20), (-10, 25), (-20, 40)]])
    cars = random_boxes(rng, 30)
    ego = (1.0, -3.0)
    full = det.occluded(ego, cars, skip=False)
    fast = det.occluded(ego, cars, skip=True)
    np.testing.assert_array_equal(full.hidden, fast.hidden)
    assert full.region.symmetric_difference(fast.region).area < 1e-6
    np.testing.assert_array_equal(full.hidden, _brute_force_hidden(ego, cars, full))
    assert len(fast.shadows) <= len(full.shadows)


def test_skip_rule_drops_shadows_of_hidden_vehicles():
    truck = box(10.0, 0.0, length=10.0, width=3.0, heading=math.pi / 2)
    cars = np.stack([truck, box(30.0, 0.0), box(40.0, 1.0)])
    full = OcclusionDetector([]).occluded((0.0, 0.0), cars, skip=False)
    fast = OcclusionDetector([]).occluded((0.0, 0.0), cars, skip=True)
    assert len(full.shadows) == 3 and len(fast.shadows) == 1
    assert full.region.symmetric_difference(fast.region).area < 1e-6


def _frame(rows) -> Frame:
    ids, x, y, h, ln, wd, cls = zip(*rows)
    n = len(ids)
    return Frame(0.0, np.array(ids, object), np.array(x, float), np.array(y, float), np.array(h, float),
                 np.zeros(n), np.zeros(n), np.array(ln, float), np.array(wd, float),
                 np.array(cls, object), np.array([""] * n, object))


def test_for_frame_pedestrians_are_not_obstacles_parked_cars_are():
    det = OcclusionDetector([])
    # a pedestrian group (wide box) right in front of the ego would hide the car if it were an obstacle
    f = _frame([("ego", 0, 0, 0, 4.5, 1.8, "car"), ("ped", 5, 0, math.pi / 2, 6.0, 1.0, "pedestrian"),
                ("car", 30, 0, 0, 4.5, 1.8, "car")])
    res = det.for_frame(f, "ego")
    np.testing.assert_array_equal(res.hidden, [False, False, False])
    f2 = _frame([("ego", 0, 0, 0, 4.5, 1.8, "car"), ("van", 6, 0, math.pi / 2, 6.0, 2.0, "parked"),
                 ("car", 30, 0, 0, 4.5, 1.8, "car")])
    res2 = det.for_frame(f2, "ego")
    np.testing.assert_array_equal(res2.hidden, [False, False, True])
    assert res2.hidden_ids(f2.ids) == ["car"]
    assert set(res2.shadows.owner.tolist()) == {1}  # shadow owners are frame rows


def test_scenario_buildings_hide_what_is_behind_them():
    from recognizer.scenario import load_scenario

    sc = load_scenario("heckstrasse")
    det = OcclusionDetector.from_scenario(sc)
    poly = shapely.Polygon(sc.buildings[0])
    c = np.array(poly.centroid.coords[0])
    ego = c + np.array([-15.0, 25.0])  # NW of the SW building, outside it
    assert not poly.contains(shapely.Point(ego))
    behind = c + (c - ego) * 0.6
    res = det.occluded(ego, np.zeros((0, 4, 2)))
    assert res.contains_points(behind[None])[0]
    assert not res.contains_points((ego + np.array([0.0, 5.0]))[None])[0]


def test_ego_inside_an_obstacle_gets_no_shadow_from_it():
    res = OcclusionDetector([SQUARE]).occluded((12.0, 0.0), np.stack([box(0.0, 0.0)]))
    assert len(res.shadows) == 1 and res.shadows.owner[0] == 0


def test_bad_input_raises_clear_errors():
    det = OcclusionDetector([])
    with pytest.raises(OcclusionError, match="shape"):
        det.occluded((0, 0), np.zeros((3, 2)))
    with pytest.raises(OcclusionError, match="box 1"):
        det.occluded((0, 0), np.stack([box(5, 0), np.full((4, 2), np.nan)]))
    with pytest.raises(OcclusionError, match="building 0"):
        OcclusionDetector([[(0, 0), (1, 1)]])
    with pytest.raises(OcclusionError, match="ego"):
        det.occluded((0, np.inf), np.zeros((0, 4, 2)))
    with pytest.raises(OcclusionError, match="'nobody'"):
        det.for_frame(_frame([("a", 0, 0, 0, 4.5, 1.8, "car")]), "nobody")


def test_for_frame_with_only_the_ego_and_buildings():
    import numpy as np

    from recognizer.frame import Frame
    from recognizer.occlusion.detector import OcclusionDetector

    det = OcclusionDetector([[(10, -2), (14, -2), (14, 2), (10, 2)]])
    obj = lambda *v: np.array(v, dtype=object)  # noqa: E731
    f = Frame(0.0, obj("ego"), np.r_[0.0], np.r_[0.0], np.r_[0.0], np.r_[1.0], np.r_[0.0], np.r_[4.0], np.r_[2.0],
              obj("car"), obj(""))
    res = det.for_frame(f, "ego")
    assert res.hidden.tolist() == [False]
    assert bool(res.contains_points(np.array([[20.0, 0.0]]))[0])  # behind the building


# --------------------------------------------------------------------------- culling = no culling

def _unculled(det: OcclusionDetector, ego, corners, casts):
    """The pass without any culling (every edge of every box clipped against every shadow, as
    before the culling was added): hidden flags, and which shadows the skip rule keeps."""
    from recognizer.occlusion.kernels.shadows import box_edges, edge_intervals, edges_covered, outside_intervals

    full = det.occluded(ego, corners, skip=False, casts_shadow=casts)  # every shadow
    sh, radius = full.shadows, det.radius
    rel = corners - np.asarray(ego)[None, None, :]
    m, k = rel.shape[:2]
    dist = np.hypot(rel[..., 0], rel[..., 1]).min(axis=1)
    a, b = box_edges(rel)
    lo, hi = edge_intervals(a, b, sh)
    own = np.repeat(np.arange(m), k)[:, None] == sh.owner[None, :]
    outside = outside_intervals(a, b, radius)
    hidden = edges_covered(a, b, lo, hi, radius, ~own, outside).reshape(m, k).all(axis=1)
    keep = np.ones(len(sh), bool)
    veh = sh.owner >= 0
    rank = np.where(veh, dist[np.maximum(sh.owner, 0)], -np.inf)
    for j in np.flatnonzero(veh & hidden[np.maximum(sh.owner, 0)]):
        e = sh.owner[j] * k + np.arange(k)
        nearer = np.broadcast_to(rank < dist[sh.owner[j]], (k, len(sh)))
        keep[j] = not edges_covered(a[e], b[e], lo[e], hi[e], radius, nearer, (outside[0][e], outside[1][e])).all()
    in_full = edges_covered(a, b, lo, hi, radius, None, outside).reshape(m, k).all(axis=1)  # contains_box
    return full, hidden, keep, in_full


def _random_scene(rng: np.random.Generator, radius: float):
    """Boxes around an ego: uniform up to 1.3 x range (many straddle the range circle), some on
    the circle, some behind the ego (angles near +-pi, the wrap-around), scaled copies of others
    along the ego's rays (corners exactly on shadow rays), one around the ego; random buildings."""
    ego = rng.uniform(-20, 20, 2)
    n = int(rng.integers(5, 120))
    r = np.concatenate([rng.uniform(2, 1.3 * radius, n), radius + rng.uniform(-3, 3, n // 5)])
    ang = np.concatenate([rng.uniform(-np.pi, np.pi, n), rng.uniform(-np.pi, np.pi, n // 5)])
    ang[: n // 6] = np.pi + rng.normal(0, 0.05, n // 6)                      # behind: wrap-around
    xy = ego + r[:, None] * np.stack([np.cos(ang), np.sin(ang)], 1)
    size = rng.choice([(4.5, 1.8), (10.0, 2.5), (0.8, 0.8)], size=len(xy))
    boxes = [box(x, y, ln, wd, rng.uniform(-np.pi, np.pi)) for (x, y), (ln, wd) in zip(xy, size)]
    for i in rng.choice(len(boxes), size=min(6, len(boxes)), replace=False):
        boxes.append(ego + rng.uniform(1.5, 3.0) * (boxes[i] - ego))         # same angular extent, farther
    boxes.append(box(*ego, 4.5, 1.8, 0.3))                                   # contains the ego
    at = np.pi - 0.1 if rng.random() < 0.5 else rng.uniform(-np.pi, np.pi)  # half of them across +-pi
    boxes += _barely_hidden(ego, at, 10 ** rng.uniform(-5, -3), rng.uniform(8, radius / 3))
    buildings = []
    for _ in range(int(rng.integers(0, 6))):
        c = ego + rng.uniform(5, 1.2 * radius) * np.array([math.cos(a := rng.uniform(-np.pi, np.pi)), math.sin(a)])
        k = int(rng.integers(3, 8))
        t = np.sort(rng.uniform(0, 2 * np.pi, k))
        buildings.append(c + rng.uniform(3, 25, (k, 1)) * np.stack([np.cos(t), np.sin(t)], 1))
    casts = rng.random(len(boxes)) > 0.1
    casts[-3:] = True
    return ego, np.stack(boxes), buildings, casts


def _sector(ego, a0: float, a1: float, r0: float, r1: float) -> np.ndarray:
    """A convex quadrilateral between angles a0 < a1 [rad] and distances r0 < r1 [m] from ``ego``."""
    pts = [(r0, a0), (r0, a1), (r1, a1), (r1, a0)]
    return np.array([(ego[0] + r * math.cos(a), ego[1] + r * math.sin(a)) for r, a in pts])


def _barely_hidden(ego, at: float, delta: float, r: float) -> list[np.ndarray]:
    """Two obstacles side by side whose angular intervals overlap by ``delta`` [rad] and a box
    behind them reaching ``delta / 2`` into the second one's interval: hidden only because of the
    thin overlap (the culling must keep the second shadow)."""
    return [_sector(ego, at, at + 0.1, r, r + 1), _sector(ego, at + 0.1 - delta, at + 0.2, r, r + 1),
            _sector(ego, at + 0.05, at + 0.1 + delta / 2, 2 * r, 2 * r + 2)]


@pytest.mark.parametrize("cull_min", [0, 10 ** 9])  # cull always / never (only the nearer-first order)
@pytest.mark.parametrize("seed", range(40))
def test_culled_pass_equals_unculled_pass_on_random_scenes(seed, cull_min, monkeypatch):
    import recognizer.occlusion.kernels.reference
    from recognizer.occlusion.kernels import occlusion_jit

    monkeypatch.setattr(recognizer.occlusion.kernels.reference, "CULL_MIN_PAIRS", cull_min)
    monkeypatch.setattr(occlusion_jit, "AVAILABLE", False)  # the array pass is the one that culls
    rng = np.random.default_rng(1000 + seed)
    radius = float(rng.choice([30.0, 60.0, 100.0]))
    ego, corners, buildings, casts = _random_scene(rng, radius)
    det = OcclusionDetector(buildings, radius=radius)
    full, hidden, keep, in_full = _unculled(det, ego, corners, casts)
    assert 0 < hidden.sum() < len(hidden)  # a scene with both kinds of boxes
    assert hidden[-1]  # the barely hidden box (see _barely_hidden)
    np.testing.assert_array_equal(full.hidden, hidden)
    fast = det.occluded(ego, corners, skip=True, casts_shadow=casts)
    np.testing.assert_array_equal(fast.hidden, hidden)
    np.testing.assert_array_equal(fast.shadows.owner, full.shadows.owner[keep])
    np.testing.assert_array_equal(fast.shadows.v1, full.shadows.v1[keep])
    np.testing.assert_array_equal(full.contains_box(corners), in_full)
    assert full.region.symmetric_difference(fast.region).area < 1e-6 * max(1.0, full.region.area)


def _stretches_unculled(res, line: np.ndarray) -> np.ndarray:
    """Occluded stretches of one polyline without culling: every segment clipped against every
    shadow and the range, the non-empty intervals merged in a plain loop."""
    from recognizer.occlusion.kernels.shadows import edge_intervals, outside_intervals

    a = line[:-1] - np.asarray(res.ego_xy)
    b = np.diff(line, axis=0)
    seg = np.hypot(b[:, 0], b[:, 1])
    s0 = np.concatenate([[0.0], np.cumsum(seg)[:-1]])
    lo, hi = outside_intervals(a, b, res.radius)
    if len(res.shadows):
        slo, shi = edge_intervals(a, b, res.shadows)
        lo, hi = np.hstack([lo, slo]), np.hstack([hi, shi])
    rows, cols = np.nonzero(hi > lo)
    parts = sorted(zip(s0[rows] + lo[rows, cols] * seg[rows], s0[rows] + hi[rows, cols] * seg[rows]))
    out: list[list[float]] = []
    for s, e in parts:
        if out and s <= out[-1][1] + 1e-9:
            out[-1][1] = max(out[-1][1], e)
        else:
            out.append([s, e])
    return np.array(out).reshape(-1, 2)


@pytest.mark.parametrize("seed", range(10))
def test_culled_occluded_stretches_equal_unculled_on_random_lines(seed):
    rng = np.random.default_rng(2000 + seed)
    radius = float(rng.choice([30.0, 60.0, 100.0]))
    ego, corners, buildings, casts = _random_scene(rng, radius)
    res = OcclusionDetector(buildings, radius=radius).occluded(ego, corners, casts_shadow=casts)
    lines = [ego + np.cumsum(rng.normal(0, radius / 8, (int(rng.integers(2, 30)), 2)), axis=0)
             + rng.uniform(-radius, radius, 2) for _ in range(30)]
    lines.append(ego + np.array([[-2 * radius, 0.3], [0.0, 0.3], [-2 * radius, -0.3]]))  # behind the ego, at +-pi
    lines.append(ego + np.array([[-5.0, 0.0], [5.0, 0.0]]))                              # through the ego
    lines.append(ego + np.array([[radius + 1, -50.0], [radius + 1, 50.0]]))             # wholly beyond range
    lines.append(np.array([ego, ego]))                                                   # zero length
    got = res.occluded_stretches_many(lines)
    assert any(len(g) for g in got) and any(not len(g) for g in got)
    for line, g in zip(lines, got):
        np.testing.assert_allclose(g, _stretches_unculled(res, line), atol=1e-9)


def test_selected_shadows_keep_exactly_their_half_planes():
    rng = np.random.default_rng(11)
    ego, corners, buildings, casts = _random_scene(rng, 100.0)
    sh = OcclusionDetector(buildings).occluded(ego, corners, skip=False, casts_shadow=casts).shadows
    w, c = sh.half_planes()
    mask = rng.random(len(sh)) < 0.5
    sub = sh.select(mask)
    fresh = type(sh)(sub.v1.copy(), sub.v2.copy(), sub.owner.copy())  # no cache: built from scratch
    for got, ref in zip(sub.half_planes(), fresh.half_planes()):
        np.testing.assert_array_equal(got, ref)
    assert not sub.half_planes()[0].flags.writeable
    moved = sh.with_owner(sh.owner + 1)
    assert moved.half_planes()[0] is w and np.array_equal(moved.owner, sh.owner + 1)


def _random_frame(rng: np.random.Generator, n: int) -> Frame:
    """An ego at the origin and ``n`` cars and parked cars scattered within 120 m."""
    xy = rng.uniform(-120, 120, size=(n, 2))
    rows = [("ego", 0.0, 0.0, 0.0, 4.5, 1.8, "car")]
    rows += [(f"v{i}", x, y, rng.uniform(-np.pi, np.pi), 4.5, 1.8, "parked" if i % 7 == 0 else "car")
             for i, (x, y) in enumerate(xy) if math.hypot(x, y) > 4.0]
    return _frame(rows)


@pytest.mark.parametrize("compiled", [True, False])
def test_occlusion_levels_reach_both_paths_over_many_frames(compiled, monkeypatch):
    """The levels of the closed loop: no occluders hide nothing within range, buildings alone hide
    strictly less than buildings + vehicles (summed over many random frames and seeds), and
    ``vehicles_occlude=False`` reaches the compiled pass (``for_frame`` calls it directly) as well as
    the numpy reference."""
    from recognizer.occlusion.kernels import occlusion_jit

    if not compiled:
        monkeypatch.setattr(occlusion_jit, "AVAILABLE", False)
    elif not occlusion_jit.AVAILABLE:
        pytest.skip("numba is not installed")
    buildings = [[(x, y), (x + 8, y), (x + 8, y + 8), (x, y + 8)] for x, y in
                 ((15, -4), (-30, 20), (40, 40), (-50, -45), (5, -60))]
    none = OcclusionDetector([], vehicles_occlude=False)
    only_buildings = OcclusionDetector(buildings, vehicles_occlude=False)
    full = OcclusionDetector(buildings)
    counts = {"none": 0, "buildings": 0, "full": 0}
    for seed in range(12):
        rng = np.random.default_rng(seed)
        for _ in range(6):
            f = _random_frame(rng, 60)
            in_range = np.hypot(f.x, f.y) + 2.5 < OcclusionDetector().radius  # the whole box within range
            h_none, h_b, h_f = (d.for_frame(f, "ego").hidden for d in (none, only_buildings, full))
            assert not h_none[in_range].any()  # no occluders: nothing within range is hidden
            assert not (h_b & ~h_f).any()  # a vehicle hidden by buildings alone is hidden by buildings + vehicles
            # occluded() (the boxes without the ego) agrees with for_frame
            others = np.arange(len(f)) != 0
            np.testing.assert_array_equal(
                only_buildings.occluded((0.0, 0.0), f.corners()[others],
                                        casts_shadow=f.cls[others] != "pedestrian").hidden, h_b[others])
            counts["none"] += int(h_none[in_range].sum())
            counts["buildings"] += int(h_b[in_range].sum())
            counts["full"] += int(h_f[in_range].sum())
    assert counts["none"] == 0 < counts["buildings"] < counts["full"]
