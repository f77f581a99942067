"""The moments of the calibration and the metamodel fit on known numbers (no SUMO)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from calibration_fakes import TRUE, Inline, bit_sensitive_trial, linear_setup, linear_trial

from experiments.calibration.metamodel import design, regress, solve
from experiments.calibration.moments import (MIN_SAMPLES, MISSING, MOMENTS, NAMES, block_bootstrap_se, identifiability,
                                             measure_moments, residuals)


def test_every_fitted_parameter_has_one_moment():
    from experiments.calibration.objective import PARAMETERS

    assert sorted(m.parameter for m in MOMENTS) == sorted(p.name for p in PARAMETERS)
    assert len(set(NAMES)) == len(NAMES)


def test_the_block_bootstrap_gives_the_standard_error_of_a_mean_and_of_a_median():
    rng = np.random.default_rng(0)
    v = rng.normal(5.0, 2.0, 4000)
    se_mean = block_bootstrap_se(v, np.mean)
    assert se_mean == pytest.approx(2.0 / math.sqrt(4000), rel=0.25)
    # the median's: sqrt(pi / 2) times the mean's for a normal sample
    assert block_bootstrap_se(v, np.median) == pytest.approx(math.sqrt(math.pi / 2) * 2.0 / math.sqrt(4000), rel=0.3)
    assert block_bootstrap_se(v, np.mean) == se_mean  # seeded
    assert math.isnan(block_bootstrap_se(v[:1], np.mean))


def test_correlated_samples_get_the_error_of_their_blocks_not_of_their_count():
    """A queue's standstill gaps repeat one value for many samples: 20 queues of 300 samples each hold 20
    values' worth of information, not 6000 (a jackknife of the median would say ~0 here)."""
    rng = np.random.default_rng(1)
    v = np.repeat(rng.normal(2.0, 0.5, 20), 300)
    se = block_bootstrap_se(v, np.median)
    assert se > 0.5 / math.sqrt(20) * 0.6  # near the 20 values' error, far above 6000 samples' (0.006)


def test_moments_are_read_from_the_samples_in_the_speed_factors_units():
    rng = np.random.default_rng(2)
    values = {"free_speed": 13.89 * rng.normal(0.9, 0.05, 300), "launch_accel": rng.normal(1.9, 0.3, 50),
              "stop_approach_decel": -rng.normal(2.0, 0.4, 50), "following_headway_s": rng.normal(1.6, 0.4, 500),
              "standstill_gap_m": rng.normal(2.2, 0.3, 200), "turn_max_lat_acc": rng.normal(2.5, 0.4, 100),
              "stop_duration": np.full(5, 10.0)}
    m = measure_moments(values, 13.89)
    assert m["free_speed"]["value"] == pytest.approx(0.9, abs=0.01)
    assert m["free_speed_sd"]["value"] == pytest.approx(0.05, abs=0.01)
    assert m["approach"]["value"] == pytest.approx(2.0, abs=0.15)  # braking, positive
    assert m["wait"] == {"value": None, "se": None, "n": 5} and 5 < MIN_SAMPLES
    assert all(m[k]["se"] > 0 for k in NAMES if m[k]["value"] is not None)
    with pytest.raises(ValueError, match="speed limit"):
        measure_moments(values, float("nan"))


def test_a_residual_is_the_difference_in_both_sides_standard_errors():
    rec = {k: {"value": 1.0, "se": 0.3, "n": 100} for k in NAMES}
    rec["wait"] = {"value": None, "se": None, "n": 3}  # the recordings lack it: nothing to match
    sim = {k: {"value": 1.5, "se": 0.4, "n": 100} for k in NAMES}
    sim["turn"] = {"value": None, "se": None, "n": 2}  # the trial lacks it
    r = dict(zip(NAMES, residuals(sim, rec)))
    assert r["headway"] == pytest.approx(0.5 / 0.5) and r["wait"] == 0.0 and r["turn"] == MISSING


def test_the_regression_recovers_a_linear_map_and_the_solve_inverts_it():
    lo, hi = np.array([0.0, 0.0, 0.0]), np.array([2.0, 2.0, 2.0])
    centre = np.array([1.0, 1.0, 1.0])
    x = design(centre, np.array([0.5, 0.5, 0.5]), lo, hi, 19, seed=0)
    assert np.array_equal(x[0], centre) and np.all((x >= lo) & (x <= hi))
    assert np.array_equal(x, design(centre, np.array([0.5, 0.5, 0.5]), lo, hi, 19, seed=0))  # seeded
    B = np.array([[2.0, 0.0, 0.0], [0.5, 1.0, 0.0]])  # two moments; the third parameter moves neither
    y = (x - centre) @ B.T + np.array([3.0, 1.0])
    y[4, 1] = np.nan  # a trial that lacks a moment is left out of that moment's regression only
    a, b = regress(x, y, centre)
    assert a == pytest.approx([3.0, 1.0]) and b == pytest.approx(B)
    target = np.array([3.4, 1.3])  # reached at x = (1.2, 1.2, *)
    se = np.array([0.01, 0.01])
    got = solve(a, b, target, se, centre, lo, hi, prior=centre)
    assert got[:2] == pytest.approx([1.2, 1.2], abs=1e-3)
    assert got[2] == pytest.approx(1.0)  # unidentified: stays at the prior
    # the bounds hold: a target beyond them ends on them
    assert solve(a, b, np.array([30.0, 1.0]), se, centre, lo, hi, prior=centre)[0] == pytest.approx(2.0)


