"""Shared fixtures.

``shared_reference``: the OGRIT reference maps/configs in ``../shared/reference``;
tests that use it skip cleanly when it is absent (e.g. on a user's machine).
"""

from __future__ import annotations

import pytest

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
