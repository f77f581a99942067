"""What goes in and out of an ``OcclusionAwareTree``: checks of training data and of
tree dicts, and the exporters: JSON-able dict, text, Graphviz DOT and a matplotlib
drawing in the style of the paper's Fig. 4 (indicator nodes as red ovals,
possibly-missing nodes as blue octagons, edge weights ``L_child / L_parent`` on the
edges, likelihoods ``L_n`` at the leaves).

The exporters take a fitted estimator and read only its public fitted attributes
(``tree_``, ``feature_names_in_``, ``possibly_missing_``), as scikit-learn's exporters read
``tree_``; nothing in :mod:`recognizer.trees.learner` imports them. Errors are
:class:`recognizer.trees.arrays.TreeError` (a ``ValueError``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from recognizer.schema import FEATURE_KIND
from recognizer.trees.arrays import fitted_arrays

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes

    from recognizer.trees.learner import OcclusionAwareTree

_INDICATOR_COLOUR = "red"
_MISSING_COLOUR = "blue"


# ------------------------------------------------------------------ node kinds
def node_kinds(est: "OcclusionAwareTree") -> list[str]:
    """Per node: "leaf", "indicator" (tests an indicator), "missing" (tests a
    possibly-missing feature) or "plain"."""
    tree = fitted_arrays(est)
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
    >>> from recognizer.trees.learner import OcclusionAwareTree
    >>> x = np.r_[np.zeros(20), np.ones(20)][:, None]
    >>> tree = OcclusionAwareTree(possibly_missing={}).fit(x, x[:, 0] > 0.5, feature_names=["a"])
    >>> print(export_text(tree))
    a > 0.500  [L=0.500 n=40 goal=20]
    |-- T x1.909: leaf L=0.955 n=20 goal=20
    |-- F x0.091: leaf L=0.045 n=20 goal=0
    """
    tree = fitted_arrays(est)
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
    tree = fitted_arrays(est)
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

    tree = fitted_arrays(est)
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
