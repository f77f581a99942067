"""Shared fixtures.

``shared_reference``: the OGRIT reference maps/configs in ``../shared/reference``;
tests that use it skip cleanly when it is absent (e.g. on a user's machine).

Ray: the suite never lets Ray use a non-loopback address. ``RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0``
is set here, when pytest loads this file and so before any test imports Ray (Ray reads it once, at
import, and then takes 127.0.0.1 as its node address), and kept set for every test by the autouse
fixture ``ray_on_loopback``; tests that start Ray pass ``experiments.executors.local_ray_options``
(``_node_ip_address="127.0.0.1"``) too. ``tests/experiments/test_executors.py`` asserts both.
"""

from __future__ import annotations

import os

import pytest

RAY_LOOPBACK_ENV = {"RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER": "0"}
os.environ.update(RAY_LOOPBACK_ENV)


@pytest.fixture(autouse=True)
def ray_on_loopback(monkeypatch):
    """Every test runs with Ray's node address pinned to loopback (see the module docstring)."""
    for k, v in RAY_LOOPBACK_ENV.items():
        monkeypatch.setenv(k, v)

from recognizer.paths import shared_reference_dir


@pytest.fixture(scope="session")
def shared_reference():
    ref = shared_reference_dir()
    if ref is None:
        pytest.skip("../shared/reference is not present")
    return ref


@pytest.fixture(scope="session")
def heck_traffic():
    """(scenario, road map, frames): 45 s of seeded SUMO traffic at Heckstrasse (seed 3, demand
    60 s, 900 veh/h), shared by the tests that compare query paths on real traffic."""
    from ogrit_sim.bridge.simulation import Simulation
    from recognizer.map.road_map import RoadMap
    from recognizer.scenario import load_scenario

    sc = load_scenario("heckstrasse")
    with Simulation(sc, seed=3, demand=60.0, rate=900.0) as sim:
        frames = list(sim.frames(45.0))
    return sc, RoadMap.from_scenario(sc), frames


def _has_sumo() -> bool:
    try:
        from ogrit_sim.bridge.sumo_home import sumo_binary

        sumo_binary("sumo")
        return True
    except Exception:
        return False


def pytest_collection_modifyitems(config, items):
    if _has_sumo():
        return
    skip = pytest.mark.skip(reason="SUMO is not installed")
    for item in items:
        if "sumo" in item.keywords:
            item.add_marker(skip)
