"""``experiment stress``: generated bad flags are one line and exit code 2, before anything runs or is
written (issue 24's "Done when": closed-loop and render-episode have theirs in
``tests/ogrit_sim/commands/test_closed_loop_cli.py``)."""

from __future__ import annotations

import os

import pytest

from ogrit_sim.cli import main

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

PROPS = settings(max_examples=int(os.environ.get("HYPOTHESIS_EXAMPLES", 40)), deadline=None,
                 derandomize=not os.environ.get("HYPOTHESIS_EXAMPLES"),
                 suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])

_numbers = st.one_of(st.sampled_from(["nan", "inf", "-inf", "-1", "0", "1", "2", "12", "13", "1e400", "1e9", "",
                                      "x", "99999999999999999999", "0x10", "1.5"]),
                     st.floats(allow_nan=True, allow_infinity=True).map(repr),
                     st.integers(-(10 ** 12), 10 ** 12).map(str))
_names = st.one_of(st.sampled_from(["", ",", ",,", "fog", "parked,fog", "PARKED", "parked,,boxes", "ogrit,nope",
                                    "igp2", "atlantis", "x" * 300, "../heckstrasse", "bendplatz.toml"]),
                   st.text(min_size=1, max_size=30))
FLAGS = {"--levels": _numbers, "--max-egos": _numbers, "--duration": _numbers, "--warmup": _numbers,
         "--max-recordings": _numbers, "--jobs": _numbers, "--seed": _numbers, "--kinds": _names,
         "--models": _names, "--scenario": _names}


@PROPS
@given(data=st.data(), flag=st.sampled_from(sorted(FLAGS)))
def test_generated_stress_flags_never_trace_back(tmp_path, capsys, data, flag):
    value = data.draw(FLAGS[flag], label="value")
    # a second, certainly bad setting: a generated value that happens to be good must not start a run
    guard = ["--scenario", "atlantis"] if flag == "--models" else ["--models", "nope"]
    out = tmp_path / "s"
    try:
        rc = main(["experiment", "stress", "--out", str(out), "--quiet", *guard, f"{flag}={value}"])
    except SystemExit as e:  # pragma: no cover - main() returns argparse's exit code
        rc = e.code
    err = capsys.readouterr().err.strip()
    assert rc == 2 and len(err.splitlines()) == 1 and "Traceback" not in err, (flag, value, err)
    assert not out.exists()


@pytest.mark.parametrize("kwargs, words", [({"levels": 2.5}, "--levels must be an integer, got 2.5"),
                                           ({"levels": True}, "--levels must be an integer"),
                                           ({"jobs": 1.5}, "--jobs must be an integer, got 1.5")])
def test_run_stress_refuses_counts_that_are_no_integers(tmp_path, kwargs, words):
    """``levels=2.5`` passed the range check and started the extraction (issue 24)."""
    from experiments.stress.occluders import OccluderError
    from experiments.stress.runner import run_stress

    with pytest.raises(OccluderError, match=words):
        run_stress(tmp_path / "s", kinds=("parked",), models=("ogrit",), progress=False, **kwargs)
    assert not (tmp_path / "s").exists()
