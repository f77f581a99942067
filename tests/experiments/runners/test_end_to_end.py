"""A tiny run of the whole pipeline: SUMO -> extraction -> training -> metrics -> report."""

import json

import pytest

import experiments.data.dataset as dataset
from experiments.data.dataset import Traffic
from experiments.data.extract import ExtractionConfig
from experiments.config import RunConfig, default_models
from experiments.runners.common import run_within


@pytest.mark.sumo
def test_within_on_one_short_episode_per_part_and_resume(tmp_path, monkeypatch):
    cfg = RunConfig(out=tmp_path, traffic=Traffic("simulated", None, duration=45.0, warmup=10.0, seed=1),
                    extraction=ExtractionConfig(max_egos_per_step=2, seed=1), n_jobs=1, max_recordings=1,
                    scenarios=("heckstrasse",), progress=False, command="pytest e2e", log=lambda s: None)
    res = run_within(cfg)
    doc = json.loads((tmp_path / "heckstrasse" / "metrics.json").read_text())
    five = set(default_models())  # the paper's five models (lstm when torch imports)
    assert doc["scenario"] == "heckstrasse" and set(doc["models"]) == five
    for m in doc["models"].values():
        assert m["n_samples"] > 0 and 0.0 <= m["true_goal_prob"] <= 1.0 and 0.0 <= m["accuracy"] <= 1.0
        assert sum(b["n"] for b in m["by_fraction"]) == m["n_samples"]
        assert all(0.0 <= b["fraction"] <= 1.0 for b in m["by_fraction"])
    assert (tmp_path / "true_goal_prob.png").exists() and (tmp_path / "true_goal_prob.svg").exists()
    report = (tmp_path / "report.md").read_text()
    assert "pytest e2e" in report and "`seed=1`" in report and "| heckstrasse | OGRIT |" in report
    assert {p.name for p in (tmp_path / "models").iterdir()} == {f"{m}.json" for m in five}
    assert len({m["n_samples"] for m in doc["models"].values()}) == 1  # every model on the same queries
    assert len(list((tmp_path / "cache" / "heckstrasse").glob("*.parquet"))) == 3
    test_id = __import__("recognizer.scenario", fromlist=["x"]).load_scenario("heckstrasse").split.test[0]
    manifest = json.loads((tmp_path / "cache" / "heckstrasse" / f"{test_id}.json").read_text())
    assert manifest["stats"]["queries"] == doc["models"]["ogrit"]["n_samples"]
    assert manifest["inputs"]["source"]["kind"] == "simulated" and manifest["inputs"]["source"]["seed"] >= 0
    assert res["checks"] and all(c.startswith(("PASS", "FAIL")) for c in res["checks"])

    calls = []
    monkeypatch.setattr(dataset, "run_extraction", lambda job: calls.append(job) or None)
    again = run_within(cfg)  # everything cached: no simulation, no extraction
    assert calls == []
    assert again["documents"][0]["models"]["ogrit"]["n_samples"] == doc["models"]["ogrit"]["n_samples"]


@pytest.mark.sumo
def test_process_pool_gives_the_serial_result(tmp_path):
    from recognizer.scenario import load_scenario

    sc = load_scenario("heckstrasse")
    traffic = Traffic("simulated", None, duration=25.0, warmup=10.0, seed=3)
    jobs = dataset.jobs_for([sc], traffic, tmp_path, ExtractionConfig(), parts=("train", "test"))
    serial = dataset.build(jobs, tmp_path / "serial", n_jobs=1, progress=False)
    pooled = dataset.build(jobs, tmp_path / "pool", n_jobs=2, progress=False)
    assert set(serial) == set(pooled) == {("heckstrasse", "train"), ("heckstrasse", "test")}
    for key in serial:
        a, b = serial[key], pooled[key]
        assert len(a) == len(b) > 0
        for col in ("sample_id", "target_id", "time", "label", "speed", "path_to_goal_length"):
            assert (a[col] == b[col]).all(), col


@pytest.mark.sumo
def test_recorded_traffic_replayed_through_sumo_gives_the_same_samples(tmp_path):
    """A recording written in the inD format, extracted from the files directly and from the
    Frames SUMO streams while replaying it (moveToXY, exact positions): the same samples."""
    import numpy as np

    from experiments.data.extract import extract_samples
    from experiments.data.sources import RecordedSource, SimulatedSource
    from ogrit_sim.recordings import Recording, write_recording
    from recognizer.scenario import load_scenario
    from recognizer.schema import ALL_FEATURES

    sc = load_scenario("heckstrasse")
    frames = list(SimulatedSource("heckstrasse", "30", seed=4, duration=100.0, warmup=20.0).frames())
    write_recording(Recording.from_frames(frames, sc, "30"), tmp_path)
    direct = extract_samples(sc, RecordedSource("heckstrasse", "30", str(tmp_path)).frames(), recording="30")
    replayed = extract_samples(sc, RecordedSource("heckstrasse", "30", str(tmp_path), replay=True).frames(),
                               recording="30")
    assert len(direct) > 20
    assert len(replayed) == len(direct)
    # the same samples; vehicles sampled at the same time may come in another order (the files list them by
    # id, SUMO by insertion), so both are put in (time, target) order, each target's goal rows kept in theirs
    direct, replayed = (s.select(np.lexsort((s["target_id"].astype(str), s["time"]))) for s in (direct, replayed))
    np.testing.assert_array_equal(replayed["target_id"], direct["target_id"])
    np.testing.assert_array_equal(replayed["label"], direct["label"])
    a, b = replayed.matrix(ALL_FEATURES), direct.matrix(ALL_FEATURES)
    same = np.isclose(a, b, atol=1e-3)
    # Replayed Frames carry SUMO's lane of each vehicle, files none (the map is asked instead):
    # at junction boundaries that can change which vehicle counts as in front / oncoming.
    lane_free = [ALL_FEATURES.index(f) for f in ("speed", "angle_in_lane", "angle_to_goal", "path_to_goal_length",
                                                "heading_change_1s", "exit_number")]
    assert same[:, lane_free].all()
    assert same.mean() > 0.98


@pytest.mark.sumo
def test_a_users_model_joins_every_result_with_no_other_edit(tmp_path, monkeypatch):
    """The README's example model (examples/my_models.py), registered by OGRIT_SIM_PLUGINS, is
    trained, evaluated, drawn and reported by `experiment within` like the built-in ones."""
    from pathlib import Path

    from recognizer.models.registry import PLUGINS_VARIABLE, reload_plugins

    monkeypatch.syspath_prepend(str(Path(__file__).resolve().parents[3] / "examples"))
    monkeypatch.setenv(PLUGINS_VARIABLE, "my_models")
    reload_plugins()
    cfg = RunConfig(out=tmp_path, traffic=Traffic("simulated", None, duration=45.0, warmup=10.0, seed=1),
                    extraction=ExtractionConfig(max_egos_per_step=2, seed=1), n_jobs=1, max_recordings=1,
                    scenarios=("heckstrasse",), models=("ogrit", "heading_only"), progress=False,
                    command="pytest plugin", log=lambda s: None)
    run_within(cfg)
    doc = json.loads((tmp_path / "heckstrasse" / "metrics.json").read_text())
    assert set(doc["models"]) == {"ogrit", "heading_only"}
    assert doc["models"]["heading_only"]["n_samples"] == doc["models"]["ogrit"]["n_samples"] > 0
    assert "heading_only" in (tmp_path / "report.md").read_text()
    assert (tmp_path / "models" / "heading_only.json").exists()
