import json

import numpy as np
import pytest

from recognizer.map.road_map import RoadMap
from recognizer.scenario import load_scenario


@pytest.fixture(scope="module")
def bendplatz_geometry():
    from ogrit_sim.env.scene import JunctionGeometry

    return JunctionGeometry(RoadMap.from_scenario(load_scenario("bendplatz")))


def _via(geo, from_lane, to_edge):
    return geo.connection_to(from_lane, to_edge).via


def test_conflicts_of_known_bendplatz_movements(bendplatz_geometry):
    geo = bendplatz_geometry
    straight_e1 = _via(geo, "e1_0", "e3r")  # minor road straight across
    assert geo.conflicts(straight_e1, _via(geo, "e0_0", "e2r"))  # crosses the major road's straight
    assert geo.conflicts(straight_e1, _via(geo, "e2_0", "e0r"))  # both directions
    assert geo.conflicts(_via(geo, "e1_0", "e2r"), _via(geo, "e0_0", "e2r"))  # right turn merges with straight
    assert not geo.conflicts(straight_e1, _via(geo, "e1_0", "e2r"))  # same road: following, not conflicting
    assert not geo.conflicts(_via(geo, "e1_0", "e2r"), _via(geo, "e3_0", "e0r"))  # two right turns, far apart
    assert not geo.conflicts((), straight_e1)
    # symmetric, and a lane change to the turning lane is found
    assert geo.conflicts(_via(geo, "e2_0", "e0r"), straight_e1)
    assert _via(geo, "e0_0", "e3r") == _via(geo, "e0_1", "e3r")


def test_parse_policy():
    from ogrit_sim.env.policies import Oracle, PolicyError, RecognizerPolicy, parse_policy

    assert isinstance(parse_policy("oracle"), Oracle) and parse_policy("oracle").privileged
    p = parse_policy("recognizer:ogrit@0.6")
    assert isinstance(p, RecognizerPolicy) and p.threshold == 0.6 and p.model == "ogrit"
    for bad in ("reckless", "recognizer:", "recognizer:ogrit@x", "recognizer:ogrit@1.5"):
        with pytest.raises(PolicyError):
            parse_policy(bad)


def test_yielding_policy_stops_before_the_line_and_going_one_accelerates(bendplatz_geometry):
    from ogrit_sim.env.scene import Scene, Target
    from ogrit_sim.env.policies import parse_policy

    geo = bendplatz_geometry
    via = _via(geo, "e1_0", "e3r")
    car = Target("7", 0, 0, 0, 10.0, "e0_0", visible=False, time_to_junction=2.0,
                 true_via=_via(geo, "e0_0", "e2r"))
    scene = Scene(time=0, ego_speed=10.0, ego_via=via, stop_distance=15.0, cleared=False, speed_limit=13.89,
                  junction_speed=10.0, targets=[car], geometry=geo, road_map=geo.map, scenario=None)
    oracle, naive = parse_policy("oracle"), parse_policy("naive")
    assert oracle.yields_to(scene) == [car]  # hidden, but the oracle knows it crosses
    assert naive.yields_to(scene) == []  # hidden: the naive ego does not know it
    a = float(oracle.act(scene)[0])
    assert a == pytest.approx(-10.0 ** 2 / (2 * 14.0), rel=1e-6)  # above the braking curve (9.2 m/s at 14 m):
    # the constant deceleration that stops 1 m before the line
    scene.ego_speed = 8.0  # below the curve: follows it up
    assert float(oracle.act(scene)[0]) == pytest.approx(2.0)
    scene.ego_speed = 10.0
    assert float(naive.act(scene)[0]) > 0
    scene.stop_distance = 5.0  # too close to stop even at 8 m/s^2 (6.25 m needed): committed, goes
    assert float(oracle.act(scene)[0]) > 0


