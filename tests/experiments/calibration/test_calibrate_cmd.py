"""``ogrit-sim calibrate``: the counted demand of a known recording, the overlay round trip, resuming a killed
run, recovery moving the right way on a tiny budget, and bad input as one line with exit code 2."""

from __future__ import annotations

import json

import pytest

pytest.importorskip("optuna")

from ogrit_sim.cli import main  # noqa: E402

TRUTH = ('scenario = "heckstrasse"\n[drivers]\nspeed_factor_mean = 0.75\nspeed_factor_dev = 0.05\n'
         '[turning.e0]\n0 = 0.7\n1 = 0.3\n')


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """A user's folder: 15 min of Heckstrasse driven by known, slow drivers, e0's split 0.7 / 0.3."""
    d = tmp_path_factory.mktemp("cal")
    (d / "truth.toml").write_text(TRUTH)
    assert main(["simulate", "heckstrasse", "--duration", "900", "--seed", "5", "--out", str(d / "rec" / "heckstrasse"),
                 "--overlay", str(d / "truth.toml"), "--no-parked", "--quiet"]) == 0
    return d


def _calibrate(d, out, budget, *extra):
    return main(["calibrate", "heckstrasse", "--recordings", str(d / "rec"), "--out", str(out), "--budget", str(budget),
                 "--duration", "150", "--jobs", "2", "--seed", "3", "--quiet", *extra])


@pytest.mark.sumo
@pytest.mark.slow
def test_counts_resume_and_recovery_direction(recorded, tmp_path, capsys):
    from experiments.calibration.counts import count
    from experiments.calibration.objective import PARAMETERS, run_trial
    from experiments.realism.recorded import recordings
    from recognizer.scenario import apply_overlay, load_scenario, read_overlay

    base = load_scenario("heckstrasse")
    counted = count(base, list(recordings(recorded / "rec", base)))
    assert counted.turning["e0"][0] == pytest.approx(0.7, abs=0.1)
    assert sum(counted.entry_rates.values()) == pytest.approx(base.demand.rate_veh_h, rel=0.2)
    assert counted.car_length == pytest.approx(4.5, abs=0.1)

    out = tmp_path / "calibrated.toml"
    assert _calibrate(recorded, out, 4, "--objective", "distributions") == 0
    state = tmp_path / "calibrated.calibration"
    first = {p.name: p.read_text() for p in (state / "trials").glob("*.json")}
    assert sorted(first) == [f"{i:05d}.json" for i in range(4)]
    # a resumed run keeps the finished trials and only runs the missing ones
    assert _calibrate(recorded, out, 10, "--objective", "distributions") == 0
    after = {p.name: p.read_text() for p in (state / "trials").glob("*.json")}
    assert len(after) == 10 and all(after[k] == v for k, v in first.items())
    history = json.loads((state / "history.json").read_text())["trials"]
    assert [h["number"] for h in history] == list(range(10)) and history[0]["params"]["speed_factor_mean"] == 1.0
    capsys.readouterr()

    # the objective points at the truth: the known drivers score better than the scenario's own
    setup = json.loads((state / "setup.json").read_text())
    truth = apply_overlay(base, read_overlay(recorded / "truth.toml"))
    spec = {"scenario": "heckstrasse", "seed": 3, "duration": 150.0, "tables": setup["tables"],
            "recorded": setup["recorded"], "number": -1,
            "params": {p.name: getattr(truth.drivers, p.name) for p in PARAMETERS}}
    assert run_trial(spec)["value"] < 0.7 * history[0]["value"]

    # recovery moves the right way: the search lowers the distance (parameter by parameter recovery needs the
    # benchmark's budget: benchmarks/calibration_recovery.py)
    cal = apply_overlay(base, read_overlay(out))
    best = min(h["value"] for h in history)
    assert best < history[0]["value"]
    assert out.read_text().splitlines()[3] == "# objective: distributions"
    assert "realism distance" in out.read_text().splitlines()[4] and f"-> {best:.4f} calibrated" in out.read_text()
    assert cal.turning and dict(cal.turning)["e0"][0] == pytest.approx(counted.turning["e0"][0], abs=1e-3)
    assert main(["simulate", "heckstrasse", "--duration", "5", "--seed", "1", "--out", str(tmp_path / "sim"),
                 "--overlay", str(out), "--quiet"]) == 0

    # another setup in the same state folder is refused
    code = _calibrate(recorded, out, 10, "--objective", "distributions", "--seed", "4")
    assert code == 2 and "holds a calibration with another seed" in capsys.readouterr().err
    code = _calibrate(recorded, out, 10)  # the default objective, moments
    assert code == 2 and "holds a calibration with another sampler" in capsys.readouterr().err


