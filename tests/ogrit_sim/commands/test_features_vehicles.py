"""``features --vehicle`` is checked as a recording's tracks are (issue 24): ranges, a bounded count,
every vehicle on the network, no two overlapping; each failure one line and exit code 2, never a
silent wrong row (a negative speed used to print as positive, 1e300 m/s was accepted, two vehicles
at one pose, traffic off the network and 10,000 vehicles ran without a word)."""

from __future__ import annotations

import json
import math
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ogrit_sim.cli import main
from ogrit_sim.commands.features import MAX_VEHICLES
from recognizer.map import RoadMap
from recognizer.scenario import load_scenario


@pytest.fixture(scope="module")
def heck_map():
    return RoadMap.from_scenario(load_scenario("heckstrasse"))


def pose(m, lane, s, speed, turn_deg: float = 0.0) -> str:
    x, y = m.point_at(lane, s)
    return f"{x},{y},{math.degrees(m.heading_at(lane, s)) + turn_deg},{speed}"


def _error(capsys, *args) -> str:
    code = main(["features", "heckstrasse", *args])
    out, err = capsys.readouterr()
    assert code == 2 and out == "", (code, out, err)
    assert len(err.strip().splitlines()) == 1, err
    return err.strip()


def _rows(capsys, *args) -> list[dict]:
    assert main(["features", "heckstrasse", *args, "--json"]) == 0, capsys.readouterr().err
    return json.loads(capsys.readouterr().out)


@pytest.mark.parametrize("speed, words", [("-30", "speed must be in [0, 200] m/s"), ("1e300", "speed must be in [0, 200]"),
                                          ("200.5", "speed must be in [0, 200]")])
def test_a_speed_out_of_range_is_refused(capsys, heck_map, speed, words):
    x, y, h, _ = pose(heck_map, "e2_0", 20.0, 8.0).split(",")
    line = _error(capsys, "--vehicle", f"{x},{y},{h},{speed}")
    assert line.startswith("ogrit-sim features: error: argument --vehicle:") and words in line, line


@pytest.mark.parametrize("text, words", [("1e6,0,0,5", "within 100000 m"), ("0,-2e5,0,5", "within 100000 m"),
                                         ("86.2,-56.4,1e4,3", "heading must be in [-720, 720] deg")])
def test_a_position_or_heading_out_of_range_is_refused(capsys, text, words):
    assert words in _error(capsys, "--vehicle", text)


def test_a_speed_in_range_is_used_as_given(capsys, heck_map):
    rows = _rows(capsys, "--vehicle", pose(heck_map, "e2_0", 20.0, 13.5))
    assert rows and all(r["features"]["speed"] == 13.5 for r in rows)


def test_two_vehicles_at_one_pose_or_overlapping_are_refused(capsys, heck_map):
    target = pose(heck_map, "e2_0", 20.0, 8.0)
    line = _error(capsys, "--vehicle", target, "--vehicle", target)
    assert "vehicle 0 (the target)" in line and "vehicle 1 (traffic)" in line and "overlap (8.10 m^2" in line, line
    line = _error(capsys, "--vehicle", target, "--vehicle", pose(heck_map, "e2_0", 30.0, 5.0),
                  "--vehicle", pose(heck_map, "e2_0", 33.0, 5.0))  # 3 m apart: 1.5 m of the 4.5 m boxes
    assert "vehicle 1 (traffic)" in line and "vehicle 2 (traffic)" in line and "overlap" in line, line


def test_vehicles_bumper_to_bumper_do_not_overlap(capsys, heck_map):
    a, b = pose(heck_map, "e2_0", 20.0, 8.0), pose(heck_map, "e2_0", 24.6, 8.0)  # 0.1 m gap
    assert len(_rows(capsys, "--vehicle", a, "--vehicle", b)) > 0


def test_traffic_off_the_network_or_against_its_lane_is_refused(capsys, heck_map):
    target = pose(heck_map, "e2_0", 20.0, 8.0)
    line = _error(capsys, "--vehicle", target, "--vehicle", "500,500,0,5")
    assert "vehicle 1 (traffic)" in line and "off the network" in line, line
    line = _error(capsys, "--vehicle", target, "--vehicle", pose(heck_map, "e2_0", 40.0, 5.0, turn_deg=180.0))
    assert "vehicle 1 (traffic)" in line and "off the network" in line, line
    assert "vehicle 0 (the target)" in _error(capsys, "--vehicle", pose(heck_map, "e2_0", 20.0, 8.0, turn_deg=90.0))


