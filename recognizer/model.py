"""Goal-recognition models: OGRIT, GRIT and OGRIT-Oracle, their posteriors,
explanations and versioned JSON files.

Every model implements :class:`GoalRecognitionModel`: ``fit(samples)``,
``likelihood(samples)`` (one L(o|g) per row), ``predict_proba(samples)`` (the
posterior, normalised within each ``sample_id``) and ``explain(samples, row)``.
The posterior is the paper's equation::

    P(g | o) = L(o | g) P(g) / sum_{g'} L(o | g') P(g')

over the goals of one query, with uniform priors unless priors are given per
scenario goal (``{"bendplatz": (0.32, 0.22, 0.44, 0.02)}``, e.g. from
:func:`scenario_priors`). A goal whose tree does not exist (goal type unseen in
training) has likelihood :data:`UNSEEN_LIKELIHOOD` = 0.5, as in the authors' code.
If every ``L * P`` of a query is 0 the posterior of that query is uniform and
:attr:`Posterior.uniform_fallback` says so; no NaN is ever returned.

Models: ``ogrit`` (one occlusion-aware tree per goal type over ALL_FEATURES; a
possibly-missing feature only below its indicator's False branch), ``grit`` (one tree
per goal of a scenario over ``schema.NEVER_MISSING``) and ``ogrit_oracle`` (one tree
per goal type over every feature's true value, indicators as ordinary features).

>>> model = make_model("ogrit", ccp_alpha=1e-4)          # doctest: +SKIP
>>> model.fit(train).save("ogrit.json")                   # doctest: +SKIP
>>> load_model("ogrit.json").predict_proba(test)          # doctest: +SKIP
"""

from __future__ import annotations

import inspect
import json
from abc import ABC, abstractmethod
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar, Mapping, Sequence

import numpy as np

from recognizer.atomic import write_text
from recognizer.explain import INDICATOR_MEANING, describe_condition, describe_path, feature_label  # noqa: F401
from recognizer.samples import Samples
from recognizer.schema import ALL_FEATURES, NEVER_MISSING, POSSIBLY_MISSING
from recognizer.tree import OcclusionAwareTree
from recognizer.errors import OgritSimError

FILE_FORMAT = "ogrit-sim-model"
FILE_VERSION = 1
UNSEEN_LIKELIHOOD = 0.5
# ccp_alpha of the authors' GRIT baseline per scenario; other scenarios use GRIT_DEFAULT_CCP_ALPHA.
GRIT_CCP_ALPHA: Mapping[str, float] = {
    "bendplatz": 0.00127, "frankenburg": 0.00616, "heckstrasse": 0.00298, "neuweiler": 0.001,
}
GRIT_DEFAULT_CCP_ALPHA = 0.001


class ModelError(OgritSimError, ValueError):
    """A model is misused: unknown name or parameter, not fitted, bad priors or row."""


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


def scenario_priors(scenarios: Sequence) -> dict[str, tuple[float, ...]]:
    """Goal priors (``Scenario.priors``) of the given :class:`~recognizer.scenario.Scenario` objects that
    give them, by scenario name."""
    return {sc.name: sc.priors for sc in scenarios if sc.priors is not None}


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
            raise ModelError(f"priors of scenario {sc!r} are not numbers: {vals!r}") from None
        if a.ndim != 1 or len(a) == 0 or not np.all(np.isfinite(a)) or np.any(a < 0) or a.sum() <= 0:
            raise ModelError(f"priors of scenario {sc!r} must be a non-empty list of finite numbers >= 0 "
                             f"with a positive sum, got {vals!r}")
        out[str(sc)] = tuple(float(v) for v in a)
    return out


