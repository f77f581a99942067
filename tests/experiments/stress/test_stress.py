"""Stress tests (synthetic occluders): placement, dropout bursts, measured occlusion, determinism."""

from __future__ import annotations

import json

import numpy as np
import pytest
import shapely

from experiments.data.dataset import Traffic
from experiments.data.extract import ExtractionConfig
from experiments.stress.occluders import (ALL_KINDS, DropoutDetector, OccluderError, Perturbation, grown_buildings,
                                   lane_polygons, levels_for, parked_boxes, perturbation, static_boxes)
from experiments.stress.runner import StressJob, occlusion_shares, run_stress, run_stress_job, stress_jobs
from recognizer.frame import Frame
from recognizer.map.road_map import RoadMap
from recognizer.occlusion.detector import OcclusionDetector
from recognizer.scenario import load_scenario


@pytest.fixture(scope="module")
def bendplatz():
    sc = load_scenario("bendplatz")
    return sc, RoadMap.from_scenario(sc)


# --------------------------------------------------------------------------- placement

@pytest.mark.parametrize("name", ["bendplatz", "heckstrasse"])
def test_no_box_or_parked_vehicle_overlaps_a_driving_lane(name):
    sc = load_scenario(name)
    rm = RoadMap.from_scenario(sc)
    lanes = shapely.union_all(lane_polygons(rm))
    boxes = static_boxes(rm, sc, 30, seed=3)
    vans = parked_boxes(rm, sc, 6.0, seed=3)
    assert len(boxes) >= 15 and len(vans) >= 5
    for b in boxes + vans:
        poly = shapely.Polygon(b)
        assert poly.is_valid and poly.area > 0.5
        assert not lanes.intersects(poly)
    for b in sc.buildings:  # nor a building
        assert all(not shapely.Polygon(b).intersects(shapely.Polygon(x)) for x in boxes + vans)


def test_placements_are_seeded_and_nested(bendplatz):
    sc, rm = bendplatz
    few, many = static_boxes(rm, sc, 5, seed=1), static_boxes(rm, sc, 15, seed=1)
    assert len(few) == 5 and len(many) == 15
    assert all(np.allclose(a, b) for a, b in zip(few, many[:5]))  # a heavier level adds, never moves
    again = static_boxes(rm, sc, 15, seed=1)
    assert all(np.allclose(a, b) for a, b in zip(many, again))
    other = static_boxes(rm, sc, 15, seed=2)
    assert not all(np.allclose(a, b) for a, b in zip(many, other))


def test_perturbations_change_the_scenario(bendplatz):
    sc, rm = bendplatz
    assert Perturbation("boxes", 0).apply(sc, rm) is sc
    boxed = Perturbation("boxes", 10, seed=0).apply(sc, rm)
    assert len(boxed.buildings) == len(sc.buildings) + 10
    parked = Perturbation("parked", 4.0, seed=0).apply(sc, rm)
    assert len(parked.demand.parked_vehicles) > len(sc.demand.parked_vehicles)
    assert Perturbation("traffic", 0.5).apply(sc).demand.truck_share == 0.5
    grown = Perturbation("buildings", 2.0).apply(sc, rm)
    for a, b in zip(sc.buildings, grown.buildings):  # a 2 m buffer: area grows by at most perimeter * 2 m
        pa, pb = shapely.Polygon(a), shapely.Polygon(b)
        assert pb.contains(pa.buffer(-0.06)) and pa.length * 2.0 * 0.3 < pb.area - pa.area < pa.length * 2.0 * 1.25
    lanes = shapely.union_all(lane_polygons(rm))
    for b in Perturbation("buildings", 4.0).apply(sc, rm).buildings:  # never into a driving lane
        assert shapely.Polygon(b).is_valid and shapely.Polygon(b).intersection(lanes).area < 1e-6
    assert Perturbation("range", 80).radius() == 20.0
    assert grown_buildings(sc.buildings, 0) == tuple(sc.buildings)