@pytest.mark.parametrize("n", [MAX_VEHICLES + 1, 10_000])
def test_the_number_of_vehicles_is_bounded_before_any_work(capsys, heck_map, n):
    args = [a for k in range(n) for a in ("--vehicle", pose(heck_map, "e2_0", 20.0, 8.0))]
    t0 = time.perf_counter()
    line = _error(capsys, *args)
    assert f"argument --vehicle: given more than {MAX_VEHICLES} times: at most {MAX_VEHICLES} vehicles" in line, line
    assert time.perf_counter() - t0 < 3.0


def test_the_bound_holds_for_callers_of_feature_rows_too(heck_map):
    from ogrit_sim.commands.features import check_vehicles
    from recognizer.errors import UserError

    with pytest.raises(UserError, match=f"at most {MAX_VEHICLES} vehicles"):
        check_vehicles(heck_map, [(0.0, 0.0, 0.0, 1.0)] * (MAX_VEHICLES + 1))


def test_the_most_vehicles_give_a_result_in_bounded_time(capsys):
    """MAX_VEHICLES vehicles on Neuweiler's lanes, none overlapping: a result, in seconds (the bound is usable)."""
    import shapely

    m = RoadMap.from_scenario(load_scenario("neuweiler"))
    kept, boxes = [], []
    for lane in (i for i in m.lane_ids if m.lane(i).allows_cars and not m.lane(i).is_internal):
        for s in np.arange(2.5, m.lane(lane).length - 2.5, 5.0):
            (x, y), h = m.point_at(lane, float(s)), m.heading_at(lane, float(s))
            box = shapely.affinity.rotate(shapely.box(x - 2.3, y - 1.0, x + 2.3, y + 1.0), h, origin=(x, y),
                                          use_radians=True)
            if not any(box.intersects(b) for b in boxes):
                kept.append(f"{x},{y},{math.degrees(h)},5")
                boxes.append(box)
    assert len(kept) >= MAX_VEHICLES
    t0 = time.perf_counter()
    code = main(["features", "neuweiler", *[a for v in kept[:MAX_VEHICLES] for a in ("--vehicle", v)], "--json"])
    out, err = capsys.readouterr()
    assert code == 0 and json.loads(out), err
    assert time.perf_counter() - t0 < 60.0


# --------------------------------------------------------------------------- generated vehicles

NUMBER = (st.floats(allow_nan=True, allow_infinity=True) | st.floats(-300, 300) | st.integers(-10 ** 6, 10 ** 6)
          | st.sampled_from(["1e300", "-0", "nan", "x", ""]))


def _on_lane(m, data) -> str:
    lane = data.draw(st.sampled_from([i for i in m.lane_ids if m.lane(i).allows_cars]))
    s = data.draw(st.floats(0.0, m.lane(lane).length))
    turn = data.draw(st.sampled_from([0.0] * 6 + [30.0, 90.0, 180.0]))
    speed = data.draw(st.floats(0.0, 40.0) | st.sampled_from([0.0, 13.9, -0.5, -30.0, 250.0]))
    return pose(m, lane, s, speed, turn)


@settings(max_examples=60, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(data=st.data())
def test_generated_vehicles_give_rows_or_one_line(capsys, heck_map, data):
    """Vehicles on lanes (some turned against them, some overlapping) and arbitrary numbers: exit 0 with
    one row per goal whose speed is the target's, or one line and exit 2; never a traceback."""
    n = data.draw(st.integers(1, 3))
    vehicles = [_on_lane(heck_map, data) if data.draw(st.integers(0, 7)) else
                ",".join(str(data.draw(NUMBER)) for _ in range(data.draw(st.sampled_from([4, 4, 4, 3, 5]))))
                for _ in range(n)]
    args = [a for v in vehicles for a in ("--vehicle", v)]
    if n > 1 and data.draw(st.booleans()):
        args += ["--ego", str(data.draw(st.integers(1, n - 1) | st.integers(-1, n)))]
    code = main(["features", "heckstrasse", *args, "--json"])
    out, err = capsys.readouterr()
    if code == 0:
        rows = json.loads(out)
        speed = float(vehicles[0].split(",")[3])
        assert rows and all(r["features"]["speed"] == pytest.approx(speed) for r in rows) and speed >= 0
        assert all(np.isfinite(list(r["features"].values())).all() for r in rows)
    else:
        assert code == 2 and out == "" and len(err.strip().splitlines()) == 1, (code, err)
        assert err.startswith("ogrit-sim features: error: "), err
