"""Closed-loop sweeps run on the executors (tests of the closed loop on Ray and of the multi-node cluster).

``run_marked`` is the episode job with a mark left at each start, so a test can count retries, and an
optional worker death; Ray workers cannot import this file: register it with
``ray.cloudpickle.register_pickle_by_value(closed_loop_runs)`` first.
"""

from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path

TINY_SWEEP = dict(cases=("a",), levels=("none",), policies=("blind", "oracle"), episodes=2, seed=5, warmup=15.0,
                  max_episode_seconds=25.0, log=lambda *a: None)  # Bendplatz: 4 episodes of about 1 s each


def run_marked(marks: str, dies: tuple[str, int] | None, job, hold: float = 0.0):
    """``run_episode_job(job)``, leaving a mark ``POLICY-SEED.N`` in ``marks`` at each start (N: the starts
    before; it holds the Ray node's id, on Ray, and the episode's file: :func:`running`); the first start of the
    episode ``dies`` = (policy, seed) kills its worker process instead (as a crash or an out-of-memory kill would).
    ``hold`` [s]: wait that long after the mark, so that a watcher who sees the mark without the episode's file
    knows the task is still running (else it may finish before a node removal lands)."""
    from experiments.closed_loop.jobs import policy_slug, run_episode_job

    name = f"{policy_slug(job.policy)}-{job.seed}"
    before = len(list(Path(marks).glob(name + ".*")))
    ray = sys.modules.get("ray")  # imported in a Ray worker, not in a pool's
    node = ray.get_runtime_context().get_node_id() if ray is not None and ray.is_initialized() else ""
    (Path(marks) / f"{name}.{before}").write_text(json.dumps([node, str(job.path)]))
    if dies is not None and (job.policy, job.seed) == tuple(dies) and before == 0:
        os._exit(1)
    if hold > 0.0:
        time.sleep(hold)
    return run_episode_job(job)


def starts(marks: Path) -> list[str]:
    """The marks of :func:`run_marked`, sorted (``oracle-6.1``: the second start of oracle's seed 6)."""
    return sorted(p.name for p in Path(marks).iterdir())


def running(marks: Path) -> tuple[int, list[str]]:
    """(episodes finished, Ray node ids of the episodes started and not finished) by the marks of
    :func:`run_marked`."""
    state = []
    for p in Path(marks).iterdir():
        try:
            state.append(json.loads(p.read_text()))
        except ValueError:  # being written
            pass
    done = {path for _, path in state if Path(path).is_file()}
    return len(done), [node for node, path in state if path not in done]


def episode_files(out: Path) -> dict[str, dict]:
    """Every episode file of the sweep in ``out`` without its CPU time (a measurement, not a result)."""
    files = {}
    for p in sorted((Path(out) / "episodes").rglob("*.json")):
        rec = json.loads(p.read_text(encoding="utf-8"))
        rec.pop("cpu_s")
        files[str(p.relative_to(out))] = rec
    return files


def without_command(path: Path) -> dict:
    """A result document without ``provenance.command`` (the one part that names how it was run)."""
    doc = json.loads(Path(path).read_text(encoding="utf-8"))
    doc["provenance"].pop("command")
    return doc
