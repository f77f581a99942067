"""``benchmarks/calibration_replay.py``: a finished moments fit replays from its stored trials without running
one; a fit whose floating point parts (a nudged solve, off the grid) is reported with the point it asks for."""

from __future__ import annotations

import json

import numpy as np
import pytest
from calibration_fakes import DEFAULTS, Inline, bit_sensitive_trial, linear_setup
from scripts import load_script


@pytest.fixture(scope="module")
def replay():
    return load_script("benchmarks/calibration_replay.py")


def _finished(folder):
    """A finished moments fit of the bit-sensitive simulator in ``folder``, with its setup.json."""
    from experiments.calibration.metamodel import fit
    from experiments.calibration.moments import NAMES
    from experiments.calibration.objective import PARAMETERS

    setup = linear_setup()
    trials, _ = fit(setup, folder, budget=60, executor=Inline(), trial_fn=bit_sensitive_trial,
                    on_trial=lambda *a: None, parameters=PARAMETERS, moment_names=NAMES)
    (folder / "setup.json").write_text(json.dumps({"scenario": "heckstrasse", "objective": "moments",
                                                   "recorded_moments": setup["recorded_moments"]}), encoding="utf-8")
    return trials


def test_a_finished_fit_replays_on_the_same_path(tmp_path, replay):
    trials = _finished(tmp_path)
    r = replay.replay(tmp_path, defaults=DEFAULTS)
    assert r["same_path"] and r["trials"] == len(trials) and r["final"] is not None


def test_a_fit_whose_floating_point_parts_is_found_with_the_point_it_asks_for(tmp_path, replay, monkeypatch, capsys):
    """Off the grid and with the solve a few ulps off, the replay asks at the first new centre for a point some
    1e-16 of an interval from the stored one; the script says so and exits 1."""
    from experiments.calibration import metamodel

    monkeypatch.setattr(metamodel, "on_grid", lambda x: np.asarray(x, float))  # the fit as it was before the grid
    _finished(tmp_path)
    assert replay.replay(tmp_path, defaults=DEFAULTS)["same_path"]  # the same machine: the same path
    solve = metamodel.solve

    def nudged(*a, **k):
        x = solve(*a, **k)
        for _ in range(3):
            x = np.nextafter(x, np.inf)
        return x

    monkeypatch.setattr(metamodel, "solve", nudged)  # another machine's last bits
    r = replay.replay(tmp_path, defaults=DEFAULTS)
    assert not r["same_path"] and r["nearest"] == 19 and 0 < r["distance"] < 1e-14  # round 1's centre
    monkeypatch.setattr(replay, "replay", lambda state: r)
    assert replay.main([str(tmp_path)]) == 1
    assert "trial 20" in capsys.readouterr().out


def test_a_folder_that_is_no_moments_calibration_is_a_one_line_error(tmp_path, replay, capsys):
    assert replay.main([str(tmp_path)]) == 2
    (tmp_path / "setup.json").write_text(json.dumps({"scenario": "heckstrasse", "objective": "distributions"}))
    assert replay.main([str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and "no calibration state folder" in err[0] and "only a moments fit replays" in err[1]
