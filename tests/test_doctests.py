"""The ``>>>`` examples in the docstrings are part of the documentation: they must run."""

import doctest
import importlib

import pytest

PURE = ["recognizer.moved", "experiments.provenance", "experiments.evaluation.findings", "recognizer.trees.explain", "recognizer.synthetic.samples", "recognizer.goals.generation", "recognizer.occlusion.history", "recognizer.map.road_map", "recognizer.map.conflicts", "recognizer.models", "recognizer.models.registry",
        "recognizer.occlusion.detector", "recognizer.pipeline", "recognizer.plotting", "recognizer.verification.propositions",
        "recognizer.trees.learner", "recognizer.trees.arrays", "recognizer.trees.export", "recognizer.verification.verifier", "recognizer.atomic", "ogrit_sim.demand.generation",
        "recognizer.scenario", "ogrit_sim.recordings", "experiments", "experiments.evaluation.metrics",
        "ogrit_sim.env.safety", "ogrit_sim.env.render", "ogrit_sim.env.policies"]
WITH_SUMO = ["ogrit_sim.bridge.simulation", "ogrit_sim.env.environment", "ogrit_sim.replay"]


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
