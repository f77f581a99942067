"""Recordings: the model, inD/rounD CSV and openDD SQLite round trips, and the readers' errors."""

from __future__ import annotations

import math
import re
import sqlite3
from pathlib import Path

import numpy as np
import pytest

from ogrit_sim.recordings import Recording, RecordingError, read_recording, write_recording
from ogrit_sim.recordings.ind import RECORDING_META, TRACKS, TRACKS_META
from ogrit_sim.recordings.utm import latlon_to_utm
from recognizer.scenario import load_scenario
from recognizer.frame import Frame

RATE = 25.0


def _frames(n: int = 50, t0: float = 0.0, period: float = 1 / RATE, centre=(30.0, -20.0)):
    """A car turning left on a circle (v = 5 m/s, yaw rate 0.5 rad/s), a pedestrian appearing at
    step 6, and a parked car; positions around ``centre`` [m]."""
    cx, cy = centre
    for k in range(n):
        t = t0 + k * period
        h = -0.5 + 0.5 * t
        car = (cx + 10 * math.sin(h), cy - 10 * math.cos(h), h, 5.0, 0.3, 4.5, 1.8, "car")
        rows = [("veh0", *car)]
        if k >= 6:
            rows.append(("ped1", cx + 5, cy + 0.5 * t, math.pi / 2, 0.5, 0.0, 0.5, 0.5, "pedestrian"))
            rows.append(("p2", cx - 8, cy - 3, 0.25, 0.0, 0.0, 4.0, 1.7, "parked"))
        cols = list(zip(*rows))
        num = [np.array(c, dtype=float) for c in cols[1:8]]
        yield Frame(t, np.array(cols[0], dtype=object), *num, np.array(cols[8], dtype=object),
                    np.array([""] * len(rows), dtype=object))


@pytest.fixture(scope="module")
def heck():
    return load_scenario("heckstrasse")


@pytest.fixture(scope="module")
def rdb1():
    return load_scenario("rdb1")


@pytest.fixture()
def ind_dir(tmp_path, heck) -> Path:
    rec = Recording.from_frames(_frames(), heck, 7)
    write_recording(rec, tmp_path)
    return tmp_path


def _edit(path: Path, line: int, col: str, value: str) -> None:
    """Set cell ``col`` of 1-based spreadsheet row ``line`` (header = row 1)."""
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    cells = lines[line - 1].split(",")
    cells[header.index(col)] = value
    lines[line - 1] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")


# ----------------------------------------------------------------------------- model

def test_from_frames_tracks_and_kinematics(heck):
    rec = Recording.from_frames(_frames(), heck, 7)
    assert rec.dataset == "ind" and rec.recording_id == "7" and rec.frame_rate == 25.0
    assert [(t.id, t.name, t.cls, t.parked, len(t)) for t in rec.tracks] == [
        (0, "veh0", "car", False, 50), (1, "ped1", "pedestrian", False, 44), (2, "p2", "car", True, 44)]
    car = rec.tracks[0]
    np.testing.assert_array_equal(car.frame, np.arange(50))
    # the box centre moves along the heading: no lateral velocity (to the differentiation error)
    np.testing.assert_allclose(car.lat_velocity, 0.0, atol=1e-4)
    np.testing.assert_allclose(car.lon_velocity, 5.0)
    np.testing.assert_allclose(car.vx, 5 * np.cos(car.heading), atol=1e-4)
    np.testing.assert_allclose(car.vy, 5 * np.sin(car.heading), atol=1e-4)
    # centripetal acceleration of the circle: v * yaw rate = 5 * 0.5
    np.testing.assert_allclose(car.lat_acceleration, 2.5, atol=1e-9)
    np.testing.assert_allclose(car.lon_acceleration, 0.3)
    np.testing.assert_allclose(np.hypot(car.ax, car.ay), math.hypot(0.3, 2.5), atol=1e-9)
    m = rec.meta
    assert (m["locationId"], m["numTracks"], m["numVehicles"], m["numVRUs"]) == (3, 3, 2, 1)
    assert m["duration"] == pytest.approx(2.0)