def test_identifiability_is_a_steps_effect_in_standard_errors():
    J = np.array([[4.0, 0.0], [3.0, 0.1]])  # [se per unit]
    assert identifiability(J, np.array([0.1, 0.1])) == pytest.approx([0.5, 0.01])


def test_the_metamodel_fit_finds_the_parameters_of_a_linear_simulator_and_resumes(tmp_path):
    """Three rounds of 19 trials and the answer: a linear 'simulator' is inverted to within 1 % of each interval
    (the ridge's pull toward the defaults: the prior costs 4 se an interval, the moments' error is 0.01); a
    rerun reads every trial and gives the same answer."""
    from experiments.calibration.metamodel import fit
    from experiments.calibration.moments import NAMES
    from experiments.calibration.objective import PARAMETERS

    setup = linear_setup()
    seen = []
    trials, answer = fit(setup, tmp_path, budget=60, executor=Inline(), trial_fn=linear_trial,
                         on_trial=lambda t, ts: seen.append(t.number), parameters=PARAMETERS, moment_names=NAMES)
    # 3 rounds of a centre and 18 new design points, and the final centre: 58 trials, fewer when a new centre
    # rounds onto a point already run (this exact simulator's last two centres do); no point is run twice
    points = [tuple(t.params.values()) for t in trials]
    assert 54 <= len(trials) <= 58 and len(set(points)) == len(points) and seen == list(range(len(trials)))
    assert answer is not None
    for p in PARAMETERS:
        assert answer.params[p.name] == pytest.approx(TRUE[p.name], abs=0.01 * (p.high - p.low)), p.name
    again, answer2 = fit(setup, tmp_path, budget=60, executor=Inline(), trial_fn=linear_trial,
                         on_trial=lambda t, ts: pytest.fail("a finished trial was run again"), parameters=PARAMETERS,
                         moment_names=NAMES)
    assert answer2.number == answer.number and len(again) == len(trials)


def test_the_fits_path_does_not_depend_on_the_last_bits_of_its_least_squares(tmp_path, monkeypatch):
    """Every trial lies on the grid of DECIMALS decimals, so a solve that differs in its last bits (another
    machine's BLAS kernel: measured 1.4e-15 of an interval) runs the same trials and gives the same answer with
    a simulator whose runs depend on every bit; unrounded, the two fits part at the first new centre."""
    from experiments.calibration import metamodel
    from experiments.calibration.moments import NAMES
    from experiments.calibration.objective import PARAMETERS

    setup = linear_setup()
    solve = metamodel.solve

    def runs(folder, ulps):
        def nudged(*a, **k):  # the same solve, a few ulps off (another machine's floating point)
            x = solve(*a, **k)
            for _ in range(ulps):
                x = np.nextafter(x, np.inf)
            return x

        monkeypatch.setattr(metamodel, "solve", nudged)
        trials, answer = metamodel.fit(setup, folder, budget=60, executor=Inline(), trial_fn=bit_sensitive_trial,
                                       on_trial=lambda t, ts: None, parameters=PARAMETERS, moment_names=NAMES)
        return [tuple(t.params.values()) for t in trials], answer

    here, answer = runs(tmp_path / "a", 0)
    there, answer2 = runs(tmp_path / "b", 3)
    assert len(here) == 58 and here == there and answer.params == answer2.params
    for point in here:  # on the grid: what the overlay writes is what was run
        assert all(v == round(v, metamodel.DECIMALS) for v in point)
    monkeypatch.setattr(metamodel, "on_grid", lambda x: np.asarray(x, float))  # without the grid: another path
    assert runs(tmp_path / "c", 0)[0] != runs(tmp_path / "d", 3)[0]


def test_a_moments_calibration_from_before_the_grid_is_not_resumed(tmp_path):
    """A state folder whose setup lacks ``param_decimals`` (trials off the grid) is refused with a one-line
    error, not resumed into trials that no longer match."""
    import json

    from experiments.calibration.search import CalibrationStateError, SETUP_KEYS, check_setup

    setup = {k: None for k in SETUP_KEYS} | {"objective": "moments", "param_decimals": 4}
    old = {k: v for k, v in setup.items() if k != "param_decimals"}
    (tmp_path / "setup.json").write_text(json.dumps(old), encoding="utf-8")
    with pytest.raises(CalibrationStateError, match="another param_decimals"):
        check_setup(tmp_path, setup)
