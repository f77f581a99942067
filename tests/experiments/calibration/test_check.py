"""The calibration's check (:mod:`experiments.calibration.check`): the runs it asks for, its verdict on a
parameter set that does worse or jams, and resuming from ``check.json`` (no SUMO: a stand-in trial)."""

from __future__ import annotations

import json

import pytest

from experiments.calibration.check import check_specs, run_check, verdict
from calibration_fakes import DEFAULTS, TRUE, Inline

SETUP = {"trial": {"scenario": "heckstrasse", "seed": 3, "duration": 150.0, "tables": {}, "recorded": {},
                   "recorded_moments": None, "objective": "moments"}}


class Jamming:
    """A stand-in trial: its value is the squared distance of the parameters from :data:`TRUE`; a ``tau`` below
    ``jam_below`` teleports 30 vehicles. Counts its calls."""

    def __init__(self, jam_below: float = 0.0):
        self.jam_below, self.calls = jam_below, []

    def __call__(self, spec):
        self.calls.append(spec)
        p = spec["params"]
        value = sum((p[k] - TRUE[k]) ** 2 for k in TRUE)
        return {"number": spec["number"], "params": dict(p), "value": value, "distance": 2.0 * value,
                "teleports": 30 if p["tau"] < self.jam_below else 2, "vehicles": 900, "seconds": 1.0}


def test_the_check_runs_both_parameter_sets_on_its_own_seed_and_length():
    specs = check_specs(SETUP, {"default": DEFAULTS, "calibrated": TRUE}, 600.0, 1003)
    assert list(specs) == ["default", "calibrated"]
    for label, want in (("default", DEFAULTS), ("calibrated", TRUE)):
        s = specs[label]
        assert s["params"] == want and s["duration"] == 600.0 and s["seed"] == 1003
        assert s["objective"] == "moments" and s["scenario"] == "heckstrasse"  # the trials' comparison
    assert SETUP["trial"]["seed"] == 3 and SETUP["trial"]["duration"] == 150.0  # the trials' spec untouched
    # a setup.json (what calibrate writes: no "trial" spec) gives the same runs
    from experiments.calibration.search import SETUP_KEYS

    as_written = {k: SETUP["trial"].get(k) for k in SETUP_KEYS}
    assert check_specs(as_written, {"default": DEFAULTS, "calibrated": TRUE}, 600.0, 1003) == specs
    with pytest.raises(ValueError, match="has no 'recorded_moments': not a setup of calibrate"):
        check_specs({"scenario": "heckstrasse", "tables": {}, "recorded": {}}, {"default": DEFAULTS}, 600.0, 1003)


def test_a_calibration_that_does_better_and_does_not_jam_holds():
    res = run_check(SETUP, {"default": DEFAULTS, "calibrated": TRUE}, 600.0, 1003, Inline(), Jamming())
    assert res["runs"]["calibrated"]["value"] == 0.0 < res["runs"]["default"]["value"]
    ok, lines = verdict(res, "moments")
    assert ok and lines[-1].endswith("teleports 2 -> 2; holds")
    assert "check over 600 s (seed 1003): moments' squared residuals [se^2]" in lines[0] and "100 % lower" in lines[0]
    assert "realism distance" in lines[1]


def test_a_calibration_that_jams_or_does_worse_fails():
    jam = {**TRUE, "tau": 0.8}  # nearer the truth than the defaults, but jams
    ok, lines = verdict(run_check(SETUP, {"default": DEFAULTS, "calibrated": jam}, 600.0, 1003, Inline(),
                                  Jamming(jam_below=0.9)), "moments")
    assert not ok and "FAILED: the calibrated drivers jam: 30 vehicles teleported" in lines[-1] and "against 2" in lines[-1]
    assert "(p = 1.2e-07)" in lines[-1]
    worse = {**DEFAULTS, "tau": 2.0}
    ok, lines = verdict(run_check(SETUP, {"default": DEFAULTS, "calibrated": worse}, 600.0, 1003, Inline(),
                                  Jamming()), "distributions")
    assert not ok and "FAILED: the realism distance is not lower with the calibrated drivers than with the scenario's own" in lines[-1] and "% higher" in lines[0]
    assert len(lines) == 2  # the distributions' value is the realism distance: not said twice


def test_more_teleports_is_a_jam_only_beyond_their_poisson_noise():
    from experiments.calibration.check import JAM_ALPHA, jam_p

    assert jam_p(0, 0) == 1.0 and jam_p(5, 0) == 1.0
    assert jam_p(2, 3) == 0.5 and jam_p(0, 6) == 0.5 ** 6 and jam_p(0, 6) > JAM_ALPHA  # 6 of 6 could be chance
    assert jam_p(0, 7) < JAM_ALPHA  # 7 of 7 not (2^-7)
    assert jam_p(8, 32) < 1e-4  # Neuweiler's off-default answer over 7200 s (docs/guide/calibration.md)
    assert jam_p(10, 20) == pytest.approx(0.0494, abs=1e-4)  # scipy's exact binomial tail


def test_a_failed_run_fails_the_check():
    def broken(spec):
        return {"number": spec["number"], "params": spec["params"], "value": None, "error": "TraCIException: boom"}

    ok, lines = verdict(run_check(SETUP, {"default": DEFAULTS, "calibrated": TRUE}, 600.0, 1003, Inline(), broken),
                        "moments")
    assert not ok and lines == ["check over 600 s (seed 1003): FAILED: the run of the scenario's own drivers failed "
                                "(TraCIException: boom)"]


def test_the_check_resumes_from_its_file_and_reruns_what_changed(tmp_path):
    trial = Jamming()
    first = run_check(SETUP, {"default": DEFAULTS, "calibrated": TRUE}, 600.0, 1003, Inline(), trial, tmp_path)
    assert len(trial.calls) == 2 and json.loads((tmp_path / "check.json").read_text()) == first
    assert first["wall_s"] >= 0.0 and set(first) == {"duration", "seed", "runs", "wall_s"}
    again = run_check(SETUP, {"default": DEFAULTS, "calibrated": TRUE}, 600.0, 1003, Inline(), trial, tmp_path)
    assert len(trial.calls) == 2 and again == {**first, "wall_s": 0.0}  # nothing run again
    moved = {**TRUE, "tau": 1.31}  # another answer: only its run is made
    run_check(SETUP, {"default": DEFAULTS, "calibrated": moved}, 600.0, 1003, Inline(), trial, tmp_path)
    assert len(trial.calls) == 3 and trial.calls[-1]["params"] == moved
    longer = run_check(SETUP, {"default": DEFAULTS, "calibrated": moved}, 1200.0, 1003, Inline(), trial, tmp_path)
    assert len(trial.calls) == 5 and longer["duration"] == 1200.0
    (tmp_path / "check.json").write_text("{not json")  # a corrupt file is run again, not a crash
    run_check(SETUP, {"default": DEFAULTS, "calibrated": moved}, 1200.0, 1003, Inline(), trial, tmp_path)
    assert len(trial.calls) == 7


def test_a_failed_run_in_the_file_is_run_again(tmp_path):
    (tmp_path / "check.json").write_text(json.dumps(
        {"duration": 600.0, "seed": 1003, "runs": {"default": {"params": DEFAULTS, "duration": 600.0, "seed": 1003,
                                                               "value": None, "error": "x"}}}))
    trial = Jamming()
    run_check(SETUP, {"default": DEFAULTS, "calibrated": TRUE}, 600.0, 1003, Inline(), trial, tmp_path)
    assert len(trial.calls) == 2
