"""Safety measures: the box-overlap check, SUMO's SSM output read per foe, nuPlan's fault rule."""

import math

import numpy as np
import pytest

from ogrit_sim.env.safety import (ENCOUNTER_TYPES, UNSAFE_DRAC, Encounter, at_fault, collides, committed, read_ssm,
                                  ssm_arguments, unsafe)

SSM = """<?xml version="1.0" encoding="UTF-8"?>
<SSMLog>
    <conflict begin="30.00" end="35.52" ego="ego" foe="2">
        <minTTC time="33.32" position="64.32,-25.78" type="2" value="1.23" speed="12.00"/>
        <maxDRAC time="30.12" position="51.02,-41.89" type="2" value="1.74" speed="12.00"/>
        <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
    </conflict>
    <conflict begin="31.80" end="36.00" ego="ego" foe="5">
        <minTTC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA" speed="NA"/>
        <PET time="34.47" position="54.86,-36.03" type="17" value="0.56" speed="12.00"/>
    </conflict>
    <conflict begin="31.80" end="36.04" ego="4" foe="5">
        <minTTC time="32.04" position="54.57,-37.52" type="11" value="0.3" speed="9.35"/>
    </conflict>
</SSMLog>
"""


def test_boxes_overlap_exactly():
    def row(x, y, h):
        return [x, y, h, 0.0, 4.5, 1.8]

    ego = np.array(row(0, 0, 0))
    others = np.array([row(4.0, 1.0, 0.5), row(0, 2.0, 0), row(3, -3.1, np.pi / 2), row(3, -3.3, np.pi / 2)])
    # overlapping; side by side 0.2 m apart; corner touching by 0.05 m; 0.15 m apart
    assert collides(ego, others).tolist() == [True, False, True, False]
    assert collides(ego, np.zeros((0, 6))).shape == (0,)


def test_ssm_file_read_per_foe_with_types(tmp_path):
    p = tmp_path / "ssm.xml"
    p.write_text(SSM)
    enc = read_ssm(p)
    assert [e.foe for e in enc] == ["2", "5"]  # only the ego's encounters
    a, b = enc
    assert (a.ttc, a.drac, a.pet, a.ttc_type) == (1.23, 1.74, None, "following_follower")
    assert (b.ttc, b.pet, b.pet_type) == (None, 0.56, "both_left_conflict_area")
    assert a.unsafe and b.unsafe  # TTC 1.23 < 1.5; PET 0.56 < 1.0
    assert not Encounter("x", 0, 1, ttc=2.0, drac=3.0, pet=1.5).unsafe
    assert Encounter("x", 0, 1, drac=3.5).unsafe
    # only encounters with vehicles whose paths conflict count, collisions always
    assert unsafe(False, enc, {"5"}) and not unsafe(False, enc, {"9"}) and unsafe(True, [], set())
    assert read_ssm(tmp_path / "missing.xml") == []
    (tmp_path / "torn.xml").write_text(SSM[:200])
    assert read_ssm(tmp_path / "torn.xml") == []
    assert ENCOUNTER_TYPES[9] == "crossing"


def test_ssm_values_count_only_once_the_ego_is_committed(tmp_path):
    """An ego that can still stop at its line comfortably is not in danger, whatever SSM extrapolates:
    a value measured before the ego became committed does not make the episode unsafe."""
    p = tmp_path / "ssm.xml"
    p.write_text(SSM)
    a, b = read_ssm(p)
    assert (a.ttc_time, a.drac_time, a.pet_time, b.pet_time) == (33.32, 30.12, None, 34.47)
    assert a.unsafe_from(33.0) and not a.unsafe_from(34.0)  # its TTC 1.23 s was measured at 33.32 s
    assert b.unsafe_from(34.47) and not b.unsafe_from(35.0)
    assert unsafe(False, [a, b], {"2", "5"}, committed_at=34.0)  # b's PET came after
    assert not unsafe(False, [a, b], {"2", "5"}, committed_at=35.0)
    assert not unsafe(False, [a, b], {"2", "5"}, committed_at=math.inf)  # never committed: only a collision counts
    assert unsafe(True, [], set(), committed_at=math.inf)
    assert Encounter("x", 0, 1, drac=4.0).unsafe_from(1e9)  # a value without its time always counts
    assert "drac_time" in a.to_dict()


