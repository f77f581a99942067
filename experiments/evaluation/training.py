"""Training with the paper's hyper-parameter selection, and evaluation per scenario.

Each model declares its own search (:meth:`~recognizer.models.base.GoalRecognitionModel.search_space`);
this module never switches on model names:

* a grid (OGRIT: lambda = ``ccp_alpha`` in {1e-3, 3e-4, 1e-4}) is searched by the mean
  validation true-goal probability (mean of the per-scenario means, so every scenario counts
  the same);
* ``per_scenario`` (GRIT): the value is chosen per scenario on that scenario's validation queries;
* ``share_from`` (OGRIT-Oracle): the parameters chosen for that model in the same run (as in
  the paper), searched like a grid when that model is not trained;
* no grid: the model's defaults. Models that monitor validation data themselves (the LSTM's
  early stopping) get the validation samples in ``fit(train, valid=valid)``.

``jobs`` (every function below): processes a model may train with, given to a model whose ``fit``
takes a ``jobs`` argument (the LSTM trains its goal types' networks side by side); the trained
models do not depend on it.

Without validation samples the search space's defaults are used (OGRIT lambda = 1e-4, GRIT
the authors' per-scenario values) and the selection says so.
"""

from __future__ import annotations

import inspect
import itertools
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

import numpy as np

from experiments.evaluation.metrics import query_metrics, scenario_metrics
from recognizer.errors import OgritSimError
from recognizer.models import make_model, model_class, training_progress
from recognizer.samples import Samples


class TrainingError(OgritSimError, ValueError):
    """Training cannot run (no training samples for a model, unknown model, ...)."""


@dataclass
class Selection:
    """The hyper-parameters chosen for one model and the validation scores behind them."""

    model: str
    params: dict[str, Any]
    scores: dict[str, Any] = field(default_factory=dict)  # grid value -> score (or per scenario)
    note: str = ""

    def to_dict(self) -> dict[str, Any]:
        return {"model": self.model, "params": self.params, "scores": self.scores, "note": self.note}


def mean_true_goal_prob(samples: Samples, probs: np.ndarray, scenarios: Sequence[str] | None = None) -> float:
    """Mean over scenarios of the per-scenario mean true-goal probability."""
    names = sorted(set(samples["scenario"].tolist())) if scenarios is None else list(scenarios)
    vals = []
    for sc in names:
        mask = samples["scenario"] == sc
        if mask.any():
            vals.append(float(query_metrics(samples.select(mask), probs[mask]).true_goal_prob.mean()))
    return float(np.mean(vals)) if vals else float("nan")


def _check_train(name: str, train: Samples) -> None:
    if not len(train):
        raise TrainingError(f"{name}: no training samples (the training recordings gave no queries: "
                            "longer recordings or more traffic are needed)")


def _fit(name: str, params: Mapping[str, Any], train: Samples, valid: Samples, jobs: int = 1,
         checkpoint: str | Path | None = None):
    model = make_model(name, **params)
    accepts = inspect.signature(model.fit).parameters
    extra = {"jobs": jobs} if jobs > 1 and "jobs" in accepts else {}
    if checkpoint is not None and "checkpoint" in accepts:
        extra["checkpoint"] = checkpoint
    return model.fit(train, valid=valid if len(valid) else None, **extra)


def _combinations(grid: Mapping[str, Sequence[Any]]) -> list[dict[str, Any]]:
    keys = list(grid)
    return [dict(zip(keys, vals)) for vals in itertools.product(*(grid[k] for k in keys))]


def _label(combo: Mapping[str, Any]) -> str:
    return repr(next(iter(combo.values()))) if len(combo) == 1 else repr(dict(combo))


def fit_grid(name: str, train: Samples, valid: Samples, *, grid: Mapping[str, Sequence[Any]] | None = None,
             params: Mapping[str, Any] | None = None, jobs: int = 1, checkpoint: str | Path | None = None):
    """Fit ``name`` with its search-space grid (or ``grid``) searched on ``valid``; (model, Selection)."""
    _check_train(name, train)
    space = model_class(name).search_space()
    grid = dict(space.grid if grid is None else grid)
    params = dict(params or {})
    if not len(valid) or not grid:
        chosen = {**params, **space.default} if grid else params
        note = space.note if grid else "defaults"
        return _fit(name, chosen, train, valid, jobs, checkpoint), Selection(name, chosen, {}, note)
    best, scores = None, {}
    for combo in _combinations(grid):
        model = _fit(name, {**params, **combo}, train, valid, jobs, checkpoint)
        score = mean_true_goal_prob(valid, model.predict_proba(valid))
        scores[_label(combo)] = score
        if best is None or score > best[0] + 1e-12:
            best = (score, combo, model)
    return best[2], Selection(name, {**params, **best[1]}, scores, "chosen by validation true-goal prob")