def test_levels_and_errors(bendplatz):
    from experiments.stress.runner import KINDS

    sc, _ = bendplatz
    assert KINDS == ALL_KINDS
    for kind in ALL_KINDS:
        lv = levels_for(kind, 4, sc)
        assert len(lv) == 4 and all(b > a for a, b in zip(lv, lv[1:]))
    assert levels_for("range", 3) == [0.0, 40.0, 80.0]
    assert perturbation("traffic", sc.demand.truck_share, 0, sc).is_none  # the scenario's own share: no change
    with pytest.raises(OccluderError, match="unknown occluder kind"):
        Perturbation("fog", 1.0)
    with pytest.raises(OccluderError, match="range"):
        Perturbation("range", 100.0)
    with pytest.raises(OccluderError, match="at least 2"):
        levels_for("boxes", 1)


# --------------------------------------------------------------------------- dropout

def _lost_series(det, pairs, times):
    return np.array([[det.lost(e, v, t) for t in times] for e, v in pairs])


def test_dropout_share_and_burst_length_match_the_nominal_values():
    det = DropoutDetector(OcclusionDetector(), 0.3, burst=1.0, seed=7)
    dt = 0.04
    times = np.arange(0.0, 400.0, dt)
    pairs = [(f"e{i}", f"t{i}") for i in range(20)]
    lost = _lost_series(det, pairs, times)
    assert lost.mean() == pytest.approx(0.3, abs=0.03)
    bursts = []
    for row in lost:
        edges = np.diff(np.r_[0, row.astype(int), 0])
        starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
        bursts += list((ends - starts)[1:-1] * dt)  # drop bursts cut by the window
    assert len(bursts) > 500
    assert np.mean(bursts) == pytest.approx(1.0, rel=0.12)


def test_dropout_is_seeded_and_independent_of_how_often_it_is_asked():
    fine = DropoutDetector(OcclusionDetector(), 0.4, seed=1)
    coarse = DropoutDetector(OcclusionDetector(), 0.4, seed=1)
    t_fine = np.arange(0.0, 60.0, 0.04)
    a = _lost_series(fine, [("a", "b")], t_fine)[0]
    b = _lost_series(coarse, [("a", "b")], t_fine[::25])[0]  # asked once a second only
    assert np.array_equal(a[::25], b)
    other = DropoutDetector(OcclusionDetector(), 0.4, seed=2)
    assert not np.array_equal(a, _lost_series(other, [("a", "b")], t_fine)[0])
    assert not np.array_equal(a, _lost_series(fine, [("b", "a")], t_fine)[0])  # per (ego, target)
    assert not DropoutDetector(OcclusionDetector(), 0.0).lost("a", "b", 3.0)


def test_dropout_marks_lost_targets_hidden_in_the_frame():
    n = 4
    f = lambda v: np.asarray(v, dtype=float)  # noqa: E731
    frame = Frame(5.0, np.array(["ego", "c1", "c2", "p"], dtype=object), f([0, 10, 0, 5]), f([0, 0, 10, 5]),
                  np.zeros(n), np.zeros(n), np.zeros(n), np.full(n, 4.5), np.full(n, 1.8),
                  np.array(["car", "car", "truck_bus", "pedestrian"], dtype=object), np.array([""] * n, dtype=object))
    det = DropoutDetector(OcclusionDetector(), 0.5, seed=0)
    for t in np.arange(0.0, 30.0, 0.5):
        fr = Frame(t, *[getattr(frame, k) for k in ("ids", "x", "y", "heading", "speed", "acceleration", "length",
                                                    "width", "cls", "lane")])
        res = det.for_frame(fr, "ego")
        want = [False, det.lost("ego", "c1", t), det.lost("ego", "c2", t), False]
        assert res.hidden.tolist() == want
    with pytest.raises(OccluderError):
        DropoutDetector(OcclusionDetector(), 1.0)


# --------------------------------------------------------------------------- measured occlusion (SUMO)