@pytest.mark.parametrize("stop, speed, expected", [
    (70.0, 13.9, False),   # entering, 70 m before the line at 50 km/h: 1.4 m/s^2 stops it
    (28.0, 13.9, True),    # 3.45 m/s^2 needed
    (0.5, 0.0, False),     # standing at the line
    (0.0, 0.0, True),      # on the line / past it
    (None, 5.0, True),     # in the junction or beyond
])
def test_committed_when_stopping_at_the_line_needs_more_than_the_unsafe_deceleration(stop, speed, expected):
    assert committed(stop, speed) is expected
    assert UNSAFE_DRAC == 3.4


def test_ssm_arguments_equip_only_the_ego():
    args = ssm_arguments("ego", "/x/ssm.xml")
    assert args[args.index("--device.ssm.explicit") + 1] == "ego"
    assert "--device.ssm.deterministic" not in args  # with it SUMO equips every vehicle
    assert args[args.index("--collision.check-junctions") + 1] == "true"


@pytest.mark.parametrize("ego, other, fault", [
    ([0, 0, 0, 10.0, 4.5, 1.8], [4.0, 0.5, 1.57, 8.0, 4.5, 1.8], True),   # the ego drives into a crossing car
    ([0, 0, 0, 0.2, 4.5, 1.8], [4.0, 0.5, 1.57, 8.0, 4.5, 1.8], False),   # the ego stood still
    ([0, 0, 0, 5.0, 4.5, 1.8], [-4.0, 0.2, 0.1, 9.0, 4.5, 1.8], False),   # hit from behind
    ([0, 0, 0, 9.0, 4.5, 1.8], [-4.0, 0.2, 0.1, 3.0, 4.5, 1.8], True),    # reversing into a slower follower
])
def test_nuplan_fault(ego, other, fault):
    assert at_fault(np.array(ego, float), np.array(other, float)) is fault


# ----------------------------------------------------------------- bent bodies
def _drive_arc(fp, vid, centre, radius, start, sweep, length, frames=40, ccw=True):
    """Feed ``frames`` SUMO steps of ``vid``'s front along a circular arc (centre, radius [m], from angle
    ``start`` over ``sweep`` [rad]); returns SUMO's straight box (x, y, heading) at the end: the chord
    from the back (``length`` back along the arc) to the front."""
    for a in np.linspace(start, start + sweep, frames):
        front = np.array(centre) + radius * np.array([math.cos(a), math.sin(a)])
        fp.update([vid], [front[0]], [front[1]], [a + (math.pi / 2 if ccw else -math.pi / 2)])
    b = a - np.sign(sweep) * length / radius
    back = np.array(centre) + radius * np.array([math.cos(b), math.sin(b)])
    mid = (front + back) / 2
    return mid[0], mid[1], math.atan2(front[1] - back[1], front[0] - back[0])


def test_bodies_bend_along_the_path_their_fronts_took():
    """Two vehicles in concentric curves, a lane apart, going opposite ways (Frankenburg's case): the
    straight boxes overlap (the bus's chord cuts into the car's lane) but the bodies, bent as SUMO
    draws them, 0.35 m apart, do not; 0.5 m closer (0.15 m into each other) they do."""
    from ogrit_sim.env.safety import Footprints

    fp = Footprints()
    car = _drive_arc(fp, "car", (0, 0), 12.0, 0.0, 1.2, 4.5)
    bus = _drive_arc(fp, "bus", (0, 0), 14.5, 2.0, -1.2, 12.0, ccw=False)
    rows = np.array([[*car, 5.0, 4.5, 1.8], [*bus, 5.0, 12.0, 2.5]])
    assert collides(rows[0], rows[1:]).tolist() == [True]  # the straight boxes: a false collision
    assert fp.overlap("car", 4.5, 1.8, ["bus"], [12.0], [2.5]).tolist() == [False]
    line = fp.centreline("bus", 12.0)
    assert np.hypot(*np.diff(line, axis=0).T).sum() == pytest.approx(12.0)
    assert np.allclose(np.hypot(line[:, 0], line[:, 1]), 14.5, atol=0.05)  # on the bus's curve
    fp2 = Footprints()
    _drive_arc(fp2, "car", (0, 0), 12.0, 0.0, 1.2, 4.5)
    _drive_arc(fp2, "bus", (0, 0), 14.0, 2.0, -1.2, 12.0, ccw=False)
    assert fp2.overlap("car", 4.5, 1.8, ["bus"], [12.0], [2.5]).tolist() == [True]


