"""``ogrit-sim realism``: realism.json in DESIGN.md's format, the figure, recordings beside the simulation,
and bad input as one line with exit code 2 before anything is written."""

from __future__ import annotations

import json

import pytest

from ogrit_sim.cli import main

DESIGN_NAMES = ("lat_acc_junction", "turn_max_lat_acc", "turn_peak_speed", "jerk_abs", "braking", "speed",
                "speed_junction", "yaw_rate", "heading_change_1s", "headway_s", "gap_m", "lane_offset_abs")


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    cap = capsys.readouterr()
    return code, cap.out, cap.err


@pytest.fixture(scope="module")
def recordings(tmp_path_factory):
    """A user's recordings folder: one simulated Heckstrasse recording (seed 2) in DIR/heckstrasse/."""
    d = tmp_path_factory.mktemp("data")
    assert main(["simulate", "heckstrasse", "--duration", "60", "--seed", "2", "--out", str(d / "heckstrasse"),
                 "--quiet"]) == 0
    return d


@pytest.mark.sumo
def test_realism_json_figure_and_recordings(tmp_path, capsys, recordings):
    out = tmp_path / "out"
    code, stdout, err = _run(capsys, "realism", "heckstrasse", "--duration", "60", "--seed", "1", "--out", str(out),
                             "--recordings", str(recordings), "--quiet")
    assert code == 0, err
    doc = json.loads((out / "realism.json").read_text())
    assert sorted(doc) == ["provenance", "scenarios"] and sorted(doc["scenarios"]) == ["heckstrasse",
                                                                                       "heckstrasse:recorded"]
    assert sorted(doc["provenance"]) == ["command", "commit", "machine", "seed", "version"] and doc["provenance"]["seed"] == 1
    sim, rec = doc["scenarios"]["heckstrasse"], doc["scenarios"]["heckstrasse:recorded"]
    assert sim["source"] == "simulated" and rec["source"] == "recorded"
    for entry in (sim, rec):
        assert {"source", "duration_s", "teleports", "track_gaps", "stats", "bands"} <= set(entry)
        assert set(DESIGN_NAMES) <= set(entry["stats"]) and set(DESIGN_NAMES) <= set(entry["bands"])
        for s in entry["stats"].values():
            assert sorted(s) == ["median", "n", "p5", "p95", "p99"]
        assert entry["stats"]["speed"]["n"] > 1000 and entry["teleports"] == 0
    assert sim["duration_s"] == 60.0 and rec["duration_s"] == pytest.approx(60.0, abs=0.1)
    assert all(len(b) == 2 and b[0] < b[1] for b in sim["bands"].values())
    assert (out / "realism_heckstrasse.png").stat().st_size > 10_000
    assert "lat_acc_junction" in stdout and "PASS heckstrasse jerk_abs" in stdout


@pytest.mark.sumo
def test_recordings_of_another_place(tmp_path, capsys, recordings):
    """Bendplatz's recording in heckstrasse/ is an error naming the location; in a flat folder of
    another place's recordings none is of Heckstrasse: one line, exit code 2, nothing written."""
    wrong = tmp_path / "wrong"
    assert main(["simulate", "bendplatz", "--duration", "5", "--seed", "1", "--out", str(wrong / "heckstrasse"),
                 "--quiet"]) == 0
    capsys.readouterr()
    for folder, words in ((wrong, "locationId"), (wrong / "heckstrasse", "no recording of heckstrasse's place")):
        out = tmp_path / f"out_{folder.name}"
        code, _, err = _run(capsys, "realism", "heckstrasse", "--duration", "5", "--out", str(out),
                            "--recordings", str(folder), "--quiet")
        assert code == 2 and words in err and "Traceback" not in err, err
        assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("argv, words", [
    (["atlantis"], "unknown scenario 'atlantis'"),
    (["heckstrasse", "--duration", "-5"], "argument --duration"),
    (["heckstrasse", "--duration", "nan"], "argument --duration"),
    (["heckstrasse", "--seed", "-1"], "argument --seed"),
    (["heckstrasse", "heckstrasse"], "named twice"),
    (["heckstrasse", "--recordings", "/nonexistent/folder"], "no such folder"),
])
def test_bad_input_is_one_line_and_writes_nothing(tmp_path, capsys, argv, words):
    out = tmp_path / "out"
    code, _, err = _run(capsys, "realism", *argv, "--out", str(out))
    assert code == 2 and words in err and "Traceback" not in err, err
    assert not out.exists()


def test_registered_as_experiment_and_command():
    from experiments.registry import experiments

    exp = experiments()["realism"]
    assert exp.command and exp.defaults == {"duration": 600.0}


@pytest.mark.sumo
def test_an_overlay_is_drawn_before_and_after(tmp_path, capsys):
    overlay = tmp_path / "slow.toml"
    overlay.write_text('scenario = "heckstrasse"\n[drivers]\nspeed_factor_mean = 0.7\n')
    out = tmp_path / "out"
    code, _, err = _run(capsys, "realism", "heckstrasse", "--duration", "40", "--seed", "1", "--out", str(out),
                        "--overlay", str(overlay), "--quiet")
    assert code == 0, err
    doc = json.loads((out / "realism.json").read_text())
    after, before = doc["scenarios"]["heckstrasse"], doc["scenarios"]["heckstrasse:default"]
    assert (after["source"], before["source"]) == ("simulated", "default")
    assert after["stats"]["speed"]["p95"] < before["stats"]["speed"]["p95"]  # the overlay's slower drivers
    assert (out / "realism_heckstrasse.png").is_file()


@pytest.mark.sumo
def test_on_ray_the_same_bytes_as_the_local_pool_and_a_rerun_computes_nothing(tmp_path, capsys):
    """One job a scenario on the executor: Ray writes the local pool's realism.json (apart from the
    provenance's command line) and figures byte for byte; a rerun reads the cache (OUT/cache/realism)."""
    ray = pytest.importorskip("ray")
    from experiments.executors import local_ray_options

    outs = {k: tmp_path / k for k in ("local", "ray")}
    argv = ["realism", "heckstrasse", "bendplatz", "--duration", "20", "--seed", "3", "--jobs", "2", "--quiet"]
    assert main([*argv, "--out", str(outs["local"])]) == 0
    cached = {p: p.stat().st_mtime_ns for p in (outs["local"] / "cache" / "realism").iterdir()}
    assert len(cached) == 4
    first = (outs["local"] / "realism.json").read_bytes()
    assert main([*argv, "--out", str(outs["local"])]) == 0  # the rerun: nothing simulated again
    assert {p: p.stat().st_mtime_ns for p in cached} == cached
    ray.init(**local_ray_options(2), include_dashboard=False, log_to_driver=False)
    try:
        assert main([*argv, "--executor", "ray", "--out", str(outs["ray"])]) == 0
    finally:
        ray.shutdown()
    capsys.readouterr()

    def without_command(p):
        doc = json.loads(p.read_text())
        doc["provenance"].pop("command")
        return doc

    assert (outs["local"] / "realism.json").read_bytes() == first
    assert without_command(outs["local"] / "realism.json") == without_command(outs["ray"] / "realism.json")
    for name in ("realism_heckstrasse.png", "realism_bendplatz.png", "cache/realism/bendplatz.npz"):
        assert (outs["local"] / name).read_bytes() == (outs["ray"] / name).read_bytes(), name
