"""The fast query path gives the same features as before it was optimised (issue 12).

Traffic: 30 vehicles driving along seeded random lane routes of the real maps (as in
``benchmarks/bench_recognizer.py``, no SUMO). ``stored_queries.json`` holds feature rows of a few
queries at t = 4 s, a regression pin: they were computed by the code before the optimisation
(commit ebb3cb2) until the networks were regenerated (issue 20), and since by the code whose fast
path the other tests here compare with straightforward references on every query of that traffic."""

from __future__ import annotations

import hashlib
import json
import re
import sys
from pathlib import Path

import numpy as np
import pytest


from recognizer.synthetic.traffic import RouteTraffic
from recognizer.map.road_map import RoadMap
from recognizer.features.queries import QueryBuilder
from recognizer.scenario import load_scenario
from recognizer.schema import ALL_FEATURES, NO_VEHICLE_DIST, NO_VEHICLE_SPEED

EGOS = ("v0", "v7", "v13")

STORED_FILE = Path(__file__).with_name("stored_queries.json")
"""Feature rows (one per goal) of a few (scenario, ego, target) queries at t = 4 s, with the network
bodies they were computed on: ``python tests/recognizer/features/test_query_speedups.py --write``
after a deliberate change of the networks (check the diff of the rows is the change you meant)."""


def net_body_sha(name: str) -> str:
    """sha256 of the network file without its header comment (netconvert writes the build time there)."""
    text = load_scenario(name).network_path.read_text(encoding="utf-8")
    return hashlib.sha256(re.sub(r"<!-- generated on.*?-->", "", text, count=1, flags=re.S).encode()).hexdigest()


def _load_stored() -> dict:
    return json.loads(STORED_FILE.read_text(encoding="utf-8"))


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
    name, _, queries = traffic_queries
    stored = _load_stored()[name]
    assert net_body_sha(name) == stored["network_sha256"], (
        f"{name}: the network changed since the stored rows were computed: if that is meant, rewrite them with "
        "python tests/recognizer/features/test_query_speedups.py --write and check their diff")
    assert stored["queries"]
    for key, rows in stored["queries"].items():
        ego, target = key.split("->")
        got = queries[(ego, target)].features
        np.testing.assert_allclose(got, np.array(rows), rtol=1e-9, atol=1e-12, err_msg=f"{name} {ego}->{target}")
    # the stored queries exercise both missing indicators
    cols = [ALL_FEATURES.index(f) for f in ("vehicle_in_front_missing", "oncoming_vehicle_missing")]
    rows = np.vstack([np.array(r) for r in stored["queries"].values()])
    assert rows[:, cols].any(axis=0).all()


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


def write_stored() -> None:
    """Recompute the stored rows on the shipped networks (queries chosen to set both missing indicators)."""
    cols = [ALL_FEATURES.index(f) for f in ("vehicle_in_front_missing", "oncoming_vehicle_missing")]
    out = {}
    for name in ("bendplatz", "neuweiler"):
        qb = builder(name)
        qs = [(e, q) for e in EGOS for q in qb.queries(e)[0]]
        pick = [qs[0]]
        for c in cols:
            pick += [next(((e, q) for e, q in qs if np.asarray(q.features)[:, c].any()), qs[1])]
        out[name] = {"network_sha256": net_body_sha(name),
                     "queries": {f"{e}->{q.target}": np.asarray(q.features).tolist() for e, q in pick}}
    STORED_FILE.write_text(json.dumps(out, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {STORED_FILE}")


if __name__ == "__main__" and "--write" in sys.argv:
    write_stored()