@pytest.mark.sumo
@pytest.mark.slow
def test_the_moments_fit_resumes_to_the_same_answer_and_moves_toward_the_truth(recorded, tmp_path, capsys):
    """The default objective: a killed fit (budget 12 stops it inside its first round) resumed to 39 trials (two
    rounds of 19 and the answer) gives the trials and overlay of an uninterrupted one; its answer is the last
    trial, moved from the scenario's speed factor (1.0) toward the recording's (0.75), which the free speeds see."""
    from recognizer.scenario import apply_overlay, load_scenario, read_overlay

    a, b = tmp_path / "a.toml", tmp_path / "b.toml"
    assert _calibrate(recorded, a, 12) == 0
    first = {p.name: p.read_text() for p in (tmp_path / "a.calibration" / "trials").glob("*.json")}
    assert len(first) == 12
    assert _calibrate(recorded, a, 39) == 0
    assert _calibrate(recorded, b, 39) == 0
    ta = {p.name: json.loads(p.read_text())["params"] for p in (tmp_path / "a.calibration" / "trials").glob("*.json")}
    tb = {p.name: json.loads(p.read_text())["params"] for p in (tmp_path / "b.calibration" / "trials").glob("*.json")}
    assert len(ta) == 39 and ta == tb
    assert all((tmp_path / "a.calibration" / "trials" / k).read_text() == v for k, v in first.items())
    history = json.loads((tmp_path / "a.calibration" / "history.json").read_text())
    answer = history["answer"]
    assert answer in (0, 19, 38) and history["trials"][0]["params"]["speed_factor_mean"] == 1.0  # a centre
    body = lambda p: [ln for ln in p.read_text().splitlines() if not ln.startswith("# command")]  # noqa: E731
    assert body(a) == body(b)
    cal = apply_overlay(load_scenario("heckstrasse"), read_overlay(a))
    assert cal.drivers.speed_factor_mean == pytest.approx(ta[f"{answer:05d}.json"]["speed_factor_mean"], abs=1e-4)
    assert abs(cal.drivers.speed_factor_mean - 0.75) < 0.5 * abs(1.0 - 0.75)
    assert "# objective: moments" in a.read_text()
    # the check: both drivers once more on 4 x 150 s with seed 3 + 1000, its verdict the header's last line
    check = json.loads((tmp_path / "a.calibration" / "check.json").read_text())
    assert (check["duration"], check["seed"]) == (600.0, 1003) and sorted(check["runs"]) == ["calibrated", "default"]
    assert check["runs"]["calibrated"]["params"] == ta[f"{answer:05d}.json"]
    verdict = [ln for ln in a.read_text().splitlines() if ln.startswith("# check over 600 s (seed 1003): teleports")]
    assert len(verdict) == 1 and (verdict[0].endswith("; holds") or "FAILED" in verdict[0])
    capsys.readouterr()


@pytest.mark.sumo
def test_an_answer_that_is_the_scenarios_own_drivers_has_nothing_to_check(recorded, tmp_path, capsys):
    out = tmp_path / "one.toml"
    assert _calibrate(recorded, out, 1) == 0  # one trial: the scenario's own drivers
    text = capsys.readouterr()
    line = "check over 600 s: none, the answer is the scenario's own drivers (trial 1)"
    assert line in text.out and f"# {line}" in out.read_text() and "check in" not in text.out
    assert not (tmp_path / "one.calibration" / "check.json").exists()


def _err(capsys, argv):
    code = main(argv)
    err = capsys.readouterr().err.strip()
    return code, err


@pytest.mark.sumo
def test_bad_input_is_one_line_exit_2(recorded, tmp_path, capsys):
    out = tmp_path / "c.toml"
    base = ["calibrate", "heckstrasse", "--out", str(out), "--quiet"]
    cases = [
        (base + ["--recordings", str(recorded / "rec"), "--budget", "0"], "expected an integer >= 1"),
        (base + ["--budget", "2"], "calibrate needs --recordings"),
        (base + ["--recordings", str(recorded / "rec"), "--sampler", "tpe"], "--objective moments fits by"),
        (base + ["--recordings", str(tmp_path / "none")], "no such folder"),
        (["calibrate", "bendplatz", "--out", str(out), "--recordings", str(recorded / "rec" / "heckstrasse")],
         "does not match scenario bendplatz"),
    ]
    cases += [(base + ["--recordings", str(recorded / "rec"), "--seed", "5", "--check-seed", "5"],
               "--check-seed 5 is the trials' seed"),
              (base + ["--recordings", str(recorded / "rec"), "--check-duration", "-1"],
               "expected a number of seconds 0 <= S")]
    bad = tmp_path / "bad.toml"
    bad.write_text('scenario = "heckstrasse"\n[drivers]\nreaction = 1\n')
    cases.append((base + ["--recordings", str(recorded / "rec"), "--overlay", str(bad)], "drivers.reaction': unknown key"))
    for argv, msg in cases:
        code, err = _err(capsys, argv)
        assert code == 2 and msg in err and len(err.splitlines()) == 1, (argv, err)
    assert not out.exists()


@pytest.mark.sumo
def test_too_few_tracks_says_how_many_are_needed(tmp_path, capsys):
    rec = tmp_path / "rec"
    assert main(["simulate", "heckstrasse", "--duration", "40", "--seed", "1", "--out", str(rec / "heckstrasse"),
                 "--quiet"]) == 0
    code, err = _err(capsys, ["calibrate", "heckstrasse", "--recordings", str(rec), "--out", str(tmp_path / "c.toml"),
                              "--quiet"])
    assert code == 2 and "at least 50 are needed" in err and len(err.splitlines()) == 1
    assert not (tmp_path / "c.toml").exists() and not (tmp_path / "c.calibration").exists()
