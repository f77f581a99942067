"""The recognizer models of ``recognizer:MODEL@T`` policies: a file, a file in ``--models-dir``, or trained.

``MODEL`` is resolved per scenario, in this order: a model JSON file (a path ending in ``.json``,
which must exist), ``MODELS_DIR/MODEL.json`` when ``--models-dir`` is given, and for a registered
model name (:func:`recognizer.models.available_models`: ``ogrit``, ``grit``, ``lstm``, ``igp2``,
a plugin's) a quick model: fitted on ``QUICK_TRAIN_SECONDS`` of the scenario's simulated traffic
(one training and one validation recording, seeded apart from every episode, extracted as the
``within`` experiment does, clipped to the recorded area; the extraction is cached in
``OUT/cache``) and saved as ``OUT/models/MODEL_SCENARIO.json`` (reused by reruns). Anything else
is a :class:`ClosedLoopError` naming what was looked for.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable, Sequence

from recognizer.errors import OgritSimError

QUICK_TRAIN_SECONDS = 300.0  # [s] of simulated traffic per quick training / validation recording
QUICK_TRAIN_SEED = 10_000  # added to the run's seed: training traffic differs from every episode's


class ClosedLoopError(OgritSimError, ValueError):
    """Bad settings of the closed-loop experiment (unknown policy, model not found, ...)."""


def quick_model_path(out: Path, model: str, scenario: str) -> Path:
    return Path(out) / "models" / f"{model}_{scenario}.json"


def resolve(model: str, scenario: str, models_dir: Path | None) -> Path | None:
    """The file of ``recognizer:MODEL`` for ``scenario`` if one is given (ClosedLoopError when a named
    file is missing); None when MODEL is a registered name to train."""
    from recognizer.models import available_models

    if model.endswith(".json"):
        p = Path(model)
        if not p.is_file():
            raise ClosedLoopError(f"recognizer model file {model!r} does not exist")
        return p
    if models_dir is not None:
        p = Path(models_dir) / f"{model}.json"
        if p.is_file():
            return p
    if model in available_models():
        return None
    where = f" and no {Path(models_dir) / (model + '.json')}" if models_dir is not None else ""
    raise ClosedLoopError(f"recognizer model {model!r}: not a registered model ({', '.join(available_models())})"
                          f"{where}; give a model JSON file or --models-dir")


def train_quick_models(names: Sequence[str], scenario: str, out: Path, *, seed: int = 0, jobs: int = 1,
                       progress: bool = False, log: Callable[[str], object] = print) -> dict[str, Path]:
    """Fit the registered models ``names`` on the scenario's quick training traffic (module docstring)
    and save them; returns {name: file}, reusing files already there."""
    paths = {n: quick_model_path(out, n, scenario) for n in names}
    todo = [n for n, p in paths.items() if not p.is_file()]
    if not todo:
        return paths
    from experiments.data import ExtractionConfig, Traffic, build, jobs_for, part_samples
    from experiments.evaluation import fit_models
    from recognizer.scenario import load_scenario

    sc = load_scenario(scenario)
    traffic = Traffic(duration=QUICK_TRAIN_SECONDS, warmup=20.0, seed=QUICK_TRAIN_SEED + seed)
    config = ExtractionConfig(max_egos_per_step=5, seed=seed)
    log(f"closed loop: training {', '.join(todo)} on {QUICK_TRAIN_SECONDS:g} s of {scenario}'s simulated traffic")
    data = build(jobs_for([sc], traffic, Path(out), config, parts=("train", "valid"), limit=1), Path(out),
                 n_jobs=jobs, progress=progress)
    fitted, _ = fit_models(todo, part_samples(data, "train"), part_samples(data, "valid"), log=lambda s: None)
    for n in todo:
        paths[n].parent.mkdir(parents=True, exist_ok=True)
        fitted[n].save(paths[n])
    return paths


__all__ = ["ClosedLoopError", "QUICK_TRAIN_SECONDS", "quick_model_path", "resolve", "train_quick_models"]
