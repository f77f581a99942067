"""``ogrit-sim demo``: the whole pipeline in a few minutes on a laptop.

Simulates the four default scenarios (heckstrasse, bendplatz, frankenburg,
neuweiler) with SUMO, extracts samples, trains the paper's five models (OGRIT, OGRIT-Oracle,
GRIT, the LSTM and IGP2, which learns nothing) with the paper's hyper-parameter selection,
evaluates them on the test recordings and writes one ``metrics.json`` per scenario,
``true_goal_prob.png/.svg`` and ``report.md`` under ``out``. To fit in minutes it shortens the data (said in the report): at most
:data:`DEMO_RECORDINGS` recordings per split part, :data:`DEMO_DURATION` seconds of
traffic each (the paper's recordings last about 20 minutes); the sampling protocol
itself is the paper's (every vehicle is the ego, :data:`DEMO_EGOS` = None; set it to
subsample egos on a slow machine). Everything is cached under ``out/cache``: an
interrupted demo resumes where it stopped, and a rerun of a finished one reuses its samples and
trained models (:mod:`experiments.evaluation.model_cache`).
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from experiments.data import Traffic
from experiments.data import ExtractionConfig
from experiments.registry import register_experiment
from experiments.config import WITHIN_SCENARIOS, RunConfig, default_models
from experiments.runners.common import run_within

DEMO_DURATION = 300.0  # [s] of traffic per recording
DEMO_WARMUP = 20.0  # [s] to fill the network first
DEMO_EGOS: int | None = None  # egos per sample time (None: every vehicle, the paper's protocol)
DEMO_RECORDINGS = 2  # per split part
DEMO_IGP2_QUERIES = 500  # IGP2 on a seeded subset of at most this many test queries per scenario (its planning
# costs ~10-30 ms per query: all of Neuweiler's ~4800 would double the demo's time)


def demo_config(out: str | Path, *, n_jobs: int = 2, seed: int = 0, progress: bool = True,
                command: str = "ogrit-sim demo", log=print, executor: str = "local",
                ray_address: str | None = None) -> RunConfig:
    """The demo's shortened within-dataset run (see the module docstring); ``executor``
    "local" or "ray" (see :mod:`experiments.executors`) gives the same files."""
    return RunConfig(
        out=Path(out),
        traffic=Traffic("simulated", None, DEMO_DURATION, DEMO_WARMUP, seed),
        extraction=ExtractionConfig(max_egos_per_step=DEMO_EGOS, seed=seed),
        n_jobs=n_jobs, executor=executor, ray_address=ray_address, max_recordings=DEMO_RECORDINGS,
        models=default_models(), scenarios=WITHIN_SCENARIOS, max_context_queries=DEMO_IGP2_QUERIES,
        progress=progress, command=command, log=log)


def run_demo(out: str | Path = "ogrit-demo", *, n_jobs: int = 2, seed: int = 0, progress: bool = True,
             command: str = "ogrit-sim demo", log=print, executor: str = "local",
             ray_address: str | None = None) -> dict[str, Any]:
    """Run the demo; returns the within summary plus ``seconds`` (wall time)."""
    t0 = time.perf_counter()
    cfg = demo_config(out, n_jobs=n_jobs, seed=seed, progress=progress, command=command, log=log,
                      executor=executor, ray_address=ray_address)
    egos = "every vehicle as ego" if DEMO_EGOS is None else f"<= {DEMO_EGOS} egos per second"
    log(f"ogrit-sim demo: {', '.join(cfg.scenarios)}; <= {cfg.max_recordings} simulated recording(s) of "
        f"{DEMO_DURATION:g} s per split part, {egos}; output in {cfg.out}")
    res = run_within(cfg)
    res["seconds"] = time.perf_counter() - t0
    return res


@register_experiment("demo", help="the main job: simulate, extract, train, evaluate and report in minutes",
                     description="Simulate the four default scenarios (heckstrasse, bendplatz, frankenburg, "
                                 "neuweiler), extract samples, train the paper's five models (ogrit, ogrit_oracle, "
                                 "grit, lstm, igp2; lstm only with torch), evaluate them and write metrics.json per "
                                 "scenario, the figure and report.md. About 3 minutes on 2 cores (the first run on "
                                 "a machine also compiles the occlusion kernels, ~30 s). Resumable: rerun to "
                                 "continue after an interruption; a finished run's samples and models are reused.",
                     flags=("out", "jobs", "seed", "executor", "ray_address", "quiet"), defaults={"out": "ogrit-demo"},
                     command=True)
def run(args) -> dict[str, Any]:
    """``ogrit-sim demo``: :func:`run_demo` with the flags' output folder, jobs and seed."""
    from experiments.config import command_line

    res = run_demo(args.out, n_jobs=args.jobs, seed=args.seed, progress=not args.quiet, command=command_line(),
                   executor=args.executor, ray_address=args.ray_address)
    return {**res, "footer": f"{res['seconds']:.0f} s; report: {Path(args.out) / 'report.md'}"}
