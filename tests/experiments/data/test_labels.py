import numpy as np
import pytest

from experiments.data.labels import collect_tracks, true_goal, true_goals
from recognizer.frame import Frame

GOALS = np.array([[0.0, 0.0], [10.0, 0.0], [20.0, 0.0]])


def _line(x0, x1, n=21):
    xs = np.linspace(x0, x1, n)
    return np.arange(n) * 0.5, np.column_stack([xs, np.full(n, 0.3)])


def test_goal_passed_last_is_true_goal_and_cut_where_first_reached():
    # drives from x=-5 to x=15 in 0.5 s steps of 1 m: passes goal 0 (x=0) and then goal 1 (x=10)
    t, xy = _line(-5, 15)
    g = true_goal(t, xy, GOALS, threshold=1.5)
    assert g.goal_index == 1
    # first point within 1.5 m of (10, 0): x = 9 (distance ~1.04), index 14 -> t = 7.0 s
    assert g.goal_time == pytest.approx(7.0)
    assert g.first_time == 0.0
    assert g.fraction(3.5) == pytest.approx(0.5)
    assert g.fraction(np.array([0.0, 7.0, 9.0])).tolist() == [0.0, 1.0, 1.0]


def test_returning_to_an_earlier_goal_does_not_change_the_order():
    # passes goal 1 first, then goal 2, then comes back past goal 1: goals by first pass = [1, 2]
    xs = np.concatenate([np.linspace(8, 22, 15), np.linspace(21, 8, 14)])
    xy = np.column_stack([xs, np.zeros_like(xs)])
    g = true_goal(np.arange(len(xs)) * 1.0, xy, GOALS, threshold=1.5)
    assert g.goal_index == 2
    assert g.goal_time == pytest.approx(11.0)  # x = 19 at index 11


def test_no_goal_reached_and_threshold_is_strict():
    t, xy = _line(2, 8, n=7)
    assert true_goal(t, xy, GOALS, threshold=1.5) is None
    assert true_goal(np.array([0.0]), np.array([[1.5, 0.0]]), GOALS, threshold=1.5) is None


def _frame(t, ids, xs, cls, y=0.0):
    n = len(ids)
    return Frame(t, np.array(ids, dtype=object), np.array(xs, float), np.full(n, y), np.zeros(n), np.ones(n),
                 np.zeros(n), np.full(n, 4.5), np.full(n, 1.8), np.array(cls, dtype=object),
                 np.array([""] * n, dtype=object))


def test_tracks_from_frames_and_target_filter():
    frames = []
    for k in range(21):
        x = -5.0 + k
        frames.append(_frame(k * 0.5, ["car1", "ped", "parked", "bike", "bus"],
                             [x, x, 10.2, x, 25.0 - k], ["car", "pedestrian", "car", "bicycle", "truck_bus"]))
    frames.append(_frame(10.5, ["late"], [0.0], ["car"]))
    tracks = collect_tracks(frames)
    assert set(tracks) == {"car1", "ped", "parked", "bike", "bus", "late"}
    assert tracks["car1"].times[0] == 0.0 and tracks["car1"].lifetime == 10.0
    assert tracks["parked"].is_parked and not tracks["car1"].is_parked
    goals = true_goals(tracks, GOALS, 1.5)
    # pedestrian and bicycle are never targets, a parked car sitting on goal 1 neither,
    # "late" has one state only and stands on goal 0 -> reaches goal 0 at once (is parked: single point)
    assert set(goals) == {"car1", "bus"}
    assert goals["car1"].goal_index == 1
    # bus: x = 25 - k, passes goal 2 (x=20) then goal 1 (x=10)
    assert goals["bus"].goal_index == 1 and goals["bus"].goal_time == pytest.approx(7.0)  # x = 11 at k = 14


def test_gate_counts_a_crossing_off_the_goal_point_in_the_road_direction_only():
    from experiments.data.labels import GoalGate

    gate = GoalGate(np.array([10.0, -4.0]), np.array([10.0, 4.0]), np.array([1.0, 0.0]))
    goals = np.array([[10.0, 0.0]])
    xs = np.linspace(0.0, 20.0, 41)
    east = np.column_stack([xs, np.full_like(xs, 2.5)])  # 2.5 m from the point: outside the 1.5 m circle
    t = np.arange(len(xs)) * 0.1
    assert true_goal(t, east, goals, 1.5) is None
    g = true_goal(t, east, goals, 1.5, [gate])
    assert g is not None and g.goal_index == 0 and g.goal_time == pytest.approx(t[np.argmax(xs >= 10.0)])
    assert true_goal(t, east[::-1], goals, 1.5, [gate]) is None  # the other way: entering, not leaving


def test_frankenburg_gates_lie_across_the_exit_roads():
    from experiments.data.labels import goal_gates
    from recognizer.scenario import load_scenario
    from recognizer.map.road_map import RoadMap

    sc = load_scenario("frankenburg")
    m = RoadMap.from_scenario(sc)
    gates = goal_gates(m, sc)
    centre = sc.goal_points.mean(axis=0)
    for g, p in zip(gates, sc.goal_points):
        assert g is not None
        assert np.dot(g.direction, p - centre) > 0  # pointing away from the junction: an exit
        assert 3.0 < np.hypot(*(g.b - g.a)) < 12.0
