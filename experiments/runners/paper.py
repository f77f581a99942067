"""``ogrit-sim experiment paper``: the paper's experiments at the datasets' scale.

The demo shortens the data to fit in minutes (at most two 300 s recordings per split part); this preset
does not: every recording of every scenario's split, each :data:`PAPER_DURATION` seconds long (the inD
recordings run about 15-20 minutes each; rounD and openDD hold as much traffic in total), every vehicle the
ego, the paper's five models. It runs

1. ``within`` (heckstrasse, bendplatz, frankenburg, neuweiler) into ``OUT/within``, and
2. ``cross-dataset`` (train on rdb1..rdb7, test on neuweiler) into ``OUT/cross-dataset``,

each with its usual files (``SCENARIO/metrics.json``, the figure, ``report.md``, ``models/``), on the
executor (``--executor``, ``--ray-address``), cached and resumable like every experiment: rerun the same
command after an interruption. ``--parts within`` (or ``cross-dataset``) runs one of them.

After each part, ``OUT/timing.json`` says what it cost (:func:`part_timing`): its extraction jobs' worker
time per scenario (kept in the cache's manifests, so also after a resumed run), each model's training CPU
time (kept in the model cache) and the wall time of the invocation that finished it, split into extraction,
training and evaluation. IGP2 plans a seeded subset of :data:`PAPER_IGP2_QUERIES` test queries per
scenario (its planning costs 10-30 ms a query). Its cost is that of the simulated minutes: see the
experiments guide for the time it takes.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from experiments.registry import register_experiment

PAPER_DURATION = 1200.0  # [s] per simulated recording (an inD recording lasts ~15-20 min)
PAPER_WARMUP = 20.0  # [s]
PAPER_IGP2_QUERIES = 500
PARTS = ("within", "cross-dataset")


def parts_list(text: str) -> tuple[str, ...]:
    """``--parts within,cross-dataset`` -> the parts in the preset's order (argparse type)."""
    import argparse

    names = [t.strip() for t in text.split(",") if t.strip()]
    bad = [n for n in names if n not in PARTS]
    if not names or bad:
        raise argparse.ArgumentTypeError(f"{text!r}: expected a comma-separated subset of {', '.join(PARTS)}")
    return tuple(p for p in PARTS if p in names)


def add_arguments(parser) -> None:
    parser.add_argument("--parts", type=parts_list, default=PARTS, metavar="P,P",
                        help="which of the preset's parts to run: within, cross-dataset (default both, in that order)")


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
                     flags=("out", "jobs", "seed", "executor", "ray_address", "quiet"), arguments=add_arguments)
def run(args) -> dict[str, Any]:
    from dataclasses import replace

    from experiments.runners.common import run_cross_dataset, run_within

    cfg = paper_config(args)
    out = Path(cfg.out)
    parts = tuple(getattr(args, "parts", None) or PARTS)
    cfg.log(f"paper preset: every split recording, {PAPER_DURATION:g} s each; "
            + ", ".join(f"{p} -> {out / p}" for p in parts))
    runners = {"within": run_within, "cross-dataset": run_cross_dataset}
    results, checks = {}, []
    for part in parts:
        pcfg = replace(cfg, out=out / part)
        t0 = time.perf_counter()
        results[part] = runners[part](pcfg)
        record_timing(out, part, part_timing(pcfg, part, time.perf_counter() - t0, results[part].get("wall_s", {})))
        checks += results[part].get("checks", [])
    return {"table": "\n\n".join(f"{p}\n{r['table']}" for p, r in results.items()), "checks": checks,
            "footer": "results in " + " and ".join(str(out / p) for p in parts) + f"; its cost in {out / 'timing.json'}"}


def part_timing(cfg, part: str, wall_s: float, phases: dict[str, float]) -> dict[str, Any]:
    """What ``part`` cost: the extraction jobs' worker time per scenario (from the cache manifests: the work
    of every invocation that extracted them), the models' training CPU time (from the model cache), and the
    wall time of this invocation [s], total and by phase (``phases``: the runner's ``wall_s``)."""
    from experiments.config import CROSS_TEST, CROSS_TRAIN
    from experiments.data import extraction_cost
    from experiments.evaluation import training_cpu
    from experiments.runners.common import run_provenance

    names = tuple(cfg.scenarios) if part == "within" else (*CROSS_TRAIN, CROSS_TEST)
    return {"extraction": extraction_cost(cfg.out / "cache", names), "jobs": cfg.n_jobs, "executor": cfg.executor,
            "training_cpu_s": {k: round(v, 1) for k, v in training_cpu(cfg.out / "cache" / "models").items()},
            "wall_s_this_invocation": round(wall_s, 1), "wall_s_by_phase": {k: round(v, 1) for k, v in phases.items()},
            "provenance": run_provenance(cfg)}


def record_timing(out: Path, part: str, timing: dict[str, Any]) -> None:
    """Merge ``part``'s timing into ``OUT/timing.json`` (written atomically; the other part's entry stays)."""
    import json

    from recognizer.atomic import write_json

    path = out / "timing.json"
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
        parts = doc["parts"] if isinstance(doc.get("parts"), dict) else {}
    except (OSError, ValueError, AttributeError):
        parts = {}
    parts[part] = timing
    write_json(path, {"parts": parts})
