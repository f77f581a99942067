"""``benchmarks/calibration_recovery.py``'s independent evaluation: each parameter set run once more on a
seed no trial uses, against the calibration's own recorded profile and counted tables, and the drops
computed from those runs."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest
from scripts import load_script


@pytest.fixture(scope="module")
def rec():
    return load_script("benchmarks/calibration_recovery.py")


def _calibration(tmp_path: Path) -> Path:
    out = tmp_path / "calibrated_heckstrasse.toml"
    state = tmp_path / "calibrated_heckstrasse.calibration"
    state.mkdir()
    (state / "setup.json").write_text(json.dumps({"seed": 0, "duration": 1800.0, "tables": {"demand": {"rate_veh_h": 650.0}},
                                                  "recorded": {"speed": {"q": [1.0]}}, "recorded_moments": None,
                                                  "objective": "moments"}))
    return out


def test_the_evaluation_runs_each_parameter_set_on_an_unused_seed_and_measures_the_drop(rec, tmp_path, monkeypatch):
    from experiments.calibration import objective
    from recognizer.scenario import Overlay, apply_overlay, load_scenario

    seen = []

    def fake_trial(spec):  # the distance a parameter set would reach, by its tau
        seen.append(spec)
        return {"distance": {1.0: 10.0, 1.2: 3.0, 1.4: 2.5}[round(spec["params"]["tau"], 1)]}

    monkeypatch.setattr(objective, "run_trial", fake_trial)
    base = load_scenario("heckstrasse")
    with_tau = lambda tau: apply_overlay(base, Overlay("<test>", base.name, {"drivers": {"tau": tau}}))  # noqa: E731
    args = argparse.Namespace(eval_duration=7200.0, eval_seed=1000, jobs=1)
    ev = rec._evaluate(_calibration(tmp_path), {"default": with_tau(1.0), "calibrated": with_tau(1.2),
                                                 "truth": with_tau(1.4)}, args)
    assert ev["distance"] == {"default": 10.0, "calibrated": 3.0, "truth": 2.5}
    assert ev["drop"] == pytest.approx(0.7) and ev["drop_at_truth"] == pytest.approx(0.75) and not ev["drop_ok"]
    assert {s["seed"] for s in seen} == {1000} and {s["duration"] for s in seen} == {7200.0}
    # against what the trials were compared with: the calibration's recorded profile and counted tables
    assert all(s["recorded"] == {"speed": {"q": [1.0]}} and s["tables"]["demand"]["rate_veh_h"] == 650.0 for s in seen)
    assert sorted(s["params"]["tau"] for s in seen) == [1.0, 1.2, 1.4]
    assert all(s["params"]["speed_factor_mean"] == base.drivers.speed_factor_mean for s in seen)


def test_a_failed_evaluation_run_stops_the_benchmark(rec, tmp_path, monkeypatch):
    from experiments.calibration import objective
    from recognizer.scenario import load_scenario

    monkeypatch.setattr(objective, "run_trial", lambda spec: {"distance": None, "error": "RuntimeError: SUMO died"})
    args = argparse.Namespace(eval_duration=60.0, eval_seed=1000, jobs=1)
    with pytest.raises(SystemExit, match="evaluation run default failed: RuntimeError: SUMO died"):
        rec._evaluate(_calibration(tmp_path), {"default": load_scenario("heckstrasse")}, args)


def test_the_evaluation_seed_must_not_be_the_trials(rec, capsys):
    with pytest.raises(SystemExit):
        rec.main(["--seed", "3", "--eval-seed", "3"])
    assert "--eval-seed differ from --seed" in capsys.readouterr().err
