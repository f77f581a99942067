"""Replay of recordings through SUMO: fidelity, gaps, VRUs, removal, SUMO-driven vehicles."""

from __future__ import annotations

import json

import numpy as np
import pytest

from ogrit_sim.recordings import Recording, read_recording, write_recording
from ogrit_sim.replay import EgoSpec, Replayer, ReplayError, replay
from recognizer.scenario import load_scenario
from recognizer.frame import Frame

pytestmark = pytest.mark.sumo
RATE = 25.0
GAP = range(40, 45)  # frames where vehicle "a" was not seen


@pytest.fixture(scope="module")
def heck():
    return load_scenario("heckstrasse")


@pytest.fixture(scope="module")
def road_map(heck):
    from recognizer.map.road_map import RoadMap

    return RoadMap.from_scenario(heck)


def _lane_at(road_map, point):
    """The driving lane nearest a point (no hard-coded ids: the network may be rebuilt)."""
    return road_map.nearest_lanes([point], None)[0][0]


def _on_lane(road_map, lane, s0, v, n):
    s = s0 + v * np.arange(n) / RATE
    xy = np.array([road_map.point_at(lane, float(si)) for si in s])
    h = np.array([road_map.heading_at(lane, float(si)) for si in s])
    return xy, h


@pytest.fixture(scope="module")
def lane_frames(road_map):
    """Vehicle 'a' drives 8 m/s along the western arm (with a gap), 'b' 5 m/s along the
    north-eastern arm from frame 10 on, pedestrian 'p' (size 0, as inD has it) stands off the road."""
    la, lb = _lane_at(road_map, (9.5, -6.2)), _lane_at(road_map, (67.28, -12.94))
    n = 100
    a_xy, a_h = _on_lane(road_map, la, 5.0, 8.0, n)
    nb = min(60, int((road_map.lane(lb).length - 8.0) / 5.0 * RATE))  # front bumper stays on the lane
    b_xy, b_h = _on_lane(road_map, lb, 1.0, 5.0, nb)
    frames = []
    for k in range(n):
        rows = []
        if k not in GAP:
            rows.append(("a", *a_xy[k], a_h[k], 8.0, 0.0, 4.5, 1.8, "car"))
        if 10 <= k < 10 + nb:
            rows.append(("b", *b_xy[k - 10], b_h[k - 10], 5.0, 0.0, 10.0, 2.5, "truck_bus"))
        rows.append(("p", 30.0, -30.0, 0.3, 0.0, 0.0, 0.0, 0.0, "pedestrian"))  # inD: VRU boxes are 0
        cols = list(zip(*rows))
        frames.append(Frame(k / RATE, np.array(cols[0], dtype=object),
                            *[np.array(c, dtype=float) for c in cols[1:8]],
                            np.array(cols[8], dtype=object), np.array([""] * len(rows), dtype=object), k))
    return frames


@pytest.fixture(scope="module")
def lane_rec(heck, lane_frames):
    return Recording.from_frames(lane_frames, heck, 5)


def _track(rec, name):
    return next(t for t in rec.tracks if t.name == name)


def test_replay_on_lanes_is_exact_with_gaps_vru_and_removal(heck, lane_rec, road_map):
    r = Replayer(heck, lane_rec, keep_route=2)
    out = list(r.frames())
    rep = r.report
    a, b, p = (str(_track(lane_rec, n).id) for n in "abp")
    assert len(out) == 100 and [f.frame for f in out] == list(range(100))
    assert rep.position_samples == 100 - len(GAP) + len(_track(lane_rec, "b")) + 100
    assert rep.position_error_median < 1e-6 and rep.position_error_max < 1e-3
    assert rep.unplaced == {}
    # the lanes SUMO reports are the lanes the vehicles were put on
    assert rep.lane_checked > 100 and rep.lane_mismatches == 0 and rep.off_network == 0
    # gap: 'a' stays in SUMO but is left out of the stream; classes and sizes are the recorded ones
    assert all(a not in f.ids for f in out[GAP.start:GAP.stop]) and a in out[GAP.stop].ids
    f20 = out[20]
    assert f20.cls[f20.index(b)] == "truck_bus" and f20.length[f20.index(b)] == 10.0
    assert f20.cls[f20.index(p)] == "pedestrian" and f20.length[f20.index(p)] == 0.0
    assert f20.speed[f20.index(a)] == pytest.approx(8.0)
    # the recorded lateral acceleration (speed * yaw rate along the lane), not SUMO's
    tb = _track(lane_rec, "b")
    assert f20.lat_acceleration[f20.index(b)] == pytest.approx(tb.lat_acceleration[20 - tb.initial_frame])
    assert f20.lat_acceleration[f20.index(p)] == 0.0
    # 'b' is removed after its last frame
    last_b = _track(lane_rec, "b").final_frame
    assert b in out[last_b].ids and all(b not in f.ids for f in out[last_b + 1:])
    assert rep.steps == 100


