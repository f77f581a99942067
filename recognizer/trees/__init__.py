"""OGRIT's decision trees: the occlusion-aware learner, its node arrays, exporters and explanations.

* :mod:`~recognizer.trees.learner`: :class:`OcclusionAwareTree` (the paper's Algorithms 1 and 2:
  entropy splits, the one-level look-ahead, cost-complexity pruning).
* :mod:`~recognizer.trees.split`: the vectorised split search.
* :mod:`~recognizer.trees.arrays`: :class:`TreeArrays`, the fitted tree as parallel node arrays.
* :mod:`~recognizer.trees.export`: :func:`export_text`, :func:`export_dot`, :func:`plot_tree`.
* :mod:`~recognizer.trees.explain`: a leaf's path in words.
"""

from __future__ import annotations

from recognizer.trees.arrays import TreeArrays, TreeError
from recognizer.trees.explain import describe_path
from recognizer.trees.export import export_dot, export_text, plot_tree
from recognizer.trees.learner import OcclusionAwareTree

__all__ = ["TreeArrays", "TreeError", "describe_path", "export_dot", "export_text", "plot_tree", "OcclusionAwareTree"]
