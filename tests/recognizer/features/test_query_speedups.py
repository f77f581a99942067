"""The fast query path gives the same features as before it was optimised (issue 12).

Traffic: 30 vehicles driving along seeded random lane routes of the real maps (as in
``benchmarks/bench_recognizer.py``, no SUMO). ``STORED`` holds feature rows computed by the
code before the optimisation (commit ebb3cb2) for a few queries at t = 4 s; the other tests
compare the optimised parts with straightforward references on every query of that traffic.
"""

from __future__ import annotations

import numpy as np
import pytest


from recognizer.synthetic.traffic import RouteTraffic
from recognizer.map.road_map import RoadMap
from recognizer.features.queries import QueryBuilder
from recognizer.scenario import load_scenario
from recognizer.schema import ALL_FEATURES, NO_VEHICLE_DIST, NO_VEHICLE_SPEED

EGOS = ("v0", "v7", "v13")

# the networks STORED was computed on (sha256 prefix of networks/NAME.net.xml): the rows hold for them only
STORED_NETWORKS = {"bendplatz": "243f875d2c9bad13", "neuweiler": "7451487c57d94149"}

# (scenario, ego, target) -> feature rows (one per goal), from the code before the optimisation
STORED = [
    (('bendplatz', 'v0', 'v12'),
     [[7.886682870654313, 5.650796702517863, -0.011098078464814254, -0.06779159310854421, 0.07762591412076825, 1.0, 12.9055089970764, -0.09169411223472634, 0.0, 100.0, 20.0, 4.799162746073154, 9.771906721552654, 0.0, 0.0, 1.0, 1.0, 0.0, 1.0], [7.886682870654313, 5.650796702517863, -0.46621615951376594, 1.1258174509235892, 0.07762591412076825, 1.0, 16.631683510370777, 1.4501341506431413, 0.0, 4.027891360694127, 8.754400241597574, 2.958201176007483, 4.672122748659079, 0.0, 0.0, 1.0, 1.0, 0.0, 1.0]]),
    (('bendplatz', 'v0', 'v14'),
     [[8.754400241597574, 0.0, -0.027974063876122557, 0.4521844147811702, 0.6556786750778452, 1.0, 12.60379214967665, 1.4501341506431413, 0.0, 100.0, 20.0, 2.958201176007483, 4.672122748659079, 0.0, 0.0, 1.0, 1.0, 0.0, 1.0]]),
    (('neuweiler', 'v0', 'v12'),
     [[11.115902674792002, 0.0, 0.08065326181709098, 0.5552512524641005, 0.5767879677530385, 1.0, 36.913287307436555, -1.0320753501396167, 2.0, 100.0, 20.0, 100.0, 20.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0], [11.115902674792002, 0.0, 0.08065326181709098, 1.5461524397046311, 0.5767879677530385, 1.0, 77.7012563349616, -1.0972393331616983, 3.0, 64.1943492558979, 10.859234212700555, 100.0, 20.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0], [11.115902674792002, 0.0, 0.08065326181709098, 2.3620644269641278, 0.5767879677530385, 1.0, 109.04633762795135, -1.044557886312779, 4.0, 64.1943492558979, 10.859234212700555, 100.0, 20.0, 1.0, 0.0, 1.0, 0.0, 1.0, 1.0], [11.115902674792002, 0.0, 0.08065326181709098, -1.1695612119140453, 0.5767879677530385, 1.0, 149.95155206432267, -0.9747486069750844, 1.0, 64.1943492558979, 10.859234212700555, 100.0, 20.0, 0.0, 1.0, 1.0, 0.0, 1.0, 1.0]]),
    (('neuweiler', 'v0', 'v16'),
     [[8.98549715748834, 27.822824261423676, -1.3322676295501878e-15, 0.7996596618724543, 0.6034463244744481, 0.0, 51.611301261382074, -0.9747486069750844, 0.0, 41.4901048351227, 8.331689761992735, 100.0, 20.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0], [8.98549715748834, 27.822824261423676, -1.3322676295501878e-15, 1.669257374915201, 0.6034463244744481, 0.0, 72.99834356740188, -1.0320753501396167, 0.0, 30.140265853113842, 11.536904884051982, 100.0, 20.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0], [8.98549715748834, 27.822824261423676, -1.3322676295501878e-15, 2.881959794264864, 0.6034463244744481, 0.0, 107.08458795351522, -1.0972393331616983, 0.0, 30.140265853113842, 11.536904884051982, 100.0, 20.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0], [8.98549715748834, 27.822824261423676, -1.3322676295501878e-15, -0.9310637220020777, 0.6034463244744481, 0.0, 130.46274164273402, -1.0430764059151345, 0.0, 30.140265853113842, 11.536904884051982, 100.0, 20.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0]]),
    (('bendplatz', 'v0', 'v15'),
     [[11.122194816038338, 0.0, -8.881784197001252e-16, -4.440892098500626e-16, 0.0, 1.0, 1.2293065044203573, 0.0, 0.0, 100.0, 20.0, 100.0, 20.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]]),
    (('neuweiler', 'v0', 'v11'),
     [[9.771906721552654, 0.0, 0.001137675516265979, -0.3170940695316746, -0.13003695786995717, 1.0, 13.366103339349033, -1.044557886312779, 1.0, 100.0, 20.0, 100.0, 20.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0], [9.771906721552654, 0.0, 0.001137675516265979, 1.0271368970446915, -0.13003695786995717, 1.0, 54.271317775720355, -0.9747486069750844, 2.0, 44.15012134946098, 8.331689761992735, 100.0, 20.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0], [9.771906721552654, 0.0, 0.001137675516265979, 1.8112788475029316, -0.13003695786995717, 1.0, 83.72607400392295, -1.0320753501396167, 3.0, 46.81278669648639, 11.115902674792002, 100.0, 20.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0], [9.771906721552654, 0.0, 0.001137675516265979, 2.9008993086279506, -0.13003695786995717, 1.0, 124.51404303144801, -1.0972393331616983, 4.0, 46.81278669648639, 11.115902674792002, 100.0, 20.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0]])
]


