"""``benchmarks/calibration_recovery.py``'s independent evaluation: ``calibrate``'s own check (the scenario's
and the calibrated drivers on a seed no trial uses) and the known parameters on the same run, against the
calibration's own recorded profile and counted tables, and the drops computed from those runs."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest
from scripts import load_script


@pytest.fixture(scope="module")
def rec():
    return load_script("benchmarks/calibration_recovery.py")


TRIAL = {"scenario": "heckstrasse", "seed": 0, "duration": 1800.0, "tables": {"demand": {"rate_veh_h": 650.0}},
         "recorded": {"speed": {"q": [1.0]}}, "recorded_moments": None, "objective": "moments"}


def _drivers(tau: float) -> dict:
    """Heckstrasse's fitted drivers with ``tau`` changed, as a check run's ``params``."""
    from experiments.calibration.objective import PARAMETERS
    from recognizer.scenario import load_scenario

    d = load_scenario("heckstrasse").drivers
    return {p.name: float(tau if p.name == "tau" else getattr(d, p.name)) for p in PARAMETERS}


def _run(tau: float, value: float, distance: float, teleports: int, **extra) -> dict:
    return {"params": _drivers(tau), "duration": 7200.0, "seed": 1000, "value": value, "distance": distance,
            "teleports": teleports, "vehicles": 900, "seconds": 50.0, **extra}


def _calibration(tmp_path: Path, calibrated_teleports: int = 3, **extra) -> Path:
    """A finished calibration's state as ``calibrate --check-duration 7200 --check-seed 1000`` leaves it."""
    out = tmp_path / "calibrated_heckstrasse.toml"
    state = tmp_path / "calibrated_heckstrasse.calibration"
    state.mkdir(parents=True)
    # setup.json as calibrate writes it (its SETUP_KEYS: no "trial" spec)
    (state / "setup.json").write_text(json.dumps({**TRIAL, "sampler": "metamodel", "parameters": [],
                                                  "param_decimals": 4}))
    (state / "check.json").write_text(json.dumps({"duration": 7200.0, "seed": 1000, "wall_s": 61.0, "runs": {
        "default": _run(1.0, 40.0, 10.0, 2, **extra), "calibrated": _run(1.2, 4.0, 3.0, calibrated_teleports)}}))
    out.write_text('scenario = "heckstrasse"\n[drivers]\ntau = 1.2\n')  # the answer: the check's calibrated run
    return out


def test_the_evaluation_is_calibrates_check_and_the_known_parameters_on_the_same_run(rec, tmp_path, monkeypatch):
    from experiments.calibration import objective
    from recognizer.scenario import Overlay, apply_overlay, load_scenario

    seen = []

    def fake_trial(spec):  # the known parameters' run: the only one the benchmark makes itself
        seen.append(spec)
        return {"value": 1.0, "distance": 2.5, "teleports": 2}

    monkeypatch.setattr(objective, "run_trial", fake_trial)
    base = load_scenario("heckstrasse")
    truth = apply_overlay(base, Overlay("<test>", base.name, {"drivers": {"tau": 1.4}}))
    args = argparse.Namespace(eval_duration=7200.0, eval_seed=1000, jobs=1)
    ev = rec._evaluate(_calibration(tmp_path), truth, args)
    assert ev["distance"] == {"default": 10.0, "calibrated": 3.0, "truth": 2.5}
    assert ev["teleports"] == {"default": 2, "calibrated": 3, "truth": 2}
    assert ev["drop"] == pytest.approx(0.7) and ev["drop_at_truth"] == pytest.approx(0.75) and not ev["drop_ok"]
    assert ev["holds"] and ev["verdict"].endswith("teleports 2 -> 3; holds") and ev["check_wall_s"] == 61.0
    # the known parameters on the check's seed and length, against the calibration's recorded profile and tables
    assert len(seen) == 1 and seen[0]["seed"] == 1000 and seen[0]["duration"] == 7200.0
    assert seen[0]["recorded"] == {"speed": {"q": [1.0]}} and seen[0]["tables"]["demand"]["rate_veh_h"] == 650.0
    assert seen[0]["params"]["tau"] == 1.4 and seen[0]["params"]["speed_factor_mean"] == base.drivers.speed_factor_mean
    # a calibrated run that jams: the check's verdict is carried
    ev = rec._evaluate(_calibration(tmp_path / "jam", calibrated_teleports=30), truth, args)
    assert not ev["holds"] and "FAILED: the calibrated drivers jam: 30 vehicles teleported" in ev["verdict"]


def test_without_a_check_the_benchmark_runs_both_drivers_itself(rec, tmp_path, monkeypatch):
    """``calibrate`` checks nothing when its answer is the scenario's own drivers: the benchmark then runs them."""
    from experiments.calibration import objective
    from recognizer.scenario import load_scenario

    seen = []
    monkeypatch.setattr(objective, "run_trial", lambda spec: seen.append(spec) or
                        {"value": 1.0, "distance": 4.0, "teleports": 0})
    out = _calibration(tmp_path)
    (out.with_name(out.stem + ".calibration") / "check.json").unlink()
    out.write_text('scenario = "heckstrasse"\n')
    history = out.with_name(out.stem + ".calibration") / "history.json"
    history.write_text(json.dumps({"trials": [{"number": 0, "params": _drivers(1.0), "value": 1.0}], "answer": 0}))
    base = load_scenario("heckstrasse")
    ev = rec._evaluate(out, base, argparse.Namespace(eval_duration=7200.0, eval_seed=1000, jobs=1))
    assert sorted(sp["params"].get("tau") for sp in seen) == [1.0, 1.0, base.drivers.tau]
    assert len(seen) == 3 and ev["holds"] and ev["verdict"] == "none: the answer is the scenario's own drivers"
    assert ev["distance"] == {"default": 4.0, "calibrated": 4.0, "truth": 4.0} and ev["check_wall_s"] == 0.0
    # a check.json of another answer (the overlay's drivers moved since) is refused, not reported
    out.write_text('scenario = "heckstrasse"\n[drivers]\ntau = 1.3\n')
    with pytest.raises(SystemExit, match="is missing or holds the check of another answer"):
        rec._evaluate(out, base, argparse.Namespace(eval_duration=7200.0, eval_seed=1000, jobs=1))


def test_a_failed_or_other_evaluation_run_stops_the_benchmark(rec, tmp_path, monkeypatch):
    from experiments.calibration import objective
    from recognizer.scenario import load_scenario

    monkeypatch.setattr(objective, "run_trial", lambda spec: {"value": None, "error": "RuntimeError: SUMO died"})
    args = argparse.Namespace(eval_duration=7200.0, eval_seed=1000, jobs=1)
    with pytest.raises(SystemExit, match="evaluation run truth failed: RuntimeError: SUMO died"):
        rec._evaluate(_calibration(tmp_path), load_scenario("heckstrasse"), args)
    with pytest.raises(SystemExit, match="holds a check of 7200 s, seed 1000"):
        rec._evaluate(_calibration(tmp_path / "b"), load_scenario("heckstrasse"),
                      argparse.Namespace(eval_duration=3600.0, eval_seed=1000, jobs=1))


def test_the_evaluation_seed_must_not_be_the_trials(rec, capsys):
    with pytest.raises(SystemExit):
        rec.main(["--seed", "3", "--eval-seed", "3"])
    assert "--eval-seed differ from --seed" in capsys.readouterr().err