def _job(sc, kind, level, seed=0, duration=120.0):
    traffic = Traffic(duration=duration, warmup=20.0, seed=seed, rate=1800.0)  # busy: many (ego, target) pairs
    rid = sc.split.test[0]
    return StressJob(sc.name, rid, traffic.simulated(sc.name, rid), perturbation(kind, level, seed, sc),
                     ExtractionConfig(seed=seed))


@pytest.fixture(scope="module")
def baseline(bendplatz):
    sc, _ = bendplatz
    return run_stress_job(_job(sc, "boxes", 0))


@pytest.mark.sumo
@pytest.mark.parametrize("kind,level", [("boxes", 24), ("buildings", 4.0), ("range", 80.0), ("dropout", 0.5)])
def test_more_occluders_give_a_higher_measured_occlusion_share(bendplatz, baseline, kind, level):
    sc, _ = bendplatz
    s0, e0 = baseline
    s1, e1 = run_stress_job(_job(sc, kind, level))
    none, heavy = occlusion_shares(s0, [e0["stats"]]), occlusion_shares(s1, [e1["stats"]])
    assert none["pairs"] > 100
    assert heavy["target_hidden"] > none["target_hidden"] + 0.02, (kind, none, heavy)


@pytest.mark.sumo
def test_same_seed_gives_the_same_numbers(bendplatz, baseline):
    sc, _ = bendplatz
    s0, e0 = baseline
    s1, e1 = run_stress_job(_job(sc, "boxes", 0))
    assert e0["stats"]["hidden"] == e1["stats"]["hidden"] and len(s0) == len(s1)
    for col in ("sample_id", "target_id", "time", "label", "vehicle_in_front_missing", "target_1s_occluded"):
        assert np.array_equal(s0[col], s1[col])
    a, b = (run_stress_job(_job(sc, "dropout", 0.3, duration=45.0)) for _ in range(2))
    assert a[1]["stats"]["hidden"] > 0 and a[1]["stats"]["queries"] > 0
    assert a[1]["stats"] == {**b[1]["stats"], "seconds": a[1]["stats"]["seconds"]}


@pytest.mark.sumo
def test_run_stress_writes_the_documented_format_and_reuses_the_cache(tmp_path):
    kw = dict(scenario="bendplatz", kinds=("range", "dropout"), levels=2, models=("ogrit", "grit_unaware"), seed=0,
              duration=60.0, warmup=10.0, jobs=1, max_recordings=1, progress=False, log=lambda *_: None)
    doc = run_stress(tmp_path, **kw)
    on_disk = json.loads((tmp_path / "stress.json").read_text())
    assert on_disk == json.loads(json.dumps(doc))
    assert set(on_disk) == {"scenario", "threshold", "kinds", "provenance"} and on_disk["scenario"] == "bendplatz"
    assert set(on_disk["provenance"]) == {"command", "seed", "version", "commit", "machine"}
    assert list(on_disk["kinds"]) == ["range", "dropout"]
    for kind, entries in on_disk["kinds"].items():
        assert [e["level"] for e in entries] == sorted(e["level"] for e in entries) and len(entries) == 2
        for e in entries:
            assert set(e) == {"level", "occlusion", "models", "uniform_decisions"}
            assert 0 <= e["occlusion"]["target_hidden"] <= 1 and 0 <= e["occlusion"]["fixed_hidden"] <= 1
            for name in ("vehicle_in_front_missing", "oncoming_vehicle_missing", "exit_number_missing",
                         "target_1s_occluded"):
                assert 0 <= e["occlusion"][name] <= 1
            for m in ("ogrit", "grit_unaware"):
                got = e["models"][m]
                assert set(got["fixed"]) == {"true_goal_prob", "sem", "accuracy", "recognised_share", "n"}
                assert set(got["remaining"]) == {"true_goal_prob", "sem", "accuracy", "n"}
                assert {"conflict_auroc", "false_go_rate", "indicator_effect"} <= set(got)
                assert 0 <= got["fixed"]["recognised_share"] <= got["fixed"]["accuracy"] + 1e-12
        none, heavy = entries
        n0 = none["models"]["ogrit"]["fixed"]["n"]
        assert n0 > 0 and heavy["models"]["ogrit"]["fixed"]["n"] == n0  # the same queries at every level
        assert none["occlusion"]["fixed_hidden"] == 0.0 < heavy["occlusion"]["fixed_hidden"]
        assert none["models"]["ogrit"]["fixed"]["true_goal_prob"] == none["models"]["ogrit"]["remaining"][
            "true_goal_prob"]  # nothing hidden: the fixed set is the remaining set
        assert heavy["models"]["ogrit"]["remaining"]["n"] == round(n0 * (1 - heavy["occlusion"]["fixed_hidden"]))
    assert on_disk["kinds"]["range"][0] == on_disk["kinds"]["dropout"][0] | {"level": 0.0}  # one unperturbed run
    assert (tmp_path / "stress.png").stat().st_size > 1000 and (tmp_path / "stress.svg").exists()
    manifests = sorted(p.name for p in (tmp_path / "cache" / "bendplatz").glob("*.json"))
    assert len([m for m in manifests if m.startswith(sc_test())]) == 3  # none, range-80, dropout-0.5
    mtimes = {p: p.stat().st_mtime_ns for p in (tmp_path / "cache").rglob("*.parquet")}
    assert run_stress(tmp_path, **kw) == doc  # the rerun computes nothing new and gives the same file
    assert {p: p.stat().st_mtime_ns for p in (tmp_path / "cache").rglob("*.parquet")} == mtimes


