"""Bad input fails fast with one line naming the file and the row, key or column (issue 13).

One regression test per class of bad input; the property-based versions are in
``test_bad_input_props.py``.
"""

from __future__ import annotations

import math
import os
import re
import sqlite3
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from ogrit_sim.cli import main
from ogrit_sim.recordings import Recording, RecordingError, read_recording, write_recording
from ogrit_sim.replay import ReplayError, Replayer
from recognizer.frame import Frame
from recognizer.scenario import ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parents[3]


def _frames(n: int = 30, period: float = 0.04, centre=(30.0, -20.0)):
    cx, cy = centre
    for k in range(n):
        t = k * period
        ids = ["a", "p"] if k >= 3 else ["a"]
        rows = [(cx + 5 * t, cy, 0.0, 5.0, 0.0, 4.5, 1.8), (cx, cy + 3, 1.0, 1.0, 0.0, 0.5, 0.5)][:len(ids)]
        num = [np.array(c, dtype=float) for c in zip(*rows)]
        cls = ["car", "pedestrian"][:len(ids)]
        yield Frame(t, np.array(ids, dtype=object), *num, np.array(cls, dtype=object),
                    np.array([""] * len(ids), dtype=object))


@pytest.fixture(scope="module")
def heck():
    return load_scenario("heckstrasse")


@pytest.fixture()
def ind_dir(tmp_path, heck) -> Path:
    write_recording(Recording.from_frames(_frames(), heck, 7), tmp_path / "rec")
    return tmp_path / "rec"


def _set(path: Path, row: int, col: str, value: str) -> None:
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    cells = lines[row - 1].split(",")
    cells[header.index(col)] = value
    lines[row - 1] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")


def _one_line_error(exc_info, *patterns: str) -> str:
    msg = str(exc_info.value)
    assert "\n" not in msg, msg
    for p in patterns:
        assert re.search(p, msg), msg
    return msg


def _cli(capsys, *argv: str) -> tuple[int, str]:
    code = main(list(argv))
    err = capsys.readouterr().err
    return code, err


# ----------------------------------------------------------------------------- huge lines

def test_huge_header_line_fails_fast_in_bounded_memory(ind_dir):
    """A header-only tracks file whose one line is 300 MB: an error in well under 5 s and
    500 MB (measured in a fresh process: peak RSS), not a csv field-limit error after 2 GB."""
    p = ind_dir / "07_tracks.csv"
    with open(p, "wb") as f:
        f.write(b"recordingId,trackId,")
        block = b"x" * (1 << 20)
        for _ in range(300):
            f.write(block)
        f.write(b"\n")
    code = textwrap.dedent(f"""
        import resource, sys, time
        t = time.perf_counter()
        from ogrit_sim.recordings import RecordingError, read_recording
        try:
            read_recording({str(ind_dir)!r})
        except RecordingError as e:
            print(e)
        # the peak RSS of this process's own memory (VmHWM; ru_maxrss keeps the parent's peak across exec)
        try:
            hwm = [int(l.split()[1]) for l in open("/proc/self/status") if l.startswith("VmHWM")][0]
        except OSError:
            hwm = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        print(time.perf_counter() - t, hwm)
    """)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=60).stdout
    msg, numbers = out.strip().splitlines()
    assert re.search(r"07_tracks\.csv: row 1 \(header\) is longer than 65536 bytes", msg), out
    seconds, rss_kb = numbers.split()
    assert float(seconds) < 5.0 and int(rss_kb) < 500 * 1024, out


def test_huge_data_row_is_named(ind_dir, heck):
    p = ind_dir / "07_tracks.csv"
    lines = p.read_text().splitlines()
    lines[4] = lines[4] + "9" * (3 << 20)
    p.write_text("\n".join(lines) + "\n")
    with pytest.raises(RecordingError) as e:
        read_recording(ind_dir, heck)
    _one_line_error(e, r"07_tracks\.csv: row 5: longer than 1048576 bytes")


def test_truncated_row_is_named(ind_dir, heck):
    p = ind_dir / "07_tracks.csv"
    lines = p.read_text().splitlines()
    lines[6] = ",".join(lines[6].split(",")[:5])
    p.write_text("\n".join(lines) + "\n")
    with pytest.raises(RecordingError) as e:
        read_recording(ind_dir, heck)
    _one_line_error(e, r"07_tracks\.csv: row 7: 5 cells, the header has 17")