def row_priors(samples: Samples, priors: Mapping[str, Sequence[float]] | None) -> np.ndarray:
    """Prior weight of each row (n_rows,): ``priors[scenario][goal_index]``.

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


class GoalRecognitionModel(ABC):
    """The estimator interface every goal-recognition model shares.

    ``__init__`` stores keyword parameters only; ``fit`` learns, returns ``self`` and
    sets attributes ending in ``_``. Subclasses define :attr:`name`, ``fit``,
    ``likelihood``, ``explain`` and the two hooks ``_state`` / ``_set_state`` used by
    :meth:`save` and :func:`load_model`.
    """

    name: ClassVar[str] = ""

    def __init__(self, *, priors: Mapping[str, Sequence[float]] | None = None):
        self.priors = _check_priors(priors)

    # -------------------------------------------------------------- interface
    @abstractmethod
    def fit(self, samples: Samples) -> "GoalRecognitionModel":
        """Learn from a samples table; returns ``self``."""

    @abstractmethod
    def likelihood(self, samples: Samples) -> np.ndarray:
        """Goal likelihood L(o|g) of each row, shape (n_rows,), in [0, 1]."""

    @abstractmethod
    def explain(self, samples: Samples, row: int) -> str:
        """A sentence saying why row ``row`` got its likelihood."""

    @abstractmethod
    def _state(self) -> dict[str, Any]:
        """Learned state as JSON-compatible data (written under ``"trees"``)."""

    @abstractmethod
    def _set_state(self, state: Mapping[str, Any], source: str) -> None:
        """Restore what :meth:`_state` returned; raise ModelFileError if malformed."""

    # -------------------------------------------------------------- shared
    def get_params(self) -> dict[str, Any]:
        """The constructor's keyword arguments (JSON-compatible)."""
        return {p: getattr(self, p) for p in inspect.signature(type(self).__init__).parameters if p != "self"}

    def posterior(self, samples: Samples, *, priors: Mapping[str, Sequence[float]] | None = None) -> Posterior:
        """Likelihoods, priors and posteriors of every row; ``priors`` overrides ``self.priors``."""
        lik = np.asarray(self.likelihood(samples), dtype=float)
        if lik.shape != (len(samples),) or not np.all(np.isfinite(lik)) or np.any(lik < 0):
            raise ModelError(f"{self.name}: likelihood() returned invalid values (shape {lik.shape})")
        prior = row_priors(samples, self.priors if priors is None else priors)
        _, group = samples.group_index()
        prob, fallback = normalise_groups(lik * prior, group)
        return Posterior(prob, lik, prior, fallback)

    def predict_proba(self, samples: Samples, *, priors: Mapping[str, Sequence[float]] | None = None) -> np.ndarray:
        """Posterior P(g|o) of every row (n_rows,), normalised within each ``sample_id``."""
        return self.posterior(samples, priors=priors).probability

    def to_dict(self) -> dict[str, Any]:
        return {"format": FILE_FORMAT, "version": FILE_VERSION, "model": self.name,
                "params": self.get_params(), "trees": self._state()}

    def save(self, path: str | Path) -> Path:
        """Write the model as versioned JSON to ``path``, atomically."""
        text = json.dumps(self.to_dict(), indent=1, allow_nan=False)
        return write_text(path, text)


