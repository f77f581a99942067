"""Training with the paper's hyper-parameter selection, and evaluation per scenario.

* OGRIT: one set of trees for all training scenarios; lambda (``ccp_alpha``) from the
  grid {1e-3, 3e-4, 1e-4} chosen by the mean validation true-goal probability (mean of
  the per-scenario means, so every scenario counts the same).
* OGRIT-Oracle: the same hyper-parameters as the chosen OGRIT (as in the paper).
* GRIT: per-scenario trees; lambda per scenario from :data:`GRIT_GRID` by that
  scenario's validation true-goal probability.
* any other registered model (``recognizer.model.make_model(name)``) is fitted with
  its defaults.

Without validation samples the paper's values are used (OGRIT lambda = 1e-4, GRIT
the authors' per-scenario values) and the selection says so.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence

import numpy as np

from experiments.metrics import query_metrics, scenario_metrics
from recognizer.samples import Samples
from recognizer.errors import OgritSimError

OGRIT_GRID = (1e-3, 3e-4, 1e-4)
GRIT_GRID = (1e-2, 3e-3, 1e-3, 3e-4, 1e-4)
PAPER_LAMBDA = 1e-4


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


def _make(name: str, **params):
    from recognizer.model import make_model

    return make_model(name, **params)


def _check_train(name: str, train: Samples) -> None:
    if not len(train):
        raise TrainingError(f"{name}: no training samples (the training recordings gave no queries: "
                            "longer recordings or more traffic are needed)")


def fit_ogrit(train: Samples, valid: Samples, *, name: str = "ogrit", grid: Sequence[float] = OGRIT_GRID,
              params: Mapping[str, Any] | None = None):
    """Fit OGRIT (or any model with ``ccp_alpha``) with lambda chosen on ``valid``; (model, Selection)."""
    _check_train(name, train)
    params = dict(params or {})
    if not len(valid):
        model = _make(name, **params, ccp_alpha=PAPER_LAMBDA).fit(train)
        return model, Selection(name, {**params, "ccp_alpha": PAPER_LAMBDA}, {},
                                "no validation samples: the paper's lambda = 1e-4")
    best, scores = None, {}
    for lam in grid:
        model = _make(name, **params, ccp_alpha=lam).fit(train)
        score = mean_true_goal_prob(valid, model.predict_proba(valid))
        scores[repr(lam)] = score
        if best is None or score > best[0] + 1e-12:
            best = (score, lam, model)
    return best[2], Selection(name, {**params, "ccp_alpha": best[1]}, scores, "chosen by validation true-goal prob")


def fit_grit(train: Samples, valid: Samples, *, grid: Sequence[float] = GRIT_GRID,
             params: Mapping[str, Any] | None = None):
    """Fit GRIT with lambda chosen per scenario on ``valid``; (model, Selection)."""
    from recognizer.model import GRIT_CCP_ALPHA, GRIT_DEFAULT_CCP_ALPHA

    _check_train("grit", train)
    params = dict(params or {})
    scenarios = sorted(set(train["scenario"].tolist()))
    chosen: dict[str, float] = {}
    scores: dict[str, dict[str, float]] = {sc: {} for sc in scenarios}
    fitted = {lam: _make("grit", **params, ccp_alpha=lam).fit(train) for lam in grid} if len(valid) else {}
    for sc in scenarios:
        mask = valid["scenario"] == sc if len(valid) else np.zeros(0, bool)
        if not mask.any():
            chosen[sc] = float(GRIT_CCP_ALPHA.get(sc, GRIT_DEFAULT_CCP_ALPHA))
            continue
        sub = valid.select(mask)
        best = None
        for lam, model in fitted.items():
            s = mean_true_goal_prob(sub, model.predict_proba(sub))
            scores[sc][repr(lam)] = s
            if best is None or s > best[0] + 1e-12:
                best = (s, lam)
        chosen[sc] = best[1]
    model = _make("grit", **params, ccp_alpha=chosen).fit(train)
    note = "per scenario, chosen by validation true-goal prob"
    if any(not scores[sc] for sc in scenarios):
        note += "; scenarios without validation samples use the authors' values"
    return model, Selection("grit", {**params, "ccp_alpha": chosen}, scores, note)


def fit_models(names: Sequence[str], train: Samples, valid: Samples, *,
               ogrit_params: Mapping[str, Any] | None = None,
               ogrit_grid: Sequence[float] = OGRIT_GRID, grit_grid: Sequence[float] = GRIT_GRID,
               log=print) -> tuple[dict[str, Any], dict[str, Selection]]:
    """Fit every named model; OGRIT-Oracle reuses OGRIT's chosen lambda when OGRIT is fitted first."""
    models: dict[str, Any] = {}
    sel: dict[str, Selection] = {}
    order = sorted(names, key=lambda n: (n != "ogrit", n != "grit", n != "ogrit_oracle"))
    for name in order:
        log(f"training {name} on {len(np.unique(train['sample_id'])) if len(train) else 0} queries ...")
        if name == "ogrit":
            models[name], sel[name] = fit_ogrit(train, valid, grid=ogrit_grid, params=ogrit_params)
        elif name == "ogrit_oracle" and "ogrit" in sel:
            lam = sel["ogrit"].params["ccp_alpha"]
            _check_train(name, train)
            models[name] = _make(name, ccp_alpha=lam).fit(train)
            sel[name] = Selection(name, {"ccp_alpha": lam}, {}, "OGRIT's hyper-parameters (as in the paper)")
        elif name == "ogrit_oracle":
            models[name], sel[name] = fit_ogrit(train, valid, name=name, grid=ogrit_grid)
        elif name == "grit":
            models[name], sel[name] = fit_grit(train, valid, grid=grit_grid)
        else:
            _check_train(name, train)
            models[name] = _make(name).fit(train)
            sel[name] = Selection(name, {}, {}, "defaults")
    return {n: models[n] for n in names}, sel


def evaluate(models: Mapping[str, Any], test: Samples, scenarios: Sequence[str]) -> list[dict]:
    """One ``metrics.json`` document per scenario with every model's metrics on ``test``."""
    probs = {name: np.asarray(m.predict_proba(test)) for name, m in models.items()} if len(test) else {}
    docs = []
    for sc in scenarios:
        if len(test) and (test["scenario"] == sc).any():
            docs.append(scenario_metrics(sc, test, probs))
        else:
            docs.append({"scenario": sc, "models": {}, "note": "no test samples"})
    return docs
