"""The fitted occlusion-aware tree as data: its node arrays (:class:`TreeArrays`), the checks
of training data and of tree dicts, and the versioned JSON-able dict of a tree.

The bottom of the tree modules: :mod:`recognizer.trees.learner` (the learner) and
:mod:`recognizer.trees.export` (text, DOT, drawing) both import this module, and the
exporters read only the estimator's public fitted arrays (``tree_``, ``feature_names_in_``,
``possibly_missing_``), the way scikit-learn's exporters read ``tree_``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Any, Mapping, Sequence

import numpy as np

from recognizer.schema import ALL_FEATURES, POSSIBLY_MISSING
from recognizer.errors import OgritSimError

if TYPE_CHECKING:  # pragma: no cover
    from recognizer.trees.learner import OcclusionAwareTree

FORMAT = "ogrit-sim/occlusion-aware-tree"
FORMAT_VERSION = 1
LEAF = -1          # children_* and feature at a leaf
UNDEFINED = -2.0   # threshold at a leaf
_EPS = 1e-12       # a split must decrease the cost by more than this
ARRAYS_INT = ("children_left", "children_right", "feature", "n_node_samples", "n_node_goal", "depth")
ARRAYS_FLOAT = ("threshold", "value", "impurity", "weighted_n_node_samples", "weighted_n_node_goal")


class TreeError(OgritSimError, ValueError):
    """Bad input to the tree learner (shapes, NaN, labels, params) or a corrupt tree dict."""


@dataclass(frozen=True, eq=False)
class TreeArrays:
    """The fitted tree as parallel node arrays (node 0 is the root, pre-order).

    ``children_left[n]`` is the child for ``x[feature[n]] <= threshold[n]`` (the paper's
    "false" child), ``children_right[n]`` for ``x > threshold`` ("true"); both are -1 and
    ``feature`` is -1 at a leaf. ``value`` is the node likelihood L_n, ``impurity`` the
    entropy [nat] of L_n; ``n_node_samples`` / ``n_node_goal`` count training rows (all /
    true goal), ``weighted_*`` the same with sample weights.
    """

    children_left: np.ndarray
    children_right: np.ndarray
    feature: np.ndarray
    threshold: np.ndarray
    value: np.ndarray
    n_node_samples: np.ndarray
    n_node_goal: np.ndarray
    weighted_n_node_samples: np.ndarray
    weighted_n_node_goal: np.ndarray
    impurity: np.ndarray
    depth: np.ndarray

    @property
    def node_count(self) -> int:
        return int(self.feature.shape[0])

    @property
    def max_depth(self) -> int:
        return int(self.depth.max())

    @property
    def is_leaf(self) -> np.ndarray:
        return self.feature < 0

    @cached_property
    def parent(self) -> np.ndarray:
        """Parent of each node (-1 for the root)."""
        parent = np.full(self.node_count, -1, dtype=np.intp)
        inner = np.flatnonzero(~self.is_leaf)
        parent[self.children_left[inner]] = inner
        parent[self.children_right[inner]] = inner
        return parent

    def edge_weight(self, node: int) -> float:
        """``L_node / L_parent`` of the edge into ``node`` (1.0 for the root)."""
        if not 0 <= node < self.node_count:
            raise TreeError(f"node {node} is not in 0..{self.node_count - 1}")
        p = self.parent[node]
        return 1.0 if p < 0 else float(self.value[node] / self.value[p])


# ---------------------------------------------------------------- likelihood


def fitted_arrays(est) -> TreeArrays:
    """The fitted node arrays ``est.tree_``; :class:`TreeError` when the estimator is not fitted."""
    tree = getattr(est, "tree_", None)
    if tree is None:
        raise TreeError(f"this {type(est).__name__} is not fitted yet; call fit() or from_dict()")
    return tree


# ------------------------------------------------------- training data checks
def check_names(feature_names: Sequence[str]) -> tuple[str, ...]:
    """Non-empty, unique feature names as a tuple."""
    if isinstance(feature_names, str):
        raise TreeError("feature_names must be a sequence of names, not one string")
    names = tuple(feature_names)
    if not names or not all(isinstance(f, str) and f for f in names):
        raise TreeError(f"feature_names must be non-empty strings, got {names!r}")
    dup = sorted({f for f in names if names.count(f) > 1})
    if dup:
        raise TreeError(f"feature_names has duplicates: {dup}")
    return names


def as_matrix(X, n_features: int, what: str) -> np.ndarray:
    """X as a float (n, n_features) array."""
    try:
        X = np.asarray(X, dtype=float)
    except (TypeError, ValueError) as e:
        raise TreeError(f"{what} is not a numeric matrix: {e}") from None
    if X.ndim != 2 or X.shape[1] != n_features:
        raise TreeError(f"{what} has shape {X.shape}, expected (n, {n_features}) (one column per feature)")
    return X


def as_labels(y, n: int) -> np.ndarray:
    """y as a bool (n,) array (bools or 0/1 accepted)."""
    y = np.asarray(y)
    if y.shape != (n,):
        raise TreeError(f"y has shape {y.shape}, expected ({n},)")
    if y.dtype != bool:
        if not np.isin(y, (0, 1)).all():
            bad = int(np.flatnonzero(~np.isin(y, (0, 1)))[0])
            raise TreeError(f"y row {bad}: label {y[bad].item()!r} is not a bool (or 0/1)")
        y = y.astype(bool)
    return y


def as_weights(sample_weight, n: int) -> np.ndarray:
    """Sample weights as a float (n,) array of finite values >= 0 (None: ones)."""
    if sample_weight is None:
        return np.ones(n)
    sw = np.asarray(sample_weight, dtype=float)
    if sw.shape != (n,):
        raise TreeError(f"sample_weight has shape {sw.shape}, expected ({n},)")
    bad = np.flatnonzero(~np.isfinite(sw) | (sw < 0))
    if bad.size:
        raise TreeError(f"sample_weight row {int(bad[0])}: {sw[bad[0]].item()!r} is not a finite number >= 0")
    if sw.sum() <= 0:
        raise TreeError("sample_weight sums to 0")
    return sw


def check_values(X: np.ndarray, names: tuple[str, ...], pm: Mapping[str, str]) -> None:
    """No inf; indicators 0/1; NaN only in possibly-missing columns whose indicator is 1."""
    col = {f: i for i, f in enumerate(names)}
    for ind in set(pm.values()):
        v = X[:, col[ind]]
        bad = np.flatnonzero((v != 0) & (v != 1))
        if bad.size:
            raise TreeError(f"X row {int(bad[0])}: indicator {ind!r} = {v[bad[0]].item()!r}, expected 0 or 1")
    inf = np.isinf(X)
    if inf.any():
        r, c = np.argwhere(inf)[0]
        raise TreeError(f"X row {int(r)}: feature {names[c]!r} is infinite")
    nan = np.isnan(X)
    for c, f in enumerate(names):
        bad = nan[:, c]
        if f in pm:
            bad = bad & (X[:, col[pm[f]]] != 1)
        if bad.any():
            r = int(np.flatnonzero(bad)[0])
            why = f"its indicator {pm[f]!r} is 0" if f in pm else "it is never missing"
            raise TreeError(f"X row {r}: feature {f!r} is NaN but {why}")


def resolve_missing(possibly_missing: Mapping[str, str] | None, names: tuple[str, ...]) -> dict[str, str]:
    """The effective possibly-missing map (None: the schema's), restricted to the
    features in ``names``; each kept feature's indicator must be in ``names`` too."""
    present = set(names)
    pm = dict(POSSIBLY_MISSING if possibly_missing is None else possibly_missing)
    unknown = [f for f in pm if f not in present and f not in ALL_FEATURES]
    if unknown:
        raise TreeError(f"possibly_missing: {unknown} are neither in feature_names nor schema features")
    pm = {f: i for f, i in pm.items() if f in present}
    for f, ind in pm.items():
        if ind not in present:
            raise TreeError(f"possibly_missing: the indicator {ind!r} of feature {f!r} is not in "
                         f"feature_names (add it, or pass possibly_missing={{}} to treat all "
                         "features as never missing)")
        if ind in pm:
            raise TreeError(f"possibly_missing: {ind!r} is both an indicator and possibly missing")
    return pm


def resolve_allowed(allowed_features: Sequence[str] | None, names: tuple[str, ...]) -> tuple[str, ...]:
    """The features that may be split on (None: all of ``names``)."""
    if allowed_features is None:
        return names
    allowed = tuple(allowed_features)
    unknown = [f for f in allowed if f not in names]
    if unknown:
        raise TreeError(f"allowed_features: {unknown} not in feature_names")
    return allowed


# ----------------------------------------------------------------- node arrays
def check_arrays(arrays: Mapping[str, np.ndarray], *, n_features: int) -> None:
    """Validate node arrays read from a dict: equal 1-D lengths, children in range,
    one parent per node, no cycles, consistent depths, counts and likelihoods.
    Raises TreeError naming the node and the problem."""
    lengths = {k: np.shape(v) for k, v in arrays.items()}
    n = len(arrays["feature"])
    if n == 0 or any(s != (n,) for s in lengths.values()):
        raise TreeError(f"tree dict: node arrays must be 1-D of one length >= 1, got shapes {lengths}")
    feat, left, right = arrays["feature"], arrays["children_left"], arrays["children_right"]
    leaf = feat < 0
    for node in range(n):
        if leaf[node]:
            if feat[node] != -1 or left[node] != -1 or right[node] != -1:
                raise TreeError(f"tree dict: leaf node {node} must have feature and children -1")
        elif not (feat[node] < n_features and 0 < left[node] < n and 0 < right[node] < n):
            raise TreeError(f"tree dict: node {node}: feature {feat[node]} or children "
                         f"({left[node]}, {right[node]}) out of range (n_nodes={n}, n_features={n_features})")
    refs = np.bincount(np.r_[left[~leaf], right[~leaf]], minlength=n)
    if refs[0] or (refs[1:] != 1).any():
        bad = int(np.flatnonzero(refs != np.r_[0, np.ones(n - 1, int)])[0])
        raise TreeError(f"tree dict: node {bad} has {refs[bad]} parents (a tree gives 1, the root 0)")
    seen, stack = np.zeros(n, bool), [0]
    while stack:
        node = stack.pop()
        if seen[node]:
            raise TreeError(f"tree dict: node {node} is reached twice (cycle)")
        seen[node] = True
        if not leaf[node]:
            stack += [int(left[node]), int(right[node])]
    if not seen.all():
        raise TreeError(f"tree dict: nodes {np.flatnonzero(~seen).tolist()} are not reachable from the root")
    _check_node_values(arrays, leaf)


def _check_node_values(a: Mapping[str, np.ndarray], leaf: np.ndarray) -> None:
    inner = np.flatnonzero(~leaf)
    kids = (a["children_left"][inner], a["children_right"][inner])
    if a["depth"][0] != 0 or any((a["depth"][k] != a["depth"][inner] + 1).any() for k in kids):
        raise TreeError("tree dict: depth is not 0 at the root and parent depth + 1 below")
    if (a["n_node_samples"][inner] != a["n_node_samples"][kids[0]] + a["n_node_samples"][kids[1]]).any() \
            or (a["n_node_goal"][inner] != a["n_node_goal"][kids[0]] + a["n_node_goal"][kids[1]]).any():
        raise TreeError("tree dict: a node's sample counts are not the sum of its children's")
    v = a["value"]
    if not (np.isfinite(v) & (v > 0) & (v < 1)).all():
        raise TreeError(f"tree dict: node {int(np.flatnonzero(~((v > 0) & (v < 1)))[0])}: value not in (0, 1)")
    if not np.isfinite(a["threshold"][inner]).all():
        raise TreeError("tree dict: an inner node has a non-finite threshold")


def tree_to_dict(est: "OcclusionAwareTree", fmt: str, version: int, arrays: tuple[str, ...]) -> dict[str, Any]:
    """The body of ``OcclusionAwareTree.to_dict``."""
    tree = fitted_arrays(est)
    params = est.get_params()
    params.update(max_depth=int(est.max_depth), min_samples_leaf=int(est.min_samples_leaf),
                  alpha=float(est.alpha), ccp_alpha=float(est.ccp_alpha), lookahead=bool(est.lookahead))
    return {
        "format": fmt, "version": version, "params": params,
        "feature_names": list(est.feature_names_in_),
        "possibly_missing": dict(est.possibly_missing_),
        "allowed_features": list(est.allowed_features_),
        "class_weight": [float(w) for w in est.class_weight_], "alpha_": float(est.alpha_),
        "nodes": {k: getattr(tree, k).tolist() for k in arrays},
    }


def tree_from_dict(cls: "type[OcclusionAwareTree]", d: Mapping[str, Any]) -> "OcclusionAwareTree":
    """The body of ``OcclusionAwareTree.from_dict`` (validates everything)."""
    if not isinstance(d, Mapping):
        raise TreeError(f"tree dict: expected a mapping, got {type(d).__name__}")
    missing = [k for k in ("format", "version", "params", "feature_names", "possibly_missing",
                           "allowed_features", "class_weight", "alpha_", "nodes") if k not in d]
    if missing:
        raise TreeError(f"tree dict: missing keys {missing}")
    if d["format"] != FORMAT or d["version"] != FORMAT_VERSION:
        raise TreeError(f"tree dict: format {d['format']!r} v{d['version']!r} is not {FORMAT!r} v{FORMAT_VERSION}")
    est = cls(**dict(d["params"]))
    est.validate_params()
    names = check_names(d["feature_names"])
    pm = resolve_missing(dict(d["possibly_missing"]), names)
    allowed = tuple(d["allowed_features"])
    if any(f not in names for f in allowed):
        raise TreeError("tree dict: allowed_features not in feature_names")
    nodes = d["nodes"]
    if not isinstance(nodes, Mapping) or any(k not in nodes for k in ARRAYS_INT + ARRAYS_FLOAT):
        raise TreeError(f"tree dict: 'nodes' must hold the arrays {list(ARRAYS_INT + ARRAYS_FLOAT)}")
    arrays = {k: np.asarray(nodes[k], dtype=np.intp) for k in ARRAYS_INT}
    arrays |= {k: np.asarray(nodes[k], dtype=float) for k in ARRAYS_FLOAT}
    check_arrays(arrays, n_features=len(names))
    cw = [float(w) for w in d["class_weight"]]
    if len(cw) != 2 or not np.isfinite(cw).all() or min(cw) <= 0:
        raise TreeError(f"tree dict: class_weight {cw!r} must be two positive numbers")
    est.tree_ = TreeArrays(**arrays)
    est.feature_names_in_, est.n_features_in_ = names, len(names)
    est.possibly_missing_, est.allowed_features_ = pm, allowed
    est.class_weight_, est.alpha_ = (cw[0], cw[1]), float(d["alpha_"])
    return est