Traffic = RouteTraffic  # the benchmark's traffic (recognizer.synthetic.traffic)


def builder(name: str, seconds: float = 4.0) -> QueryBuilder:
    sc = load_scenario(name)
    m = RoadMap.from_scenario(sc)
    traffic = Traffic(m, 30, 0)
    qb = QueryBuilder(m, sc)
    for i in range(int(round(seconds * 25)) + 1):
        qb.observe(traffic.frame(i / 25.0))
    return qb


@pytest.fixture(scope="module", params=["bendplatz", "neuweiler"])
def traffic_queries(request):
    qb = builder(request.param)
    return request.param, qb, {(e, q.target): q for e in EGOS for q in qb.queries(e)[0]}


def test_stored_features_unchanged(traffic_queries):
    import hashlib

    name, _, queries = traffic_queries
    net = load_scenario(name).network_path
    if hashlib.sha256(net.read_bytes()).hexdigest()[:16] != STORED_NETWORKS[name]:
        pytest.skip(f"{net.name} changed since the stored rows were computed (the other tests compare the "
                    "fast path with references on every query)")
    mine = [(k, rows) for k, rows in STORED if k[0] == name]
    assert mine
    for (_, ego, target), rows in mine:
        got = queries[(ego, target)].features
        np.testing.assert_allclose(got, np.array(rows), rtol=1e-9, atol=1e-12, err_msg=f"{name} {ego}->{target}")
    # the stored queries exercise both missing indicators
    cols = [ALL_FEATURES.index(f) for f in ("vehicle_in_front_missing", "oncoming_vehicle_missing")]
    assert all(np.array(rows)[:, cols].any() for _, rows in STORED[:4])


def test_prefetch_changes_nothing(traffic_queries):
    """The batched per-ego prefetch of occluded stretches and pieces is only a speed-up."""
    name, _, queries = traffic_queries
    plain = builder(name)
    plain.features.prepare = lambda occlusion, targets: None  # every lane computed on demand
    for e in EGOS:
        for q in plain.queries(e)[0]:
            np.testing.assert_allclose(q.features, queries[(e, q.target)].features, rtol=1e-9, atol=1e-12)
    assert len(queries) == sum(len(plain.queries(e)[0]) for e in EGOS)


