"""The online recognizer's memory: IGP2 smoothed over time gets its previous posterior across frames."""

from __future__ import annotations

import numpy as np
import pytest

from recognizer.baselines.igp2.temporal import fold_previous
from recognizer.frame import Frame
from recognizer.map.road_map import RoadMap
from recognizer.models import make_model
from recognizer.pipeline import Recognizer
from recognizer.scenario import load_scenario


def frame(t, rows) -> Frame:
    ids, x, y, h, v = zip(*rows)
    n = len(ids)
    return Frame(t, np.array(ids, object), np.array(x, float), np.array(y, float), np.array(h, float),
                 np.array(v, float), np.zeros(n), np.full(n, 4.5), np.full(n, 1.8), np.full(n, "car", object),
                 np.array([""] * n, object))


@pytest.fixture(scope="module")
def drive():
    """Heckstrasse: a car at 7 m/s along e2_0's last 45 m, through the junction (:j3_3_0) and out on e1r_0,
    seen by an ego standing 49 m before the junction; 25 Hz frames for 9 s."""
    sc = load_scenario("heckstrasse")
    m = RoadMap.from_scenario(sc)
    path = np.array([(*m.point_at(lane, s), m.heading_at(lane, s)) for lane in ("e2_0", ":j3_3_0", "e1r_0")
                     for s in np.arange(0.0, m.lane(lane).length, 0.05)])
    along = np.r_[0.0, np.cumsum(np.hypot(*np.diff(path[:, :2], axis=0).T))]
    entry = max(0.0, m.lane("e2_0").length - 50.0)  # where e2_0 enters the recorded area (50 m before the junction)
    t = np.arange(225) / 25
    s = np.minimum(entry + 5 + 7 * t, along[-1] - 1)
    x, y, h = (np.interp(s, along, c) for c in (path[:, 0], path[:, 1], np.unwrap(path[:, 2])))
    ego = (*m.point_at("e2_0", entry + 1.0), m.heading_at("e2_0", entry + 1.0), 0.0)
    frames = [frame(tk, [("ego", *ego), ("car", xk, yk, hk, 7.0)]) for tk, xk, yk, hk in zip(t, x, y, h)]
    return sc, m, frames


def test_smoothed_online_posteriors_are_the_rule_over_the_frames_queries(drive):
    sc, m, frames = drive
    plain = Recognizer(make_model("igp2").fit(None), m, sc)
    smooth = Recognizer(make_model("igp2", smoothing="previous").fit(None), m, sc)
    raw, got = [], []
    for k, f in enumerate(frames):
        plain.observe(f)
        smooth.observe(f)
        if k and k % 25 == 0:  # once a second
            raw.append(plain.infer("ego")["car"])
            got.append(smooth.infer("ego")["car"])
            assert smooth.infer("ego")["car"] == got[-1]  # asked twice at one frame: the same answer
    assert len(raw) == 8 and all([g for g, _ in r] == [g for g, _ in s] for r, s in zip(raw, got))
    goals = tuple(range(len(raw[0])))
    prior = np.full(len(goals), 1.0 / len(goals))
    want = fold_previous([(goals, prior, np.array([p for _, p in r]), np.array([p for _, p in r]) > 0) for r in raw])
    np.testing.assert_allclose([[p for _, p in s] for s in got], [p for p, _ in want], atol=1e-12)
    assert not np.allclose([[p for _, p in s] for s in got], [[p for _, p in r] for r in raw])  # it does smooth
    assert set(smooth.memory) == {(sc.name, "online", "ego", "car")}
    last = frames[-1]
    i = last.index("ego")
    smooth.observe(frame(last.time + 0.04, [("ego", last.x[i], last.y[i], last.heading[i], 8.0)]))  # the car left
    assert smooth.memory == {}
