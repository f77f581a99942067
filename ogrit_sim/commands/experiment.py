"""``ogrit-sim experiment NAME ...`` and ``ogrit-sim demo``.

::

    ogrit-sim demo [--out DIR] [--jobs N] [--seed N] [--executor local|ray] [--ray-address HOST:PORT]
    ogrit-sim experiment within|cross-dataset|speed|verify --traffic simulated|recorded
        [--recordings DIR] --out DIR [--jobs N] [--seed N] [--duration S] [--max-recordings N]
        [--max-egos N] [--rate VEH_PER_H] [--models ogrit,grit,...] [--scenarios a,b,...]
        [--executor local|ray] [--ray-address HOST:PORT]
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

EXPERIMENTS = ("within", "cross-dataset", "speed", "verify")


def _positive_int(v: str) -> int:
    try:
        n = int(v)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {v!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {v!r}")
    return n


def _positive_float(v: str) -> float:
    try:
        x = float(v)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {v!r}") from None
    if not x > 0:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {v!r}")
    return x


def _default_jobs() -> int:
    return max(1, min(os.cpu_count() or 1, 8))


def add_executor_flags(p) -> None:
    """``--executor local|ray`` and ``--ray-address`` (same files, byte for byte, on either)."""
    p.add_argument("--executor", choices=("local", "ray"), default="local",
                   help="where recordings are simulated and extracted: a local process pool (default) or Ray "
                        "tasks (pip install 'ogrit-sim[ray]'); the same files either way")
    p.add_argument("--ray-address", default=None, metavar="HOST:PORT",
                   help="with --executor ray: join this Ray cluster (e.g. HEAD:6379, or auto); default: start "
                        "a local Ray instance with --jobs CPUs")


def register(sub) -> None:
    p = sub.add_parser("experiment", help="run an experiment of the paper (within, cross-dataset, speed, verify)",
                       description="Run one of the paper's experiments; prints a table and writes results under --out.")
    p.add_argument("name", choices=EXPERIMENTS, help="which experiment")
    p.add_argument("--traffic", choices=("simulated", "recorded"), default="simulated",
                   help="simulated SUMO episodes, or recorded dataset files (default: simulated)")
    p.add_argument("--recordings", type=Path, default=None,
                   help="folder of inD/rounD/openDD recordings (SCENARIO/NN_tracks.csv, ...); with --traffic "
                        "recorded and no folder, the project's recordings are simulated into OUT/recordings")
    p.add_argument("--replay", action="store_true",
                   help="with --traffic recorded: drive the recordings through SUMO (moveToXY every frame) "
                        "and extract from the simulator's Frames")
    p.add_argument("--out", type=Path, required=True, help="output folder (results, cache, models)")
    p.add_argument("--jobs", type=_positive_int, default=_default_jobs(), help="parallel processes")
    p.add_argument("--seed", type=int, default=0, help="base seed of the simulations and the ego subsampling")
    p.add_argument("--duration", type=_positive_float, default=300.0, help="[s] per simulated recording")
    p.add_argument("--warmup", type=float, default=20.0, help="[s] simulated before recording starts")
    p.add_argument("--rate", type=_positive_float, default=None,
                   help="[veh/h] insertion rate of simulated traffic (default: the scenario's demand)")
    p.add_argument("--max-recordings", type=_positive_int, default=None,
                   help="at most N recordings per split part (default: the scenario's whole split)")
    p.add_argument("--max-egos", type=_positive_int, default=None,
                   help="at most N random egos per sample time (default: every vehicle, the paper's protocol)")
    p.add_argument("--models", default="ogrit,ogrit_oracle,grit",
                   help="comma-separated model names (recognizer.models.available_models())")
    p.add_argument("--scenarios", default=None,
                   help="comma-separated scenarios of within / speed (default: heckstrasse,bendplatz,"
                        "frankenburg,neuweiler)")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    add_executor_flags(p)
    p.set_defaults(handler=_experiment)

    d = sub.add_parser("demo", help="the main job: simulate, extract, train, evaluate and report in minutes",
                       description="Simulate the four default scenarios, extract samples, train OGRIT, GRIT and "
                                   "OGRIT-Oracle, evaluate and write metrics.json per scenario, the figure and "
                                   "report.md. Resumable: rerun to continue after an interruption.")
    d.add_argument("--out", type=Path, default=Path("ogrit-demo"), help="output folder (default ./ogrit-demo)")
    d.add_argument("--jobs", type=_positive_int, default=_default_jobs(), help="parallel processes")
    d.add_argument("--seed", type=int, default=0, help="base seed")
    d.add_argument("--quiet", action="store_true", help="no progress bars")
    add_executor_flags(d)
    d.set_defaults(handler=_demo)


def _models(text: str) -> tuple[str, ...]:
    from ogrit_sim.cli import UserError

    names = tuple(m.strip() for m in text.split(",") if m.strip())
    if not names:
        raise UserError("--models: give at least one model name")
    try:
        from recognizer.models import available_models
    except ImportError:
        return names
    unknown = [m for m in names if m not in available_models()]
    if unknown:
        raise UserError(f"--models: unknown model(s) {', '.join(unknown)}; known: {', '.join(available_models())}")
    return names


def _scenarios(text: str | None) -> tuple[str, ...]:
    from experiments.runners import WITHIN_SCENARIOS
    from recognizer.scenario import load_scenario

    if text is None:
        return WITHIN_SCENARIOS
    names = tuple(n.strip() for n in text.split(",") if n.strip())
    for n in names:
        load_scenario(n)  # unknown name -> ScenarioError (exit code 2)
    return names


def _user_facing(fn):
    """Map the experiments' input errors to :class:`UserError` (one line, exit code 2)."""
    import functools

    @functools.wraps(fn)
    def run(args) -> int:
        from experiments.executors import ExecutorError
        from experiments.extract import ExtractionError
        from experiments.metrics import MetricsError
        from experiments.sources import SourceError
        from experiments.training import TrainingError
        from ogrit_sim.cli import UserError

        from recognizer.models import ModelError

        try:
            return fn(args)
        except (SourceError, ExtractionError, TrainingError, MetricsError, ModelError, ExecutorError) as e:
            raise UserError(str(e)) from e
    return run


