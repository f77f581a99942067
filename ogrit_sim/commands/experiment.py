"""``ogrit-sim experiment NAME ...`` and ``ogrit-sim demo``, built from the experiment registry.

::

    ogrit-sim demo [--out DIR] [--jobs N] [--seed N] [--executor local|ray] [--ray-address HOST:PORT]
    ogrit-sim experiment within|cross-dataset|speed|verify|... --out DIR [--traffic simulated|recorded]
        [--recordings DIR] [--replay] [--jobs N] [--seed N] [--duration S] [--warmup S] [--rate VEH_PER_H]
        [--max-recordings N] [--max-egos N] [--models ogrit,grit,...] [--scenarios a,b,...]
        [--executor local|ray] [--ray-address HOST:PORT] [the experiment's own flags]

Each experiment is a module of :mod:`experiments` registered with
``@register_experiment`` (see :mod:`experiments.registry`); the flags every experiment
shares are defined once here (:data:`_SHARED`).
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
from typing import Callable

from ogrit_sim.commands.args import (MAX_DURATION, MAX_JOBS, MAX_RATE, OVERLAY_FLAG, duration_s, jobs_int, out_dir,
                                     positive_int, rate_veh_h, seed_int, usage_handler, warmup_s)

EXECUTORS = ("local", "ray")
"""Where the jobs run: ``local`` (a process pool on this machine)."""


def _default_jobs() -> int:
    return max(1, min(os.cpu_count() or 1, 8))


# name in args -> (flags, add_argument keywords, what the default is in words or None to show the value);
# ``required`` flags become optional when an experiment gives them a default
_SHARED: dict[str, tuple[tuple[str, ...], dict, str | None]] = {
    "out": (("--out",), dict(type=out_dir, required=True, metavar="DIR",
                             help="output folder (results, cache, models)"), None),
    "jobs": (("--jobs",), dict(type=jobs_int, default=_default_jobs(), metavar="N",
                               help=f"parallel processes (at most {MAX_JOBS})"),
             "the number of CPUs, at most 8"),
    "seed": (("--seed",), dict(type=seed_int, default=0, metavar="N",
                               help="base seed of the simulations and the ego subsampling (0 <= N < 2**31)"), None),
    "executor": (("--executor",), dict(choices=EXECUTORS, default="local",
                                       help="where the jobs run: local (a process pool) or ray "
                                            "(pip install 'ogrit-sim[ray]'); the same files either way"), None),
    "ray_address": (("--ray-address",), dict(default=None, metavar="HOST:PORT",
                                             help="with --executor ray: a running Ray cluster (or 'auto')"),
                    "a local Ray instance with --jobs CPUs"),
    "quiet": (("--quiet",), dict(action="store_true", help="no progress bars"), None),
    "traffic": (("--traffic",), dict(choices=("simulated", "recorded"), default="simulated",
                                     help="simulated SUMO episodes, or recorded dataset files"), None),
    "recordings": (("--recordings",), dict(type=Path, default=None, metavar="DIR",
                                           help="with --traffic recorded: a folder of inD/rounD/openDD recordings "
                                                "(SCENARIO/NN_tracks.csv, ...)"),
                   "the project's recordings, simulated into OUT/recordings"),
    "replay": (("--replay",), dict(action="store_true",
                                   help="with --traffic recorded: drive the recordings through SUMO (moveToXY "
                                        "every frame) and extract from the simulator's Frames"), None),
    "duration": (("--duration",), dict(type=duration_s, default=300.0, metavar="S",
                                       help=f"[s] per simulated recording (at most {MAX_DURATION:g})"), None),
    "warmup": (("--warmup",), dict(type=warmup_s, default=20.0, metavar="S",
                                   help=f"[s] simulated before recording starts (at most {MAX_DURATION:g})"), None),
    "rate": (("--rate",), dict(type=rate_veh_h, default=None, metavar="VEH_PER_H",
                               help=f"[veh/h] insertion rate of simulated traffic (at most {MAX_RATE:g})"),
             "the scenario's demand"),
    "max_recordings": (("--max-recordings",), dict(type=positive_int, default=None, metavar="N",
                                                   help="at most N recordings per split part"),
                       "the scenario's whole split"),
    "max_egos": (("--max-egos",), dict(type=positive_int, default=None, metavar="N",
                                       help="at most N random egos per sample time"),
                 "every vehicle, the paper's protocol"),
    "models": (("--models",), dict(default=None, metavar="A,B,...",
                                   help="comma-separated model names (ogrit-sim train --help lists them)"),
               "ogrit,ogrit_oracle,grit,lstm,igp2; lstm only with torch"),
    "scenarios": (("--scenarios",), dict(default=None, metavar="A,B,...", help="comma-separated scenarios"),
                  "heckstrasse,bendplatz,frankenburg,neuweiler"),
    "overlay": (("--overlay",), OVERLAY_FLAG, None),
}


def _default_text(value, words: str | None) -> str | None:
    """How a flag's default reads in its help: ``words`` when given, else the value (None: no default)."""
    if words is not None:
        return words
    if value is None or value is False:
        return None
    return f"{value:g}" if isinstance(value, float) else str(value)


def add_shared_arguments(parser: argparse.ArgumentParser, flags, defaults=None) -> None:
    """Add the shared flags ``flags`` (names of :data:`experiments.registry.SHARED_FLAGS`) to ``parser``,
    each flag's default shown once (an experiment's own default, from ``defaults``, replaces the shared one;
    an own default of None is explained by the experiment's description)."""
    defaults = dict(defaults or {})
    for name in flags:
        opts, kw, words = _SHARED[name]
        kw = dict(kw)
        if name in defaults:
            kw["default"], kw["required"] = defaults[name], False
            words = None
        shown = _default_text(kw.get("default"), words)
        if shown is not None and kw.get("action") != "store_true":
            kw["help"] = f"{kw['help']} (default: {shown})"
        parser.add_argument(*opts, **kw)


def register(sub) -> None:
    from experiments.registry import experiments, skipped

    exps = experiments()
    names = ", ".join(exps)
    p = sub.add_parser("experiment", help=f"run an experiment ({names})",
                       description="Run one of the experiments; prints a table and writes results under --out."
                                   + (f" Not available (missing packages): "
                                      f"{', '.join(f'{m} ({d})' for m, d in skipped().items())}."
                                      if skipped() else ""))
    esub = p.add_subparsers(dest="experiment", metavar="EXPERIMENT")
    for exp in exps.values():
        _add_experiment(esub, exp)
        if exp.command:
            _add_experiment(sub, exp)
    p.set_defaults(handler=usage_handler(p))


def _add_experiment(sub, exp) -> None:
    ep = sub.add_parser(exp.name, help=exp.help, description=exp.description or exp.help)
    add_shared_arguments(ep, exp.flags, exp.defaults)
    exp.add_arguments(ep)
    ep.set_defaults(handler=_runner(exp))


def _runner(exp) -> Callable:
    def handler(args) -> int:
        res = exp(args) or {}
        return print_result(res, res.get("footer") or f"results in {args.out}")
    return handler


def print_result(res, last: str) -> int:
    """The run's table, its expected-result checks, then ``last``."""
    if res.get("table"):
        print()
        print(res["table"])
    for line in res.get("checks", []):
        print(line)
    print(f"\n{last}")
    return 0
