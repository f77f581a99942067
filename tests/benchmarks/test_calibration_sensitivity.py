"""``benchmarks/calibration_sensitivity.py``: the paired rise of the distance per parameter step, and the
verdict "identifiable" only when both steps stand out of the seed-to-seed noise."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from scripts import load_script


@pytest.fixture(scope="module")
def sens():
    return load_script("benchmarks/calibration_sensitivity.py")


@pytest.fixture(autouse=True)
def _no_recording(sens, monkeypatch):
    """The recorded profile is measured on the recovery run's recording; these folders have none."""
    monkeypatch.setattr(sens, "recorded_profile", lambda name, work: dict(PROFILE, measured={"std": 0.0, "of": name}))


PROFILE = {"speed": {"std": 1.0, "noise": 0.5}, "headway_s": {"std": 1.0, "noise": 0.01}}
"""A recorded profile's scales: ``headway_s`` is 50 times less noisy than ``speed`` for its spread."""


def _work(tmp_path: Path) -> Path:
    """A recovery folder as calibration_recovery.py leaves it: the known overlay and the trial setup."""
    (tmp_path / "truth_heckstrasse.toml").write_text(
        'scenario = "heckstrasse"\n[drivers]\nspeed_factor_mean = 0.9\ntau = 1.4\n', encoding="utf-8")
    state = tmp_path / "calibrated_heckstrasse.calibration"
    state.mkdir()
    (state / "setup.json").write_text(json.dumps({"seed": 7, "duration": 600.0, "tables": {}, "recorded": {}}))
    return tmp_path


def test_trials_step_each_parameter_both_ways_with_shared_seeds(sens, tmp_path):
    from experiments.calibration.objective import PARAMETERS

    specs, truth = sens.trial_specs("heckstrasse", _work(tmp_path), 0.1, 2)
    assert truth["speed_factor_mean"] == 0.9 and truth["tau"] == 1.4
    assert len(specs) == 2 * (1 + 2 * len(PARAMETERS))
    assert {s["seed"] for s in specs} == {7, 8}  # the recovery run's trial seed and the next
    assert all(s["recorded"]["measured"]["of"] == "heckstrasse" for s in specs)  # measured now, not setup.json's
    up = next(s for s in specs if s["key"] == ("tau", 1, 1))
    assert up["params"]["tau"] == pytest.approx(1.54) and up["seed"] == 8
    assert {k: v for k, v in up["params"].items() if k != "tau"} == {k: v for k, v in truth.items() if k != "tau"}
    low = next(s for s in specs if s["key"] == ("speed_factor_dev", -1, 0))  # clipped into the search interval
    lo = next(p.low for p in PARAMETERS if p.name == "speed_factor_dev")
    assert low["params"]["speed_factor_dev"] >= lo
    assert {s["duration"] for s in specs} == {600.0}  # the recovery run's trial length, unless told
    assert {s["duration"] for s in sens.trial_specs("heckstrasse", tmp_path, 0.1, 2, 1800.0)[0]} == {1800.0}
    with pytest.raises(SystemExit, match="no recovery run of neuweiler"):
        sens.trial_specs("neuweiler", tmp_path, 0.1, 2)


def test_a_parameter_is_identifiable_only_when_both_steps_rise_beyond_the_noise(sens, tmp_path):
    specs, _ = sens.trial_specs("heckstrasse", _work(tmp_path), 0.1, 3)
    base = {0: 3.0, 1: 5.0, 2: 4.0}  # the known parameters' distance moves a lot with the seed
    rise = {"speed_factor_mean": {-1: (1.0, 1.2, 1.1), 1: (2.0, 2.1, 1.9)},  # clear, paired
            "tau": {-1: (0.3, -0.2, 0.0), 1: (0.10, 0.12, 0.11)}}            # down: noise; up: clear
    drowned = {"speed": (0.5, -0.6, 0.1), "headway_s": (0.05, 0.06, 0.055)}  # min_gap: a quiet statistic sees it
    results = {}
    for s in specs:
        param, d, k = s["key"]
        r = rise.get(param, {}).get(d, (0.0, 0.0, 0.0))[k] if param else 0.0
        parts = {"speed": r, "headway_s": r / 2}
        if param == "min_gap":
            parts = {st: v[k] for st, v in drowned.items()}
            r = sum(parts.values())
        results[s["number"]] = {"value": base[k] + r, "parts": parts}
    out = sens.summarise(specs, results, 3)
    mg = out["parameters"]["min_gap"]
    assert out["weights"]["speed"] == pytest.approx(2.0) and out["weights"]["headway_s"] == pytest.approx(100.0)
    assert mg["seen_by"] == ["headway_s"] and not mg["identifiable"] and mg["identifiable_weighted"]
    assert out["parameters"]["tau"]["seen_by"] == [] and out["parameters"]["speed_factor_mean"]["identifiable_weighted"]
    assert out["floor"]["mean"] == pytest.approx(4.0) and out["floor"]["sd"] == pytest.approx(1.0)
    sf, tau = out["parameters"]["speed_factor_mean"], out["parameters"]["tau"]
    assert sf["up"]["rise_mean"] == pytest.approx(2.0) and sf["down"]["rise_mean"] == pytest.approx(1.1)
    assert sf["identifiable"] and not tau["identifiable"]
    assert tau["up"]["stands_out"] and not tau["down"]["stands_out"]  # one clear direction is not enough
    assert sf["up"]["parts_mean"]["headway_s"] == pytest.approx(1.0)
    assert not out["parameters"]["accel"]["identifiable"]  # no rise at all