def test_stopping_early_closes_sumo_and_fills_the_report(heck, lane_rec):
    r = Replayer(heck, lane_rec, check_lanes=False)
    it = r.frames()
    for _ in range(3):
        next(it)
    it.close()
    assert r.report.steps == 3 and r.report.position_samples == 6 and r.simulation is None
    assert replay(heck, lane_rec, duration=0.2, check_lanes=False).steps == 5  # SUMO can start again


def test_replay_drop_vru_and_duration(heck, lane_rec):
    rep = replay(heck, lane_rec, vru="drop", duration=1.0, check_lanes=False)
    assert rep.dropped == [str(_track(lane_rec, "p").id)] and rep.steps == 25
    assert rep.position_samples == 25 + 15  # 'a' frames 0-24, 'b' frames 10-24


def test_keep_route_1_follows_the_lane(heck, lane_rec):
    rep = replay(heck, lane_rec, keep_route=1, vru="drop")
    assert rep.unplaced == {}
    assert rep.position_error_max < 0.05  # the recorded points lie on lane centre lines


def test_round_trip_of_a_simulated_recording(tmp_path, heck):
    """simulate -> write -> read -> replay reproduces the tracks (median < 0.1 m)."""
    from ogrit_sim.bridge.simulation import Simulation

    with Simulation(heck, seed=3, demand=30.0, step_length=1 / RATE) as sim:
        rec = Recording.from_frames(sim.frames(20.0), heck, 9)
    assert len(rec.tracks) >= 3
    write_recording(rec, tmp_path)
    back = read_recording(tmp_path, heck)
    r = Replayer(heck, back, check_lanes=False)
    recorded = {f.frame: f for f in back.frames()}
    for f in r.frames():  # frames without any road user are streamed too, empty
        assert sorted(f.ids) == (sorted(recorded[f.frame].ids) if f.frame in recorded else [])
    rep = r.report
    assert rep.position_error_median < 0.1 and rep.position_error_max < 0.01
    assert rep.unplaced == {} and rep.position_samples == back.n_rows


def test_sumo_driven_track_and_ego(heck, lane_rec, road_map):
    a_id = _track(lane_rec, "a").id
    pair = heck.reachable_pairs[0]
    start, goal = pair.start, pair.goal
    r = Replayer(heck, lane_rec, sumo_driven=[a_id], ego=EgoSpec(start, goal, depart=0.4), check_lanes=False)
    out = list(r.frames())
    assert r.report.sumo_driven == [str(a_id), "ego"]
    with_ego = [f for f in out if "ego" in f.ids]
    assert with_ego and with_ego[0].frame >= 10  # inserted at 0.4 s or later (when its lane start is free)
    assert with_ego[-1].x[with_ego[-1].index("ego")] != with_ego[0].x[with_ego[0].index("ego")]
    rows = [(f.x[f.index(str(a_id))], f.y[f.index(str(a_id))], f.lane[f.index(str(a_id))])
            for f in out[1:50] if str(a_id) in f.ids]
    assert len(rows) == 49  # SUMO drives it through the recorded gap too
    assert all(lane for _, _, lane in rows)  # on its lanes, not off-road
    assert np.hypot(rows[-1][0] - rows[0][0], rows[-1][1] - rows[0][1]) > 1.0
    with pytest.raises(ReplayError, match="no track 99"):
        Replayer(heck, lane_rec, sumo_driven=[99])
    with pytest.raises(ReplayError, match="ego: no route"):
        Replayer(heck, lane_rec, ego=EgoSpec(start, (500.0, 500.0)))


def test_cli_replay_writes_json(tmp_path, heck, lane_rec):
    from ogrit_sim.cli import build_parser

    write_recording(lane_rec, tmp_path / "rec")
    parser = build_parser()
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    if "replay" not in sub.choices:
        from ogrit_sim.commands.replay import register_replay

        register_replay(sub)
    args = parser.parse_args(["replay", "heckstrasse", str(tmp_path / "rec"), "--drop-vru",
                              "--duration", "2", "--json", str(tmp_path / "r.json")])
    assert args.handler(args) == 0
    d = json.loads((tmp_path / "r.json").read_text())
    assert d["steps"] == 50 and d["vru"] == "drop" and d["position_error_max"] < 1e-3


def test_opendd_simulated_take_replays_on_rdb1(tmp_path):
    """openDD: SUMO at 1/29.97 s counts whole ms, so the stream is numbered by step count."""
    from ogrit_sim.bridge.simulation import Simulation

    rdb1 = load_scenario("rdb1")
    with Simulation(rdb1, seed=2, demand=20.0, step_length=0.033366) as sim:
        rec = Recording.from_frames(sim.frames(12.0), rdb1, "sim_take", numbering="count")
    path = write_recording(rec, tmp_path)[0]
    back = read_recording(path, recording_id="sim_take")
    rep = replay(rdb1, back, check_lanes=False)
    assert rep.unplaced == {} and rep.position_samples == back.n_rows > 0
    assert rep.position_error_median < 0.1 and rep.position_error_max < 0.01
