"""Old module paths that still import, for one release, with a :class:`DeprecationWarning`.

Version 0.2 grouped the flat packages into subpackages by noun (``recognizer.tree`` became
:mod:`recognizer.trees.learner`, ``ogrit_sim.sim`` became :mod:`ogrit_sim.bridge.simulation`, ...).
Each top package installs its table of moves (:data:`MOVED`) once, with :func:`install`: an
``import`` of an old path warns and gives the new module itself (the same object, so
``isinstance`` and monkeypatching behave). Paths that are now a subpackage of the same name
(``recognizer.map``, ``recognizer.goals``, ``recognizer.occlusion``, ``recognizer.features``,
``ogrit_sim.env``, ``ogrit_sim.demand``) need no entry: the subpackage exports the old names.

>>> import warnings
>>> with warnings.catch_warnings(record=True) as caught:
...     warnings.simplefilter("always")
...     import recognizer.tree_arrays as old
>>> import recognizer.trees.arrays as new
>>> old is new, caught[0].category.__name__
(True, 'DeprecationWarning')
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys
import warnings

MOVED: dict[str, str] = {
    "recognizer.map_index": "recognizer.map.index",
    "recognizer.lanes": "recognizer.map.lanes",
    "recognizer.lanegeom": "recognizer.map.lane_geometry",
    "recognizer.netfile": "recognizer.map.netfile",
    "recognizer.right_of_way": "recognizer.map.right_of_way",
    "recognizer.crossings": "recognizer.map.crossings",
    "recognizer.graph": "recognizer.map.graph",
    "recognizer.goal_match": "recognizer.goals.matching",
    "recognizer.shadow_region": "recognizer.occlusion.region",
    "recognizer.occluded_pieces": "recognizer.occlusion.lane_pieces",
    "recognizer.piece_ops": "recognizer.occlusion.piece_ops",
    "recognizer.sightings": "recognizer.occlusion.sightings",
    "recognizer.history": "recognizer.occlusion.history",
    "recognizer.shadows": "recognizer.occlusion.kernels.shadows",
    "recognizer.occlusion_arrays": "recognizer.occlusion.kernels.reference",
    "recognizer.occlusion_jit": "recognizer.occlusion.kernels.occlusion_jit",
    "recognizer.shadows_jit": "recognizer.occlusion.kernels.shadows_jit",
    "recognizer.region_jit": "recognizer.occlusion.kernels.region_jit",
    "recognizer.clip_jit": "recognizer.occlusion.kernels.clip_jit",
    "recognizer.queries": "recognizer.features.queries",
    "recognizer.context": "recognizer.features.context",
    "recognizer.scene_rows": "recognizer.features.scene_rows",
    "recognizer.warmup": "recognizer.features.warmup",
    "recognizer.tree": "recognizer.trees.learner",
    "recognizer.tree_arrays": "recognizer.trees.arrays",
    "recognizer.tree_split": "recognizer.trees.split",
    "recognizer.tree_export": "recognizer.trees.export",
    "recognizer.explain": "recognizer.trees.explain",
    "recognizer.verify": "recognizer.verification.verifier",
    "recognizer.verify_encode": "recognizer.verification.encoding",
    "recognizer.verify_scope": "recognizer.verification.scope",
    "recognizer.propositions": "recognizer.verification.propositions",
    "recognizer.synthetic_traffic": "recognizer.synthetic.traffic",
    "ogrit_sim.sim": "ogrit_sim.bridge.simulation",
    "ogrit_sim.sim_frames": "ogrit_sim.bridge.frames",
    "ogrit_sim.sumo_cmd": "ogrit_sim.bridge.command",
    "ogrit_sim.sumo_home": "ogrit_sim.bridge.sumo_home",
    "ogrit_sim.routes": "ogrit_sim.demand.routes",
    "ogrit_sim.flow": "ogrit_sim.traffic.flow",
    "ogrit_sim.netbuild": "ogrit_sim.networks.build",
    "ogrit_sim.netcoverage": "ogrit_sim.networks.coverage",
    "ogrit_sim.nettopology": "ogrit_sim.networks.topology",
    "ogrit_sim.env_render": "ogrit_sim.env.render",
    "ogrit_sim.env_safety": "ogrit_sim.env.safety",
    "ogrit_sim.env_scene": "ogrit_sim.env.scene",
    "ogrit_sim.policies": "ogrit_sim.env.policies",
    "experiments.extract": "experiments.data.extract",
    "experiments.labels": "experiments.data.labels",
    "experiments.sources": "experiments.data.sources",
    "experiments.cache": "experiments.data.cache",
    "experiments.dataset": "experiments.data.dataset",
    "experiments.contexts": "experiments.data.contexts",
    "experiments.metrics": "experiments.evaluation.metrics",
    "experiments.training": "experiments.evaluation.training",
    "experiments.plots": "experiments.evaluation.plots",
    "experiments.report": "experiments.evaluation.report",
    "experiments.within": "experiments.runners.within",
    "experiments.cross_dataset": "experiments.runners.cross_dataset",
    "experiments.speed": "experiments.runners.speed",
    "experiments.verify": "experiments.runners.verify",
    "experiments.demo": "experiments.runners.demo",
    "experiments.occluders": "experiments.stress.occluders",
    "experiments.stress_figure": "experiments.stress.figure",
}
"""Old module path -> new module path (0.1 -> 0.2)."""


class _Alias(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Finds an old path, warns, and hands out the new module."""

    def find_spec(self, fullname, path=None, target=None):
        if fullname not in MOVED:
            return None
        return importlib.util.spec_from_loader(fullname, self)

    def create_module(self, spec):
        new = MOVED[spec.name]
        warnings.warn(f"{spec.name} moved to {new}; the old path goes away in the next release",
                      DeprecationWarning, stacklevel=3)
        return importlib.import_module(new)

    def exec_module(self, module):  # the new module is already executed
        pass


def install() -> None:
    """Put the alias finder on ``sys.meta_path`` (once; each top package calls it)."""
    if not any(isinstance(f, _Alias) for f in sys.meta_path):
        sys.meta_path.append(_Alias())


__all__ = ["MOVED", "install"]
