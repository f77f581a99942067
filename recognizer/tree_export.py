"""What goes in and out of an ``OcclusionAwareTree``: checks of training data and of
tree dicts, and the exporters: JSON-able dict, text, Graphviz DOT and a matplotlib
drawing in the style of the paper's Fig. 4 (indicator nodes as red ovals,
possibly-missing nodes as blue octagons, edge weights ``L_child / L_parent`` on the
edges, likelihoods ``L_n`` at the leaves).

The exporters take the estimator and are re-exported by :mod:`recognizer.tree`. This
module does not import :mod:`recognizer.tree` at import time (no import cycle); its
errors are ``recognizer.tree.TreeError`` (a ``ValueError``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Mapping, Sequence

import numpy as np

from recognizer.schema import ALL_FEATURES, FEATURE_KIND, POSSIBLY_MISSING

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes

    from recognizer.tree import OcclusionAwareTree

_INDICATOR_COLOUR = "red"
_MISSING_COLOUR = "blue"


def _error(msg: str) -> Exception:
    from recognizer.tree import TreeError

    return TreeError(msg)


# ------------------------------------------------------- training data checks
def check_names(feature_names: Sequence[str]) -> tuple[str, ...]:
    """Non-empty, unique feature names as a tuple."""
    if isinstance(feature_names, str):
        raise _error("feature_names must be a sequence of names, not one string")
    names = tuple(feature_names)
    if not names or not all(isinstance(f, str) and f for f in names):
        raise _error(f"feature_names must be non-empty strings, got {names!r}")
    dup = sorted({f for f in names if names.count(f) > 1})
    if dup:
        raise _error(f"feature_names has duplicates: {dup}")
    return names


def as_matrix(X, n_features: int, what: str) -> np.ndarray:
    """X as a float (n, n_features) array."""
    try:
        X = np.asarray(X, dtype=float)
    except (TypeError, ValueError) as e:
        raise _error(f"{what} is not a numeric matrix: {e}") from None
    if X.ndim != 2 or X.shape[1] != n_features:
        raise _error(f"{what} has shape {X.shape}, expected (n, {n_features}) (one column per feature)")
    return X


def as_labels(y, n: int) -> np.ndarray:
    """y as a bool (n,) array (bools or 0/1 accepted)."""
    y = np.asarray(y)
    if y.shape != (n,):
        raise _error(f"y has shape {y.shape}, expected ({n},)")
    if y.dtype != bool:
        if not np.isin(y, (0, 1)).all():
            bad = int(np.flatnonzero(~np.isin(y, (0, 1)))[0])
            raise _error(f"y row {bad}: label {y[bad].item()!r} is not a bool (or 0/1)")
        y = y.astype(bool)
    return y


def as_weights(sample_weight, n: int) -> np.ndarray:
    """Sample weights as a float (n,) array of finite values >= 0 (None: ones)."""
    if sample_weight is None:
        return np.ones(n)
    sw = np.asarray(sample_weight, dtype=float)
    if sw.shape != (n,):
        raise _error(f"sample_weight has shape {sw.shape}, expected ({n},)")
    bad = np.flatnonzero(~np.isfinite(sw) | (sw < 0))
    if bad.size:
        raise _error(f"sample_weight row {int(bad[0])}: {sw[bad[0]].item()!r} is not a finite number >= 0")
    if sw.sum() <= 0:
        raise _error("sample_weight sums to 0")
    return sw


def check_values(X: np.ndarray, names: tuple[str, ...], pm: Mapping[str, str]) -> None:
    """No inf; indicators 0/1; NaN only in possibly-missing columns whose indicator is 1."""
    col = {f: i for i, f in enumerate(names)}
    for ind in set(pm.values()):
        v = X[:, col[ind]]
        bad = np.flatnonzero((v != 0) & (v != 1))
        if bad.size:
            raise _error(f"X row {int(bad[0])}: indicator {ind!r} = {v[bad[0]].item()!r}, expected 0 or 1")
    inf = np.isinf(X)
    if inf.any():
        r, c = np.argwhere(inf)[0]
        raise _error(f"X row {int(r)}: feature {names[c]!r} is infinite")
    nan = np.isnan(X)
    for c, f in enumerate(names):
        bad = nan[:, c]
        if f in pm:
            bad = bad & (X[:, col[pm[f]]] != 1)
        if bad.any():
            r = int(np.flatnonzero(bad)[0])
            why = f"its indicator {pm[f]!r} is 0" if f in pm else "it is never missing"
            raise _error(f"X row {r}: feature {f!r} is NaN but {why}")


def resolve_missing(possibly_missing: Mapping[str, str] | None, names: tuple[str, ...]) -> dict[str, str]:
    """The effective possibly-missing map (None: the schema's), restricted to the
    features in ``names``; each kept feature's indicator must be in ``names`` too."""
    present = set(names)
    pm = dict(POSSIBLY_MISSING if possibly_missing is None else possibly_missing)
    unknown = [f for f in pm if f not in present and f not in ALL_FEATURES]
    if unknown:
        raise _error(f"possibly_missing: {unknown} are neither in feature_names nor schema features")
    pm = {f: i for f, i in pm.items() if f in present}
    for f, ind in pm.items():
        if ind not in present:
            raise _error(f"possibly_missing: the indicator {ind!r} of feature {f!r} is not in "
                         f"feature_names (add it, or pass possibly_missing={{}} to treat all "
                         "features as never missing)")
        if ind in pm:
            raise _error(f"possibly_missing: {ind!r} is both an indicator and possibly missing")
    return pm


def resolve_allowed(allowed_features: Sequence[str] | None, names: tuple[str, ...]) -> tuple[str, ...]:
    """The features that may be split on (None: all of ``names``)."""
    if allowed_features is None:
        return names
    allowed = tuple(allowed_features)
    unknown = [f for f in allowed if f not in names]
    if unknown:
        raise _error(f"allowed_features: {unknown} not in feature_names")
    return allowed


# ----------------------------------------------------------------- node arrays
def check_arrays(arrays: Mapping[str, np.ndarray], *, n_features: int) -> None:
    """Validate node arrays read from a dict: equal 1-D lengths, children in range,
    one parent per node, no cycles, consistent depths, counts and likelihoods.
    Raises TreeError naming the node and the problem."""
    lengths = {k: np.shape(v) for k, v in arrays.items()}
    n = len(arrays["feature"])
    if n == 0 or any(s != (n,) for s in lengths.values()):
        raise _error(f"tree dict: node arrays must be 1-D of one length >= 1, got shapes {lengths}")
    feat, left, right = arrays["feature"], arrays["children_left"], arrays["children_right"]
    leaf = feat < 0
    for node in range(n):
        if leaf[node]:
            if feat[node] != -1 or left[node] != -1 or right[node] != -1:
                raise _error(f"tree dict: leaf node {node} must have feature and children -1")
        elif not (feat[node] < n_features and 0 < left[node] < n and 0 < right[node] < n):
            raise _error(f"tree dict: node {node}: feature {feat[node]} or children "
                         f"({left[node]}, {right[node]}) out of range (n_nodes={n}, n_features={n_features})")
    refs = np.bincount(np.r_[left[~leaf], right[~leaf]], minlength=n)
    if refs[0] or (refs[1:] != 1).any():
        bad = int(np.flatnonzero(refs != np.r_[0, np.ones(n - 1, int)])[0])
        raise _error(f"tree dict: node {bad} has {refs[bad]} parents (a tree gives 1, the root 0)")
    seen, stack = np.zeros(n, bool), [0]
    while stack:
        node = stack.pop()
        if seen[node]:
            raise _error(f"tree dict: node {node} is reached twice (cycle)")
        seen[node] = True
        if not leaf[node]:
            stack += [int(left[node]), int(right[node])]
    if not seen.all():
        raise _error(f"tree dict: nodes {np.flatnonzero(~seen).tolist()} are not reachable from the root")
    _check_node_values(arrays, leaf)


def _check_node_values(a: Mapping[str, np.ndarray], leaf: np.ndarray) -> None:
    inner = np.flatnonzero(~leaf)
    kids = (a["children_left"][inner], a["children_right"][inner])
    if a["depth"][0] != 0 or any((a["depth"][k] != a["depth"][inner] + 1).any() for k in kids):
        raise _error("tree dict: depth is not 0 at the root and parent depth + 1 below")
    if (a["n_node_samples"][inner] != a["n_node_samples"][kids[0]] + a["n_node_samples"][kids[1]]).any() \
            or (a["n_node_goal"][inner] != a["n_node_goal"][kids[0]] + a["n_node_goal"][kids[1]]).any():
        raise _error("tree dict: a node's sample counts are not the sum of its children's")
    v = a["value"]
    if not (np.isfinite(v) & (v > 0) & (v < 1)).all():
        raise _error(f"tree dict: node {int(np.flatnonzero(~((v > 0) & (v < 1)))[0])}: value not in (0, 1)")
    if not np.isfinite(a["threshold"][inner]).all():
        raise _error("tree dict: an inner node has a non-finite threshold")


def tree_to_dict(est: "OcclusionAwareTree", fmt: str, version: int, arrays: tuple[str, ...]) -> dict[str, Any]:
    """The body of ``OcclusionAwareTree.to_dict``."""
    tree = est._fitted()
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
    from recognizer.tree import _ARRAYS_FLOAT, _ARRAYS_INT, FORMAT, FORMAT_VERSION, TreeArrays, TreeError

    if not isinstance(d, Mapping):
        raise TreeError(f"tree dict: expected a mapping, got {type(d).__name__}")
    missing = [k for k in ("format", "version", "params", "feature_names", "possibly_missing",
                           "allowed_features", "class_weight", "alpha_", "nodes") if k not in d]
    if missing:
        raise TreeError(f"tree dict: missing keys {missing}")
    if d["format"] != FORMAT or d["version"] != FORMAT_VERSION:
        raise TreeError(f"tree dict: format {d['format']!r} v{d['version']!r} is not {FORMAT!r} v{FORMAT_VERSION}")
    est = cls(**dict(d["params"]))
    est._check_params()
    names = check_names(d["feature_names"])
    pm = resolve_missing(dict(d["possibly_missing"]), names)
    allowed = tuple(d["allowed_features"])
    if any(f not in names for f in allowed):
        raise TreeError("tree dict: allowed_features not in feature_names")
    nodes = d["nodes"]
    if not isinstance(nodes, Mapping) or any(k not in nodes for k in _ARRAYS_INT + _ARRAYS_FLOAT):
        raise TreeError(f"tree dict: 'nodes' must hold the arrays {list(_ARRAYS_INT + _ARRAYS_FLOAT)}")
    arrays = {k: np.asarray(nodes[k], dtype=np.intp) for k in _ARRAYS_INT}
    arrays |= {k: np.asarray(nodes[k], dtype=float) for k in _ARRAYS_FLOAT}
    check_arrays(arrays, n_features=len(names))
    cw = [float(w) for w in d["class_weight"]]
    if len(cw) != 2 or not np.isfinite(cw).all() or min(cw) <= 0:
        raise TreeError(f"tree dict: class_weight {cw!r} must be two positive numbers")
    est.tree_ = TreeArrays(**arrays)
    est.feature_names_in_, est.n_features_in_ = names, len(names)
    est.possibly_missing_, est.allowed_features_ = pm, allowed
    est.class_weight_, est.alpha_ = (cw[0], cw[1]), float(d["alpha_"])
    return est


# ------------------------------------------------------------------ node kinds
def node_kinds(est: "OcclusionAwareTree") -> list[str]:
    """Per node: "leaf", "indicator" (tests an indicator), "missing" (tests a
    possibly-missing feature) or "plain"."""
    tree = est._fitted()
    indicators = set(est.possibly_missing_.values())
    kinds = []
    for f in tree.feature:
        name = est.feature_names_in_[f] if f >= 0 else None
        kinds.append("leaf" if name is None else "indicator" if name in indicators
                     else "missing" if name in est.possibly_missing_ else "plain")
    return kinds


def _is_binary(est: "OcclusionAwareTree", name: str, threshold: float) -> bool:
    binary = FEATURE_KIND.get(name) == "binary" or name in set(est.possibly_missing_.values())
    return binary and threshold == 0.5


def _condition(est: "OcclusionAwareTree", node: int, decimals: int) -> str:
    tree = est.tree_
    name = est.feature_names_in_[tree.feature[node]]
    thr = float(tree.threshold[node])
    return name if _is_binary(est, name, thr) else f"{name} > {thr:.{decimals}f}"


# ------------------------------------------------------------------------ text
def export_text(est: "OcclusionAwareTree", *, decimals: int = 3) -> str:
    """Indented text; right ("true", x > threshold) branch first, each edge with its weight.

    >>> import numpy as np
    >>> from recognizer.tree import OcclusionAwareTree
    >>> x = np.r_[np.zeros(20), np.ones(20)][:, None]
    >>> tree = OcclusionAwareTree(possibly_missing={}).fit(x, x[:, 0] > 0.5, feature_names=["a"])
    >>> print(export_text(tree))
    a > 0.500  [L=0.500 n=40 goal=20]
    |-- T x1.909: leaf L=0.955 n=20 goal=20
    |-- F x0.091: leaf L=0.045 n=20 goal=0
    """
    tree = est._fitted()
    kinds = node_kinds(est)
    tag = {"indicator": "  (indicator)", "missing": "  (possibly missing)", "plain": "", "leaf": ""}
    lines: list[str] = []

    def describe(node: int) -> str:
        stats = f"L={tree.value[node]:.{decimals}f} n={tree.n_node_samples[node]} goal={tree.n_node_goal[node]}"
        if kinds[node] == "leaf":
            return f"leaf {stats}"
        return f"{_condition(est, node, decimals)}{tag[kinds[node]]}  [{stats}]"

    def walk(node: int, prefix: str) -> None:
        for child, mark in ((tree.children_right[node], "T"), (tree.children_left[node], "F")):
            w = tree.edge_weight(int(child))
            lines.append(f"{prefix}|-- {mark} x{w:.{decimals}f}: {describe(int(child))}")
            if kinds[child] != "leaf":
                walk(int(child), prefix + "|   ")

    lines.append(describe(0))
    if kinds[0] != "leaf":
        walk(0, "")
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------------- DOT
def export_dot(est: "OcclusionAwareTree", *, decimals: int = 3) -> str:
    """Graphviz DOT source (``dot -Tpdf``): red ovals for indicators, blue octagons for
    possibly-missing features, boxes otherwise; edges labelled T/F and the weight."""
    tree = est._fitted()
    kinds = node_kinds(est)
    style = {"indicator": f'shape=oval, color={_INDICATOR_COLOUR}, penwidth=2',
             "missing": f'shape=octagon, color={_MISSING_COLOUR}, penwidth=2',
             "plain": "shape=box", "leaf": "shape=box, style=rounded"}
    out = ["digraph OcclusionAwareTree {", '  node [fontname="Helvetica"];',
           '  edge [fontname="Helvetica"];']
    for node, kind in enumerate(kinds):
        head = f"L = {tree.value[node]:.{decimals}f}" if kind == "leaf" else _condition(est, node, decimals)
        label = f"{head}\\nn = {tree.n_node_samples[node]}".replace('"', r'\"')
        out.append(f'  {node} [label="{label}", {style[kind]}];')
    for node in np.flatnonzero(~tree.is_leaf):
        for child, mark in ((tree.children_right[node], "T"), (tree.children_left[node], "F")):
            out.append(f'  {node} -> {child} [label="{mark} x{tree.edge_weight(int(child)):.{decimals}f}"];')
    out.append("}")
    return "\n".join(out) + "\n"


# -------------------------------------------------------------------- drawing
def _layout(est: "OcclusionAwareTree") -> np.ndarray:
    """(n_nodes, 2) positions: leaves at consecutive x (true branch left), parents
    centred over their children, y = -depth."""
    tree = est.tree_
    xy = np.zeros((tree.node_count, 2))
    next_x = [0.0]

    def place(node: int) -> float:
        if tree.is_leaf[node]:
            x = next_x[0]
            next_x[0] += 1.0
        else:
            x = (place(int(tree.children_right[node])) + place(int(tree.children_left[node]))) / 2
        xy[node] = (x, -float(tree.depth[node]))
        return x

    place(0)
    return xy


def plot_tree(est: "OcclusionAwareTree", *, ax: "Axes | None" = None, decimals: int = 2,
              fontsize: float = 7.0) -> "Axes":
    """Draw the tree with matplotlib (the paper's Fig. 4 style) and return the Axes.

    Indicator nodes are red ``Ellipse`` patches, possibly-missing nodes blue 8-gon
    ``RegularPolygon`` patches; edges carry "T"/"F" and the weight, leaves ``L_n``.
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import Ellipse, RegularPolygon

    tree = est._fitted()
    kinds = node_kinds(est)
    xy = _layout(est)
    if ax is None:
        n_leaves = int(tree.is_leaf.sum())
        _, ax = plt.subplots(figsize=(max(6.0, 1.7 * n_leaves), max(3.0, 1.4 * (tree.max_depth + 1))))
    for node in np.flatnonzero(~tree.is_leaf):
        for child, mark in ((tree.children_right[node], "T"), (tree.children_left[node], "F")):
            (x0, y0), (x1, y1) = xy[node], xy[child]
            ax.plot([x0, x1], [y0, y1], color="0.4", lw=1, zorder=1)
            ax.text((x0 + x1) / 2, (y0 + y1) / 2, f"{mark} x{tree.edge_weight(int(child)):.{decimals}f}",
                    ha="center", va="center", fontsize=fontsize * 0.9, zorder=3,
                    bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none"))
    for node, kind in enumerate(kinds):
        x, y = xy[node]
        if kind == "leaf":
            text = f"L={tree.value[node]:.{decimals}f}\nn={tree.n_node_samples[node]}"
        else:
            text = f"{_condition(est, node, decimals)}\nn={tree.n_node_samples[node]}"
        bbox = None
        if kind == "indicator":
            ax.add_patch(Ellipse((x, y), 0.95, 0.5, fc="white", ec=_INDICATOR_COLOUR, lw=1.5, zorder=2))
        elif kind == "missing":
            ax.add_patch(RegularPolygon((x, y), numVertices=8, radius=0.3, orientation=np.pi / 8,
                                        fc="white", ec=_MISSING_COLOUR, lw=1.5, zorder=2))
        else:
            bbox = dict(boxstyle="round" if kind == "leaf" else "square", fc="white", ec="black")
        ax.text(x, y, text, ha="center", va="center", fontsize=fontsize, zorder=4, bbox=bbox)
    ax.set_xlim(xy[:, 0].min() - 0.7, xy[:, 0].max() + 0.7)
    ax.set_ylim(xy[:, 1].min() - 0.6, 0.6)
    ax.set_axis_off()
    return ax
