"""The occlusion-aware decision-tree learner of OGRIT (the paper's Algorithms 1 and 2).

``OcclusionAwareTree`` is an sklearn-like binary classifier whose output is the goal
likelihood ``L_n`` of the leaf a row reaches. A possibly-missing feature ``l`` (a key
of ``possibly_missing``) is tested only below an ancestor that split its indicator
``ind(l)`` to False, so a well-formed tree never looks at a missing value.

>>> import numpy as np
>>> x = np.r_[np.zeros(20), np.ones(20)][:, None]
>>> tree = OcclusionAwareTree(possibly_missing={}).fit(x, x[:, 0] > 0.5, feature_names=["a"])
>>> float(tree.tree_.threshold[0]), tree.predict(x[[0, -1]]).round(4).tolist()
(0.5, [0.0455, 0.9545])

Decisions (the paper is the spec; the authors' code, see the reference notes, fills
gaps; N are sample-weighted counts, alpha the Laplace pseudo-count):

* Class weights ``w_G = (N + 2a) / (N_G + a)``, ``w_notG = (N + 2a) / (N_notG + a)``
  with ``a = alpha * mean(sample_weight)`` (the authors' scaling; a tree is unchanged
  when all weights are scaled). Node likelihood (the paper's equation with
  Laplace pseudo-counts) ``L_n = w_G (N_nG + a) / (w_G (N_nG + a) + w_notG (N_nnotG + a))``,
  so the root's likelihood is exactly 0.5; edge weight = ``L_child / L_parent``.
* Impurity of a node = binary entropy [nat] of ``L_n`` (the class-weighted,
  Laplace-smoothed label distribution), natural logarithms as in the authors' code, so
  the paper's lambda grid {1e-3, 3e-4, 1e-4} means what it meant there. Node mass
  ``m_n = w_G N_nG + w_notG N_nnotG``;
  ``impuritydecrease = (m_n H_n - m_l H_l - m_r H_r) / m_root`` (CART's weighted
  fraction, class weights included as in sklearn's ``class_weight``), so the
  decreases of a parent and of its child add up as the look-ahead needs.
* A node is a leaf when its depth is ``max_depth``, it has fewer than
  ``2 * min_samples_leaf`` rows, or it is pure. A split leaving a child with fewer than
  ``min_samples_leaf`` rows is not a candidate, with one exception below; a split is
  made only when its score exceeds 1e-12 (numerical zero). Thresholds are midpoints of
  consecutive distinct values (0.5 for 0/1 features); ties go to the first feature,
  then the lowest threshold.
* Look-ahead (Algorithm 2, lines 9-14): for an indicator not yet split on the path,
  score = decrease of the indicator split at 0.5 on ``D_n`` + best decrease of one of
  its possibly-missing features on the indicator-false subset ``D_nf`` - ``ccp_alpha``.
  The leaf minimum applies to the feature split beneath (``D_nf`` not terminal at
  depth + 1, both its children >= ``min_samples_leaf`` rows), not to the indicator's
  true side, which may be small or empty (it becomes a leaf): otherwise a rare
  indicator (the target occluded on 5 of 200 rows) would lock its features out for
  good. Ordinary candidates: never-missing features, indicators (leaf minimum on both
  sides), possibly-missing features whose indicator is in ``C_f``. The ordinary best
  wins ties. ``lookahead=False`` drops the look-ahead.
* Pruning: minimal cost-complexity with the fixed ``ccp_alpha``: ``C(T) = sum_leaves
  m_n H_n / m_root + ccp_alpha |T|``; bottom-up, a subtree collapses when its cost
  >= its root's cost as a leaf. Nodes are then renumbered in pre-order.
* ``allowed_features`` restricts the features that may be split on; a possibly-missing
  feature whose indicator is not allowed is never used.

Differences from the authors' code: the look-ahead's second decrease uses the
subset's own counts (they use the parent's); pruning compares the whole subtree cost
(they collapse nodes whose children are leaves and whose gain <= ccp, with a
leaf-test quirk); ``min_samples_leaf`` is a leaf minimum, as the paper has it ("the
minimum number of training samples allowed at each leaf"), except for an indicator's
true side in the look-ahead (see above); theirs is a minimum to split; the impurity
is the entropy of ``L_n`` (theirs a class-weighted sum, also in nats); the split fraction includes the class weights.
"""

