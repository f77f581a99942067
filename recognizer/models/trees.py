"""Models made of occlusion-aware trees: one :class:`~recognizer.trees.learner.OcclusionAwareTree` per key
(a goal type for OGRIT and OGRIT-Oracle; a scenario goal and goal type for GRIT).

At prediction time each possibly-missing feature whose indicator is true is set to NaN
(:meth:`TreeModel.mask`), so a tree that read it would raise instead of silently using an
occluded value. A goal whose key has no tree gets :data:`~recognizer.models.base.UNSEEN_LIKELIHOOD`.
"""

from __future__ import annotations

from typing import Any, ClassVar, Mapping, Sequence

import numpy as np

from recognizer.trees import describe_path
from recognizer.models.base import (GoalRecognitionModel, ModelError, ModelFileError, SearchSpace,
                                    UNSEEN_LIKELIHOOD, check_features)
from recognizer.samples import Samples
from recognizer.schema import ALL_FEATURES, POSSIBLY_MISSING
from recognizer.trees import OcclusionAwareTree

PAPER_LAMBDA = 1e-4
"""The paper's ccp_alpha (lambda), used when there are no validation samples."""
LAMBDA_GRID = (1e-3, 3e-4, 1e-4)
"""The paper's lambda grid, chosen on the validation recordings."""
OGRIT_SHARED = SearchSpace(grid={"ccp_alpha": LAMBDA_GRID}, default={"ccp_alpha": PAPER_LAMBDA}, share_from="ogrit",
                           note="no validation samples: the paper's lambda = 1e-4")
"""The search of a model that takes OGRIT's chosen lambda when both are trained in one run (OGRIT-Oracle, as in
the paper, and GRIT-unaware), searched like OGRIT's otherwise."""


_MASK_COLUMNS: dict = {}  # (model class, features) -> (possibly-missing columns, their indicators' columns)


def scenario_weights(scenario: np.ndarray) -> np.ndarray:
    """Balancing weight per row: total rows / (rows of its scenario * number of scenarios)."""
    _, inv, counts = np.unique(scenario, return_inverse=True, return_counts=True)
    return len(scenario) / (counts[inv] * len(counts))


def _is_int(v: Any, lo: int) -> bool:
    return isinstance(v, (int, np.integer)) and not isinstance(v, bool) and v >= lo


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool) and np.isfinite(v)