def fit_per_scenario(name: str, train: Samples, valid: Samples, *, grid: Mapping[str, Sequence[Any]] | None = None,
                     params: Mapping[str, Any] | None = None, jobs: int = 1, checkpoint: str | Path | None = None):
    """Fit ``name`` with each grid parameter chosen per scenario on that scenario's validation
    queries (the parameter becomes a dict scenario -> value); (model, Selection)."""
    _check_train(name, train)
    space = model_class(name).search_space()
    grid = dict(space.grid if grid is None else grid)
    params = dict(params or {})
    scenarios = sorted(set(train["scenario"].tolist()))
    combos = _combinations(grid)
    fitted = [(c, _fit(name, {**params, **c}, train, valid, jobs, checkpoint)) for c in combos] if len(valid) else []
    chosen: dict[str, dict[str, Any]] = {k: {} for k in grid}
    scores: dict[str, dict[str, float]] = {sc: {} for sc in scenarios}
    for sc in scenarios:
        mask = valid["scenario"] == sc if len(valid) else np.zeros(0, bool)
        if not mask.any():
            continue  # the model's own default for this scenario (e.g. the authors' value)
        sub, best = valid.select(mask), None
        for combo, model in fitted:
            s = mean_true_goal_prob(sub, model.predict_proba(sub))
            scores[sc][_label(combo)] = s
            if best is None or s > best[0] + 1e-12:
                best = (s, combo)
        for k, v in best[1].items():
            chosen[k][sc] = v
    final = {**params, **{k: (v or space.default.get(k)) for k, v in chosen.items()}}
    model = _fit(name, final, train, valid, jobs, checkpoint)
    note = "per scenario, chosen by validation true-goal prob"
    if any(not scores[sc] for sc in scenarios):
        note += "; " + (space.note or "scenarios without validation samples use the model's defaults")
    return model, Selection(name, final, scores, note)


def fit_model(name: str, train: Samples, valid: Samples, *, chosen: Mapping[str, Selection] | None = None,
              params: Mapping[str, Any] | None = None, grid: Mapping[str, Sequence[Any]] | None = None,
              jobs: int = 1, checkpoint: str | Path | None = None):
    """Fit one registered model with the search its class declares; (model, Selection).
    ``checkpoint``: a folder for the training state of a model whose ``fit`` takes one (the LSTM
    resumes a killed fit there; the trained model does not depend on it)."""
    space = model_class(name).search_space()
    chosen = chosen or {}
    if space.share_from and space.share_from in chosen:
        src = chosen[space.share_from]
        shared = {k: src.params[k] for k in space.grid if k in src.params}
        _check_train(name, train)
        all_params = {**(params or {}), **shared}
        return _fit(name, all_params, train, valid, jobs, checkpoint), Selection(
            name, all_params, {}, f"{space.share_from}'s hyper-parameters (as in the paper)")
    if space.per_scenario:
        return fit_per_scenario(name, train, valid, grid=grid, params=params, jobs=jobs, checkpoint=checkpoint)
    return fit_grid(name, train, valid, grid=grid, params=params, jobs=jobs, checkpoint=checkpoint)


def fit_models(names: Sequence[str], train: Samples, valid: Samples, *,
               params: Mapping[str, Mapping[str, Any]] | None = None,
               log: Callable[[str], Any] = print, progress: bool = False, jobs: int = 1
               ) -> tuple[dict[str, Any], dict[str, Selection]]:
    """Fit every named model (``params``: extra constructor parameters per model name); a model that
    shares another's parameters is fitted after it. ``progress``: models that train for long show
    progress bars (:func:`recognizer.models.training_progress`)."""
    models: dict[str, Any] = {}
    sel: dict[str, Selection] = {}
    names = list(names)
    order = sorted(names, key=lambda n: model_class(n).search_space().share_from in names)
    params = params or {}
    for name in order:
        log(f"training {name} on {len(np.unique(train['sample_id'])) if len(train) else 0} queries ...")
        with training_progress(progress):
            models[name], sel[name] = fit_model(name, train, valid, chosen=sel, params=params.get(name), jobs=jobs)
    return {n: models[n] for n in names}, sel


