"""``experiment closed-loop`` and ``render-episode``: every bad argument is one line and exit code 2,
before anything runs or is written (issue 24), also for generated flags (hypothesis)."""

from __future__ import annotations

import os
import re

import pytest

from ogrit_sim.cli import main

BAD_CLOSED_LOOP = [
    (["--levels", "sometimes"], "unknown occlusion level"),
    (["--levels", ","], "no occlusion level"),
    (["--policies", ","], "no policy"),
    (["--policies", "reckless"], "unknown policy"),
    (["--policies", "recognizer:ogrit@nan"], "[0, 1)"),
    (["--policies", "recognizer:ogrit@2"], "[0, 1)"),
    (["--policies", "recognizer:ogrit@-0.1"], "[0, 1)"),
    (["--policies", "recognizer:ogrit@high"], "not a number"),
    (["--policies", "recognizer:@0.4"], "name the model"),
    (["--policies", "recognizer:missing.json"], "does not exist"),
    (["--policies", "recognizer:nosuchmodel"], "not a registered model"),
    (["--policies", "recognizer:" + "x" * 290], "longer than"),
    (["--episodes", "1000000000"], "expected an integer in [1, 100000]"),
    (["--episodes", "0"], "expected an integer"),
    (["--episodes", "many"], "expected an integer"),
    (["--seed", "-1"], "seed"),
    (["--seed", "2147483640", "--episodes", "100"], "2**31"),
    (["--agents", "robots"], "unknown agents"),
    (["--cases", "zz"], "no closed-loop case 'zz'"),
    (["--scenarios", "rdb1"], "no closed-loop cases"),
    (["--scenarios", "atlantis"], "unknown scenario"),
    (["--max-seconds", "0"], "> 0"),
    (["--max-seconds", "nan"], "finite"),
    (["--max-seconds", "1e9"], "at most 600"),
    (["--recordings", "nowhere"], "--recordings is for --agents replay"),
    (["--agents", "replay", "--recordings", "nowhere"], "not a folder"),
    (["--executor", "cluster"], "invalid choice"),
    # these three ran the whole sweep: a missing --models-dir trained quick models instead, ',' meant all cases
    (["--models-dir", "/nonexistent/models"], "--models-dir /nonexistent/models: not a folder"),
    (["--models-dir", __file__], "not a folder"),
    (["--cases", ","], "no case given"),
]


def _one_line_exit_2(capsys, argv, words):
    rc = main(argv)
    err = capsys.readouterr().err.strip()
    assert rc == 2, (argv, err)
    assert len(err.splitlines()) == 1, err
    assert words in err, (words, err)
    assert "Traceback" not in err


@pytest.mark.parametrize("flags, words", BAD_CLOSED_LOOP)
def test_bad_closed_loop_flags_are_one_line(tmp_path, capsys, flags, words):
    out = tmp_path / "out"
    _one_line_exit_2(capsys, ["experiment", "closed-loop", "--out", str(out), "--quiet", *flags], words)
    assert not out.exists()  # nothing written


BAD_RENDER = [
    (["--max-seconds", "0"], "> 0"), (["--max-seconds", "-5"], "> 0"), (["--max-seconds", "inf"], "finite"),
    (["--seed", "-1"], "seed"), (["--policy", "reckless"], "unknown policy"),
    (["--policy", "recognizer:ogrit"], "needs a model"), (["--policy", "recognizer:ogrit@3"], "[0, 1)"),
    (["--case", "zz"], "no closed-loop case"), (["--model", "missing.json"], "does not exist"),
]


@pytest.mark.parametrize("flags, words", BAD_RENDER)
def test_bad_render_episode_flags_are_one_line(tmp_path, capsys, flags, words):
    out = tmp_path / "e.gif"
    _one_line_exit_2(capsys, ["render-episode", "bendplatz", "--out", str(out), *flags], words)
    assert not out.exists()


def test_render_episode_refuses_what_it_cannot_write_before_running(tmp_path, capsys):
    _one_line_exit_2(capsys, ["render-episode", "bendplatz", "--out", str(tmp_path / "e.png")], "give a .gif")
    (tmp_path / "d.gif").mkdir()
    _one_line_exit_2(capsys, ["render-episode", "bendplatz", "--out", str(tmp_path / "d.gif")], "is a folder")
    # a scenario whose ego has no road that must yield: one line (it was a traceback)
    _one_line_exit_2(capsys, ["render-episode", "rdb1", "--out", str(tmp_path / "r.gif")], "no minor route")


