"""The SUMO bridge: exact pose conversions, the command line, streaming frames from SUMO."""

from __future__ import annotations

import dataclasses
import math
import warnings

import numpy as np
import pytest

from recognizer.scenario import ParkedVehicle, ScenarioError, load_scenario
from ogrit_sim.bridge.simulation import (Simulation, SimulationError, from_sumo_pose, net_offset, sumo_command,
                           to_sumo_pose, vclass_to_cls)
from recognizer.angles import wrap_to_pi as wrap_angle

# --------------------------------------------------------------------------- pure conversions


@pytest.mark.parametrize("angle, heading", [(0.0, math.pi / 2), (90.0, 0.0), (180.0, -math.pi / 2),
                                            (270.0, math.pi), (45.0, math.pi / 4), (315.0, 3 * math.pi / 4)])
def test_from_sumo_heading_exact(angle, heading):
    x, y, h = from_sumo_pose(0.0, 0.0, angle, 4.0)
    assert h == pytest.approx(heading, abs=1e-12)
    # the centre is 2 m behind the front bumper, opposite the heading
    assert (x, y) == pytest.approx((-2.0 * math.cos(heading), -2.0 * math.sin(heading)), abs=1e-12)


def test_known_poses_both_ways():
    assert from_sumo_pose(10.0, 5.0, 90.0, 4.0) == pytest.approx((8.0, 5.0, 0.0), abs=1e-12)  # east
    assert from_sumo_pose(3.0, 7.0, 0.0, 5.0) == pytest.approx((3.0, 4.5, math.pi / 2), abs=1e-12)  # north
    assert to_sumo_pose(8.0, 5.0, 0.0, 4.0) == pytest.approx((10.0, 5.0, 90.0), abs=1e-12)
    assert to_sumo_pose(3.0, 4.5, math.pi / 2, 5.0) == pytest.approx((3.0, 7.0, 0.0), abs=1e-12)
    assert to_sumo_pose(0.0, 0.0, -math.pi / 2, 2.0) == pytest.approx((0.0, -1.0, 180.0), abs=1e-12)
    assert to_sumo_pose(0.0, 0.0, math.pi, 2.0) == pytest.approx((-1.0, 0.0, 270.0), abs=1e-12)


def test_heading_wrapped_to_half_open_interval():
    assert wrap_angle(-math.pi) == math.pi
    assert wrap_angle(3 * math.pi) == pytest.approx(math.pi)
    h = wrap_angle(np.array([-math.pi, 0.0, 2 * math.pi + 0.1, -3.0]))
    assert np.all(h > -math.pi) and np.all(h <= math.pi)
    assert h[2] == pytest.approx(0.1)


def test_round_trip_arrays():
    rng = np.random.default_rng(3)
    x, y = rng.uniform(-100, 100, 200), rng.uniform(-100, 100, 200)
    h, ln = rng.uniform(-math.pi, math.pi, 200), rng.uniform(2, 12, 200)
    xf, yf, ang = to_sumo_pose(x, y, h, ln)
    assert np.all((ang >= 0) & (ang < 360))
    x2, y2, h2 = from_sumo_pose(xf, yf, ang, ln)
    np.testing.assert_allclose(x2, x, atol=1e-9)
    np.testing.assert_allclose(y2, y, atol=1e-9)
    np.testing.assert_allclose(np.cos(h2 - h), 1.0, atol=1e-12)


def test_vclass_mapping():
    assert vclass_to_cls("passenger") == "car"
    assert {vclass_to_cls(c) for c in ("truck", "bus", "coach", "trailer")} == {"truck_bus"}
    assert vclass_to_cls("bicycle") == "bicycle"
    assert vclass_to_cls("pedestrian") == "pedestrian"


def test_networks_have_no_offset():
    sc = load_scenario("heckstrasse")
    assert net_offset(sc.network_path) == (0.0, 0.0)


# --------------------------------------------------------------------------- command line