@_user_facing
def _experiment(args) -> int:
    from experiments.dataset import Traffic
    from experiments.extract import ExtractionConfig
    from experiments.runners import RunConfig, command_line, run_cross_dataset, run_verify, run_within
    from ogrit_sim.cli import UserError

    if args.recordings is not None and args.traffic != "recorded":
        raise UserError("--recordings needs --traffic recorded")
    if args.recordings is not None and not args.recordings.is_dir():
        raise UserError(f"--recordings {args.recordings}: no such folder")
    if args.replay and args.traffic != "recorded":
        raise UserError("--replay needs --traffic recorded")
    traffic = Traffic(args.traffic, str(args.recordings) if args.recordings else None, args.duration,
                      args.warmup, args.seed, args.rate, replay=args.replay)
    cfg = RunConfig(out=args.out, traffic=traffic,
                    extraction=ExtractionConfig(max_egos_per_step=args.max_egos, seed=args.seed),
                    n_jobs=args.jobs, executor=args.executor, ray_address=args.ray_address,
                    max_recordings=args.max_recordings, models=_models(args.models),
                    scenarios=_scenarios(args.scenarios), progress=not args.quiet, command=command_line())
    if args.name == "within":
        res = run_within(cfg)
    elif args.name == "cross-dataset":
        res = run_cross_dataset(cfg)
    elif args.name == "verify":
        res = run_verify(cfg)
    else:
        from experiments.speed import run_speed

        res = run_speed(cfg)
    return _print_result(res, f"results in {args.out}")


def _print_result(res: dict, last: str) -> int:
    """The run's table, its expected-result checks, then ``last``."""
    print()
    print(res["table"])
    for line in res.get("checks", []):
        print(line)
    print(f"\n{last}")
    return 0


@_user_facing
def _demo(args) -> int:
    from experiments.demo import run_demo
    from experiments.runners import command_line

    res = run_demo(args.out, n_jobs=args.jobs, seed=args.seed, progress=not args.quiet, command=command_line(),
                   executor=args.executor, ray_address=args.ray_address)
    return _print_result(res, f"{res['seconds']:.0f} s; report: {args.out / 'report.md'}")