# ----------------------------------------------------------------------------- implausible values

@pytest.mark.parametrize("file, row, col, value, pattern", [
    ("07_tracks.csv", 4, "xCenter", "1e308", r"07_tracks\.csv: row 4: column 'xCenter' is 1e\+308, outside"),
    ("07_tracks.csv", 9, "lonVelocity", "-5e6", r"07_tracks\.csv: row 9: column 'lonVelocity' is -5e\+06"),
    ("07_tracks.csv", 3, "frame", "-1", r"07_tracks\.csv: row 3: column 'frame' is -1, outside \[0"),
    ("07_tracksMeta.csv", 2, "width", "-1.8", r"07_tracksMeta\.csv: row 2: column 'width' is -1\.8, outside"),
    ("07_tracksMeta.csv", 2, "length", "0", r"07_tracksMeta\.csv: row 2: column 'length' is 0: a car needs a "
                                            r"positive size"),
    ("07_recordingMeta.csv", 2, "frameRate", "0", r"07_recordingMeta\.csv: row 2: column 'frameRate' is 0"),
])
def test_implausible_values_name_file_row_and_column(ind_dir, heck, file, row, col, value, pattern):
    _set(ind_dir / file, row, col, value)
    with pytest.raises(RecordingError) as e:
        read_recording(ind_dir, heck)
    _one_line_error(e, pattern)


def test_pedestrian_without_a_box_is_fine(ind_dir, heck):
    """inD leaves the boxes of pedestrians at 0: not an error (vehicles need a size)."""
    _set(ind_dir / "07_tracksMeta.csv", 3, "length", "0")
    _set(ind_dir / "07_tracksMeta.csv", 3, "width", "0")
    assert read_recording(ind_dir, heck).tracks[1].length == 0.0


# ----------------------------------------------------------------------------- empty recordings

def test_header_only_tracks_with_listed_tracks(ind_dir, heck, capsys):
    p = ind_dir / "07_tracks.csv"
    p.write_text(p.read_text().splitlines()[0] + "\n")
    code, err = _cli(capsys, "replay", "heckstrasse", str(ind_dir))
    assert code == 2
    assert re.search(r"07_tracksMeta\.csv: row 2: track 0 has no rows in 07_tracks\.csv \(2 of 2", err), err


def test_replay_of_an_empty_recording_is_refused(ind_dir, heck, capsys):
    for name in ("07_tracks.csv", "07_tracksMeta.csv"):
        p = ind_dir / name
        p.write_text(p.read_text().splitlines()[0] + "\n")
    assert read_recording(ind_dir, heck).tracks == []  # an empty recording is readable ...
    code, err = _cli(capsys, "replay", "heckstrasse", str(ind_dir))
    assert code == 2 and "07_tracks.csv: recording 07 has no tracks (no data rows): nothing to replay" in err, err


def test_replay_of_an_empty_opendd_table_is_refused(tmp_path, capsys):
    rdb1 = load_scenario("rdb1")
    path = write_recording(Recording.from_frames(_frames(period=0.033366, centre=(5, 2)), rdb1, "t1"), tmp_path)[0]
    con = sqlite3.connect(path)
    con.execute('DELETE FROM "t1"')
    con.commit()
    con.close()
    code, err = _cli(capsys, "replay", "rdb1", str(path))
    assert code == 2 and "trajectories_rdb1_v3.sqlite: recording t1 has no tracks" in err, err


@pytest.mark.parametrize("duration, words", [(-3.0, "positive number of seconds, got -3"),
                                             (0.0, "positive number of seconds"),
                                             (float("nan"), "got nan"),
                                             (0.01, "shorter than one frame")])
def test_replay_duration_must_be_positive(ind_dir, heck, duration, words):
    with pytest.raises(ReplayError, match=re.escape(words)):
        Replayer(heck, read_recording(ind_dir, heck), duration=duration)


def test_replay_cli_negative_duration(ind_dir, capsys):
    code, err = _cli(capsys, "replay", "heckstrasse", str(ind_dir), "--duration", "-3")
    assert code == 2 and "--duration" in err, err


# ----------------------------------------------------------------------------- recording ids and paths