@pytest.mark.sumo
def test_command_line(tmp_path):
    net = load_scenario("heckstrasse").network_path
    cmd = sumo_command(net, seed=7, lateral_resolution=0.8, no_warnings=True)
    joined = " ".join(cmd)
    assert cmd[0].endswith("sumo") or cmd[0].endswith("sumo.exe")
    for opt in ("--seed 7", "--step-length 0.04", "--no-step-log true", "--time-to-teleport 300.0",
                "--collision.action warn", "--lateral-resolution 0.8", "--no-warnings true",
                "--ignore-junction-blocker 10.0"):
        assert opt in joined
    assert "--time-to-teleport -1.0" in " ".join(sumo_command(net, seed=1, time_to_teleport=-1))
    own = sumo_command(net, seed=1, extra_args=("--ignore-junction-blocker", "3"))
    assert own.count("--ignore-junction-blocker") == 1  # the caller's value wins
    assert "output" not in joined  # SUMO writes no files
    assert "--lateral-resolution" not in sumo_command(net, seed=1)
    with pytest.raises(SimulationError, match="seed"):
        sumo_command(net, seed=1.5)
    with pytest.raises(FileNotFoundError, match="route file"):
        sumo_command(net, seed=1, route_files=[tmp_path / "missing.rou.xml"])


def test_unknown_scenario_and_backend():
    with pytest.raises(ScenarioError, match="unknown scenario"):
        Simulation("no_such_place", seed=0)
    with pytest.raises(SimulationError, match="backend"):
        Simulation("heckstrasse", seed=0, backend="carla")
    with pytest.raises(SimulationError, match="not running"):
        Simulation("heckstrasse", seed=0).step()


# --------------------------------------------------------------------------- running SUMO

def _run(seed: int, seconds: float, backend: str = "libsumo", **kw) -> list:
    with Simulation("heckstrasse", seed=seed, demand=seconds, backend=backend, **kw) as sim:
        return list(sim.frames(seconds))


def _sumolib_net():
    import sumolib

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return sumolib.net.readNet(str(load_scenario("heckstrasse").network_path), withInternal=True)


@pytest.mark.sumo
def test_frames_on_network_and_heading_follows_motion():
    frames = _run(seed=2, seconds=40.0)
    assert len(frames) == 1000 and frames[-1].time == pytest.approx(40.0)
    assert frames[10].frame == 11
    assert max(len(f) for f in frames) >= 2
    net = _sumolib_net()
    checked = 0
    for f in frames[::50]:
        assert (f.cls == "parked").sum() == len(load_scenario("heckstrasse").demand.parked_vehicles)
        for i in np.flatnonzero(f.cls != "parked"):
            lanes = net.getNeighboringLanes(f.x[i], f.y[i], 6.0, includeJunctions=True)
            assert lanes, f"vehicle {f.ids[i]} at t={f.time} is off the network"
            # the box centre lies inside some lane (within half its width + 0.5 m of the centre line)
            assert min(d - lane.getWidth() / 2 for lane, d in lanes) <= 0.5
            assert f.cls[i] in ("car", "truck_bus") and f.lane[i]
            checked += 1
    assert checked > 20
    moved = 0
    for a, b in zip(frames[::25], frames[1::25]):
        common = set(a.ids[a.cls != "parked"]) & set(b.ids)
        for vid in common:
            i, j = a.index(vid), b.index(vid)
            d = np.array([b.x[j] - a.x[i], b.y[j] - a.y[i]])
            if b.speed[j] > 3.0 and np.hypot(*d) > 0.1:
                err = wrap_angle(math.atan2(d[1], d[0]) - b.heading[j])
                assert abs(err) < 0.15, f"vehicle {vid}: motion and heading differ by {err} rad"
                moved += 1
    assert moved > 10


@pytest.mark.sumo
def test_centre_is_behind_sumo_front_bumper():
    with Simulation("heckstrasse", seed=4, demand=20.0, parked=False) as sim:
        for f in sim.frames(15.0):
            pass
        assert len(f)
        api = sim.traci
        for i, vid in enumerate(f.ids):
            xf, yf = api.vehicle.getPosition(vid)
            assert (f.x[i] + f.length[i] / 2 * math.cos(f.heading[i]),
                    f.y[i] + f.length[i] / 2 * math.sin(f.heading[i])) == pytest.approx((xf, yf), abs=1e-9)
            assert f.length[i] == pytest.approx(api.vehicle.getLength(vid))
            assert f.width[i] == pytest.approx(api.vehicle.getWidth(vid))
            assert f.lane[i] == api.vehicle.getLaneID(vid)