class TreeModel(GoalRecognitionModel):
    """A model with one :class:`OcclusionAwareTree` per key (goal type or scenario goal)."""

    default_features: ClassVar[tuple[str, ...]] = ALL_FEATURES
    # True: a possibly-missing feature is usable only below its indicator's False branch
    # and is masked (NaN) at prediction time when its indicator is true.
    restrict_missing: ClassVar[bool] = True

    def __init__(self, *, features: Sequence[str] | None = None, max_depth: int = 7, min_samples_leaf: int = 10,
                 alpha: float = 1.0, ccp_alpha: float = 1e-4, lookahead: bool = True,
                 balance_scenarios: bool = True, priors: Mapping[str, Sequence[float]] | None = None):
        super().__init__(priors=priors)
        feats = list(self.default_features if features is None else features)
        unknown = [f for f in feats if f not in ALL_FEATURES]
        if unknown or not feats or len(set(feats)) != len(feats):
            raise ModelError(f"{self.name}: features must be distinct names from schema.ALL_FEATURES; "
                             f"bad: {unknown or feats}")
        self.features = feats
        self.max_depth = max_depth
        self.min_samples_leaf = min_samples_leaf
        self.alpha = alpha
        self.ccp_alpha = ccp_alpha
        self.lookahead = lookahead
        self.balance_scenarios = balance_scenarios
        self.trees_: dict[str, OcclusionAwareTree] = {}
        _ = self.possibly_missing  # raises ModelError if a feature lacks its indicator

    # ------------------------------------------------------------ per model
    @property
    def possibly_missing(self) -> dict[str, str]:
        """Possibly-missing feature -> indicator, restricted to ``features``."""
        if not self.restrict_missing:
            return {}
        pm = {f: ind for f, ind in POSSIBLY_MISSING.items() if f in self.features}
        lost = [f"{f} (needs {ind})" for f, ind in pm.items() if ind not in self.features]
        if lost:
            raise ModelError(f"{self.name}: possibly-missing feature(s) without their indicator in "
                             f"features: {', '.join(lost)}")
        return pm

    def row_keys(self, samples: Samples) -> np.ndarray:
        """Tree key of every row (n_rows,) of str: the goal type."""
        return samples["goal_type"].astype(str)

    def key_for(self, goal_type: str, scenario: str | None = None, goal_index: int | None = None) -> str:
        """Tree key of one goal (as :meth:`row_keys` gives for a row): its goal type."""
        return str(goal_type)

    def key_description(self, key: str) -> str:
        return f"goal type {key}"

    def ccp_alpha_for(self, key: str) -> float:
        return float(self.ccp_alpha)

    def mask(self, X: np.ndarray) -> np.ndarray:
        """Set each possibly-missing feature whose indicator is true to NaN (a copy)."""
        X = np.array(X, dtype=float)
        col = {f: i for i, f in enumerate(self.features)}
        for f, ind in self.possibly_missing.items():
            X[X[:, col[ind]] > 0.5, col[f]] = np.nan
        return X

    # ------------------------------------------------------------ fit/predict
    def fit(self, samples: Samples) -> "TreeModel":
        if not len(samples):
            raise ModelError(f"{self.name}: cannot fit on an empty samples table ({samples.source})")
        X = samples.matrix(self.features)
        y = samples["label"].astype(bool)
        w = scenario_weights(samples["scenario"]) if self.balance_scenarios else None
        keys = self.row_keys(samples)
        trees = {}
        for key in sorted(set(keys.tolist())):
            rows = keys == key
            tree = OcclusionAwareTree(max_depth=self.max_depth, min_samples_leaf=self.min_samples_leaf,
                                      alpha=self.alpha, ccp_alpha=self.ccp_alpha_for(key),
                                      possibly_missing=self.possibly_missing, lookahead=self.lookahead)
            tree.fit(X[rows], y[rows], feature_names=list(self.features),
                     sample_weight=None if w is None else w[rows])
            trees[key] = tree
        self.trees_ = trees
        return self

    def _check_fitted(self) -> None:
        if not self.trees_:
            raise ModelError(f"{self.name}: the model is not fitted (call fit or load_model first)")

    def likelihood(self, samples: Samples) -> np.ndarray:
        self._check_fitted()
        X = self.mask(samples.matrix(self.features))
        keys = self.row_keys(samples)
        out = np.full(len(samples), UNSEEN_LIKELIHOOD)
        for key in set(keys.tolist()):
            tree = self.trees_.get(key)
            if tree is not None:
                rows = np.flatnonzero(keys == key)
                out[rows] = self._predict(tree, key, X, rows, samples.source)
        return out

    def _predict(self, tree: OcclusionAwareTree, key: str, X: np.ndarray, rows: np.ndarray, source: str):
        try:
            return tree.predict(X[rows])
        except ValueError:  # a tree that tests a masked (missing) feature: name the row
            for r in rows:
                try:
                    tree.predict(X[r:r + 1])
                except ValueError as e:
                    raise ModelError(f"{source} row {r}: the tree of {self.key_description(key)} reads a "
                                     f"missing feature ({e})") from None
            raise

    def tree_for(self, key: str) -> OcclusionAwareTree | None:
        """The tree of ``key`` (see :meth:`row_keys`), or None if none was trained."""
        return self.trees_.get(key)

    def explain(self, samples: Samples, row: int) -> str:
        self._check_fitted()
        if not isinstance(row, (int, np.integer)) or not 0 <= row < len(samples):
            raise ModelError(f"row {row!r} is not a row of {samples.source} ({len(samples)} rows)")
        row = int(row)
        sid = samples["sample_id"][row]
        query = samples.select(samples["sample_id"] == sid)
        post = self.posterior(query)
        qrow = int(np.flatnonzero(np.flatnonzero(samples["sample_id"] == sid) == row)[0])
        goal = f"{samples['goal_type'][row]} (goal {samples['goal_index'][row]})"
        lik = f"{post.likelihood[qrow]:.4g}"
        key = str(self.row_keys(query)[qrow])
        tree = self.trees_.get(key)
        if tree is None:
            head = f"{goal} has likelihood {lik} because no tree was trained for {self.key_description(key)}"
        else:
            x = self.mask(query.matrix(self.features)[qrow:qrow + 1])[0]
            reasons = describe_path(tree, x)
            head = (f"{goal} has likelihood {lik} because {', '.join(reasons)}" if reasons
                    else f"{goal} has likelihood {lik} (its tree has no decision node)")
        tail = (f"posterior probability {post.probability[qrow]:.4g} among the {len(query)} goals of "
                f"sample {sid} (prior weight {post.prior[qrow]:.4g})")
        if post.uniform_fallback[qrow]:
            tail += "; every goal of this sample has likelihood x prior 0, so the posterior is uniform"
        return f"{head}; {tail}."

    # ------------------------------------------------------------ files
    def _state(self) -> dict[str, Any]:
        self._check_fitted()
        return {k: t.to_dict() for k, t in self.trees_.items()}

    def _set_state(self, state: Mapping[str, Any], source: str) -> None:
        if not isinstance(state, Mapping) or not state:
            raise ModelFileError(f"{source}: 'trees' must be a non-empty object")
        trees = {}
        for key, d in state.items():
            try:
                trees[str(key)] = OcclusionAwareTree.from_dict(d)
            except Exception as e:  # any malformed tree is a file error, never a deep crash
                raise ModelFileError(f"{source}: tree {key!r} is malformed: {e}") from None
            if tuple(trees[str(key)].feature_names_in_) != tuple(self.features):
                raise ModelFileError(f"{source}: tree {key!r} reads features {list(trees[str(key)].feature_names_in_)}"
                                     f", not the model's {self.features}")
        self.trees_ = trees