def test_frames_stream_groups_rows_by_frame(heck):
    rec = Recording.from_frames(_frames(), heck, 7)
    frames = list(rec.frames())
    assert [f.frame for f in frames] == list(range(50))
    assert list(frames[5].ids) == ["0"] and sorted(frames[6].ids) == ["0", "1", "2"]
    f = frames[10]
    assert f.time == pytest.approx(0.4)
    i = f.index("2")
    assert f.cls[i] == "parked" and f.speed[i] == 0.0 and f.length[i] == 4.0
    assert f.speed[f.index("0")] == pytest.approx(5.0)
    assert [g.frame for g in rec.frames(10, 13)] == [10, 11, 12]


def test_utm_conversion_known_point():
    # on a central meridian (9 deg E is zone 32's): easting 500 km exactly, northing of 52 deg N
    e, n = latlon_to_utm(52.0, 9.0)
    assert e == pytest.approx(500000.0, abs=1e-6)
    assert n == pytest.approx(5761038.2, abs=0.5)


# ----------------------------------------------------------------------------- inD round trip

def test_ind_round_trip_within_1mm(tmp_path, heck):
    rec = Recording.from_frames(_frames(), heck, 7)
    paths = write_recording(rec, tmp_path)
    assert sorted(p.name for p in paths) == ["07_recordingMeta.csv", "07_tracks.csv", "07_tracksMeta.csv"]
    assert (tmp_path / "07_tracks.csv").read_text().splitlines()[0].split(",") == list(TRACKS)
    assert (tmp_path / "07_tracksMeta.csv").read_text().splitlines()[0].split(",") == list(TRACKS_META)
    assert (tmp_path / "07_recordingMeta.csv").read_text().splitlines()[0].split(",") == list(RECORDING_META)
    back = read_recording(tmp_path / "07_tracks.csv", heck)
    assert back.recording_id == "07" and back.scenario == "heckstrasse" and back.frame_rate == 25.0
    assert [(t.id, t.cls, t.parked, len(t)) for t in back.tracks] == [
        (t.id, t.cls, t.parked, len(t)) for t in rec.tracks]
    for a, b in zip(rec.frames(), back.frames()):
        assert a.frame == b.frame and list(a.ids) == list(b.ids) and list(a.cls) == list(b.cls)
        assert np.max(np.hypot(a.x - b.x, a.y - b.y)) < 1e-3
        np.testing.assert_allclose(np.cos(a.heading - b.heading), 1.0, atol=1e-9)
        np.testing.assert_allclose(a.speed, b.speed, atol=1e-6)


def test_ind_heading_in_degrees_and_published_units(ind_dir):
    lines = (ind_dir / "07_tracks.csv").read_text().splitlines()
    header = lines[0].split(",")
    ped_row = next(ln.split(",") for ln in lines[1:] if ln.split(",")[1] == "1")
    assert float(ped_row[header.index("heading")]) == pytest.approx(90.0)
    assert float(ped_row[header.index("yVelocity")]) == pytest.approx(0.5)
    assert "car" in (ind_dir / "07_tracksMeta.csv").read_text()


def test_ind_reader_guesses_scenario_from_lat_lon(ind_dir):
    rec = read_recording(ind_dir)
    assert rec.scenario == "heckstrasse" and rec.dataset == "ind"


def test_round_classes_map_and_survive_a_round_trip(tmp_path):
    neu = load_scenario("neuweiler")
    rec = Recording.from_frames(_frames(centre=(100.0, -60.0)), neu, 3)
    write_recording(rec, tmp_path)
    tm = tmp_path / "03_tracksMeta.csv"
    _edit(tm, 2, "class", "van")
    _edit(tm, 3, "class", "motorcycle")
    back = read_recording(tmp_path, neu)
    assert back.dataset == "round"
    assert [(t.cls, t.source_class) for t in back.tracks[:2]] == [("truck_bus", "van"), ("car", "motorcycle")]
    out = tmp_path / "again"
    write_recording(back, out)
    assert [ln.split(",")[-1] for ln in (out / "03_tracksMeta.csv").read_text().splitlines()[1:3]] == \
        ["van", "motorcycle"]