@pytest.mark.sumo
def test_determinism():
    a, b, c = _run(5, 25.0), _run(5, 25.0), _run(6, 25.0)

    def sig(frames):
        return [(f.time, tuple(f.ids), f.x.round(9).tobytes(), f.heading.round(9).tobytes()) for f in frames]

    assert sig(a) == sig(b)
    assert sig(a) != sig(c)


@pytest.mark.sumo
def test_traci_backend_matches_libsumo():
    lib, tra = _run(8, 12.0), _run(8, 12.0, backend="traci")
    assert len(lib) == len(tra)
    for fa, fb in zip(lib[::20], tra[::20]):
        oa, ob = np.argsort(fa.ids), np.argsort(fb.ids)
        assert list(fa.ids[oa]) == list(fb.ids[ob])
        np.testing.assert_allclose(fa.x[oa], fb.x[ob], atol=1e-6)
        np.testing.assert_allclose(fa.heading[oa], fb.heading[ob], atol=1e-6)
        np.testing.assert_allclose(fa.speed[oa], fb.speed[ob], atol=1e-6)


@pytest.mark.sumo
def test_second_libsumo_start_is_refused_and_close_is_idempotent():
    first = Simulation("heckstrasse", seed=0).start()
    try:
        with pytest.raises(SimulationError, match="one simulation per process"):
            Simulation("bendplatz", seed=0).start()
        first.step()
        assert first.time == pytest.approx(0.04)
    finally:
        first.close()
    first.close()  # idempotent
    assert not first.running
    with pytest.raises(SimulationError, match="not running"):
        first.step()
    with Simulation("bendplatz", seed=0) as again:  # the slot is free again
        assert again.step().time == pytest.approx(0.04)


@pytest.mark.sumo
def test_parked_vehicles_in_every_frame():
    sc = load_scenario("heckstrasse")
    pv = (ParkedVehicle(x=20.0, y=-30.0, heading=0.5, length=4.4, width=1.8),)
    sc = dataclasses.replace(sc, demand=dataclasses.replace(sc.demand, parked_vehicles=pv))
    with Simulation(sc, seed=0) as sim:
        frames = list(sim.frames(0.2))
    for f in frames:
        i = f.index("parked_0")
        assert f.cls[i] == "parked" and f.speed[i] == 0.0
        assert (f.x[i], f.y[i], f.heading[i], f.length[i]) == (20.0, -30.0, 0.5, 4.4)


@pytest.mark.sumo
def test_ego_add_vehicle_and_set_speed():
    from ogrit_sim.demand.generation import scenario_routes

    route = next(iter(scenario_routes(load_scenario("heckstrasse")).values()))[0].edges
    with Simulation("heckstrasse", seed=0, parked=False) as sim:
        sim.add_vehicle("ego", route, depart_speed=8.0)
        f = sim.step()
        assert list(f.ids) == ["ego"] and f.speed[0] == pytest.approx(8.0, abs=0.5)
        sim.set_speed("ego", 0.0)
        for f in sim.frames(4.0):
            pass
        assert f.speed[f.index("ego")] == pytest.approx(0.0, abs=1e-6)
        with pytest.raises(SimulationError, match="ego2"):
            sim.add_vehicle("ego2", ["no_such_edge"])


@pytest.mark.sumo
def test_bad_route_file_gives_clear_error(tmp_path):
    bad = tmp_path / "bad.rou.xml"
    bad.write_text('<routes><vehicle id="a" depart="0"><route edges="no_such_edge"/></vehicle></routes>')
    with pytest.raises(SimulationError, match="no_such_edge"):
        Simulation("heckstrasse", seed=0, route_files=[bad]).start()
    with Simulation("heckstrasse", seed=0) as sim:  # the failed start left nothing running
        assert sim.step().time == pytest.approx(0.04)