def context_subset(test: Samples, max_queries: int | None, seed: int = 0, *, whole_pairs: bool = False) -> np.ndarray:
    """Rows of a seeded random subset of at most ``max_queries`` queries per scenario (all rows when None).

    ``whole_pairs``: for a model whose posterior depends on a vehicle's earlier queries
    (``model.sequential``, e.g. IGP2 smoothed over time), the subset is made of whole (recording,
    ego, target) sequences, taken in a seeded random order while they fit in ``max_queries``."""
    keep = np.ones(len(test), bool)
    if max_queries is None or not len(test):
        return keep
    rng = np.random.default_rng(seed)
    for sc in sorted(set(test["scenario"].tolist())):
        rows = test["scenario"] == sc
        ids = np.unique(test["sample_id"][rows])
        if len(ids) <= max_queries:
            continue
        if not whole_pairs:
            chosen = rng.choice(ids, size=max_queries, replace=False)
        else:
            idx = np.flatnonzero(rows)
            first = np.unique(test["sample_id"][idx], return_index=True)[1]  # one row per query
            pair = np.array([f"{test['recording'][i]}\0{test['ego_id'][i]}\0{test['target_id'][i]}"
                             for i in idx[first]])
            names, inv, size = np.unique(pair, return_inverse=True, return_counts=True)
            order = rng.permutation(len(names))
            fits = np.cumsum(size[order]) <= max_queries
            chosen = ids[np.isin(inv, order[fits])]
        keep[rows] = np.isin(test["sample_id"][rows], chosen)
    return keep


PROGRESS_CHUNKS = 50
"""A model that needs query contexts (slow: IGP2 plans each query) predicts in this many chunks, one
progress step each: chunks of whole queries, or of whole (scenario, recording, ego, target) sequences for a
``sequential`` model, so that every posterior is the one a single call gives."""


def _predict_in_chunks(name: str, model, test: Samples, context, progress: bool) -> np.ndarray:
    """``model.predict_proba(test, context=context)`` a chunk at a time (see :data:`PROGRESS_CHUNKS`), with a
    progress bar over the queries."""
    from tqdm import tqdm

    if getattr(model, "sequential", False):
        key = np.array(["\0".join(map(str, k)) for k in zip(test["scenario"], test["recording"], test["ego_id"],
                                                               test["target_id"])], dtype=object)
    else:
        key = test["sample_id"]
    groups, inv = np.unique(key, return_inverse=True)
    chunks = [c for c in np.array_split(np.arange(len(groups)), min(PROGRESS_CHUNKS, len(groups))) if len(c)]
    out = np.empty(len(test))
    with tqdm(total=len(np.unique(test["sample_id"])), desc=f"evaluate {name}", unit="query",
              disable=not progress) as bar:
        for chunk in chunks:
            rows = np.isin(inv.ravel(), chunk)
            out[rows] = model.predict_proba(test.select(rows), context=context)
            bar.update(len(np.unique(test["sample_id"][rows])))
    return out


def evaluate_models(models: Mapping[str, Any], test: Samples, scenarios: Sequence[str], *, context=None,
                    max_context_queries: int | None = None, seed: int = 0, progress: bool = False) -> list[dict]:
    """One ``metrics.json`` document per scenario with every model's metrics on ``test``; models
    that need a query context (``needs_context``) get ``context``, on at most ``max_context_queries``
    queries per scenario (a seeded subset, reported in the metrics) when given, with a progress bar
    when ``progress``."""
    probs = {}
    for name, m in models.items():
        if not len(test):
            break
        if getattr(m, "needs_context", False):
            if context is None:
                raise TrainingError(f"{name}: this model needs query contexts of the test recordings")
            keep = context_subset(test, max_context_queries, seed, whole_pairs=bool(getattr(m, "sequential", False)))
            p = np.full(len(test), np.nan)
            p[keep] = _predict_in_chunks(name, m, test.select(keep), context, progress)
            probs[name] = p
        else:
            probs[name] = np.asarray(m.predict_proba(test))
    docs = []
    for sc in scenarios:
        if len(test) and (test["scenario"] == sc).any():
            docs.append(scenario_metrics(sc, test, probs))
        else:
            docs.append({"scenario": sc, "models": {}, "note": "no test samples"})
    return docs