def _front_reference(fx, scene, st, goal, s0):
    """The nearest vehicle ahead on the path, with no range limit (the authors' rule)."""
    offs = fx.geometry.path(goal.lane_path).lane_offset
    best, d_best = (NO_VEHICLE_DIST, NO_VEHICLE_SPEED), float("inf")
    for i, (vid, lane) in enumerate(zip(scene.ids, scene.lane)):
        if lane in offs and vid != st.id:
            d = offs[lane] + scene.s[i] - s0
            if d > 1e-4 and d < d_best:
                best, d_best = (float(d), float(abs(scene.speed[i]))), d
    return best


def _oncoming_reference(fx, scene, st, goal):
    best = (NO_VEHICLE_DIST, NO_VEHICLE_SPEED)
    for c in fx.geometry.crossings(goal.lane_path):
        for i, (vid, lane) in enumerate(zip(scene.ids, scene.lane)):
            off = c.offsets.get(lane)
            if off is not None and vid != st.id and 0.0 < off - scene.s[i] < 100.0 and off - scene.s[i] < best[0]:
                best = (float(off - scene.s[i]), float(abs(scene.speed[i])))
    return best


def test_vehicle_scans_match_loops(traffic_queries):
    """Front and oncoming vehicles from the per-scene lane rows equal a scan of every vehicle."""
    _, qb, queries = traffic_queries
    fx, t = qb.features, float(qb.frame.time)
    scene = fx.scene(qb.history, t)
    found = 0
    for vid in {target for _, target in queries}:
        st = qb.history.state(vid, t)
        for g in qb.target(vid).goals:
            s0 = fx._start_s(st, g)
            fx._front_cache.clear()
            fx._oncoming_cache.clear()
            assert fx.vehicle_in_front(scene, st, g, s0) == _front_reference(fx, scene, st, g, s0)
            ref = _oncoming_reference(fx, scene, st, g)
            assert fx.oncoming_vehicle(scene, st, g) == ref
            found += ref[0] < NO_VEHICLE_DIST
    assert found  # some goal has an oncoming vehicle


def test_join_pairs_cache_matches_triu_and_brute_force():
    """The cached pair indices are ``np.triu_indices(n, 1)``, read only, and the join built on
    them groups pieces exactly as a brute-force transitive closure of "closer than PIECE_JOIN"."""
    import shapely

    from recognizer.occlusion.piece_ops import PIECE_JOIN, join as _join, pairs as _pairs

    for n in (2, 3, 7, 20):
        ii, jj = _pairs(n)
        ti, tj = np.triu_indices(n, 1)
        assert np.array_equal(ii, ti) and np.array_equal(jj, tj)
        assert _pairs(n)[0] is ii and not ii.flags.writeable
    # squares of side 1 on a line: gaps 0.3 (joined), 0.7 (not), 0.2, 0.2 (joined), then far away
    x0 = np.array([0.0, 1.3, 3.0, 4.2, 5.4, 20.0])
    pieces = shapely.box(x0, 0.0, x0 + 1.0, 1.0)
    comp = _join(pieces)
    near = shapely.dwithin(pieces[:, None], pieces[None, :], PIECE_JOIN)
    closure = near.copy()
    for _ in range(len(pieces)):
        closure = closure | (closure.astype(int) @ closure.astype(int) > 0)
    assert np.array_equal(comp[:, None] == comp[None, :], closure)
    assert len(set(comp.tolist())) == 3


def test_warm_up_fills_the_static_caches_and_changes_nothing(traffic_queries):
    name, _, queries = traffic_queries
    sc = load_scenario(name)
    m = RoadMap.from_scenario(sc)
    warm = QueryBuilder(m, sc)
    assert warm.warm_up() > 10  # goal paths prepared
    traffic = Traffic(m, 30, 0)
    for i in range(101):
        warm.observe(traffic.frame(i / 25.0))
    got = {(e, q.target): q.features for e in EGOS for q in warm.queries(e)[0]}
    assert got.keys() == queries.keys()
    for k, f in got.items():
        np.testing.assert_array_equal(f, queries[k].features, err_msg=str(k))