class TreeModel(GoalRecognitionModel):
    """A model with one :class:`OcclusionAwareTree` per key (see :meth:`row_keys`).

    Args:
        features: input features (default :attr:`default_features`).
        max_depth, min_samples_leaf, alpha, ccp_alpha, lookahead: the trees' parameters
            (depth <= 7, >= 10 samples a leaf, Laplace alpha = 1, lambda, one-level look-ahead).
        balance_scenarios: weight rows so that every training scenario counts the same.
        priors: per-scenario goal priors.
    """

    default_features: ClassVar[tuple[str, ...]] = ALL_FEATURES
    # True: a possibly-missing feature is usable only below its indicator's False branch
    # and is masked (NaN) at prediction time when its indicator is true.
    restrict_missing: ClassVar[bool] = True
    supports = frozenset({"explain", "draw", "verify"})

    def __init__(self, *, features: Sequence[str] | None = None, max_depth: int = 7, min_samples_leaf: int = 10,
                 alpha: float = 1.0, ccp_alpha: float = PAPER_LAMBDA, lookahead: bool = True,
                 balance_scenarios: bool = True, priors: Mapping[str, Sequence[float]] | None = None):
        super().__init__(priors=priors)
        self._keep_params(locals())

    @classmethod
    def search_space(cls) -> SearchSpace:
        return SearchSpace(grid={"ccp_alpha": LAMBDA_GRID}, default={"ccp_alpha": PAPER_LAMBDA},
                           note="no validation samples: the paper's lambda = 1e-4")

    # ------------------------------------------------------------ parameters
    @property
    def feature_list(self) -> list[str]:
        """The input features (``features`` or the model's default), checked."""
        return check_features(self.name, self.features, self.default_features)

    def validate_params(self) -> None:
        super().validate_params()
        _ = self.possibly_missing  # checks the features too
        if not _is_int(self.max_depth, 0):
            raise ModelError(f"{self.name}: max_depth must be an integer >= 0, got {self.max_depth!r}")
        if not _is_int(self.min_samples_leaf, 1):
            raise ModelError(f"{self.name}: min_samples_leaf must be an integer >= 1, got {self.min_samples_leaf!r}")
        if not _is_number(self.alpha) or self.alpha <= 0:
            raise ModelError(f"{self.name}: alpha must be a positive number, got {self.alpha!r}")
        lams = self.ccp_alpha.values() if isinstance(self.ccp_alpha, Mapping) else [self.ccp_alpha]
        if not all(_is_number(v) and v >= 0 for v in lams):
            raise ModelError(f"{self.name}: ccp_alpha must be a number >= 0 (or a dict of them), got {self.ccp_alpha!r}")
        for flag in ("lookahead", "balance_scenarios"):
            if not isinstance(getattr(self, flag), bool):
                raise ModelError(f"{self.name}: {flag} must be true or false, got {getattr(self, flag)!r}")

    @property
    def possibly_missing(self) -> dict[str, str]:
        """Possibly-missing feature -> indicator, restricted to the model's features."""
        if not self.restrict_missing:
            return {}
        feats = self.feature_list
        pm = {f: ind for f, ind in POSSIBLY_MISSING.items() if f in feats}
        lost = [f"{f} (needs {ind})" for f, ind in pm.items() if ind not in feats]
        if lost:
            raise ModelError(f"{self.name}: possibly-missing feature(s) without their indicator in "
                             f"features: {', '.join(lost)}")
        return pm

    # ------------------------------------------------------------ keys
    def row_keys(self, samples: Samples) -> np.ndarray:
        """Tree key of every row (n_rows,) of str: the goal type."""
        return samples["goal_type"]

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
        key = (type(self), None if self.features is None else tuple(self.features))
        cols = _MASK_COLUMNS.get(key)
        if cols is None:
            col = {f: i for i, f in enumerate(self.feature_list)}
            pm = self.possibly_missing
            cols = _MASK_COLUMNS[key] = (np.array([col[f] for f in pm], np.intp),
                                         np.array([col[i] for i in pm.values()], np.intp))
        f_cols, i_cols = cols
        if len(f_cols):
            sub = X[:, f_cols]
            sub[X[:, i_cols] > 0.5] = np.nan
            X[:, f_cols] = sub
        return X

    def inputs(self, samples: Samples) -> np.ndarray:
        """The rows the trees read at prediction time (n_rows, len(feature_list)): the stored
        features after :meth:`mask` (a model that sees other values overrides this)."""
        return self.mask(samples.matrix(self.feature_list))

    # ------------------------------------------------------------ fit/predict
    def fit(self, samples: Samples, *, valid: Samples | None = None) -> "TreeModel":
        self.validate_params()
        if not len(samples):
            raise ModelError(f"{self.name}: cannot fit on an empty samples table ({samples.source})")
        feats = self.feature_list
        X = samples.matrix(feats)
        y = samples["label"].astype(bool)
        w = scenario_weights(samples["scenario"]) if self.balance_scenarios else None
        keys = self.row_keys(samples)
        trees = {}
        for key in sorted(set(keys.tolist())):
            rows = keys == key
            tree = OcclusionAwareTree(max_depth=self.max_depth, min_samples_leaf=self.min_samples_leaf,
                                      alpha=self.alpha, ccp_alpha=self.ccp_alpha_for(key),
                                      possibly_missing=self.possibly_missing, lookahead=self.lookahead)
            tree.fit(X[rows], y[rows], feature_names=list(feats), sample_weight=None if w is None else w[rows])
            trees[key] = tree
        self.trees_ = trees
        return self

    def is_fitted(self) -> bool:
        return bool(getattr(self, "trees_", None))

    def likelihood(self, samples: Samples, context=None) -> np.ndarray:
        self.check_is_fitted()
        X = self.inputs(samples)
        keys = self.row_keys(samples)
        out = np.full(len(samples), UNSEEN_LIKELIHOOD)
        for key in dict.fromkeys(keys.tolist()):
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

    def learned(self, goal_type: str, scenario: str | None = None, goal_index: int | None = None) -> bool:
        """Whether the goal has a tree (see :meth:`GoalRecognitionModel.learned`)."""
        self.check_is_fitted()
        return self.key_for(goal_type, scenario, goal_index) in self.trees_

    def features_read(self, goal_type: str, scenario: str | None = None,
                      goal_index: int | None = None) -> frozenset[str]:
        """The features the goal's tree tests at any node, with the indicator of each
        possibly-missing one among them (:meth:`mask` reads it); none for a goal without a tree
        (its likelihood is the constant ``UNSEEN_LIKELIHOOD``)."""
        self.check_is_fitted()
        tree = self.trees_.get(self.key_for(goal_type, scenario, goal_index))
        if tree is None:
            return frozenset()
        tested = tree.features_tested()
        pm = self.possibly_missing
        return tested | {pm[f] for f in tested if f in pm}

    def tree_for(self, key: str) -> OcclusionAwareTree | None:
        """The tree of ``key`` (see :meth:`row_keys`), or None if none was trained."""
        return self.trees_.get(key)

    def explain(self, samples: Samples, row: int, context=None) -> str:
        self.check_is_fitted()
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
            x = self.inputs(query.select(np.array([qrow])))[0]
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
        self.check_is_fitted()
        return {k: t.to_dict() for k, t in self.trees_.items()}

    def _set_state(self, state: Mapping[str, Any], source: str) -> None:
        if not isinstance(state, Mapping) or not state:
            raise ModelFileError(f"{source}: 'trees' must be a non-empty object")
        feats = tuple(self.feature_list)
        trees = {}
        for key, d in state.items():
            try:
                trees[str(key)] = OcclusionAwareTree.from_dict(d)
            except Exception as e:  # any malformed tree is a file error, never a deep crash
                raise ModelFileError(f"{source}: tree {key!r} is malformed: {e}") from None
            if tuple(trees[str(key)].feature_names_in_) != feats:
                raise ModelFileError(f"{source}: tree {key!r} reads features {list(trees[str(key)].feature_names_in_)}"
                                     f", not the model's {list(feats)}")
        self.trees_ = trees
