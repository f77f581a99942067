"""Datasets show what a drone sees: the networks' approaches reach beyond the recorded area, the extraction's
Frame stream does not."""

from __future__ import annotations

import numpy as np
import pytest

from recognizer.frame import Frame
from recognizer.scenario import RecordedArea, clip_to_recorded_area, load_scenario


def _frame(xs, ys) -> Frame:
    n = len(xs)
    return Frame(0.0, np.array([f"v{i}" for i in range(n)], dtype=object), np.asarray(xs, float),
                 np.asarray(ys, float), np.zeros(n), np.ones(n), np.zeros(n), np.full(n, 4.5), np.full(n, 1.8),
                 np.array(["car"] * n, dtype=object), np.array([""] * n, dtype=object))


def test_clip_keeps_the_centres_inside_the_box_edges_included():
    area = RecordedArea(x=(0.0, 10.0), y=(-5.0, 5.0))
    f = _frame([0.0, 5.0, 10.0, 10.1, -3.0], [0.0, 5.0, -5.0, 0.0, 0.0])
    assert list(area.clip(f).ids) == ["v0", "v1", "v2"]
    assert area.clip(_frame([1.0], [1.0])).ids.tolist() == ["v0"]
    sc = load_scenario("heckstrasse")
    out = list(clip_to_recorded_area([f], sc))
    assert all(sc.recorded_area.contains(g.x, g.y).all() for g in out)


@pytest.mark.parametrize("name", ["heckstrasse", "bendplatz", "frankenburg", "neuweiler"])
def test_the_extended_networks_reach_beyond_the_recorded_area_and_the_goals_lie_inside(name):
    from recognizer.map import read_net

    sc = load_scenario(name)
    area = sc.recorded_area
    assert area.contains(sc.goal_points[:, 0], sc.goal_points[:, 1]).all()
    net = read_net(sc.network_path)
    pts = np.vstack([np.asarray(lane.getShape()) for e in net.getEdges() for lane in e.getLanes()])
    assert (~area.contains(pts[:, 0], pts[:, 1])).any()  # the approaches run on beyond it


@pytest.mark.sumo
def test_the_simulated_frame_stream_is_clipped_to_the_recorded_area():
    from experiments.data.sources import SimulatedSource, simulated_frames
    from ogrit_sim.bridge import Simulation

    sc = load_scenario("heckstrasse")
    kept = [f for f in simulated_frames(SimulatedSource("heckstrasse", "00", seed=1, duration=10.0, warmup=20.0), sc)]
    assert kept and all(sc.recorded_area.contains(f.x, f.y).all() for f in kept)
    assert sum(len(f.ids) for f in kept) > 0
    with Simulation(sc, seed=1, demand=30.0).start() as sim:  # the same traffic unclipped: some drive outside
        outside = sum(int((~sc.recorded_area.contains(f.x, f.y)).sum()) for f in sim.frames(30.0))
    assert outside > 0