# ----------------------------------------------------------------------------- inD errors

def _raises(path: Path, scenario, *patterns: str):
    with pytest.raises(RecordingError) as e:
        read_recording(path, scenario)
    for p in patterns:
        assert re.search(p, str(e.value)), str(e.value)
    return str(e.value)


def test_ind_missing_column(ind_dir, heck):
    p = ind_dir / "07_tracks.csv"
    lines = p.read_text().splitlines()
    p.write_text("\n".join(",".join(ln.split(",")[:-1]) for ln in lines) + "\n")
    _raises(ind_dir, heck, r"07_tracks\.csv", r"row 1 \(header\)", r"missing column 'latAcceleration'")


def test_ind_misspelt_column(ind_dir, heck):
    p = ind_dir / "07_tracks.csv"
    p.write_text(p.read_text().replace("xCenter", "xCentre", 1))
    _raises(ind_dir, heck, r"07_tracks\.csv", r"row 1", r"missing column 'xCenter'", r"found 'xCentre'")


def test_ind_nan(ind_dir, heck):
    _edit(ind_dir / "07_tracks.csv", 9, "yCenter", "NaN")
    _raises(ind_dir, heck, r"07_tracks\.csv: row 9: column 'yCenter' is empty or NaN")


def test_ind_not_a_number(ind_dir, heck):
    _edit(ind_dir / "07_tracks.csv", 12, "heading", "north")
    _raises(ind_dir, heck, r"07_tracks\.csv: row 12: column 'heading': 'north' is not a number")


def test_ind_non_monotonic_frame(ind_dir, heck):
    _edit(ind_dir / "07_tracks.csv", 20, "frame", "3")
    _raises(ind_dir, heck, r"07_tracks\.csv: row 20: frame 3 of track 0 does not increase")


def test_ind_unknown_class(ind_dir, heck):
    _edit(ind_dir / "07_tracksMeta.csv", 3, "class", "tank")
    _raises(ind_dir, heck, r"07_tracksMeta\.csv: row 3: track 1: unknown class 'tank'")


def test_ind_wrong_location(ind_dir, heck):
    _raises(ind_dir, load_scenario("bendplatz"), r"07_recordingMeta\.csv: row 2: locationId 3",
            r"bendplatz")
    _edit(ind_dir / "07_recordingMeta.csv", 2, "lonLocation", "6.2")
    _raises(ind_dir, heck, r"07_recordingMeta\.csv: row 2: lonLocation 6\.2 is more than 0\.01 deg")


def test_ind_tracks_meta_inconsistent(ind_dir, heck):
    _edit(ind_dir / "07_tracksMeta.csv", 2, "finalFrame", "60")
    _raises(ind_dir, heck, r"07_tracksMeta\.csv: row 2: track 0 has initialFrame/finalFrame/numFrames 0/60/50")


# ----------------------------------------------------------------------------- openDD

def _opendd(tmp_path, rdb1, take="take1", n=40) -> Path:
    rec = Recording.from_frames(_frames(n, period=0.033366, centre=(5.0, 2.0)), rdb1, take)
    return write_recording(rec, tmp_path)[0]