@pytest.mark.sumo
def test_closed_loop_small_run_is_deterministic_resumable_and_safe(tmp_path):
    from experiments.closed_loop.runner import episode_path, run_closed_loop

    kw = dict(episodes=3, seed=5, policies=("cautious", "naive", "oracle"), levels=("full",), log=lambda *a: None)
    doc = run_closed_loop(tmp_path / "a", **kw)
    pol = doc["scenarios"]["bendplatz"]["policies"]
    for name in ("cautious", "naive", "oracle"):
        m = pol[name]
        assert m["episodes"] == 3 and m["time_to_clear_s"] > 0 and m["time_to_clear_sem"] is not None
        assert set(m) >= {"episodes", "collisions", "near_misses", "hard_brakes", "time_to_clear_s",
                          "time_to_clear_sem"}
    assert pol["oracle"]["collisions"] <= pol["cautious"]["collisions"]
    assert json.loads((tmp_path / "a" / "closed_loop.json").read_text())["scenarios"] == json.loads(
        json.dumps(doc["scenarios"]))
    assert (tmp_path / "a" / "closed_loop.png").stat().st_size > 1000
    # same seeds, same numbers (a fresh folder), also with two worker processes, byte for byte
    doc2 = run_closed_loop(tmp_path / "b", jobs=2, **kw)
    assert doc2["scenarios"] == doc["scenarios"]
    assert (tmp_path / "b" / "closed_loop.json").read_bytes() == (tmp_path / "a" / "closed_loop.json").read_bytes()
    # resumable: a removed episode is the only one run again
    gone = episode_path(tmp_path / "a", "bendplatz", "full", "naive", 6)
    kept = episode_path(tmp_path / "a", "bendplatz", "full", "naive", 5)
    gone.unlink()
    before = kept.stat().st_mtime_ns
    doc3 = run_closed_loop(tmp_path / "a", **kw)
    assert gone.is_file() and kept.stat().st_mtime_ns == before
    assert doc3["scenarios"] == doc["scenarios"]
    # an episode run with other settings is stale and runs again
    rec = json.loads(kept.read_text())
    rec["key"]["max_episode_seconds"] = 1.0
    rec["decisions"] = -1
    kept.write_text(json.dumps(rec))
    run_closed_loop(tmp_path / "a", **kw)
    assert json.loads(kept.read_text())["decisions"] > 0


@pytest.mark.sumo
def test_recognizer_policy_with_a_model_file(tmp_path):
    from experiments.closed_loop.runner import run_closed_loop
    from recognizer.synthetic.samples import synthetic_model

    models = tmp_path / "models"
    models.mkdir()
    synthetic_model(n_queries=200, seed=0).save(models / "synth.json")
    doc = run_closed_loop(tmp_path / "out", episodes=2, policies=("recognizer:synth@0.4",), levels=("buildings",),
                          models_dir=models, log=lambda *a: None)
    m = doc["scenarios"]["bendplatz"]["occlusion"]["buildings"]["policies"]["recognizer:synth@0.4"]
    assert m["episodes"] == 2 and np.isfinite(m["time_to_clear_s"])
    from experiments.closed_loop.runner import ClosedLoopError

    with pytest.raises(ClosedLoopError, match="missing"):
        run_closed_loop(tmp_path / "out", episodes=1, policies=("recognizer:missing",), models_dir=models)


def test_summarize_known_records():
    from experiments.closed_loop.runner import summarize

    def rec(t, col=False, near=False, hard=False, cleared=True):
        return {"time_to_clear_s": t, "collision": col, "near_miss": near, "hard_brake": hard, "cleared": cleared}

    m = summarize([rec(4.0), rec(6.0, near=True), rec(8.0, hard=True, cleared=False), rec(1.0, col=True, cleared=False)])
    assert (m["episodes"], m["collisions"], m["near_misses"], m["hard_brakes"], m["cleared"]) == (4, 1, 1, 1, 2)
    assert m["time_to_clear_s"] == 6.0  # the collision episode is left out of the time
    assert abs(m["time_to_clear_sem"] - 2.0 / 3 ** 0.5) < 1e-12  # std 2 over sqrt(3)
    assert m["unsafe_rate"] == 0.5 and abs(m["unsafe_sem"] - 0.25) < 1e-12  # sqrt(0.5 * 0.5 / 4)
