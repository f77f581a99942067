import json

import numpy as np
import pytest

from experiments.config import RunConfig
from experiments.runners.common import expectations, run_verify
from experiments.runners.speed import summarize_times
from experiments.evaluation.training import fit_grid, fit_per_scenario, mean_true_goal_prob
from model_testdata import two_scenario_table
from recognizer.samples import Samples

_table = two_scenario_table  # two-goal queries whose true goal has angle_to_goal near 0


def test_ogrit_grid_search_picks_the_best_validation_lambda():
    train, valid = _table(300, 1), _table(200, 2)
    model, sel = fit_grid("ogrit", train, valid, grid={"ccp_alpha": (0.5, 1e-4)})
    assert set(sel.scores) == {"0.5", "0.0001"}
    assert sel.params["ccp_alpha"] == 1e-4 and sel.scores["0.0001"] > sel.scores["0.5"]
    # lambda 0.5 prunes everything back to the root: uniform posterior, true-goal prob 0.5
    assert sel.scores["0.5"] == pytest.approx(0.5)
    assert mean_true_goal_prob(valid, model.predict_proba(valid)) == pytest.approx(sel.scores["0.0001"])
    _, none = fit_grid("ogrit", train, Samples.empty())
    assert none.params["ccp_alpha"] == 1e-4 and "no validation" in none.note


def test_grit_lambda_per_scenario():
    model, sel = fit_per_scenario("grit", _table(300, 3), _table(200, 4), grid={"ccp_alpha": (0.5, 1e-3)})
    assert set(sel.params["ccp_alpha"]) == {"heckstrasse", "bendplatz"}
    assert all(v == 1e-3 for v in sel.params["ccp_alpha"].values())
    assert set(sel.scores["heckstrasse"]) == {"0.5", "0.001"}


def test_expectation_checks():
    docs = [{"scenario": "a", "models": {"ogrit": {"true_goal_prob": 0.8}, "grit": {"true_goal_prob": 0.7},
                                         "ogrit_oracle": {"true_goal_prob": 0.9}}}]
    assert expectations(docs) == ["PASS a: OGRIT 0.800 > GRIT 0.700",
                                  "FAIL a: OGRIT-Oracle - OGRIT = +0.100 (<= 0.05)"]


def test_speed_summary_in_milliseconds():
    s = summarize_times([0.001, 0.002, 0.003, 0.010], [{"trees": 0.0005, "goals": 0.001}] * 4)
    assert s["median_ms"] == pytest.approx(2.5) and s["n"] == 4
    assert s["p95_ms"] == pytest.approx(np.percentile([1, 2, 3, 10], 95))
    assert s["breakdown_ms"] == {"goals": pytest.approx(1.0), "trees": pytest.approx(0.5)}
    assert summarize_times([], [])["median_ms"] is None


def test_verify_writes_one_result_per_paper_proposition(tmp_path):
    from recognizer.models import make_model
    from recognizer.verification.verifier import PAPER_PROPOSITIONS

    # trained on angle_to_goal and speed only: no tree tests an indicator, so every proposition is vacuous
    make_model("ogrit").fit(_table(200, 5)).save(tmp_path / "models" / "ogrit.json")
    res = run_verify(RunConfig(out=tmp_path, log=lambda s: None), timeout_s=20)
    doc = json.loads((tmp_path / "verify.json").read_text())
    assert [p["name"] for p in doc["propositions"]] == [p.name for p in PAPER_PROPOSITIONS]
    for p in doc["propositions"]:
        assert (p["status"], p["reproduces"], p["counterexample"]) == ("vacuous", False, {})
        assert p["reason"].startswith("no tree reachable under the premises") and p["seconds"] >= 0
    assert [p["paper_status"] for p in doc["propositions"]] == ["verified", "counterexample", "verified"]
    rows = [line for line in res["table"].splitlines() if line.startswith(("entropy", "enter_right", "exit_number"))]
    assert len(rows) == 6  # three table rows, three explanations
    assert all("vacuous: not a reproduction" in r for r in rows[:3])
    assert "reproduces the paper" not in res["table"]


def test_verify_report_sets_results_against_the_paper():
    from experiments.evaluation.report import verify_comparison, verify_text

    assert verify_comparison("verified", "verified") == "reproduces the paper"
    assert verify_comparison("counterexample", "verified") == "differs from the paper (verified)"
    assert verify_comparison("vacuous", "verified") == "vacuous: not a reproduction"
    assert verify_comparison("unknown", "counterexample") == "unknown: not a reproduction"
    text = verify_text([{"name": "p", "status": "verified", "paper_status": "verified", "seconds": 0.5}])
    assert text.splitlines()[0].split() == ["proposition", "status", "paper", "reproduction", "seconds"]
    assert "reproduces the paper" in text and "0.50" in text


def test_time_model_measures_every_visible_target_on_handmade_traffic():
    from experiments.runners.speed import time_model
    from handmade import heck_map, traffic
    from recognizer.models import make_model

    sc, m = heck_map()
    model = make_model("ogrit").fit(_table(200, 6))
    times, stages = time_model(model, sc, traffic((sc, m)), seed=0, egos=3)
    assert times and len(times) == len(stages)
    assert all(0 < t < 1.0 for t in times)  # [s] per target
    assert {"goals", "occlusions", "features", "trees"} <= set(stages[0])
    assert sum(stages[0][k] for k in ("goals", "occlusions", "features", "trees")) <= stages[0]["total"] + 1e-9


def test_the_papers_five_model_findings_are_checked():
    docs = [{"scenario": "heckstrasse", "models": {"ogrit": {"true_goal_prob": 0.7}, "igp2": {"true_goal_prob": 0.75},
                                                   "lstm": {"true_goal_prob": 0.8}}},
            {"scenario": "bendplatz", "models": {"ogrit": {"true_goal_prob": 0.7}, "igp2": {"true_goal_prob": 0.6},
                                                 "lstm": {"true_goal_prob": 0.65}}}]
    checks = expectations(docs)
    assert "FAIL heckstrasse: OGRIT 0.700 > IGP2 0.750 (the paper: not at Heckstrasse)" in checks
    assert "PASS bendplatz: OGRIT 0.700 > IGP2 0.600" in checks
    assert checks[-1].startswith("PASS overall: LSTM highest mean true-goal probability (lstm 0.725")


def test_models_that_skip_indicators_are_also_timed_with_full_rows():
    from experiments.runners.speed import reads_some
    from recognizer.models import make_model

    table = _table(200, 6)
    ogrit, grit = make_model("ogrit").fit(table), make_model("grit").fit(table)
    skipped = any(not {"vehicle_in_front_missing", "oncoming_vehicle_missing"} <= ogrit.features_read(k)
                  for k in ogrit.trees_)
    assert reads_some(ogrit) == skipped
    assert not reads_some(grit)  # reads no indicator at all: its time leaves them out anyway