@pytest.mark.parametrize("duration", ["5", "1e9", "nan"])
def test_a_trial_length_out_of_bounds_is_a_usage_error(sens, tmp_path, duration, capsys):
    with pytest.raises(SystemExit) as e:
        sens.main(["--work", str(_work(tmp_path)), "--duration", duration])
    assert e.value.code == 2 and "--duration must lie in [60, 86400] s" in capsys.readouterr().err


def _moments_work(tmp_path: Path) -> Path:
    """A recovery folder of ``--objective moments``."""
    work = _work(tmp_path)
    setup = work / "calibrated_heckstrasse.calibration" / "setup.json"
    setup.write_text(json.dumps({"seed": 7, "duration": 1800.0, "tables": {}, "recorded": {},
                                 "objective": "moments"}))
    return work


def test_a_moments_run_is_measured_on_its_own_objective_with_each_moments_shift(sens, tmp_path, monkeypatch):
    """With a moments recovery run each trial is asked for the moments' objective (the recording's moments
    measured now), the parts are the squared residuals and each step's paired shift of every moment [se]
    is given, with the moment made for the parameter named."""
    from experiments.calibration.moments import NAMES

    recorded = {n: {"value": 1.0, "se": 0.1, "n": 50} for n in NAMES}
    monkeypatch.setattr(sens, "recorded_moments", lambda name, work: recorded)
    specs, _ = sens.trial_specs("heckstrasse", _moments_work(tmp_path), 0.1, 3)
    assert {s["objective"] for s in specs} == {"moments"} and specs[0]["recorded_moments"] is recorded
    base = {0: 0.5, 1: -0.5, 2: 0.0}  # the headway residual at the known parameters, seed by seed
    results = {}
    for s in specs:
        param, d, k = s["key"]
        r = dict.fromkeys(NAMES, 0.0)
        r["headway"] = base[k] + (3.0 * d if param == "tau" else 0.0)  # tau's 10 % moves its moment 3 se
        if param == "min_gap":
            r["standstill"] = base[k] + 0.5 * d  # min_gap's moves its own half a standard error
        res = [r[n] for n in NAMES]
        results[s["number"]] = sens.moment_parts({"value": float(sum(x * x for x in res)), "residuals": res,
                                                  "parts": {"speed": 9.9}})
    out = sens.summarise(specs, results, 3)
    assert out["objective"] == "moments" and out["weights"] == {}
    tau, mg = out["parameters"]["tau"], out["parameters"]["min_gap"]
    assert tau["own_moment"] == "headway" and mg["own_moment"] == "standstill"
    assert tau["down"]["shift_mean"]["headway"] == pytest.approx(-3.0)
    assert tau["up"]["shift_mean"]["headway"] == pytest.approx(3.0)
    assert tau["up"]["shift_sem"]["headway"] == pytest.approx(0.0)  # paired: the seed's draw cancels
    assert tau["identifiable"] and tau["seen_by"] == ["headway"]
    assert "speed" not in tau["up"]["parts_mean"]  # the distributions' parts are replaced by the moments'
    assert tau["up"]["rise_mean"] == pytest.approx(9.0)  # (r + 3)^2 - r^2 = 9 + 6 r, r's mean 0
    assert mg["up"]["shift_mean"]["standstill"] == pytest.approx(0.5) and not mg["identifiable"]
    assert "identifiable_weighted" not in tau


def test_a_distributions_run_keeps_its_objective(sens, tmp_path):
    specs, _ = sens.trial_specs("heckstrasse", _work(tmp_path), 0.1, 2)  # setup.json without "objective"
    assert all("objective" not in s and "recorded_moments" not in s for s in specs)
    r = {"value": 1.0, "parts": {"speed": 1.0}}
    assert sens.moment_parts(r) is r
