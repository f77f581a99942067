"""Which junction paths conflict: known Bendplatz pairs, and the same answer as the closed loop's."""

from __future__ import annotations

import itertools

import pytest

from recognizer.map import RoadMap, junction_via, paths_conflict
from recognizer.scenario import load_scenario


@pytest.fixture(scope="module")
def bend():
    return RoadMap.from_scenario(load_scenario("bendplatz"))


def _via(rm, frm, to):
    return next(c.via for c in rm.connections() if c.from_lane.startswith(frm) and c.to_lane.startswith(to))


def test_known_pairs_at_bendplatz(bend):
    left = _via(bend, "e0_", "e3r")  # from e0, turning left into e3r
    assert paths_conflict(bend, left, _via(bend, "e2_", "e0r"))  # the oncoming straight: they cross
    assert paths_conflict(bend, left, _via(bend, "e2_", "e3r"))  # the oncoming right turn: both end on e3r
    assert not paths_conflict(bend, left, _via(bend, "e0_", "e2r"))  # straight from the same road
    assert not paths_conflict(bend, _via(bend, "e0_", "e1r"), _via(bend, "e2_", "e3r"))  # two right turns
    assert paths_conflict(bend, left, ()) is False and paths_conflict(bend, (), left) is False


def test_junction_via_finds_the_connection_of_a_lane_path(bend):
    left = _via(bend, "e0_", "e3r")
    assert junction_via(bend, ("e0_1",) + left + ("e3r_0",), "j0") == left
    assert junction_via(bend, ("e0_1",) + left + ("e3r_0",), "elsewhere") == ()
    assert junction_via(bend, ("e0_1",), "j0") == ()


@pytest.mark.parametrize("name", ["bendplatz", "heckstrasse", "frankenburg", "neuweiler"])
def test_the_same_answer_as_the_closed_loop(name):
    from ogrit_sim.env.scene import JunctionGeometry

    rm = RoadMap.from_scenario(load_scenario(name))
    jg = JunctionGeometry(rm)
    vias = [c.via for c in rm.connections() if c.via]
    pairs = list(itertools.combinations(vias, 2))
    assert sum(paths_conflict(rm, a, b) for a, b in pairs) > 0
    assert all(paths_conflict(rm, a, b) == jg.conflicts(a, b) for a, b in pairs)