from __future__ import annotations

from typing import Any, Mapping, NamedTuple, Sequence

import numpy as np

from recognizer.trees.arrays import (ARRAYS_FLOAT, ARRAYS_INT, FORMAT, FORMAT_VERSION, LEAF, UNDEFINED,  # noqa: F401
                                    TreeArrays, TreeError, as_labels, as_matrix, as_weights, check_names,
                                    check_values, resolve_allowed, resolve_missing, fitted_arrays, tree_from_dict, tree_to_dict)
from recognizer.trees.split import Weights, best_splits, entropy  # noqa: F401

_EPS = 1e-12       # a split must decrease the cost by more than this
SMALL_BATCH = 32   # rows up to which apply() walks the tree row by row (an online query) instead of by arrays

__all__ = ["OcclusionAwareTree", "TreeArrays", "TreeError", "PathStep"]

# -------------------------------------------------------------------- growth
class _Grower:
    """Algorithm 2 (recursively grow tree) over an index set of rows, then pruning."""

    def __init__(self, X: np.ndarray, y: np.ndarray, sw: np.ndarray, weights: Weights, *,
                 pm_cols: Mapping[int, int], allowed: set[int], max_depth: int,
                 min_samples_leaf: int, ccp_alpha: float, lookahead: bool):
        self.X, self.y, self.sw, self.w = X, y, sw, weights
        self.g, self.o = np.where(y, sw, 0.0), np.where(y, 0.0, sw)
        self.pm_cols = dict(pm_cols)
        self.indicators = set(pm_cols.values())
        self.allowed = allowed
        self.ordinary = sorted(c for c in allowed if c not in pm_cols)
        groups = {i: sorted(c for c in allowed if pm_cols.get(c) == i) for i in self.indicators & allowed}
        self.groups = {i: cs for i, cs in sorted(groups.items()) if cs}
        self.max_depth, self.msl = max_depth, min_samples_leaf
        self.ccp, self.lookahead = ccp_alpha, lookahead
        self.cols: dict[str, list] = {k: [] for k in ARRAYS_INT + ARRAYS_FLOAT}

    def _add(self, rows: np.ndarray, depth: int) -> int:
        c = self.cols
        g = float(self.g[rows].sum())
        wn = float(self.sw[rows].sum())
        value = float(self.w.likelihood(g, wn - g))
        for k, v in (("children_left", LEAF), ("children_right", LEAF), ("feature", LEAF),
                     ("threshold", UNDEFINED), ("value", value), ("impurity", float(entropy(value))),
                     ("n_node_samples", rows.size), ("n_node_goal", int(self.y[rows].sum())),
                     ("weighted_n_node_samples", wn), ("weighted_n_node_goal", g), ("depth", depth)):
            c[k].append(v)
        return len(c["value"]) - 1

    def _terminal(self, rows: np.ndarray, depth: int) -> bool:
        return (depth >= self.max_depth or rows.size < 2 * self.msl
                or not self.g[rows].any() or not self.o[rows].any())

    def _splits(self, rows: np.ndarray, cols: list[int]) -> tuple[np.ndarray, np.ndarray]:
        return best_splits(self.X[np.ix_(rows, cols)], self.g[rows], self.o[rows], self.w, self.msl)

    def _choose(self, rows: np.ndarray, depth: int, ct: frozenset, cf: frozenset):
        """The (feature, threshold) of node n, or None to leave it a leaf."""
        if self._terminal(rows, depth):
            return None
        decided = ct | cf
        cols = sorted([c for c in self.ordinary if c not in decided]
                      + [c for c in self.allowed if self.pm_cols.get(c) in cf])
        best, choice, _ind_gain = _EPS, None, {}
        if cols:
            scores, thrs = self._splits(rows, cols)
            k = int(np.argmax(scores))
            if scores[k] > best:
                best, choice = float(scores[k]), (cols[k], float(thrs[k]))
            dict(zip(cols, scores))
        for ind, group in self.groups.items() if self.lookahead else ():
            if ind in decided:
                continue
            false_side = self.X[rows, ind] <= 0.5
            f_rows = rows[false_side]
            if self._terminal(f_rows, depth + 1):
                continue
            below = float(self._splits(f_rows, group)[0].max())
            if not np.isfinite(below):
                continue
            score = self._indicator_gain(rows, false_side) + below - self.ccp
            if score > best:
                best, choice = score, (ind, 0.5)
        return choice

    def _indicator_gain(self, rows: np.ndarray, false_side: np.ndarray) -> float:
        """Decrease of splitting ``rows`` by an indicator, whatever the size of its true side."""
        g, o = self.g[rows], self.o[rows]
        gf, of = float(g[false_side].sum()), float(o[false_side].sum())
        G, O = float(g.sum()), float(o.sum())
        w = self.w
        return float(w.cost(G, O) - w.cost(gf, of) - w.cost(G - gf, O - of))

    def grow(self) -> None:
        rows = np.arange(self.X.shape[0])
        stack = [(self._add(rows, 0), rows, frozenset(), frozenset())]
        c = self.cols
        while stack:
            node, rows, ct, cf = stack.pop()
            depth = c["depth"][node]
            choice = self._choose(rows, depth, ct, cf)
            if choice is None:
                continue
            f, thr = choice
            right = self.X[rows, f] > thr
            r_rows, l_rows = rows[right], rows[~right]
            left_id, right_id = self._add(l_rows, depth + 1), self._add(r_rows, depth + 1)
            c["feature"][node], c["threshold"][node] = f, thr
            c["children_left"][node], c["children_right"][node] = left_id, right_id
            is_ind = f in self.indicators  # Algorithm 2, lines 19-28
            stack.append((right_id, r_rows, ct | {f} if is_ind else ct, cf))
            stack.append((left_id, l_rows, ct, cf | {f} if is_ind else cf))

    def prune(self) -> None:
        """Minimal cost-complexity pruning with the fixed lambda (children have larger ids)."""
        c = self.cols
        wg = np.asarray(c["weighted_n_node_goal"])
        q = self.w.cost(wg, np.asarray(c["weighted_n_node_samples"]) - wg) + self.ccp
        cost = q.copy()
        for node in range(len(q) - 1, -1, -1):
            left, right = c["children_left"][node], c["children_right"][node]
            if left == LEAF:
                continue
            if cost[left] + cost[right] >= q[node]:
                c["children_left"][node] = c["children_right"][node] = c["feature"][node] = LEAF
                c["threshold"][node] = UNDEFINED
            else:
                cost[node] = cost[left] + cost[right]

    def arrays(self) -> TreeArrays:
        """The kept nodes, renumbered in pre-order."""
        c = self.cols
        order, stack = [], [0]
        while stack:
            node = stack.pop()
            order.append(node)
            if c["children_left"][node] != LEAF:
                stack += [c["children_right"][node], c["children_left"][node]]
        new = {old: i for i, old in enumerate(order)}
        out = {k: np.asarray([c[k][o] for o in order], dtype=np.intp if k in ARRAYS_INT else float)
               for k in c}
        for k in ("children_left", "children_right"):
            out[k] = np.asarray([new.get(int(x), LEAF) for x in out[k]], dtype=np.intp)
        return TreeArrays(**out)


