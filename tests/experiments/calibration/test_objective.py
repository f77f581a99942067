"""The calibration's distance: scaled Wasserstein-1 of known distributions; the clipping factor."""

from __future__ import annotations

import math

import numpy as np
import pytest

from experiments.calibration.counts import clipped_std_factor
from experiments.calibration.objective import MISSING_PENALTY, OBJECTIVE_STATS, PARAMETERS, distance, profile


def _values(rng, shift=0.0, scale=1.0, n=20000):
    return {name: rng.normal(shift, scale, n) for name in OBJECTIVE_STATS}


def test_identical_samples_are_at_distance_zero():
    v = _values(np.random.default_rng(0))
    total, parts = distance(profile(v), profile(v))
    assert total == 0.0 and set(parts) == set(OBJECTIVE_STATS)


def test_a_shift_of_one_std_costs_one_per_statistic():
    rng = np.random.default_rng(1)
    rec, sim = profile(_values(rng, 0.0, 2.0)), profile(_values(rng, 1.0, 2.0))
    total, parts = distance(sim, rec)
    # W1 of two normals of equal spread is the shift (1.0), scaled by the recorded std (2.0)
    assert all(p == pytest.approx(0.5, abs=0.03) for p in parts.values())
    assert total == pytest.approx(0.5 * len(OBJECTIVE_STATS), rel=0.05)


def test_a_statistic_missing_on_one_side_is_penalised():
    rng = np.random.default_rng(2)
    v = _values(rng)
    empty = dict(v, stop_duration=np.zeros(0))
    total, parts = distance(profile(empty), profile(v))
    assert parts["stop_duration"] == MISSING_PENALTY and total == pytest.approx(MISSING_PENALTY)
    assert distance(profile(empty), profile(empty))[0] == 0.0


def test_clipped_normal_std_factor():
    rng = np.random.default_rng(3)
    z = np.clip(rng.normal(size=400000), -5 / 3, 5 / 3)
    assert clipped_std_factor(5 / 3) == pytest.approx(z.std(), abs=0.003)
    assert clipped_std_factor(50.0) == pytest.approx(1.0)


def test_parameters_are_driver_keys_with_their_defaults_inside():
    from recognizer.scenario import DriverConfig

    d = DriverConfig()
    for p in PARAMETERS:
        assert p.low < getattr(d, p.name) < p.high or (p.name == "speed_factor_dev" and p.low <= d.speed_factor_dev)
        assert math.isfinite(p.low) and p.low >= 0