def test_opendd_round_trip_and_second_take(tmp_path, rdb1):
    rec = Recording.from_frames(_frames(40, period=0.033366, centre=(5.0, 2.0)), rdb1, "take1")
    path = write_recording(rec, tmp_path)[0]
    assert path.name == "trajectories_rdb1_v3.sqlite"
    _opendd(tmp_path, rdb1, "take2", 10)
    con = sqlite3.connect(path)
    tables = [r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table' ORDER BY name")]
    first = con.execute('SELECT CLASS, TIMESTAMP, UTM_X, UTM_Y FROM "take1" ORDER BY rowid').fetchone()
    con.close()
    assert tables == ["take1", "take2"]
    car0 = rec.tracks[0]
    assert first[0] == "Car" and first[1] == 0.0
    assert first[2] == pytest.approx(car0.x[0] + 619301.201) and first[3] == pytest.approx(car0.y[0] + 5809149.76)
    back = read_recording(path, recording_id="take1")
    assert back.dataset == "opendd" and back.scenario == "rdb1" and back.frame_rate == pytest.approx(29.9706, abs=1e-3)
    assert [(t.id, t.cls, t.parked, len(t)) for t in back.tracks] == [(t.id, t.cls, t.parked, len(t)) for t in rec.tracks]
    for a, b in zip(rec.frames(), back.frames()):
        assert a.frame == b.frame and list(a.ids) == list(b.ids)
        assert np.max(np.hypot(a.x - b.x, a.y - b.y)) < 1e-3
        np.testing.assert_allclose(a.speed, b.speed, atol=1e-9)
    assert len(read_recording(path, rdb1, recording_id="take2").tracks[0]) == 10
    with pytest.raises(RecordingError, match=r"2 tables \(take1, take2\); pass the take name"):
        read_recording(path)


def _sql(path: Path, stmt: str) -> None:
    con = sqlite3.connect(path)
    con.execute(stmt)
    con.commit()
    con.close()


def test_opendd_missing_and_misspelt_column(tmp_path, rdb1):
    path = _opendd(tmp_path, rdb1)
    _sql(path, 'ALTER TABLE "take1" RENAME COLUMN UTM_ANGLE TO UTM_ANGEL')
    _raises(path, rdb1, r"trajectories_rdb1_v3\.sqlite table take1", r"missing column 'UTM_ANGLE'",
            r"found 'UTM_ANGEL'")


def test_opendd_null_unknown_class_and_order(tmp_path, rdb1):
    path = _opendd(tmp_path, rdb1)
    _sql(path, 'UPDATE "take1" SET V = NULL WHERE rowid = 5')
    _raises(path, rdb1, r"table take1: row 5: V is None \(NULL or NaN\)")
    path = _opendd(tmp_path, rdb1)
    _sql(path, "UPDATE \"take1\" SET CLASS = 'Tram' WHERE rowid = 3")
    _raises(path, rdb1, r"table take1: row 3: unknown CLASS 'Tram'")
    path = _opendd(tmp_path, rdb1)
    _sql(path, 'UPDATE "take1" SET TIMESTAMP = 0.0 WHERE rowid = 7')
    _raises(path, rdb1, r"table take1: row 7: TIMESTAMP 0\.0 of OBJID 0 \(frame 0\) does not increase")


def test_opendd_wrong_roundabout(tmp_path, rdb1):
    path = _opendd(tmp_path, rdb1)
    # the same file read as rdb2 (another UTM origin, 3 km away): positions far from every goal
    _raises(path, load_scenario("rdb2"), r"row 1: position .* m from every goal of rdb2")


def test_read_recording_rejects_missing_path(tmp_path):
    with pytest.raises(RecordingError, match="no such file or folder"):
        read_recording(tmp_path / "nope")


def test_a_teleported_vehicle_continues_as_a_new_track(tmp_path, heck):
    """SUMO teleports a stuck vehicle: its position jumps 33 m between two frames. Position differences
    across the jump are no velocity (they gave xVelocity -244 m/s, which the reader refuses), so the
    vehicle continues as a new track, and the recording reads back."""
    from ogrit_sim.recordings.frames_in import MAX_TRACK_SPEED

    frames = []
    for k, fr in enumerate(_frames(40)):
        if k >= 20:  # from frame 20 on the car is 33 m away: the teleport
            keep = fr.ids == "veh0"
            fr.x[keep] += 2.2
            fr.y[keep] -= 33.3
        frames.append(fr)
    rec = Recording.from_frames(frames, heck, 8)
    cars = [t for t in rec.tracks if t.name.startswith("veh0")]
    assert [t.name for t in cars] == ["veh0", "veh0~2"] and [len(t.frame) for t in cars] == [20, 20]
    assert all(np.abs(t.vx).max() < MAX_TRACK_SPEED and np.abs(t.vy).max() < MAX_TRACK_SPEED for t in cars)
    write_recording(rec, tmp_path)
    back = read_recording(tmp_path / "08_tracks.csv", heck)
    assert len(back.tracks) == len(rec.tracks)
