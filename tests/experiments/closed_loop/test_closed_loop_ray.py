"""The closed loop on Ray (a local instance on loopback): the local pool's ``closed_loop.json``, episode files
and figures; an episode whose worker process died is retried; a rerun computes nothing."""

from __future__ import annotations

import functools
import json

import closed_loop_runs
import pytest
from closed_loop_runs import TINY_SWEEP, episode_files, run_marked, starts, without_command

pytestmark = [pytest.mark.sumo, pytest.mark.slow]


def test_the_closed_loop_on_ray_writes_the_local_pools_files_retries_a_dead_worker_and_resumes(tmp_path, monkeypatch):
    ray = pytest.importorskip("ray")
    import experiments.closed_loop.jobs as jobs
    from experiments.closed_loop import run_closed_loop
    from experiments.executors import local_ray_options

    assert not ray.is_initialized()
    local, dist, marks = tmp_path / "local", tmp_path / "ray", tmp_path / "marks"
    run_closed_loop(local, executor="local", jobs=1, **TINY_SWEEP)  # inline; jobs=2 gives the same: test_closed_loop
    marks.mkdir()
    monkeypatch.setattr(jobs, "run_episode_job", functools.partial(run_marked, str(marks), ("oracle", 6)))
    ray.init(**local_ray_options(2), include_dashboard=False, log_to_driver=False)
    try:
        ray.cloudpickle.register_pickle_by_value(closed_loop_runs)  # Ray workers cannot import tests/helpers
        run_closed_loop(dist, executor="ray", jobs=2, **TINY_SWEEP)
        assert starts(marks) == ["blind-5.0", "blind-6.0", "oracle-5.0", "oracle-6.0", "oracle-6.1"]  # one retry
        kept = {p: p.stat().st_mtime_ns for p in (dist / "episodes").rglob("*.json")}
        again = run_closed_loop(dist, executor="ray", jobs=2, **TINY_SWEEP)  # resumed: nothing to compute
        assert starts(marks) == ["blind-5.0", "blind-6.0", "oracle-5.0", "oracle-6.0", "oracle-6.1"]
        assert len(kept) == 4 and all(p.stat().st_mtime_ns == t for p, t in kept.items())
        assert again["rows"] == json.loads((local / "closed_loop.json").read_text())["rows"]
    finally:
        ray.shutdown()
    assert without_command(local / "closed_loop.json") == without_command(dist / "closed_loop.json")
    assert episode_files(local) == episode_files(dist)
    figures = sorted(p.name for p in local.glob("*.png"))
    assert figures and figures == sorted(p.name for p in dist.glob("*.png"))
    assert all((local / f).read_bytes() == (dist / f).read_bytes() for f in figures)