@pytest.mark.parametrize("rid", ["../../etc/x", "a/b", "..", "", "x" * 65, "a b", "ü"])
def test_simulate_rejects_unsafe_recording_ids(tmp_path, capsys, rid):
    out = tmp_path / "out"
    code, err = _cli(capsys, "simulate", "heckstrasse", "--duration", "1", "--seed", "1", "--out", str(out),
                     "--recording-id", rid, "--quiet")
    assert code == 2 and "is not a safe name" in err, err
    assert not out.exists() and not any(tmp_path.iterdir())


@pytest.mark.parametrize("rid", ["../x", "a/b", "x" * 65])
def test_writers_reject_unsafe_ids(tmp_path, heck, rid):
    rec = Recording.from_frames(_frames(), heck, 7)
    rec.recording_id = rid
    with pytest.raises(RecordingError, match="is not a safe name"):
        write_recording(rec, tmp_path / "o")
    rdb1 = load_scenario("rdb1")
    rec = Recording.from_frames(_frames(period=0.033366, centre=(5, 2)), rdb1, "ok")
    rec.meta["table"] = rid
    with pytest.raises(RecordingError, match="openDD table name .* is not a safe name"):
        write_recording(rec, tmp_path / "o")
    assert not any((tmp_path / "o").glob("*")) if (tmp_path / "o").exists() else True


def test_reading_with_an_unsafe_take_is_refused(ind_dir, heck):
    with pytest.raises(RecordingError, match=r"recording id '\.\./rec/07' is not a safe name"):
        read_recording(ind_dir, heck, recording_id="../rec/07")


@pytest.mark.parametrize("folder", ["a#b", "q?x=1", "pc%41", "sp ace"])
def test_opendd_in_a_folder_with_uri_characters(tmp_path, folder, capsys):
    rdb1 = load_scenario("rdb1")
    d = tmp_path / folder
    path = write_recording(Recording.from_frames(_frames(period=0.033366, centre=(5, 2)), rdb1, "t1"), d)[0]
    before = sorted(p.name for p in tmp_path.rglob("*"))
    assert len(read_recording(path, rdb1).tracks) == 2
    missing = d / "trajectories_rdb1_v3x.sqlite"
    missing.write_bytes(b"")  # an empty file is a valid (empty) SQLite database: no tables
    with pytest.raises(RecordingError, match="0 tables"):
        read_recording(missing, rdb1)
    missing.unlink()
    assert sorted(p.name for p in tmp_path.rglob("*")) == before  # nothing created beside or above


def test_opendd_read_never_creates_a_file(tmp_path):
    """mode=ro: a path that vanished between the checks is not created by sqlite."""
    from ogrit_sim.recordings.opendd import read_opendd

    p = tmp_path / "x#y" / "trajectories_rdb1_v3.sqlite"
    p.parent.mkdir()
    with pytest.raises(RecordingError):
        read_opendd(p, load_scenario("rdb1"))
    assert list(tmp_path.rglob("*")) == [p.parent]


# ----------------------------------------------------------------------------- scenario files

def _scenario_file(tmp_path: Path, edit) -> Path:
    text = (ROOT / "scenarios" / "heckstrasse.toml").read_text()
    p = tmp_path / "s.toml"
    p.write_text(edit(text))
    return p


def _replace_key(text: str, key: str, value: str, count: int = 1) -> str:
    new, n = re.subn(rf"(?m)^{re.escape(key)}\s*=.*$", f"{key} = {value}", text, count=count)
    assert n, key
    return new