def test_an_output_folder_that_takes_no_files_is_refused_before_the_episode_runs(tmp_path, capsys, monkeypatch):
    """The mode bits can say "writable" where no file can be made (root, a read-only mount, /proc): the
    episode ran to its end and failed writing, with matplotlib's warning as extra lines (issue 24)."""
    import errno
    import tempfile

    def refuse(*a, **k):
        raise OSError(errno.EROFS, "Read-only file system")

    monkeypatch.setattr(tempfile, "TemporaryFile", refuse)
    out = tmp_path / "e.gif"
    _one_line_exit_2(capsys, ["render-episode", "bendplatz", "--out", str(out)],
                     f"cannot write into folder {tmp_path} (Read-only file system)")
    assert not out.exists()


@pytest.mark.skipif(not os.path.isdir("/proc/self"), reason="needs Linux's /proc")
def test_proc_is_no_output_folder(capsys):
    _one_line_exit_2(capsys, ["render-episode", "bendplatz", "--out", "/proc/e.gif"], "cannot write into folder /proc")


hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

PROPS = settings(max_examples=int(os.environ.get("HYPOTHESIS_EXAMPLES", 60)), deadline=None,
                 derandomize=not os.environ.get("HYPOTHESIS_EXAMPLES"),
                 suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])

_numbers = st.one_of(st.sampled_from(["nan", "inf", "-inf", "-1", "0", "1e400", "2", "-0.1", "", "x", "1e9"]),
                     st.floats(allow_nan=True, allow_infinity=True).map(repr))
_policy = st.one_of(
    st.sampled_from(["", ",", "reckless", "recognizer:", "recognizer:@0.4", "oracle_visible,", "BLIND"]),
    st.builds(lambda m, t: f"recognizer:{m}@{t}", st.sampled_from(["ogrit", "nosuch", "a b", "m.json", "x" * 200]),
              _numbers),
    st.text(min_size=1, max_size=40))


@PROPS
@given(flag=st.sampled_from(["--episodes", "--max-seconds", "--seed", "--warmup", "--jobs"]), value=_numbers)
def test_generated_closed_loop_numbers_never_trace_back(tmp_path, capsys, flag, value):
    out = tmp_path / "h"
    rc = _run_bad(["experiment", "closed-loop", "--out", str(out), "--quiet", "--episodes", "1",
                   "--policies", "reckless", flag, value])  # a bad policy as well: nothing may run
    err = capsys.readouterr().err.strip()
    assert rc == 2 and len(err.splitlines()) == 1 and "Traceback" not in err, (flag, value, err)
    assert not out.exists()


@PROPS
@given(policies=_policy, levels=st.sampled_from(["", ",", "none,sometimes", "FULL", "full,,x"]))
def test_generated_closed_loop_policies_and_levels_never_trace_back(tmp_path, capsys, policies, levels):
    out = tmp_path / "h"
    rc = _run_bad(["experiment", "closed-loop", "--out", str(out), "--quiet", "--policies", policies,
                   "--levels", levels])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and len(err.splitlines()) == 1 and "Traceback" not in err, (policies, levels, err)
    assert not out.exists()


@PROPS
@given(flag=st.sampled_from(["--max-seconds", "--seed", "--policy", "--occlusion", "--case"]),
       value=st.one_of(_numbers, _policy))
def test_generated_render_episode_flags_never_trace_back(tmp_path, capsys, flag, value):
    out = tmp_path / "e.png"  # a bad suffix too: nothing may run
    rc = _run_bad(["render-episode", "bendplatz", "--out", str(out), flag, value])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and len(err.splitlines()) == 1 and "Traceback" not in err, (flag, value, err)
    assert not out.exists()


def _run_bad(argv):
    try:
        return main(argv)
    except SystemExit as e:  # pragma: no cover - main() returns argparse's exit code
        return e.code


@pytest.mark.parametrize("kwargs, words", [
    ({"warmup": -1}, "warmup must be a finite number of seconds in [0, 3600], got -1"),
    ({"warmup": float("nan")}, "warmup must be"), ({"max_episode_seconds": float("nan")}, "max_episode_seconds must be"),
    ({"max_episode_seconds": 0}, "in (0, 600]"), ({"max_episode_seconds": "40"}, "got '40'"),
])
def test_run_closed_loop_checks_its_seconds_before_making_the_folder(tmp_path, kwargs, words):
    """The API made OUT and failed inside the first episode (the CLI checks these while parsing; issue 24)."""
    from experiments.closed_loop import ClosedLoopError, run_closed_loop

    with pytest.raises(ClosedLoopError, match=re.escape(words)):
        run_closed_loop(tmp_path / "cl", policies=("blind",), episodes=1, log=lambda *a: None, **kwargs)
    assert not (tmp_path / "cl").exists()
