"""The estimator interface every goal-recognition model shares, with scikit-learn's conventions.

* ``__init__`` only stores its keyword arguments (no checks, no derived state);
  :meth:`GoalRecognitionModel.fit` validates them (:meth:`~GoalRecognitionModel.validate_params`),
  learns, sets attributes that end in ``_`` and returns ``self``;
* :meth:`~GoalRecognitionModel.get_params` / :meth:`~GoalRecognitionModel.set_params`;
* a model that is used before it is fitted raises :class:`NotFittedError`;
* each model declares its hyper-parameter :class:`SearchSpace` (the training runner asks the
  model, it never switches on model names) and what it supports (:attr:`~GoalRecognitionModel.supports`:
  ``"explain"``, ``"draw"``, ``"verify"``);
* a model that needs more than the feature row (an inverse planner, a sequence model over
  trajectories) sets ``needs_context = True`` and receives a
  :class:`~recognizer.features.context.QueryContext` (road map, the target's observed trajectory with
  the frames the ego could not see, the ego's view, the generated goals).

The posterior is the paper's equation::

    P(g | o) = L(o | g) P(g) / sum_{g'} L(o | g') P(g')

over the goals of one query (rows with one ``sample_id``), with uniform priors unless priors
are given per scenario goal (``{"bendplatz": (0.32, 0.22, 0.44, 0.02)}``, e.g. from
:func:`scenario_priors`). If every ``L * P`` of a query is 0 the posterior of that query is
uniform and :attr:`Posterior.uniform_fallback` says so; no NaN is ever returned.
"""

from __future__ import annotations

import contextlib
import contextvars
import inspect
import json
import os
from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar, Mapping, Sequence

import numpy as np

from recognizer.atomic import write_text
from recognizer.errors import OgritSimError
from recognizer.samples import Samples
from recognizer.schema import ALL_FEATURES

if TYPE_CHECKING:  # pragma: no cover
    from recognizer.features import QueryContext

FILE_FORMAT = "ogrit-sim-model"
FILE_VERSION = 1
UNSEEN_LIKELIHOOD = 0.5
"""Likelihood of a goal whose tree does not exist (goal type unseen in training), as in the authors' code."""


class ModelError(OgritSimError, ValueError):
    """A model is misused: bad parameter, bad input table, unknown name."""


class NotFittedError(ModelError):
    """A model was asked to predict, explain or save before it was fitted."""


class ModelFileError(ModelError):
    """A model file is missing, corrupt, truncated, foreign or of another version."""


@dataclass(frozen=True)
class Posterior:
    """Per-row result of :meth:`GoalRecognitionModel.posterior`; ``uniform_fallback`` marks
    the rows of queries whose ``L * P`` are all 0 (their probabilities are 1 / n_goals)."""

    probability: np.ndarray  # (n_rows,)
    likelihood: np.ndarray  # (n_rows,)
    prior: np.ndarray  # (n_rows,) unnormalised prior weight
    uniform_fallback: np.ndarray  # (n_rows,) bool


@dataclass(frozen=True)
class SearchSpace:
    """A model's hyper-parameter search, declared by the model (see :meth:`GoalRecognitionModel.search_space`).

    Attributes:
        grid: parameter -> candidate values, tried one parameter combination at a time.
        per_scenario: choose the value separately for each scenario (the parameter then
            takes a dict scenario -> value), as GRIT's per-scenario trees do.
        default: parameters used when there are no validation samples.
        share_from: take these parameters from the chosen parameters of another model when it
            is trained in the same run (OGRIT-Oracle uses OGRIT's, as in the paper).
        note: what the default means (e.g. "the paper's lambda = 1e-4").
    """

    grid: Mapping[str, tuple] = field(default_factory=dict)
    per_scenario: bool = False
    default: Mapping[str, Any] = field(default_factory=dict)
    share_from: str | None = None
    note: str = ""


_PROGRESS = contextvars.ContextVar("ogrit_sim_training_progress", default=False)


@contextlib.contextmanager
def training_progress(enabled: bool = True):
    """Within this block, models that train for long show progress bars (the LSTM: one bar per goal
    type, one step an epoch); off by default, so a library call prints nothing. Never a
    hyper-parameter: it changes no model and is not saved."""
    token = _PROGRESS.set(bool(enabled))
    try:
        yield
    finally:
        _PROGRESS.reset(token)


def show_progress() -> bool:
    """Whether a model's training should show progress now (see :func:`training_progress`)."""
    return _PROGRESS.get()


def _check_priors(priors: Mapping[str, Sequence[float]] | None) -> dict[str, tuple[float, ...]] | None:
    if priors is None:
        return None
    if not isinstance(priors, Mapping):
        raise ModelError(f"priors must map scenario name -> per-goal priors, got {type(priors).__name__}")
    out = {}
    for sc, vals in priors.items():
        try:
            a = np.asarray(vals, dtype=float)
        except (TypeError, ValueError):
            raise ModelError(f"priors[{sc!r}]: not a list of numbers: {vals!r}") from None
        if a.ndim != 1 or not len(a) or not np.all(np.isfinite(a)) or np.any(a < 0) or not a.sum() > 0:
            raise ModelError(f"priors[{sc!r}] must be non-negative finite numbers with a positive sum, got {vals!r}")
        out[str(sc)] = tuple(float(v) for v in a)
    return out


