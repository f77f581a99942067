"""Trained models kept between runs, keyed by their inputs like the samples cache.

Rerunning a finished ``demo`` or ``experiment within`` trains nothing: each model is stored as
``FOLDER/NAME.json`` (the model file the run writes anyway) with a manifest
``CACHE/NAME.json``::

    {"model": NAME, "hash": ..., "inputs": {...}, "model_sha256": ..., "selection": {...}, "cpu_s": ...}

The inputs are everything training reads: the model's name and extra parameters, the
hyper-parameters shared from another model (OGRIT-Oracle takes OGRIT's), a digest of the training
and validation samples (every column), the version of the code that trains (the package version and
a hash of the model, tree and training sources, plus torch's version) and the search space. A model is
reused only when its manifest's hash equals the hash of the inputs and the model file's sha256 is
the one recorded; otherwise it is trained again (with the model's own seed, so a retrained model
equals the reused one) and both files are written atomically, the manifest last. ``cpu_s`` is the
CPU time [s] its training took (hyper-parameter search and training processes included), so that a
resumed run still reports what its models cost (:func:`training_cpu`).

A model whose ``fit`` takes a ``checkpoint`` folder (the LSTM) trains with
``CACHE/checkpoints/NAME-HASH/`` (HASH: of the inputs above): a run killed while it trains resumes
from the last finished epoch (an hours-long paper-scale network loses at most one epoch), ``cpu_s``
then includes the CPU of the killed processes, and the folder is deleted once the model is saved.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import time
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

import numpy as np

from experiments.evaluation.training import Selection, fit_model, training_progress
from recognizer.atomic import write_json
from recognizer.samples import Samples

_CODE_DIRS = ("recognizer/models", "recognizer/trees", "recognizer/baselines")
_CODE_FILES = ("recognizer/schema.py", "recognizer/samples.py", "experiments/evaluation/training.py")


def training_code_version() -> str:
    """Package version (and torch's, when installed) plus a short hash of the sources that train models."""
    import ogrit_sim

    root = Path(ogrit_sim.__file__).resolve().parent.parent
    files = sorted({p for d in _CODE_DIRS for p in (root / d).rglob("*.py")} | {root / f for f in _CODE_FILES})
    h = hashlib.sha256()
    for p in files:
        if p.exists():
            h.update(str(p.relative_to(root)).encode())
            h.update(p.read_bytes())
    try:
        import torch

        extra = f"+torch{torch.__version__}"
    except ImportError:
        extra = ""
    return f"{ogrit_sim.__version__}+{h.hexdigest()[:12]}{extra}"


def samples_digest(samples: Samples) -> str:
    """sha256 over every column of ``samples`` (names, dtypes and values, in column order)."""
    h = hashlib.sha256()
    for name, col in sorted(samples.columns.items()):
        h.update(name.encode())
        a = np.asarray(col)
        if a.dtype == object:
            h.update("\x1f".join(map(str, a.tolist())).encode())
        else:
            h.update(a.dtype.str.encode())
            h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def _hash(inputs: Mapping[str, Any]) -> str:
    return hashlib.sha256(json.dumps(inputs, sort_keys=True, default=str).encode()).hexdigest()


def _file_sha256(path: Path) -> str | None:
    return hashlib.sha256(path.read_bytes()).hexdigest() if path.is_file() else None


def _reuse(name: str, inputs: Mapping[str, Any], folder: Path, cache: Path):
    """(model, Selection) from a matching manifest and model file, else None."""
    from recognizer.models import ModelFileError, load_model

    manifest = cache / f"{name}.json"
    try:
        meta = json.loads(manifest.read_text(encoding="utf-8"))
    except (OSError, ValueError, RecursionError):  # unreadable, not UTF-8, not JSON: train again
        return None
    path = folder / f"{name}.json"
    if not isinstance(meta, dict) or meta.get("hash") != _hash(inputs) \
            or meta.get("model_sha256") != _file_sha256(path):
        return None
    try:
        model = load_model(path)
        return model, Selection(**meta["selection"])
    except (ModelFileError, KeyError, TypeError):  # a manifest of another version: train again
        return None


def cpu_with_children() -> float:
    """CPU time [s] of this process and of its finished child processes (a model's training processes)."""
    import resource

    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + kids.ru_utime + kids.ru_stime


def fit_or_reuse(names: Sequence[str], train: Samples, valid: Samples, *, folder: str | Path,
                 cache: str | Path, params: Mapping[str, Mapping[str, Any]] | None = None,
                 log: Callable[[str], Any] = print, progress: bool = False, jobs: int = 1
                 ) -> tuple[dict[str, Any], dict[str, Selection]]:
    """:func:`~experiments.evaluation.training.fit_models`, reusing each model whose inputs have not
    changed (see the module docstring); every model ends up saved as ``folder/NAME.json``. ``jobs``:
    processes a model may train with (not part of the inputs: the models do not depend on it)."""
    from recognizer.models import model_class

    folder, cache = Path(folder), Path(cache)
    params = params or {}
    names = list(names)
    order = sorted(names, key=lambda n: model_class(n).search_space().share_from in names)
    data = {"train": samples_digest(train), "valid": samples_digest(valid), "code": training_code_version()}
    models: dict[str, Any] = {}
    sel: dict[str, Selection] = {}
    for name in order:
        space = model_class(name).search_space()
        shared = sel[space.share_from].params if space.share_from in sel else None
        inputs = {"model": name, "params": dict(params.get(name) or {}), "shared": shared,
                  "search_space": repr(space), **data}
        hit = _reuse(name, inputs, folder, cache)
        if hit is not None:
            log(f"{name}: reusing {folder / f'{name}.json'} (trained before on the same samples)")
            models[name], sel[name] = hit
            continue
        n = len(np.unique(train["sample_id"])) if len(train) else 0
        log(f"training {name} on {n} queries ...")
        t0 = cpu_with_children()
        checkpoint = cache / "checkpoints" / f"{name}-{_hash(inputs)[:16]}"
        with training_progress(progress):
            models[name], sel[name] = fit_model(name, train, valid, chosen=sel, params=params.get(name), jobs=jobs,
                                                checkpoint=checkpoint)
        cpu = cpu_with_children() - t0 + float(getattr(models[name], "earlier_cpu_s", 0.0))
        path = models[name].save(folder / f"{name}.json")
        write_json(cache / f"{name}.json", {"model": name, "hash": _hash(inputs), "inputs": inputs,
                                            "model_sha256": _file_sha256(Path(path)),
                                            "selection": sel[name].to_dict(), "cpu_s": round(cpu, 3)})
        shutil.rmtree(checkpoint, ignore_errors=True)  # the model is saved: its training state is not needed
    return {n: models[n] for n in names}, sel


def training_cpu(cache: str | Path) -> dict[str, float]:
    """Model name -> the CPU time [s] its training took, from the manifests in ``cache`` (a folder
    :func:`fit_or_reuse` wrote; manifests of older versions, without ``cpu_s``, are left out)."""
    out: dict[str, float] = {}
    for manifest in sorted(Path(cache).glob("*.json")):
        try:
            meta = json.loads(manifest.read_text(encoding="utf-8"))
            out[str(meta["model"])] = float(meta["cpu_s"])
        except (OSError, ValueError, KeyError, TypeError):
            continue
    return out


__all__ = ["fit_or_reuse", "samples_digest", "training_code_version", "training_cpu"]
