"""``ogrit-sim experiment paper``: the paper's experiments at the datasets' scale.

The demo shortens the data to fit in minutes (at most two 300 s recordings per split part); this preset
does not: every recording of every scenario's split, each :data:`PAPER_DURATION` seconds long (the inD
recordings run about 15-20 minutes each; rounD and openDD hold as much traffic in total), every vehicle the
ego, the paper's five models. It runs

1. ``within`` (heckstrasse, bendplatz, frankenburg, neuweiler) into ``OUT/within``, and
2. ``cross-dataset`` (train on rdb1..rdb7, test on neuweiler) into ``OUT/cross-dataset``,

each with its usual files (``SCENARIO/metrics.json``, the figure, ``report.md``, ``models/``), on the
executor (``--executor``, ``--ray-address``), cached and resumable like every experiment: rerun the same
command after an interruption. IGP2 plans a seeded subset of :data:`PAPER_IGP2_QUERIES` test queries per
scenario (its planning costs 10-30 ms a query). Its cost is that of the simulated minutes: see the
experiments guide for the time it takes.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from experiments.registry import register_experiment

PAPER_DURATION = 1200.0  # [s] per simulated recording (an inD recording lasts ~15-20 min)
PAPER_WARMUP = 20.0  # [s]
PAPER_IGP2_QUERIES = 500


def paper_config(args):
    """The preset's :class:`~experiments.config.RunConfig` (the whole split, long recordings, five models)."""
    from dataclasses import replace

    from experiments.config import default_models, run_config
    from experiments.data import Traffic

    cfg = run_config(args, max_recordings=None, max_context_queries=PAPER_IGP2_QUERIES, models=default_models())  # noqa: E501
    return replace(cfg, traffic=Traffic("simulated", None, PAPER_DURATION, PAPER_WARMUP, cfg.traffic.seed))


@register_experiment("paper", help="the paper's experiments at the datasets' scale (hours; resumable)",
                     description="Within (four scenarios) and cross-dataset (rdb1..rdb7 -> neuweiler) on every "
                                 "recording of each split, 1200 s each, every vehicle the ego, the paper's five "
                                 "models; writes OUT/within and OUT/cross-dataset. Takes hours on 2 cores: run it "
                                 "on Ray (--executor ray --ray-address HEAD:6379) or let it resume.",
                     flags=("out", "jobs", "seed", "executor", "ray_address", "quiet"))
def run(args) -> dict[str, Any]:
    from dataclasses import replace

    from experiments.runners.common import run_cross_dataset, run_within

    cfg = paper_config(args)
    out = Path(cfg.out)
    cfg.log(f"paper preset: every split recording, {PAPER_DURATION:g} s each; within -> {out / 'within'}, "
            f"cross-dataset -> {out / 'cross-dataset'}")
    within = run_within(replace(cfg, out=out / "within"))
    cross = run_cross_dataset(replace(cfg, out=out / "cross-dataset"))
    return {"table": f"within\n{within['table']}\n\ncross-dataset\n{cross['table']}", "checks": within["checks"],
            "footer": f"results in {out / 'within'} and {out / 'cross-dataset'}"}
