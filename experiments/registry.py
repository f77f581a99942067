"""The experiment registry: one module per experiment, registered by one decorator.

An experiment is a module of the :mod:`experiments` package that registers its
``run`` function::

    # experiments/stress/runner.py
    from experiments.registry import register_experiment
    from ogrit_sim.commands.args import positive_int   # the CLI's checked number/path types

    def add_arguments(parser):            # optional: the experiment's own flags
        parser.add_argument("--levels", type=positive_int, default=5, help="occlusion levels")

    @register_experiment("stress", help="recognition as occlusion grows", arguments=add_arguments)
    def run(args):
        from experiments.config import run_config     # heavy imports inside run(): the CLI starts fast
        cfg = run_config(args)                         # the RunConfig of the shared flags
        ...                                            # write OUT/stress.json (recognizer.atomic)
        return {"table": "...", "checks": ["PASS ..."], "footer": "results in OUT"}

That is all: ``ogrit-sim experiment stress --out DIR --levels 3`` exists. The contract:

* **Discovery.** :func:`experiments` imports every module of ``experiments/`` whose
  source contains ``@register_experiment(``; keep the module's top-level imports light
  (standard library, :mod:`experiments.registry`, :mod:`ogrit_sim.commands.args`).
  A module whose third-party dependency is missing is left out (``ogrit-sim experiment``
  says which); any other import error is a bug and propagates.
* **Shared flags** (:data:`SHARED_FLAGS`, defined once in :mod:`ogrit_sim.commands.experiment`):
  ``--out --jobs --seed --executor --ray-address --quiet --traffic --recordings --replay --duration
  --warmup --rate --max-recordings --max-egos --models --scenarios --overlay``. An experiment takes
  all of them (default) or the subset ``flags=...`` names (``--overlay FILE``, a scenario overlay the
  scenarios are loaded with, always); ``defaults={"out": "dir"}``
  makes a flag optional with that default. Its own flags come from ``arguments=`` or,
  when not given, the module's ``add_arguments(parser)``; they must not reuse a shared
  flag's name.
* **run(args)** gets the parsed :class:`argparse.Namespace` (attribute names are the
  flags' with ``_``: ``args.out``, ``args.max_egos``); a ``run`` whose first parameter is
  named ``cfg`` or ``config`` gets :func:`run_config` of it instead. It returns a dict:
  ``"table"`` (the console table, printed), optional ``"checks"`` (lines printed after
  it) and ``"footer"`` (the last line, default ``results in OUT``).
  Bad input raises a subclass of :class:`recognizer.errors.OgritSimError` (one-line
  error, exit code 2); results are written atomically under ``args.out``.
* ``command=True`` also makes ``ogrit-sim NAME`` a top-level command (``demo``).
"""

from __future__ import annotations

import argparse
import importlib
import inspect
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping

SHARED_FLAGS = ("out", "jobs", "seed", "executor", "ray_address", "quiet", "traffic", "recordings", "replay", "duration",
                "warmup", "rate", "max_recordings", "max_egos", "models", "scenarios", "overlay")
"""The flags defined once for every experiment (names as in ``args``); every experiment takes ``overlay``."""

MARKER = "@register_experiment("


@dataclass(frozen=True)
class Experiment:
    """One registered experiment: its name, ``run(args) -> summary dict`` and its flags."""

    name: str
    run: Callable[[argparse.Namespace], Mapping[str, Any]]
    help: str = ""
    description: str | None = None
    arguments: Callable[[argparse.ArgumentParser], None] | None = None
    flags: tuple[str, ...] = SHARED_FLAGS
    defaults: Mapping[str, Any] = field(default_factory=dict)
    command: bool = False
    module: str = ""

    def add_arguments(self, parser: argparse.ArgumentParser) -> None:
        """Add the experiment's own flags: ``arguments=``, else its module's ``add_arguments``."""
        add = self.arguments or getattr(sys.modules.get(self.module), "add_arguments", None)
        if add is not None:
            add(parser)

    def __call__(self, args: argparse.Namespace) -> Mapping[str, Any]:
        """Run it on the parsed flags (a ``run(cfg)`` gets the RunConfig, see the module docstring)."""
        params = list(inspect.signature(self.run).parameters)
        if params and params[0] in ("cfg", "config"):
            from experiments.config import run_config

            return self.run(run_config(args))
        return self.run(args)


_REGISTRY: dict[str, Experiment] = {}
_SKIPPED: dict[str, str] = {}  # module -> missing dependency
_discovered = False


def register_experiment(name: str, *, help: str = "", description: str | None = None,
                        arguments: Callable[[argparse.ArgumentParser], None] | None = None,
                        flags: tuple[str, ...] = SHARED_FLAGS, defaults: Mapping[str, Any] | None = None,
                        command: bool = False):
    """Decorator registering ``run(args)`` as the experiment ``name`` (see the module docstring).

    Registering the same function twice is harmless (a module imported again); another
    function under a taken name is a bug and raises ``ValueError``.
    """
    unknown = sorted(set(flags) - set(SHARED_FLAGS)) + sorted(set(defaults or {}) - set(flags))
    if unknown:
        raise ValueError(f"experiment {name!r}: unknown shared flag(s) {', '.join(unknown)}; "
                         f"known: {', '.join(SHARED_FLAGS)}")

    flags = tuple(dict.fromkeys((*flags, "overlay")))

    def deco(run: Callable) -> Callable:
        exp = Experiment(name, run, help, description, arguments, flags, dict(defaults or {}), command,
                         run.__module__)
        old = _REGISTRY.get(name)
        if old is not None and (old.module, old.run.__qualname__) != (exp.module, run.__qualname__):
            raise ValueError(f"experiment {name!r} is registered twice: {old.module} and {exp.module}")
        _REGISTRY[name] = exp
        return run
    return deco


def _experiment_modules() -> list[str]:
    """Modules under ``experiments/`` (subpackages included) whose source registers an experiment,
    in the order of their experiment's module name (``stress/runner.py`` counts as ``stress``)."""
    import experiments

    found = {}
    for root in map(Path, experiments.__path__):
        for path in root.rglob("*.py"):
            if "__pycache__" in path.parts or path.name == "__init__.py" or path.name == "registry.py":
                continue
            if MARKER not in path.read_text(encoding="utf-8"):
                continue
            parts = path.relative_to(root).with_suffix("").parts
            key = parts[-2] if parts[-1] == "runner" and len(parts) > 1 else parts[-1]
            found.setdefault(".".join(("experiments", *parts)), key)
    return sorted(found, key=lambda mod: (found[mod], mod))


def _discover() -> None:
    global _discovered
    if _discovered:
        return
    for modname in _experiment_modules():
        try:
            importlib.import_module(modname)
        except ModuleNotFoundError as e:
            top = (e.name or "").split(".")[0]
            if top in ("experiments", "ogrit_sim", "recognizer", ""):
                raise
            _SKIPPED[modname] = e.name or "?"
    _discovered = True


def experiments() -> dict[str, Experiment]:
    """Every registered experiment by name (in registration order)."""
    _discover()
    return dict(_REGISTRY)


def skipped() -> dict[str, str]:
    """Experiment modules left out because a package is missing: module -> package."""
    _discover()
    return dict(_SKIPPED)

