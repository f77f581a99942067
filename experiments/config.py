"""What a run of an experiment is configured by: :class:`RunConfig`, and :func:`run_config` from the shared flags.

The shared flags (:data:`experiments.registry.SHARED_FLAGS`) describe the traffic (simulated or
recorded, its duration and seed), the extraction, the models, the scenarios, the jobs and the
executor; :func:`run_config` turns them into a frozen :class:`RunConfig`, checking them.
"""

from __future__ import annotations

import argparse
import shlex
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

from experiments.data import ExtractionConfig, Traffic

WITHIN_SCENARIOS = ("heckstrasse", "bendplatz", "frankenburg", "neuweiler")
CROSS_TRAIN = tuple(f"rdb{i}" for i in range(1, 8))
CROSS_TEST = "neuweiler"
DEFAULT_MODELS = ("ogrit", "ogrit_oracle", "grit", "lstm", "igp2")
"""The paper's five models (``lstm`` is left out by :func:`default_models` when torch is missing)."""
OGRIT_ORACLE_TOLERANCE = 0.05  # [-] (true-goal probability) the expected gap OGRIT-Oracle - OGRIT at most


def default_models(names: Sequence[str] = DEFAULT_MODELS) -> tuple[str, ...]:
    """``names`` that can run here: ``lstm`` only when torch imports (``pip install 'ogrit-sim[lstm]'``)."""
    try:
        import torch  # noqa: F401
    except ImportError:
        return tuple(n for n in names if n != "lstm")
    return tuple(names)


@dataclass(frozen=True)
class RunConfig:
    """Everything a runner needs (the CLI fills it from its flags)."""

    out: Path
    traffic: Traffic = field(default_factory=Traffic)
    extraction: ExtractionConfig = field(default_factory=ExtractionConfig)
    n_jobs: int = 1
    max_context_queries: int | None = None  # IGP2 (a model that needs query contexts) on at most this many
    # test queries per scenario, a seeded subset (None: every query)
    executor: str = "local"  # where extraction runs: "local" process pool or "ray" (experiments.executors)
    ray_address: str | None = None  # a running Ray cluster (HEAD:6379, "auto"); None = a local Ray instance
    max_recordings: int | None = None  # per split part, None = the whole split
    models: tuple[str, ...] = field(default_factory=default_models)
    scenarios: tuple[str, ...] = WITHIN_SCENARIOS
    progress: bool = True
    command: str = ""
    log: Callable[[str], None] = print

    @property
    def seeds(self) -> dict[str, Any]:
        return {"seed": self.traffic.seed, "extraction_seed": self.extraction.seed}


def command_line() -> str:
    """The command that started this process, shell-quoted (for reports)."""
    arg0 = Path(sys.argv[0]) if sys.argv and sys.argv[0] else Path("ogrit-sim")
    prog = arg0.name
    if prog.endswith("__main__.py") or prog == "-c" or (prog == "cli.py" and arg0.parent.name == "ogrit_sim"):
        prog = "ogrit-sim"  # python -m ogrit_sim.cli is the same command
    return " ".join([prog] + [shlex.quote(a) for a in sys.argv[1:]])


def run_config(args: argparse.Namespace, **overrides: Any):
    """The :class:`RunConfig` the shared flags in ``args`` describe.

    Flags an experiment does not take get the runner's defaults. Raises
    :class:`recognizer.errors.UserError` for contradicting flags (``--replay`` without
    ``--traffic recorded``, ...) and unknown model or scenario names.
    """
    from recognizer.models import load_plugins

    load_plugins()  # a broken model plugin: one line before any work, also when --models is not given
    get = lambda name, default=None: getattr(args, name, default)  # noqa: E731
    kind, recordings, replay = get("traffic", "simulated"), get("recordings"), get("replay", False)
    _check_traffic(kind, recordings, replay)
    seed = get("seed", 0)
    default = Traffic()
    traffic = Traffic(kind, str(recordings) if recordings else None, get("duration", default.duration),
                      get("warmup", default.warmup), seed, get("rate"), replay=replay)
    kw = dict(out=Path(args.out), traffic=traffic,
              extraction=ExtractionConfig(max_egos_per_step=get("max_egos"), seed=seed),
              n_jobs=get("jobs", 1), max_recordings=get("max_recordings"),
              models=model_names(get("models")) if get("models") else default_models(),
              scenarios=scenario_names(get("scenarios")) if get("scenarios") else WITHIN_SCENARIOS,
              progress=not get("quiet", False), command=command_line(),
              executor=get("executor", "local"), ray_address=get("ray_address"))
    kw.update(overrides)
    return RunConfig(**kw)


def _check_traffic(kind: str, recordings, replay: bool) -> None:
    from recognizer.errors import UserError

    if recordings is not None and kind != "recorded":
        raise UserError("--recordings needs --traffic recorded")
    if recordings is not None and not Path(recordings).is_dir():
        raise UserError(f"--recordings {recordings}: no such folder")
    if replay and kind != "recorded":
        raise UserError("--replay needs --traffic recorded")


def model_names(text: str) -> tuple[str, ...]:
    """``"ogrit,grit"`` -> ``("ogrit", "grit")``, each a known model (else :class:`UserError`)."""
    from recognizer.errors import UserError
    from recognizer.models import available_models

    names = tuple(m.strip() for m in text.split(",") if m.strip())
    if not names:
        raise UserError("--models: give at least one model name")
    unknown = [m for m in names if m not in available_models()]
    if unknown:
        raise UserError(f"--models: unknown model(s) {', '.join(unknown)}; known: {', '.join(available_models())}")
    return names


def scenario_names(text: str) -> tuple[str, ...]:
    """``"heckstrasse,bendplatz"`` -> the names, each a loadable scenario (else ScenarioError)."""
    from recognizer.errors import UserError
    from recognizer.scenario import load_scenario

    names = tuple(n.strip() for n in text.split(",") if n.strip())
    if not names:
        raise UserError("--scenarios: give at least one scenario name")
    for n in names:
        load_scenario(n)  # unknown name -> ScenarioError (exit code 2)
    return names


__all__ = ["CROSS_TEST", "CROSS_TRAIN", "DEFAULT_MODELS", "OGRIT_ORACLE_TOLERANCE", "WITHIN_SCENARIOS", "RunConfig",
           "command_line", "default_models", "model_names", "run_config", "scenario_names"]