def scenario_weights(scenario: np.ndarray) -> np.ndarray:
    """Balancing weight per row: total rows / (rows of its scenario * number of scenarios)."""
    _, inv, counts = np.unique(scenario, return_inverse=True, return_counts=True)
    return len(scenario) / (counts[inv] * len(counts))


class OGRIT(TreeModel):
    """OGRIT: one occlusion-aware tree per goal type, shared across scenarios.

    ``features`` restricts the input features (e.g. ``("angle_to_goal",)``); a
    possibly-missing feature needs its indicator among them. At prediction time each
    possibly-missing feature whose indicator is true is set to NaN, so a tree that
    read it would raise instead of silently using an occluded value.
    """

    name = "ogrit"


class OGRITOracle(TreeModel):
    """OGRIT-Oracle: one tree per goal type that sees every feature's true value;
    indicators are ordinary features and nothing is masked."""

    name = "ogrit_oracle"
    restrict_missing = False


class GRIT(TreeModel):
    """GRIT: one tree per goal of one scenario (key ``"scenario:goal_index"``) over the
    features that are never missing (``schema.NEVER_MISSING``).

    ``ccp_alpha`` is one value or a dict scenario -> value (default: the authors'
    values, :data:`GRIT_CCP_ALPHA`, else :data:`GRIT_DEFAULT_CCP_ALPHA`).
    """

    name = "grit"
    default_features = NEVER_MISSING
    restrict_missing = False

    def __init__(self, *, features: Sequence[str] | None = None, max_depth: int = 7, min_samples_leaf: int = 1,
                 alpha: float = 1.0, ccp_alpha: float | Mapping[str, float] | None = None,
                 lookahead: bool = True, balance_scenarios: bool = False,
                 priors: Mapping[str, Sequence[float]] | None = None):
        if ccp_alpha is None:
            ccp_alpha = dict(GRIT_CCP_ALPHA)
        if isinstance(ccp_alpha, Mapping):
            ccp_alpha = {str(k): float(v) for k, v in ccp_alpha.items()}
        super().__init__(features=features, max_depth=max_depth, min_samples_leaf=min_samples_leaf, alpha=alpha,
                         ccp_alpha=ccp_alpha, lookahead=lookahead, balance_scenarios=balance_scenarios,
                         priors=priors)
        bad = [f for f in self.features if f in POSSIBLY_MISSING or f in POSSIBLY_MISSING.values()]
        if bad:
            raise ModelError(f"grit: features may be missing under occlusion, GRIT cannot use them: {bad}")

    def row_keys(self, samples: Samples) -> np.ndarray:
        sc = samples["scenario"].astype(str)
        gi = samples["goal_index"].astype(np.int64)
        return np.char.add(np.char.add(sc, ":"), gi.astype(str)).astype(object)

    def key_for(self, goal_type: str, scenario: str | None = None, goal_index: int | None = None) -> str:
        if scenario is None or goal_index is None:
            raise ModelError(f"grit has one tree per goal of a scenario: goal {goal_type!r} needs a scenario "
                             "and a goal_index")
        return f"{scenario}:{int(goal_index)}"

    def key_description(self, key: str) -> str:
        sc, _, gi = key.rpartition(":")
        return f"goal {gi} of scenario {sc}"

    def ccp_alpha_for(self, key: str) -> float:
        if isinstance(self.ccp_alpha, Mapping):
            return float(self.ccp_alpha.get(key.rpartition(":")[0], GRIT_DEFAULT_CCP_ALPHA))
        return float(self.ccp_alpha)


