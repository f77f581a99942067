"""``ogrit-sim experiment learning-curve``: the flags, the aggregation of a point, and one tiny run
(one scenario, 0.5 and 1 training minutes, one seed, short recordings) checked against the
``learning_curve.json`` contract, the nesting of its training sets, a rerun that computes nothing and
``--per-scenario`` (with one scenario, training it alone is training it shared: the same numbers)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from ogrit_sim.cli import main
from experiments.runners import learning_curve as lc

POINT_KEYS = {"train_minutes", "true_goal_prob", "sem", "seed_sd", "seeds", "queries", "per_seed"}


@pytest.mark.parametrize("flags, message", [
    (["--minutes", "0"], "--minutes"), (["--minutes", "5,5"], "each once"), (["--minutes", "five"], "--minutes"),
    (["--minutes", "2000"], "--minutes"), (["--minutes", "nan"], "--minutes"), (["--seeds", "0"], "--seeds"),
    (["--seeds", "21"], "--seeds"), (["--context-queries", "-1"], "--context-queries"),
    (["--models", "ogrit,bogus"], "unknown model(s) bogus"), (["--scenarios", "atlantis"], "atlantis"),
    (["--minutes", "5,15", "--simulate-minutes", "10"], "less than the largest"),
    (["--simulate-minutes", "5,15"], "one amount"),
])
def test_bad_flags_exit_2_with_one_line_before_anything_is_written(tmp_path, capsys, flags, message):
    out = tmp_path / "lc"
    assert main(["experiment", "learning-curve", "--out", str(out), "--quiet", *flags]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "Traceback" not in err
    assert not (out / "learning_curve.json").exists() and not (out / "cache").exists()


def test_minutes_are_sorted_and_the_default_is_the_acceptance_curve():
    assert lc.minutes_list("45,5,15") == (5.0, 15.0, 45.0)
    assert lc.DEFAULT_MINUTES == (5.0, 15.0, 45.0, 135.0)


def test_a_point_is_the_mean_over_seeds_with_the_query_sem_rms_and_the_seed_sd():
    entries = [{"true_goal_prob": 0.6, "true_goal_prob_sem": 0.03, "n_samples": 400},
               {"true_goal_prob": 0.8, "true_goal_prob_sem": 0.04, "n_samples": 400}]
    p = lc.point(entries, 15.0)
    assert set(p) == POINT_KEYS
    assert p["true_goal_prob"] == pytest.approx(0.7)
    assert p["sem"] == pytest.approx(np.sqrt((0.03 ** 2 + 0.04 ** 2) / 2))
    assert p["seed_sd"] == pytest.approx(np.std([0.6, 0.8], ddof=1))
    assert (p["seeds"], p["queries"]) == (2, 400) and p["per_seed"] == [0.6, 0.8]
    assert lc.point(entries[:1], 5.0)["seed_sd"] == 0.0


def test_a_point_carries_accuracy_and_cross_entropy_when_every_seed_has_them():
    entries = [{"true_goal_prob": 0.6, "n_samples": 400, "accuracy": 0.7, "cross_entropy": 0.9},
               {"true_goal_prob": 0.8, "n_samples": 400, "accuracy": 0.9, "cross_entropy": 0.5}]
    p = lc.point(entries, 15.0)
    assert p["accuracy"] == pytest.approx(0.8) and p["cross_entropy"] == pytest.approx(0.7)
    entries[1].pop("cross_entropy")  # an older score file: the key is left out, not averaged over one seed
    assert "cross_entropy" not in lc.point(entries, 15.0) and "accuracy" in lc.point(entries, 15.0)


def test_each_amount_takes_the_same_share_of_every_training_recording():
    from recognizer.scenario import load_scenario

    bendplatz = load_scenario("bendplatz")  # nine training recordings
    assert lc.recording_seconds(bendplatz, 45) == pytest.approx(300.0)
    assert lc.recording_seconds(load_scenario("heckstrasse"), 45) == pytest.approx(2700.0)


TINY = ["--scenarios", "heckstrasse", "--minutes", "0.5,1", "--seeds", "1", "--duration", "30", "--warmup", "10",
        "--models", "ogrit,grit", "--jobs", "1", "--quiet"]


@pytest.mark.sumo
@pytest.mark.slow
def test_a_tiny_curve_follows_the_contract_nests_its_training_sets_and_resumes(tmp_path, capsys):
    out = tmp_path / "lc"
    assert main(["experiment", "learning-curve", "--out", str(out), *TINY]) == 0
    first = capsys.readouterr().out
    doc = json.loads((out / "learning_curve.json").read_text())
    assert (out / "learning_curve.png").stat().st_size > 0 and (out / "learning_curve.svg").exists()
    assert set(doc["provenance"]) == {"command", "seed", "version", "commit", "machine"} and doc["training"] == "shared"
    assert list(doc["scenarios"]) == ["heckstrasse"] and list(doc["scenarios"]["heckstrasse"]) == ["ogrit", "grit"]
    for pts in doc["scenarios"]["heckstrasse"].values():
        assert [p["train_minutes"] for p in pts] == [0.5, 1.0]
        assert all(set(p) == POINT_KEYS | set(lc.EXTRA_METRICS) and 0 <= p["true_goal_prob"] <= 1 and p["seeds"] == 1 for p in pts)
        assert len({p["queries"] for p in pts}) == 1  # the same test queries at every amount
    assert "training ogrit on" in first
    cost = doc["timing"]["training_cpu_s"]  # from the model manifests: a rerun reports the same
    assert set(cost) == {"0.5", "1"} and all(set(v) == {"ogrit", "grit"} and min(v.values()) >= 0
                                             for v in cost.values()) and sum(cost["1"].values()) > 0, cost
    t = doc["timing"]  # the first run computed everything: its CPU time holds its workers' (extraction, training)
    assert t["started_empty"] is True and t["cpu_s_this_invocation"] >= sum(sum(v.values()) for v in cost.values())

    # nested: the 0.5-minute training set is the first half of the 1-minute one (one recording, 30 of 60 s)
    from recognizer.samples import Samples
    from recognizer.scenario import load_scenario

    full = Samples.read_parquet(out / "cache" / "heckstrasse" / "32-seed0.parquet")
    sc = load_scenario("heckstrasse")
    small, big = lc.training_set(full, sc, 0.5), lc.training_set(full, sc, 1.0)
    key = lambda s: set(zip(s["ego_id"], s["target_id"], s["time"].round(6), s["goal_index"]))  # noqa: E731
    assert 0 < len(small) < len(big) and key(small) <= key(big)
    assert small["time"].max() <= 30.0 + 1e-9 < big["time"].max()
    counts = [q["queries"][0] for q in doc["train_queries"]["heckstrasse"]]
    assert counts[0] < counts[1]

    # a rerun computes nothing: no extraction, no training, no scoring, the same document
    cached = sorted(p for p in (out / "cache").rglob("*") if p.is_file())
    stamps = {p: p.stat().st_mtime_ns for p in cached}
    assert main(["experiment", "learning-curve", "--out", str(out), *TINY]) == 0
    again = capsys.readouterr().out
    assert "training ogrit on" not in again and "training grit on" not in again and "reusing" in again
    assert sorted(p for p in (out / "cache").rglob("*") if p.is_file()) == cached
    assert all(p.stat().st_mtime_ns == t for p, t in stamps.items())
    rerun = json.loads((out / "learning_curve.json").read_text())
    assert rerun["scenarios"] == doc["scenarios"] and rerun["timing"]["training_cpu_s"] == cost
    assert rerun["timing"]["started_empty"] is False  # it found the first run's cache

    # fewer minutes from the same recordings (--simulate-minutes): again nothing computed, the same point
    assert main(["experiment", "learning-curve", "--out", str(out), *TINY[:3], "0.5", "--simulate-minutes", "1",
                 *TINY[4:]]) == 0
    assert "training ogrit on" not in capsys.readouterr().out
    part = json.loads((out / "learning_curve.json").read_text())
    assert part["scenarios"]["heckstrasse"]["ogrit"] == doc["scenarios"]["heckstrasse"]["ogrit"][:1]
    assert all(p.stat().st_mtime_ns == t for p, t in stamps.items())

    # --jobs 2: the points are trained side by side in worker processes (from the cached samples, the
    # largest amount first); the main loop then reuses every model, and the curve is the same
    import shutil

    out2 = tmp_path / "lc2"
    shutil.copytree(out / "cache" / "heckstrasse", out2 / "cache" / "heckstrasse")
    jobs2 = [*TINY[:-2], "2", "--quiet"]
    assert jobs2[-3] == "--jobs"
    assert main(["experiment", "learning-curve", "--out", str(out2), *jobs2]) == 0
    par = capsys.readouterr().out
    assert "trained 1 min, seed 0" in par and "trained 0.5 min, seed 0" in par
    assert "training ogrit on" not in par and par.count("ogrit: reusing") == 2
    assert json.loads((out2 / "learning_curve.json").read_text())["scenarios"] == doc["scenarios"]

    # --per-scenario with one scenario: trained alone = trained shared, the same curve
    assert main(["experiment", "learning-curve", "--out", str(out), *TINY, "--per-scenario"]) == 0
    alone = json.loads((out / "learning_curve.json").read_text())
    assert alone["training"] == "per-scenario" and alone["scenarios"] == doc["scenarios"]
    assert (out / "models" / "1min" / "seed0" / "heckstrasse" / "ogrit.json").exists()
