"""The ``>>>`` examples in the docstrings are part of the documentation: they must run."""

import doctest
import importlib

import pytest

PURE = ["recognizer.explain", "recognizer.synthetic", "recognizer.goals", "recognizer.history", "recognizer.map", "recognizer.models", "recognizer.models.registry",
        "recognizer.occlusion", "recognizer.pipeline", "recognizer.plotting", "recognizer.propositions",
        "recognizer.tree", "recognizer.tree_arrays", "recognizer.tree_export", "recognizer.verify", "recognizer.atomic", "ogrit_sim.demand",
        "recognizer.scenario", "ogrit_sim.recordings", "experiments", "experiments.metrics",
        "ogrit_sim.env_safety", "ogrit_sim.env_render", "ogrit_sim.policies"]
WITH_SUMO = ["ogrit_sim.sim", "ogrit_sim.env", "ogrit_sim.replay"]


def _run(name: str) -> None:
    mod = importlib.import_module(name)
    res = doctest.testmod(mod, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert res.failed == 0, f"{name}: {res.failed} of {res.attempted} doctest examples failed"


@pytest.mark.parametrize("name", PURE)
def test_doctests(name):
    _run(name)


@pytest.mark.sumo
@pytest.mark.parametrize("name", WITH_SUMO)
def test_doctests_with_sumo(name):
    _run(name)
