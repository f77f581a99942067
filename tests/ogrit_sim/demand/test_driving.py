"""How one of the demand's drivers drives in SUMO, on known geometry with known parameters: a cruising
car's acceleration is smooth, a routine stop brakes near the comfortable deceleration (not at the
limit), a scenario's own turn lateral acceleration sets the junction speeds; and the two-lane ring of
rdb6 stays free of jams for half an hour (the old 2.5 m wide trucks on its 2.24 m lanes jammed it)."""

from __future__ import annotations

import dataclasses
import math
from xml.sax.saxutils import quoteattr

import numpy as np
import pytest

from ogrit_sim.bridge import Simulation
from ogrit_sim.demand.generation import sample_vehicles
from recognizer.scenario import load_scenario

pytestmark = pytest.mark.sumo
STEP = 0.04  # [s]


def _driver(seed: int = 1) -> dict:
    """The vType attributes of the first car the Heckstrasse demand draws."""
    _, vehicles = sample_vehicles(load_scenario("heckstrasse"), duration=120.0, seed=seed)
    return dict(next(v for v in vehicles if v.cls == "car").vtype)


def _drive(tmp_path, vtype: dict, edges: str, seconds: float, stop: str = "") -> dict[str, np.ndarray]:
    """Drive one vehicle of ``vtype`` alone along ``edges``; its speed and acceleration per step."""
    attrs = " ".join(f"{k}={quoteattr(str(v))}" for k, v in vtype.items())
    rou = tmp_path / "one.rou.xml"
    rou.write_text(f'<routes><vType id="t" {attrs}/><route id="r" edges="{edges}"/>'
                   f'<vehicle id="v" type="t" route="r" depart="0" departSpeed="0">{stop}</vehicle></routes>')
    out = {"speed": [], "acc": [], "lane": []}
    with Simulation(load_scenario("heckstrasse").network_path, seed=1, step_length=STEP, route_files=[rou],
                    lateral_resolution=0.8) as sim:
        api = sim.traci
        for _ in range(int(seconds / STEP)):
            api.simulationStep()
            if "v" in api.vehicle.getIDList():
                out["speed"].append(api.vehicle.getSpeed("v"))
                out["acc"].append(api.vehicle.getAcceleration("v"))
                out["lane"].append(api.vehicle.getLaneID("v"))
    return {k: np.asarray(v) for k, v in out.items()}


def _krauss(vtype: dict, sigma: float = 0.5) -> dict:
    """The driver as the project drove before: Krauss with per-step noise, braking at 4.5 m/s^2."""
    old = {k: v for k, v in vtype.items() if k not in ("carFollowModel", "treaction")}
    return {**old, "carFollowModel": "Krauss", "sigma": sigma, "decel": 4.5}


def _sign_flips(a: np.ndarray) -> int:
    s = np.sign(a[np.abs(a) > 0.05])
    return int(np.count_nonzero(np.diff(s)))


def test_a_cruising_car_accelerates_smoothly(tmp_path):
    """On Heckstrasse's straight through road (e1 -> e2r, 80 m) the car speeds up once and then
    cruises: its acceleration does not flip sign from step to step and its jerk stays small. The
    Krauss driver of before (sigma 0.5 redrawn every 0.04 s) fails the same check."""
    vt = _driver()
    new = _drive(tmp_path, vt, "e1 e2r", 12.0)
    cruise = new["speed"] > 0.5 * new["speed"].max()
    jerk = np.abs(np.diff(new["acc"])) / STEP
    assert _sign_flips(new["acc"][cruise]) <= 2
    assert np.percentile(jerk, 95) <= 5.0 and jerk.max() <= 15.0
    old = _drive(tmp_path, _krauss(vt), "e1 e2r", 12.0)
    assert _sign_flips(old["acc"][old["speed"] > 0.5 * old["speed"].max()]) > 20
    assert np.percentile(np.abs(np.diff(old["acc"])) / STEP, 95) > 5.0


def test_a_routine_stop_brakes_near_the_comfortable_deceleration(tmp_path):
    """A stop on the through road: the car brakes to it at about its comfortable deceleration ``decel``
    (EIDM's b), never at the emergency limit; the old driver brakes at its full 4.5 m/s^2."""
    vt = {**_driver(), "decel": 2.5}
    stop = '<stop lane="e2r_0" endPos="30" duration="5"/>'
    new = _drive(tmp_path, vt, "e1 e2r", 25.0, stop)
    assert new["speed"].min() < 0.1  # it stopped
    assert -3.3 < new["acc"].min() < -1.5
    old = _drive(tmp_path, _krauss(vt, sigma=0.0), "e1 e2r", 25.0, stop)
    assert old["acc"].min() <= -4.4


def test_a_scenarios_turn_lateral_acceleration_sets_the_junction_speeds():
    """Drivers turning at 1.5 m/s^2 on a network built for 3 m/s^2: each internal lane's speed is what
    its radius allows at 1.5 m/s^2 (a factor sqrt(2) below the built speed on the tight turns)."""
    from recognizer.map import turn_speeds

    sc = load_scenario("heckstrasse")
    calm = dataclasses.replace(sc, drivers=dataclasses.replace(sc.drivers, turn_lat_acc=1.5))
    want = turn_speeds(sc.network_path, 1.5)
    with Simulation(calm, seed=1) as sim:
        got = {lane: sim.traci.lane.getMaxSpeed(lane) for lane in want}
    with Simulation(sc, seed=1) as sim:
        built = {lane: sim.traci.lane.getMaxSpeed(lane) for lane in want}
    assert got == pytest.approx(want, abs=1e-6)
    tight = [lane for lane in want if built[lane] < 6.0]
    assert tight and all(got[lane] == pytest.approx(built[lane] / math.sqrt(2), abs=0.02) for lane in tight)


@pytest.mark.slow
def test_rdb6_ring_flows_for_half_an_hour():
    """30 simulated minutes of rdb6's demand: no teleport (jams), no vehicle left waiting to enter."""
    from ogrit_sim.traffic import check_flow

    report = check_flow("rdb6", duration=1800.0, seed=1)
    assert report.teleports == 0, report
    assert report.ok and report.collisions == 0, report