@pytest.mark.parametrize("edit, key, words", [
    (lambda t: _replace_key(t, "frame_rate", "0"), "frame.frame_rate", "outside (0, 1000]"),
    (lambda t: _replace_key(t, "rate_veh_h", "-5.0"), "demand.rate_veh_h", "-5.0 is outside [0"),
    (lambda t: _replace_key(t, "tau", "-1.0"), "drivers.tau", "-1.0 is outside (0, 10]"),
    (lambda t: _replace_key(t, "turn_lat_acc", '"fast"'), "drivers.turn_lat_acc", "expected a number"),
    (lambda t: t.replace("[drivers]", "[drivers]\nsigmaa = 0.5", 1), "drivers.sigmaa", "unknown key"),
    (lambda t: t.replace("rate_veh_h", "insertion_rate", 1), "demand.insertion_rate", "moved: use demand.rate_veh_h"),
    (lambda t: t.replace("truck_share", "sigma = 0.5\ntruck_share", 1), "demand.sigma", "removed: the drivers use"),
    (lambda t: _replace_key(t, "network", '"s.toml"'), "network", "not an XML file"),
    (lambda t: _replace_key(t, "network", '"nowhere.net.xml"'), "network", "network file does not exist"),
    (lambda t: _replace_key(t, "prior", "-0.2"), "goals[0].prior", "-0.2 is outside [0, inf)"),
    (lambda t: _replace_key(t, "x", "5062.1"), "goals[0]", "m outside the network heckstrasse.net.xml"),
    (lambda t: _replace_key(t, "truck_share", "1.5"), "demand.truck_share", "outside [0, 1]"),
    (lambda t: _replace_key(t, "slip_road_goals", '["a"]') if "slip_road_goals" in t
     else t.replace("goal_threshold", 'slip_road_goals = ["a"]\ngoal_threshold', 1), "slip_road_goals",
     "list of goal indices"),
])
def test_bad_scenario_file_names_file_and_key(tmp_path, edit, key, words):
    p = _scenario_file(tmp_path, edit)
    with pytest.raises(ScenarioError) as e:
        load_scenario(p)
    _one_line_error(e, re.escape(f"{p}: key {key!r}"), re.escape(words))


def test_xml_network_that_is_not_a_sumo_network(tmp_path):
    (tmp_path / "n.net.xml").write_text("<routes><vehicle id='a'/></routes>")
    p = _scenario_file(tmp_path, lambda t: _replace_key(t, "network", '"n.net.xml"'))
    with pytest.raises(ScenarioError, match=r"key 'network': .*n\.net\.xml: root element <routes>, not <net>"):
        load_scenario(p)


def test_simulate_with_a_bad_scenario_is_one_line(tmp_path, capsys):
    p = _scenario_file(tmp_path, lambda t: _replace_key(t, "rate_veh_h", "-1.0"))
    code, err = _cli(capsys, "simulate", str(p), "--duration", "1", "--seed", "1", "--out", str(tmp_path / "o"))
    assert code == 2 and "key 'demand.rate_veh_h'" in err and "Traceback" not in err, err
    assert not (tmp_path / "o").exists()


def test_writing_a_non_finite_recording_leaves_no_file(tmp_path, heck):
    rec = Recording.from_frames(_frames(), heck, 7)
    rec.tracks[0].lat_velocity[3] = math.inf
    with pytest.raises(RecordingError, match="track 0 frame 3: latVelocity is not finite"):
        write_recording(rec, tmp_path / "o")
    assert not (tmp_path / "o").exists() or not any((tmp_path / "o").iterdir())


def test_fast_failure_of_bad_files_is_fast(ind_dir, heck):
    _set(ind_dir / "07_tracks.csv", 30, "yCenter", "inf")
    t = time.perf_counter()
    with pytest.raises(RecordingError, match=r"row 30: column 'yCenter' is inf \(not finite\)"):
        read_recording(ind_dir, heck)
    assert time.perf_counter() - t < 1.0


# ----------------------------------------------------------------------------- a recording off the network

def test_a_recording_of_the_right_location_id_but_off_the_network_is_refused(tmp_path, heck, capsys):
    """Every position 5 km east of Heckstrasse (another place, or another coordinate frame with the
    right locationId): refused naming the tracks file and its first far row, not drawn or measured
    off the map (issue 24; it was read without a word by view and realism)."""
    far = tmp_path / "far"
    write_recording(Recording.from_frames(_frames(centre=(5030.0, -20.0)), heck, 7), far)
    with pytest.raises(RecordingError) as e:
        read_recording(far, heck)
    _one_line_error(e, r"07_tracks\.csv: row 2: position \(5030\.0, -20\.0\) m is \d+ m from every goal of "
                       r"heckstrasse", "off the scenario's network")
    out = tmp_path / "v.html"
    code, err = _cli(capsys, "view", "heckstrasse", str(far), "--out", str(out))
    assert code == 2 and err.count("\n") == 1 and "off the scenario's network" in err and not out.exists(), err