def scenario_priors(scenarios: Sequence) -> dict[str, tuple[float, ...]]:
    """Goal priors (``Scenario.priors``) of the given :class:`~recognizer.scenario.Scenario` objects that
    give them, by scenario name."""
    return {sc.name: sc.priors for sc in scenarios if sc.priors is not None}


def row_priors(samples: Samples, priors: Mapping[str, Sequence[float]] | None) -> np.ndarray:
    """Unnormalised prior of every row (n_rows,).

    Rows of a scenario without priors get 1 (uniform); a row whose goal index is not
    one of its scenario's goals (e.g. -1 for a generated goal that is no scenario
    goal) gets the mean prior of that scenario's goals.
    """
    out = np.ones(len(samples))
    priors = _check_priors(priors)
    if not priors:
        return out
    for sc, vals in priors.items():
        rows = np.flatnonzero(samples["scenario"] == sc)
        v, g = np.asarray(vals), samples["goal_index"][rows]
        out[rows] = np.where((g >= 0) & (g < len(v)), v[np.clip(g, 0, len(v) - 1)], v.mean())
    return out


def normalise_groups(weights: np.ndarray, group: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Normalise ``weights`` (n,) within groups (``group``: inverse index (n,)) with
    ``np.bincount``; returns (probabilities, uniform_fallback): a group summing to 0 is uniform."""
    total = np.bincount(group, weights=weights)[group]
    count = np.bincount(group)[group]
    zero = ~(total > 0)
    prob = np.where(zero, 1.0 / np.maximum(count, 1), weights / np.where(zero, 1.0, total))
    return prob, zero


def check_features(model_name: str, features: Sequence[str] | None, default: Sequence[str]) -> list[str]:
    """The model's feature list (``default`` when None): distinct names of ``schema.ALL_FEATURES``."""
    feats = list(default if features is None else features)
    unknown = [f for f in feats if f not in ALL_FEATURES]
    if unknown or not feats or len(set(feats)) != len(feats) or not all(isinstance(f, str) for f in feats):
        raise ModelError(f"{model_name}: features must be distinct names from schema.ALL_FEATURES; "
                         f"bad: {unknown or feats}")
    return feats


class GoalRecognitionModel(ABC):
    """The estimator interface every goal-recognition model shares (see the module docstring).

    Subclasses set :attr:`name` (the registry name), implement ``fit``, ``likelihood``,
    ``_state`` / ``_set_state`` (what :meth:`save` writes and loading restores), and
    optionally ``explain`` (then list ``"explain"`` in :attr:`supports`),
    :meth:`validate_params` and :meth:`search_space`.
    """

    name: ClassVar[str] = ""
    supports: ClassVar[frozenset[str]] = frozenset()
    needs_context: ClassVar[bool] = False
    sequential: ClassVar[bool] = False
    """True when a query's posterior depends on the vehicle's earlier queries (IGP2 smoothed over
    time): an evaluation on a subset takes whole (ego, target) sequences."""
    all_visible: ClassVar[bool] = False
    """True for an upper bound that reads every feature's true value as if nothing were occluded
    (OGRIT-Oracle): experiments score it as if every target were visible (the stress tests)."""

    def __init__(self, *, priors: Mapping[str, Sequence[float]] | None = None):
        self.priors = priors

    # -------------------------------------------------------------- parameters
    @classmethod
    def _param_names(cls) -> list[str]:
        return [p for p in inspect.signature(cls.__init__).parameters if p != "self"]

    def _keep_params(self, args: Mapping[str, Any]) -> None:
        """Store a subclass constructor's keyword arguments (its ``locals()``) as attributes."""
        for k, v in args.items():
            if k not in ("self", "__class__", "priors"):
                setattr(self, k, v)

    def get_params(self) -> dict[str, Any]:
        """The constructor's keyword arguments (JSON-compatible)."""
        return {p: getattr(self, p) for p in self._param_names()}

    def set_params(self, **params: Any) -> "GoalRecognitionModel":
        """Set constructor parameters (validated at the next ``fit``); returns ``self``."""
        allowed = self._param_names()
        unknown = [p for p in params if p not in allowed]
        if unknown:
            raise ModelError(f"model {self.name!r} has no parameter(s) {', '.join(unknown)}; valid: {', '.join(allowed)}")
        for k, v in params.items():
            setattr(self, k, v)
        return self

    def validate_params(self) -> None:
        """Check the stored parameters; raise :class:`ModelError` naming the bad one. Called by ``fit``
        and when a model file is loaded."""
        _check_priors(self.priors)

    @classmethod
    def search_space(cls) -> SearchSpace:
        """The hyper-parameters to choose on validation data (default: none, fit with the defaults)."""
        return SearchSpace(note="defaults")

    # -------------------------------------------------------------- interface
    @abstractmethod
    def fit(self, samples: Samples, *, valid: Samples | None = None) -> "GoalRecognitionModel":
        """Learn from a samples table (``valid``: validation samples for early stopping, if the model
        uses them); returns ``self``."""

    @abstractmethod
    def likelihood(self, samples: Samples, context: "QueryContext | None" = None) -> np.ndarray:
        """Goal likelihood L(o|g) of each row, shape (n_rows,), in [0, inf)."""

    def features_read(self, goal_type: str, scenario: str | None = None,
                      goal_index: int | None = None) -> frozenset[str]:
        """The feature columns :meth:`likelihood` reads for a goal of ``goal_type`` (scenario goal
        ``goal_index`` of ``scenario``). The online recognizer leaves the costly indicators
        (:data:`~recognizer.schema.OPTIONAL_FEATURES`) that are not in it uncomputed (NaN, named in
        :attr:`Samples.not_computed`). Default: every feature of ``feature_list`` (all when the
        model has none), so a model that does not override this gets full rows."""
        return frozenset(getattr(self, "feature_list", ALL_FEATURES))

    def learned(self, goal_type: str, scenario: str | None = None, goal_index: int | None = None) -> bool:
        """Whether the fitted model learned anything for a goal of ``goal_type`` (scenario goal
        ``goal_index`` of ``scenario``); False: its likelihood is the constant :data:`UNSEEN_LIKELIHOOD`
        (no tree, no network for it). A model trained on another scenario learned none of a
        scenario's goals. Default True (a model that learns nothing per goal, e.g. IGP2)."""
        return True

    def explain(self, samples: Samples, row: int, context: "QueryContext | None" = None) -> str:
        """A sentence saying why row ``row`` got its likelihood (models listing ``"explain"`` in :attr:`supports`)."""
        raise ModelError(f"model {self.name!r} does not support explain (supports: {sorted(self.supports) or 'nothing'})")

    @abstractmethod
    def _state(self) -> dict[str, Any]:
        """Learned state as JSON-compatible data (written under ``"trees"``)."""

    @abstractmethod
    def _set_state(self, state: Mapping[str, Any], source: str) -> None:
        """Restore what :meth:`_state` returned; raise ModelFileError if malformed."""

    # -------------------------------------------------------------- shared
    def is_fitted(self) -> bool:
        """True when the model has learned state: an attribute ending in ``_`` (set by ``fit`` or a file),
        as scikit-learn's ``check_is_fitted`` looks for."""
        return any(k.endswith("_") and not k.startswith("_") for k in vars(self))

    def check_is_fitted(self) -> None:
        """Raise :class:`NotFittedError` unless the model is fitted."""
        if not self.is_fitted():
            raise NotFittedError(f"{self.name}: the model is not fitted (call fit or load_model first)")

    def _check_context(self, samples: Samples, context) -> None:
        if self.needs_context and context is None:
            raise ModelError(f"{self.name}: this model needs a QueryContext (road map, observed trajectories, "
                             f"goals) for {samples.source}; pass context=")

    def posterior(self, samples: Samples, *, priors: Mapping[str, Sequence[float]] | None = None,
                  context: "QueryContext | None" = None) -> Posterior:
        """Likelihoods, priors and posteriors of every row; ``priors`` overrides ``self.priors``."""
        self._check_context(samples, context)
        lik = np.asarray(self.likelihood(samples, context), dtype=float)
        if lik.shape != (len(samples),) or not np.all(np.isfinite(lik)) or np.any(lik < 0):
            raise ModelError(f"{self.name}: likelihood() returned invalid values (shape {lik.shape})")
        prior = row_priors(samples, self.priors if priors is None else priors)
        _, group = samples.group_index()
        prob, fallback = normalise_groups(lik * prior, group)
        return Posterior(prob, lik, prior, fallback)

    def predict_proba(self, samples: Samples, *, priors: Mapping[str, Sequence[float]] | None = None,
                      context: "QueryContext | None" = None) -> np.ndarray:
        """Posterior P(g|o) of every row (n_rows,), normalised within each ``sample_id``."""
        return self.posterior(samples, priors=priors, context=context).probability

    def to_dict(self) -> dict[str, Any]:
        """The versioned, JSON-compatible document that :func:`~recognizer.models.files.load_model` reads."""
        self.check_is_fitted()
        return {"format": FILE_FORMAT, "version": FILE_VERSION, "model": self.name,
                "params": self.get_params(), "trees": self._state()}

    def save(self, path: str | os.PathLike) -> Path:
        """Write the model as versioned JSON to ``path``, atomically."""
        return write_text(path, json.dumps(self.to_dict(), indent=1, allow_nan=False))