class PathStep(NamedTuple):
    """One decision on a row's way to its leaf (see ``OcclusionAwareTree.decision_path``)."""

    node: int
    feature: str
    threshold: float
    went_right: bool     # x > threshold (the paper's "true" child)
    edge_weight: float   # L_child / L_node


class OcclusionAwareTree:
    """OGRIT's occlusion-aware decision tree (sklearn-like estimator).

    Parameters (keyword-only; ``__init__`` only stores them):
        max_depth: deepest node depth (root = 0).
        min_samples_leaf: fewest training rows in a leaf (but an indicator's true side,
            see the module docstring).
        alpha: Laplace pseudo-count (> 0), scaled by the mean sample weight.
        ccp_alpha: lambda, the complexity penalty of pruning and of the look-ahead.
        possibly_missing: possibly-missing feature -> its indicator feature, restricted
            to the fitted features (None: ``recognizer.schema.POSSIBLY_MISSING``;
            ``{}``: an ordinary CART-like tree, for GRIT and OGRIT-Oracle).
        lookahead: use the one-level look-ahead of Algorithm 2.
        allowed_features: names that may be split on (None: all).

    Fitted attributes: ``tree_`` (``TreeArrays``), ``feature_names_in_``,
    ``n_features_in_``, ``possibly_missing_``, ``allowed_features_``,
    ``class_weight_`` ((w_G, w_notG)), ``alpha_`` (effective pseudo-count).
    """

    def __init__(self, *, max_depth: int = 7, min_samples_leaf: int = 10, alpha: float = 1.0,
                 ccp_alpha: float = 1e-4, possibly_missing: Mapping[str, str] | None = None,
                 lookahead: bool = True, allowed_features: Sequence[str] | None = None):
        self.max_depth = max_depth
        self.min_samples_leaf = min_samples_leaf
        self.alpha = alpha
        self.ccp_alpha = ccp_alpha
        self.possibly_missing = possibly_missing
        self.lookahead = lookahead
        self.allowed_features = allowed_features

    def get_params(self) -> dict[str, Any]:
        """The constructor parameters, JSON-able."""
        pm = None if self.possibly_missing is None else dict(self.possibly_missing)
        af = None if self.allowed_features is None else list(self.allowed_features)
        return {"max_depth": self.max_depth, "min_samples_leaf": self.min_samples_leaf,
                "alpha": self.alpha, "ccp_alpha": self.ccp_alpha, "possibly_missing": pm,
                "lookahead": self.lookahead, "allowed_features": af}

    def __repr__(self) -> str:
        args = ", ".join(f"{k}={v!r}" for k, v in self.get_params().items())
        return f"OcclusionAwareTree({args})"

    # ------------------------------------------------------------------ fit
    def fit(self, X, y, *, feature_names: Sequence[str], sample_weight=None) -> "OcclusionAwareTree":
        """Grow (Algorithm 2) and prune (Algorithm 1) a tree.

        Args:
            X: (n, f) feature matrix; NaN only in a possibly-missing column where its
                indicator is 1 (those values are never looked at).
            y: (n,) bool, True where the possible goal is the true goal.
            feature_names: the f column names.
            sample_weight: (n,) non-negative weights (e.g. scenario balancing); the
                class weights are applied on top.
        """
        self.validate_params()
        names = check_names(feature_names)
        X = as_matrix(X, len(names), "X")
        n = X.shape[0]
        if n == 0:
            raise TreeError("X has no rows")
        y = as_labels(y, n)
        sw = as_weights(sample_weight, n)
        pm = resolve_missing(self.possibly_missing, names)
        allowed = resolve_allowed(self.allowed_features, names)
        check_values(X, names, pm)
        col = {f: i for i, f in enumerate(names)}
        weights = Weights.from_labels(y, sw, float(self.alpha))
        grower = _Grower(X, y, sw, weights, pm_cols={col[f]: col[i] for f, i in pm.items()},
                         allowed={col[f] for f in allowed}, max_depth=int(self.max_depth),
                         min_samples_leaf=int(self.min_samples_leaf),
                         ccp_alpha=float(self.ccp_alpha), lookahead=bool(self.lookahead))
        grower.grow()   # Algorithm 1, line 4
        grower.prune()  # Algorithm 1, line 5
        self.tree_ = grower.arrays()
        self.feature_names_in_ = names
        self.n_features_in_ = len(names)
        self.possibly_missing_ = pm
        self.allowed_features_ = allowed
        self.class_weight_ = (weights.w_goal, weights.w_other)
        self.alpha_ = weights.alpha
        return self

    def validate_params(self) -> None:
        def bad(name: str, why: str) -> TreeError:
            return TreeError(f"OcclusionAwareTree: {name}={getattr(self, name)!r} {why}")
        if not isinstance(self.max_depth, (int, np.integer)) or self.max_depth < 0:
            raise bad("max_depth", "must be an integer >= 0")
        if not isinstance(self.min_samples_leaf, (int, np.integer)) or self.min_samples_leaf < 1:
            raise bad("min_samples_leaf", "must be an integer >= 1")
        number = (int, float, np.integer, np.floating)
        if not isinstance(self.alpha, number) or not np.isfinite(self.alpha) or self.alpha <= 0:
            raise bad("alpha", "must be a finite number > 0 (Laplace smoothing keeps L_n > 0)")
        if not isinstance(self.ccp_alpha, number) or not np.isfinite(self.ccp_alpha) or self.ccp_alpha < 0:
            raise bad("ccp_alpha", "must be a finite number >= 0")

    # -------------------------------------------------------------- predict
    def _fitted(self) -> TreeArrays:
        return fitted_arrays(self)

    def apply(self, X) -> np.ndarray:
        """Leaf index reached by each row of X (n, f) -> (n,) int.

        Raises TreeError (a ValueError) naming the row and feature when a row reaches
        a node whose feature value is NaN.
        """
        tree = self._fitted()
        X = as_matrix(X, self.n_features_in_, "X")
        if X.shape[0] <= SMALL_BATCH:
            return self._apply_rows(tree, X)
        node = np.zeros(X.shape[0], dtype=np.intp)
        active = np.flatnonzero(tree.feature[node] >= 0)
        while active.size:
            at = node[active]
            feat = tree.feature[at]
            vals = X[active, feat]
            nan = np.isnan(vals)
            if nan.any():
                k = int(np.flatnonzero(nan)[0])
                raise TreeError(f"row {int(active[k])}: feature {self.feature_names_in_[feat[k]]!r} is NaN "
                                f"(missing) at node {int(at[k])}, which tests it")
            right = vals > tree.threshold[at]
            node[active] = np.where(right, tree.children_right[at], tree.children_left[at])
            active = active[tree.feature[node[active]] >= 0]
        return node

    def _apply_rows(self, tree: TreeArrays, X: np.ndarray) -> np.ndarray:
        """:meth:`apply` row by row over the node arrays as Python lists (the same comparisons in
        float64; faster than the array loop for the few rows of one online query)."""
        lists = getattr(self, "_lists", None)
        if lists is None or lists[0] is not tree:
            lists = self._lists = (tree, tree.feature.tolist(), tree.threshold.tolist(),
                                   tree.children_left.tolist(), tree.children_right.tolist())
        _, feat, thr, left, right = lists
        out = np.empty(X.shape[0], dtype=np.intp)
        for r, row in enumerate(X.tolist()):
            node, f = 0, feat[0]
            while f >= 0:
                v = row[f]
                if v != v:
                    raise TreeError(f"row {r}: feature {self.feature_names_in_[f]!r} is NaN (missing) at node "
                                    f"{node}, which tests it")
                node = right[node] if v > thr[node] else left[node]
                f = feat[node]
            out[r] = node
        return out

    def features_tested(self) -> frozenset[str]:
        """Names of the features tested at some node of the fitted tree (cached per fit)."""
        tree = self._fitted()
        hit = getattr(self, "_tested", None)
        if hit is None or hit[0] is not tree:
            f = np.unique(tree.feature[tree.feature >= 0])
            hit = self._tested = (tree, frozenset(self.feature_names_in_[i] for i in f.tolist()))
        return hit[1]

    def predict(self, X) -> np.ndarray:
        """Goal likelihood L(x | g) of each row of X (n, f) -> (n,) in (0, 1)."""
        return self._fitted().value[self.apply(X)]

    def edge_weight(self, node: int) -> float:
        """``L_node / L_parent`` of the edge into ``node`` (1.0 for the root)."""
        return self._fitted().edge_weight(node)

    def decision_path(self, x) -> list[PathStep]:
        """The decisions taken by one row x (f,), root first; the product of the edge
        weights times 0.5 is the predicted likelihood."""
        tree = self._fitted()
        row = np.asarray(x, dtype=float).reshape(1, -1)
        self.apply(row)  # validates shape and NaNs
        steps: list[PathStep] = []
        node = 0
        while tree.feature[node] >= 0:
            f, thr = int(tree.feature[node]), float(tree.threshold[node])
            right = bool(row[0, f] > thr)
            child = int(tree.children_right[node] if right else tree.children_left[node])
            steps.append(PathStep(node, self.feature_names_in_[f], thr, right, tree.edge_weight(child)))
            node = child
        return steps

    # ------------------------------------------------------------ to / from
    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-able dict: params, feature names and all node arrays."""
        return tree_to_dict(self, FORMAT, FORMAT_VERSION, ARRAYS_INT + ARRAYS_FLOAT)

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "OcclusionAwareTree":
        """Rebuild a fitted tree from ``to_dict()``; TreeError (ValueError) on a corrupt dict."""
        try:
            return tree_from_dict(cls, d)
        except TreeError:
            raise
        except (TypeError, KeyError, ValueError, IndexError) as e:
            raise TreeError(f"tree dict: corrupt ({type(e).__name__}: {e})") from None
