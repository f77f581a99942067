"""The as-seen features: a vehicle the ego does not see is absent (the default distance and speed,
or the next vehicle it sees); the query builder puts them beside the true values, in every table."""

from __future__ import annotations

import numpy as np
import pytest

from handmade import _resample, _route, heck_map
from recognizer.features import QueryBuilder, query_samples
from recognizer.frame import Frame
from recognizer.occlusion import OcclusionDetector, OcclusionResult
from recognizer.schema import NO_VEHICLE_DIST, NO_VEHICLE_SPEED, SEEN_FEATURES

DT = 0.04  # [s]


class HidingDetector(OcclusionDetector):
    """The scenario's shadows, but exactly the vehicles ``hide`` hidden from every ego (the test
    decides what the ego sees)."""

    def __init__(self, buildings, hide=()):
        super().__init__(buildings)
        self.hide = set(hide)

    def for_frame(self, frame, ego_id, *, skip=True):
        res = super().for_frame(frame, ego_id, skip=skip)
        extra = np.array([str(v) in self.hide and str(v) != ego_id for v in frame.ids.tolist()], bool)
        return OcclusionResult(res.ego_xy, res.radius, extra, res.shadows)


@pytest.fixture(scope="module")
def column():
    """Frames of 2 s: target A, F 15 m and G 35 m ahead of it on A's path (its goal 1), all moving
    at 8 m/s (F and G report 6 and 4 m/s); the ego E 12 m behind A on the same path."""
    sc, m = heck_map()
    xy, h = _resample(_route(m, sc, (9.5, -6.2), 1), 0.5)  # a point every 0.5 m along A's route
    place = {"E": 0, "A": 24, "F": 54, "G": 94}  # indices: 12 m, 15 m and 35 m apart
    speed = {"E": 8.0, "A": 8.0, "F": 6.0, "G": 4.0}
    frames = []
    for k in range(int(2.0 / DT) + 1):
        ids = list(place)
        idx = [place[v] + int(round(8.0 * DT * k / 0.5)) for v in ids]
        n = len(ids)
        frames.append(Frame(round(k * DT, 6), np.array(ids, object), xy[idx, 0], xy[idx, 1], h[idx],
                            np.array([speed[v] for v in ids]), np.zeros(n), np.full(n, 4.5), np.full(n, 1.8),
                            np.array(["car"] * n, object), np.array([""] * n, object), frame=k))
    return sc, m, frames


def _query(column, hide):
    sc, m, frames = column
    qb = QueryBuilder(m, sc, detector=HidingDetector(sc.buildings, hide))
    for f in frames[:-1]:
        qb.observe(f, egos=["E"])
    qb.observe(frames[-1])
    q = qb.query("E", "A")
    assert not hasattr(q, "kind"), q  # a Query, not a Skip
    return qb, q


def _on_path(q):
    """The rows of the goal whose path holds F and G (goal 1)."""
    return np.array([g.scenario_goal == 1 for g in q.goals])


def _col(q, name):
    from recognizer.schema import ALL_FEATURES

    if name.startswith("seen_"):
        return q.seen[:, SEEN_FEATURES.index(name)]
    return q.features[:, ALL_FEATURES.index(name)]


def test_a_visible_vehicle_in_front_is_seen_as_it_is(column):
    _, q = _query(column, hide=())
    on = _on_path(q)
    d, v = _col(q, "vehicle_in_front_dist")[on], _col(q, "vehicle_in_front_speed")[on]
    assert d == pytest.approx([15.0], abs=1.0) and v == pytest.approx([6.0])
    for f in ("vehicle_in_front_dist", "vehicle_in_front_speed", "oncoming_vehicle_dist", "speed", "acceleration",
              "heading_change_1s", "exit_number"):
        assert np.array_equal(_col(q, f), _col(q, f"seen_{f}")), f  # the ego sees everything: as seen == true


def test_a_hidden_vehicle_in_front_is_absent_the_next_visible_one_counts(column):
    _, true_q = _query(column, hide=())
    _, q = _query(column, hide={"F"})
    on = _on_path(q)
    assert np.array_equal(_col(q, "vehicle_in_front_dist"), _col(true_q, "vehicle_in_front_dist"))  # truth kept
    assert _col(q, "seen_vehicle_in_front_dist")[on] == pytest.approx([35.0], abs=1.0)
    assert _col(q, "seen_vehicle_in_front_speed")[on] == pytest.approx([4.0])  # G's
    assert np.array_equal(_col(q, "seen_vehicle_in_front_dist")[~on], _col(q, "vehicle_in_front_dist")[~on])


def test_with_every_vehicle_ahead_hidden_the_default_distance_and_speed(column):
    _, q = _query(column, hide={"F", "G"})
    on = _on_path(q)
    assert np.all(_col(q, "seen_vehicle_in_front_dist") == NO_VEHICLE_DIST)
    assert np.all(_col(q, "seen_vehicle_in_front_speed") == NO_VEHICLE_SPEED)
    assert np.all(_col(q, "vehicle_in_front_dist")[on] < 20.0)


def test_the_heading_change_of_a_target_not_seen_1s_ago_is_seen_as_0(column):
    sc, m, frames = column
    qb = QueryBuilder(m, sc, detector=HidingDetector(sc.buildings))
    for f in frames:  # the ego's view is recorded only now: no record 1 s earlier
        qb.observe(f)
    q = qb.query("E", "A")
    assert np.all(np.abs(_col(q, "heading_change_1s")) > 0.01)  # A turns: the true value is not 0
    assert np.all(_col(q, "seen_heading_change_1s") == 0.0)
    assert np.all(_col(q, "target_1s_occluded") == 1.0)


def test_query_samples_carry_the_as_seen_columns(column):
    sc, _, _ = column
    _, q = _query(column, hide={"F"})
    s = query_samples([q], sc.name)
    assert s.has_seen and np.array_equal(s["seen_vehicle_in_front_dist"], _col(q, "seen_vehicle_in_front_dist"))
    no_seen = query_samples([type(q)(q.ego, q.target, q.time, q.goals, q.goal_index, q.features)], sc.name)
    assert not no_seen.has_seen