def test_a_straight_trail_is_the_straight_box():
    from ogrit_sim.env.safety import Footprints

    rng = np.random.default_rng(4)
    for _ in range(200):
        fp = Footprints()
        a = np.array([0.0, 0.0, rng.uniform(-3, 3), 5.0, 4.5, 1.8])
        b = np.array([*rng.uniform(-5, 5, 2), rng.uniform(-3, 3), 5.0, rng.uniform(3, 12), rng.uniform(1.5, 2.6)])
        for r, vid in ((a, "a"), (b, "b")):
            for back in (3.0, 1.5, 0.0):  # three frames driving straight along the heading
                f = r[:2] + (r[4] / 2 - back) * np.array([math.cos(r[2]), math.sin(r[2])])
                fp.update([vid], [f[0]], [f[1]], [r[2]])
        assert fp.overlap("a", 4.5, 1.8, ["b"], [b[4]], [b[5]])[0] == collides(a, b[None])[0]


def test_a_sideways_jump_restarts_the_trail():
    """SUMO's instantaneous lane change (no sublane model) redraws the vehicle on its new lane: the
    body is straight there, not a diagonal back to the old lane."""
    from ogrit_sim.env.safety import Footprints

    fp = Footprints()
    for x in (0.0, 2.0, 4.0):
        fp.update(["v"], [x], [0.0], [0.0])
    fp.update(["v"], [6.0], [3.2], [0.0])
    line = fp.centreline("v", 4.5)
    assert np.allclose(line[:, 1], 3.2) and line[0, 0] == pytest.approx(6.0) and line[-1, 0] == pytest.approx(1.5)
    for x in np.arange(6.05, 8.0, 0.05):  # creeping 0.05 m a step: points 0.2 m apart, none left behind
        fp.update(["v"], [x], [3.2], [0.0])
    pts = np.array(fp._trails["v"])[:, 0]
    assert pts[-1] == pytest.approx(7.95) and np.all(np.diff(pts)[:-1] >= 0.2 - 1e-9) and np.diff(pts).max() < 0.25
    for _ in range(50):  # a standing vehicle's trail does not fill with points
        fp.update(["v"], [7.95], [3.2], [0.0])
    assert len(fp._trails["v"]) == len(pts)
    fp.update(["v"], [40.0], [3.7], [0.0])  # a teleport 32 m on: the body is straight back along its heading,
    assert np.allclose(fp.centreline("v", 4.5), [[40.0, 3.7], [35.5, 3.7]])  # not towards where it was
    fp.forget(["w"])
    assert "v" not in fp._trails


def test_the_chord_box_prefilter_never_drops_an_overlap():
    """The exact test of every pair equals the prefiltered one, over random bent bodies."""
    import shapely

    from ogrit_sim.env.safety import Footprints

    rng = np.random.default_rng(7)
    touching = 0
    for _ in range(300):
        fp = Footprints()
        for vid in ("a", "b"):
            r, a0 = rng.uniform(5, 30), rng.uniform(-np.pi, np.pi)
            c = rng.uniform(-6, 6, 2) - r * np.array([math.cos(a0), math.sin(a0)])
            _drive_arc(fp, vid, c, r, a0 - rng.uniform(0.3, 1.2), rng.uniform(0.3, 1.2), 5.0, ccw=bool(rng.integers(2)))
        exact = bool(shapely.intersects(fp.body("a", 4.5, 1.8), fp.body("b", 10.0, 2.5)))
        assert fp.overlap("a", 4.5, 1.8, ["b"], [10.0], [2.5]).tolist() == [exact]
        touching += exact
    assert 30 < touching < 270  # both outcomes tested


def test_the_scalar_box_test_is_collides():
    from ogrit_sim.env.safety import _boxes_overlap

    rng = np.random.default_rng(11)
    for _ in range(500):
        a = np.array([0, 0, rng.uniform(-3, 3), 0, rng.uniform(3, 12), rng.uniform(1.5, 3)])
        b = np.array([*rng.uniform(-8, 8, 2), rng.uniform(-3, 3), 0, rng.uniform(3, 12), rng.uniform(1.5, 3)])
        assert _boxes_overlap(a[[0, 1, 2, 4, 5]], b[[0, 1, 2, 4, 5]]) == collides(a, b[None])[0]