MODELS: dict[str, type[GoalRecognitionModel]] = {"ogrit": OGRIT, "grit": GRIT, "ogrit_oracle": OGRITOracle}
TREE_MODELS = ("ogrit", "grit", "ogrit_oracle")


def make_model(name: str, **params: Any) -> GoalRecognitionModel:
    """A new, unfitted model of registry name ``name`` (see :data:`MODELS`)."""
    cls = MODELS.get(name)
    if cls is None:
        raise ModelError(f"unknown model {name!r}; known: {', '.join(sorted(MODELS))}")
    allowed = [p for p in inspect.signature(cls.__init__).parameters if p != "self"]
    unknown = [p for p in params if p not in allowed]
    if unknown:
        raise ModelError(f"model {name!r} has no parameter(s) {', '.join(unknown)}; valid: {', '.join(allowed)}")
    return cls(**params)


def check_file_header(data: Any, source: str) -> None:
    """Raise :class:`ModelFileError` unless ``data`` is an object with this project's
    ``format`` and a supported ``version`` (``source`` names the file in the message)."""
    if not isinstance(data, dict) or data.get("format") != FILE_FORMAT:
        raise ModelFileError(f"{source}: not an ogrit-sim model file (no \"format\": \"{FILE_FORMAT}\")")
    if data.get("version") != FILE_VERSION:
        raise ModelFileError(f"{source}: model file version {data.get('version')!r} is not supported "
                             f"(this ogrit-sim reads version {FILE_VERSION})")


def read_model_json(path: Path) -> Any:
    """The JSON content of model file ``path`` (ModelFileError if absent or not valid JSON)."""
    if not path.is_file():
        raise ModelFileError(f"{path}: no such model file")
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ModelFileError(f"{path}: corrupt or truncated model file (not valid JSON: {e})") from None


def model_from_dict(data: Any, source: str = "<model>") -> GoalRecognitionModel:
    """Rebuild a model from :meth:`GoalRecognitionModel.to_dict` output (strictly checked)."""
    check_file_header(data, source)
    missing = [k for k in ("model", "params", "trees") if k not in data]
    if missing or not isinstance(data["params"], dict):
        raise ModelFileError(f"{source}: model file lacks key(s) {missing} or 'params' is not an object")
    try:
        model = make_model(data["model"], **data["params"])
    except ModelError as e:
        raise ModelFileError(f"{source}: {e}") from None
    except (TypeError, ValueError) as e:
        raise ModelFileError(f"{source}: bad model parameters: {e}") from None
    model._set_state(data["trees"], source)
    return model


def load_model(path: str | Path) -> GoalRecognitionModel:
    """Read a model written by :meth:`GoalRecognitionModel.save`."""
    path = Path(path)
    return model_from_dict(read_model_json(path), str(path))


# Baselines register by name (torch is imported lazily inside the LSTM, so this stays cheap).
from recognizer.baselines.lstm import LSTMModel  # noqa: E402

MODELS["lstm"] = LSTMModel
