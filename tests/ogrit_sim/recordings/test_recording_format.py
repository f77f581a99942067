"""Written recordings follow the datasets' own conventions (issue 9): frames from 0, duration
covering every frame slot, latVelocity / latAcceleration with their signs, openDD timestamps
from 0, and the lateral acceleration carried by Frames."""

from __future__ import annotations

import csv
import math
import sqlite3
from pathlib import Path

import numpy as np
import pytest

from ogrit_sim.recordings import OPENDD_FRAME_PERIOD, Recording, read_recording, write_recording
from recognizer.frame import Frame
from recognizer.scenario import load_scenario

RATE = 25.0
L = 4.5  # [m] car length


def _sumo_like(n: int = 60, omega: float = 0.5, v: float = 5.0, late_start: int = 5, dt: float = 1 / RATE):
    """Frames as the simulator streams them: the first after one step (time dt, ``frame`` 1).
    Car ``a`` turns like a SUMO vehicle: its *front bumper* moves along a circle of radius
    v/omega with the heading tangent to it (yaw rate ``omega`` [rad/s], left turn when
    positive), the box centre L/2 behind it. Car ``b`` appears at step ``late_start`` and drives
    straight along +x."""
    r = v / omega
    for k in range(1, n + 1):
        t = k * dt
        h = omega * t
        fx, fy = r * math.sin(h), r * (1 - math.cos(h))  # d/dt = v (cos h, sin h) for either sign
        rows = [("a", fx - L / 2 * math.cos(h), fy - L / 2 * math.sin(h), h, v, 0.0)]
        if k >= late_start:
            rows.append(("b", 10.0 + 8.0 * t, -30.0, 0.0, 8.0, 0.0))
        n_ = len(rows)
        col = lambda j: np.array([row[j] for row in rows], dtype=float)  # noqa: E731
        yield Frame(t, np.array([row[0] for row in rows], dtype=object), col(1), col(2), col(3), col(4), col(5),
                    np.full(n_, L), np.full(n_, 1.8), np.array(["car"] * n_, dtype=object),
                    np.array([""] * n_, dtype=object), k)


@pytest.fixture(scope="module")
def heck():
    return load_scenario("heckstrasse")