def sc_test() -> str:
    return load_scenario("bendplatz").split.test[0] + "."


def test_stress_jobs_share_the_unperturbed_job(bendplatz):
    sc, _ = bendplatz
    jobs = stress_jobs(sc, Traffic(duration=30.0), ExtractionConfig(), ("boxes", "range", "traffic"), 3)
    assert len(jobs) == 9
    zero = {j.recording for (kind, lv), lst in jobs.items() for j in lst if jobs[(kind, lv)][0].perturbation.is_none}
    assert zero == {sc_test() + "none"}
    assert jobs[("range", 40.0)][0].inputs()["perturbation"] == {"kind": "range", "level": 40.0, "seed": 0}


def test_cli_rejects_bad_stress_flags(tmp_path, capsys):
    from ogrit_sim.cli import main

    for bad in (["--kinds", "fog"], ["--levels", "1"], ["--levels", "1000000000"], ["--duration", "1e9"],
                ["--warmup", "1e6"], ["--jobs", "100000"], ["--max-egos", "0"]):
        assert main(["experiment", "stress", "--out", str(tmp_path / "new"), *bad]) == 2, bad  # usage error
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) <= 2 and "Traceback" not in err, (bad, err)  # usage line + error line
    assert main(["experiment", "stress", "--out", str(tmp_path), "--kinds", "fog"]) == 2
    assert "fog" in capsys.readouterr().err
    assert main(["experiment", "stress", "--out", str(tmp_path), "--scenarios", "bendplatz"]) == 2
    assert "--scenarios" in capsys.readouterr().err  # not a flag of stress (it takes one --scenario)
    assert main(["experiment", "stress", "--out", str(tmp_path), "--models", "nope"]) == 2
    assert not (tmp_path / "stress.json").exists() and not (tmp_path / "new").exists()


def test_models_that_need_query_contexts_are_left_out_or_refused(tmp_path):
    from experiments.stress.occluders import OccluderError
    from experiments.stress.runner import default_models, run_stress

    assert "igp2" not in default_models() and {"ogrit", "ogrit_oracle", "grit", "grit_unaware"} <= set(default_models())
    with pytest.raises(OccluderError, match="igp2 cannot run here"):
        run_stress(tmp_path, models=("ogrit", "igp2"), kinds=("range",), levels=2, progress=False)
    assert not (tmp_path / "stress.json").exists()
