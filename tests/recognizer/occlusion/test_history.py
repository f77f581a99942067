"""The observation history: lookups by time, first states, bounded memory."""

from __future__ import annotations

import numpy as np
import pytest

from recognizer.frame import Frame
from recognizer.occlusion.history import History, HistoryError


def frame(t: float, ids, x, heading=None) -> Frame:
    n = len(ids)
    h = np.zeros(n) if heading is None else np.asarray(heading, float)
    return Frame(t, np.array(ids, object), np.asarray(x, float), np.zeros(n), h, np.ones(n), np.zeros(n),
                 np.full(n, 4.5), np.full(n, 1.8), np.array(["car"] * n, object), np.array([""] * n, object))


def test_lookups_by_time_at_any_frame_rate():
    for rate in (25.0, 29.97):
        h = History()
        for k in range(100):
            t = k / rate
            h.add(frame(t, ["a", "b"], [t, 100 + t], heading=[(3.0 + 0.2 * t + np.pi) % (2 * np.pi) - np.pi, 0.0]))
        t = 90 / rate
        assert h.state("a", t).x == pytest.approx(t)
        before = h.state_at_or_before("a", t - 1.0)
        assert t - 1.0 - 1 / rate < before.time <= t - 1.0 + 1e-9
        # interpolated heading 1 s back, wrapped across +-pi
        expect = (3.0 + 0.2 * (t - 1.0) + np.pi) % (2 * np.pi) - np.pi
        assert h.heading_at("a", t - 1.0) == pytest.approx(expect, abs=1e-9)
        assert h.first_state("b").x == pytest.approx(100.0)
        assert h.state_at_or_before("a", -1.0) is None and h.heading_at("a", -1.0) is None
        tr = h.trajectory("a", t - 1.0, t)
        assert len(tr) in (int(rate), int(rate) + 1) and np.all(np.diff(tr.time) > 0)


def test_vehicles_come_and_go():
    h = History()
    h.add(frame(0.0, ["a"], [0.0]))
    h.add(frame(0.04, ["a", "b"], [1.0, 5.0]))
    h.add(frame(0.08, ["b"], [6.0]))
    assert h.first_state("b").time == pytest.approx(0.04)
    assert h.state_at_or_before("a", 0.08).time == pytest.approx(0.04)
    assert set(h.vehicle_ids) == {"a", "b"} and "c" not in h
    assert h.frame_at(0.04).ids.tolist() == ["a", "b"]


def test_bounded_memory_keeps_the_window_and_first_states():
    h = History(max_age=2.0)
    for k in range(1000):                       # 40 s at 25 Hz
        ids = ["long"] + (["short"] if k < 100 else [])
        h.add(frame(k * 0.04, ids, [k * 0.04] * len(ids)))
    t = h.latest_time
    assert h.first_state("long").time == 0.0    # kept although older than max_age
    assert h.state_at_or_before("long", t - 1.0).time == pytest.approx(t - 1.0)
    assert "short" not in h                     # gone for 36 s: forgotten
    assert h._n < 2 * 2.0 * 25 + 512            # rows are dropped now and then, not kept forever
    with pytest.raises(HistoryError, match="no frame"):
        h.frame_at(1.0)


def test_errors_name_the_vehicle_and_time():
    h = History()
    h.add(frame(0.0, ["a"], [0.0]))
    with pytest.raises(HistoryError, match="'zz'"):
        h.state("zz", 0.0)
    with pytest.raises(HistoryError, match=r"t=0\.5"):
        h.state("a", 0.5)
    with pytest.raises(HistoryError, match="does not follow"):
        h.add(frame(0.0, ["a"], [0.0]))
    with pytest.raises(HistoryError, match="max_age"):
        History(max_age=0.0)