def _rows(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _igp2_style_load(folder: Path, prefix: str) -> dict[int, list[int]]:
    """What IGP2's inD loader does with the three files: one frame slot per frame number,
    ``round(frameRate * duration) + 1`` of them; tracks indexed by trackId in file order;
    ``finalFrame - initialFrame + 1`` rows per track, each put into slot ``frame``. Raises
    IndexError as that loader does when a frame number has no slot. Returns slot -> track ids."""
    meta = _rows(folder / f"{prefix}_recordingMeta.csv")[0]
    n_slots = round(float(meta["frameRate"]) * float(meta["duration"])) + 1
    slots: list[list[int]] = [[] for _ in range(n_slots)]
    rows = _rows(folder / f"{prefix}_tracks.csv")
    by_track: dict[int, list[dict[str, str]]] = {}
    for r in rows:
        by_track.setdefault(int(r["trackId"]), []).append(r)
    tracks = list(by_track.values())  # groupby(sort=False): file order, indexed by trackId
    for tm in _rows(folder / f"{prefix}_tracksMeta.csv"):
        track = tracks[int(tm["trackId"])]
        for idx in range(int(tm["finalFrame"]) - int(tm["initialFrame"]) + 1):
            slots[int(track[idx]["frame"])].append(int(tm["trackId"]))
    return {i: s for i, s in enumerate(slots) if s}


def test_written_recording_numbers_frames_from_0_like_ind(tmp_path, heck):
    rec = Recording.from_frames(_sumo_like(), heck, 91)
    write_recording(rec, tmp_path)
    rows = _rows(tmp_path / "91_tracks.csv")
    frames = [int(r["frame"]) for r in rows]
    assert min(frames) == 0 and max(frames) == 59
    firsts = {}
    for r in rows:
        firsts.setdefault(r["trackId"], r)
    assert {k: (int(r["frame"]), int(r["trackLifetime"])) for k, r in firsts.items()} == {"0": (0, 0), "1": (4, 0)}
    tm = _rows(tmp_path / "91_tracksMeta.csv")
    assert [(int(t["initialFrame"]), int(t["finalFrame"]), int(t["numFrames"])) for t in tm] == [(0, 59, 60),
                                                                                               (4, 59, 56)]
    meta = _rows(tmp_path / "91_recordingMeta.csv")[0]
    assert float(meta["duration"]) == pytest.approx(60 / RATE)  # frames 0..59
    slots = _igp2_style_load(tmp_path, "91")
    assert min(slots) == 0 and max(slots) == 59 and slots[59] == [0, 1] and slots[3] == [0]
    back = read_recording(tmp_path, heck)
    assert back.first_frame == 0 and back.last_frame == 59
    assert [f.frame for f in back.frames()] == list(range(60))
    assert [f.time for f in back.frames()][:2] == [0.0, pytest.approx(0.04)]


def test_duration_covers_frame_slots_when_the_first_track_starts_late(tmp_path, heck):
    """The stream's first Frame is frame 0 even when it is empty: a track that appears later
    keeps its time, and the duration still covers its last frame (the old IndexError)."""
    def frames():
        for f in _sumo_like(30):
            yield Frame.empty(f.time) if f.frame <= 10 else f
    rec = Recording.from_frames(frames(), heck, 92)
    assert rec.first_frame == 10 and rec.last_frame == 29
    write_recording(rec, tmp_path)
    assert float(_rows(tmp_path / "92_recordingMeta.csv")[0]["duration"]) == pytest.approx(30 / RATE)
    assert max(_igp2_style_load(tmp_path, "92")) == 29


@pytest.mark.parametrize("omega", [0.5, -0.4])
def test_lat_velocity_and_acceleration_of_a_turn(tmp_path, heck, omega):
    """Front-bumper pivot (SUMO): the box centre slides outwards, latVelocity = -omega L/2;
    latAcceleration = v * omega (positive = to the left, a left turn)."""
    rec = Recording.from_frames(_sumo_like(omega=omega), heck, 93)
    write_recording(rec, tmp_path)
    a = [r for r in _rows(tmp_path / "93_tracks.csv") if r["trackId"] == "0"]
    lat_v = np.array([float(r["latVelocity"]) for r in a])
    lat_a = np.array([float(r["latAcceleration"]) for r in a])
    lon_v = np.array([float(r["lonVelocity"]) for r in a])
    np.testing.assert_allclose(lat_v, -omega * L / 2, atol=2e-3)
    np.testing.assert_allclose(lat_a, 5.0 * omega, atol=1e-6)
    np.testing.assert_allclose(lon_v, 5.0)
    # the map-frame velocity is the rotation of (lon, lat) and matches the centre's motion
    xv, yv = (np.array([float(r[k]) for r in a]) for k in ("xVelocity", "yVelocity"))
    x = np.array([float(r["xCenter"]) for r in a])
    np.testing.assert_allclose(xv[1:-1], (x[2:] - x[:-2]) * RATE / 2, atol=2e-3)
    assert np.hypot(xv, yv) == pytest.approx(np.hypot(5.0, omega * L / 2), abs=2e-3)
    # the straight-driving car has none
    b = [r for r in _rows(tmp_path / "93_tracks.csv") if r["trackId"] == "1"]
    assert max(abs(float(r["latVelocity"])) for r in b) < 1e-9
    assert max(abs(float(r["latAcceleration"])) for r in b) < 1e-9


def test_frames_carry_lat_acceleration_through_a_round_trip(tmp_path, heck):
    rec = Recording.from_frames(_sumo_like(omega=0.5), heck, 94)
    write_recording(rec, tmp_path)
    back = read_recording(tmp_path, heck)
    for f, g in zip(rec.frames(), back.frames()):
        np.testing.assert_allclose(f.lat_acceleration[f.index("0")], 2.5, atol=1e-6)
        np.testing.assert_allclose(g.lat_acceleration, f.lat_acceleration, atol=1e-9)
    f = next(rec.frames())
    assert len(f.subset(np.array([True])).lat_acceleration) == 1


def test_frame_lat_acceleration_defaults_to_unknown():
    f = Frame(0.0, np.array(["a"], dtype=object), *(np.zeros(1) for _ in range(7)),
              np.array(["car"], dtype=object), np.array([""], dtype=object))
    assert np.isnan(f.lat_acceleration).all()  # not measured: the feature takes speed x yaw rate
    with pytest.raises(ValueError, match="lat_acceleration has 2 entries"):
        Frame(0.0, np.array(["a"], dtype=object), *(np.zeros(1) for _ in range(7)),
              np.array(["car"], dtype=object), np.array([""], dtype=object), 0, np.zeros(2))


def test_opendd_timestamps_start_at_0(tmp_path):
    rdb1 = load_scenario("rdb1")
    frames = (Frame(f.time * OPENDD_FRAME_PERIOD * RATE, f.ids, f.x + 5, f.y + 2, f.heading, f.speed,
                    f.acceleration, f.length, f.width, f.cls, f.lane, f.frame) for f in _sumo_like(40))
    rec = Recording.from_frames(frames, rdb1, "sim_1")
    path = write_recording(rec, tmp_path)[0]
    con = sqlite3.connect(path)
    ts = [r[0] for r in con.execute('SELECT TIMESTAMP FROM "sim_1" WHERE OBJID = 0 ORDER BY rowid')]
    con.close()
    assert ts[0] == 0.0 and ts[1] == pytest.approx(OPENDD_FRAME_PERIOD) and len(ts) == 40
    back = read_recording(path, rdb1)
    assert back.first_frame == 0 and [f.frame for f in back.frames()] == [f.frame for f in rec.frames()]


def test_numbering_keep_and_count(heck):
    assert Recording.from_frames(_sumo_like(10), heck, 1, numbering="keep").first_frame == 1
    assert Recording.from_frames(_sumo_like(10), heck, 1, numbering="count").first_frame == 0
    with pytest.raises(ValueError, match="numbering must be one of auto, keep, count"):
        Recording.from_frames(_sumo_like(10), heck, 1, numbering="zero")


def test_simulation_frames_carry_speed_times_yaw_rate():
    pytest.importorskip("libsumo")
    from ogrit_sim.bridge.simulation import Simulation
    from recognizer.angles import wrap_to_pi as wrap_angle

    sc = load_scenario("heckstrasse")
    with Simulation(sc, seed=3, demand=40.0) as sim:
        frames = list(sim.frames(40.0))
        again = sim.frame()  # the same time asked twice: the same values
    np.testing.assert_array_equal(again.lat_acceleration, frames[-1].lat_acceleration)
    turning = 0
    for f0, f1 in zip(frames[:-1], frames[1:]):
        for j, vid in enumerate(f1.ids.tolist()):
            if vid.startswith("parked_") or vid not in f0.ids:
                assert f1.lat_acceleration[j] == 0.0
                continue
            i = f0.index(vid)
            want = f1.speed[j] * wrap_angle(f1.heading[j] - f0.heading[i]) / (f1.time - f0.time)
            assert f1.lat_acceleration[j] == pytest.approx(want, abs=1e-9)
            turning += abs(want) > 0.5
    assert turning > 10  # vehicles do turn at heckstrasse
