"""Property-based tests: generated bad recordings and scenario files fail with the documented
exception (RecordingError / ScenarioError) and one line naming the file and the row or key,
and leave no file behind (issue 13)."""

from __future__ import annotations

import copy
import math
import os
import shutil
import sqlite3
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from ogrit_sim.recordings import Recording, RecordingError, read_recording, write_recording  # noqa: E402
from recognizer.frame import Frame  # noqa: E402
from recognizer.scenario import ScenarioError, check_network, load_scenario, parse_scenario  # noqa: E402

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

ROOT = Path(__file__).resolve().parents[3]
FILES = ("07_tracks.csv", "07_tracksMeta.csv", "07_recordingMeta.csv")
PROPS = settings(max_examples=int(os.environ.get("HYPOTHESIS_EXAMPLES", 150)), deadline=None,
                 derandomize=not os.environ.get("HYPOTHESIS_EXAMPLES"),
                 suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])


def _frames(n: int = 12):
    for k in range(n):
        t = k / 25
        ids = ["a", "p"] if k >= 2 else ["a"]
        rows = [(30 + 5 * t, -20.0, 0.1, 5.0, 0.2, 4.5, 1.8), (30.0, -17 + t, 1.5, 1.0, 0.0, 0.5, 0.5)][:len(ids)]
        num = [np.array(c, dtype=float) for c in zip(*rows)]
        yield Frame(t, np.array(ids, dtype=object), *num, np.array(["car", "pedestrian"][:len(ids)], dtype=object),
                    np.array([""] * len(ids), dtype=object))


@pytest.fixture(scope="module")
def heck():
    return load_scenario("heckstrasse")


@pytest.fixture(scope="module")
def base(tmp_path_factory, heck) -> Path:
    d = tmp_path_factory.mktemp("base")
    write_recording(Recording.from_frames(_frames(), heck, 7), d)
    return d


BAD_CELLS = st.one_of(
    st.sampled_from(["", "nan", "NaN", "inf", "-inf", "abc", "1e308", "-1e308", "1e400", "0x10", "--1", "1.5",
                     "99999999999999999999", "-1", "0", "\x00", '"', "car", " ", "1e-320"]),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(min_value=-(10 ** 30), max_value=10 ** 30).map(str),
    st.text(alphabet=st.characters(blacklist_categories=("Cs",), blacklist_characters="\r\n,"), max_size=12),
)


@st.composite
def mutations(draw):
    """One to three edits of the three CSV files: a cell, a truncated row, a dropped column,
    extra cells, or the file cut at a byte offset."""
    edits = []
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(["cell", "cell", "cell", "truncate_row", "drop_column", "extra", "cut"]))
        edits.append((kind, draw(st.sampled_from(FILES)), draw(st.integers(0, 10 ** 6)),
                      draw(st.integers(0, 10 ** 6)), draw(BAD_CELLS)))
    return edits


def _apply(folder: Path, edit) -> None:
    kind, name, a, b, value = edit
    p = folder / name
    lines = p.read_text(encoding="utf-8", errors="replace").split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    if not lines:
        return
    header = lines[0].split(",")
    row = 1 + a % max(len(lines) - 1, 1) if len(lines) > 1 else 0
    col = b % len(header)
    if kind == "cell" and row:
        cells = lines[row].split(",")
        cells[col % len(cells)] = value
        lines[row] = ",".join(cells)
    elif kind == "truncate_row" and row:
        lines[row] = ",".join(lines[row].split(",")[: b % len(header)])
    elif kind == "drop_column":
        lines = [",".join(c for i, c in enumerate(ln.split(",")) if i != col) for ln in lines]
    elif kind == "extra" and row:
        lines[row] += "," + value
    elif kind == "cut":
        raw = p.read_bytes()
        p.write_bytes(raw[: a % (len(raw) + 1)])
        return
    p.write_text("\n".join(lines) + "\n", encoding="utf-8")


@PROPS
@given(edits=mutations())
def test_bad_recordings_raise_one_line_recording_errors(base, heck, edits):
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp) / "rec"
        shutil.copytree(base, d)
        for e in edits:
            _apply(d, e)
        before = sorted(p.name for p in d.iterdir())
        try:
            rec = read_recording(d, heck)
        except RecordingError as e:
            msg = str(e)
            assert "\n" not in msg, msg
            assert any(f in msg for f in FILES), msg
            assert "row " in msg or "file" in msg, msg
        else:  # a harmless edit (e.g. a weekday, an equal value): the recording is still whole
            assert all(np.all(np.isfinite(t.x)) and np.all(np.abs(t.x) <= 1e5) for t in rec.tracks)
        assert sorted(p.name for p in d.iterdir()) == before  # nothing written while reading


OPENDD_BAD = st.one_of(st.none(), st.sampled_from([float("nan"), float("inf"), -1e308, 1e308, "abc", b"\x00\x01",
                                                   "", -5.0, 3]),
                       st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=6))
OPENDD_COLS = ("OBJID", "CLASS", "TIMESTAMP", "UTM_X", "UTM_Y", "UTM_ANGLE", "V", "ACC", "ACC_TAN", "ACC_LAT",
               "WIDTH", "LENGTH", "TRAILER_ID")


@pytest.fixture(scope="module")
def opendd_base(tmp_path_factory) -> Path:
    rdb1 = load_scenario("rdb1")
    frames = (Frame(f.time * 0.033366 * 25, f.ids, f.x - 25, f.y + 22, f.heading, f.speed, f.acceleration,
                    f.length, f.width, f.cls, f.lane, f.frame) for f in _frames())
    return write_recording(Recording.from_frames(frames, rdb1, "t1"), tmp_path_factory.mktemp("odd"))[0]


@PROPS
@given(cells=st.lists(st.tuples(st.integers(1, 22), st.sampled_from(OPENDD_COLS), OPENDD_BAD), min_size=1,
                      max_size=3))
def test_bad_opendd_rows_raise_one_line_recording_errors(opendd_base, cells):
    rdb1 = load_scenario("rdb1")
    with tempfile.TemporaryDirectory() as tmp:
        p = Path(tmp) / opendd_base.name
        shutil.copyfile(opendd_base, p)
        con = sqlite3.connect(p)
        for rowid, col, value in cells:
            con.execute(f'UPDATE "t1" SET {col} = ? WHERE rowid = ?', (value, rowid))
        con.commit()
        con.close()
        try:
            read_recording(p, rdb1)
        except RecordingError as e:
            msg = str(e)
            assert "\n" not in msg and p.name in msg and ("row " in msg or "TIMESTAMP" in msg), msg
        assert sorted(x.name for x in Path(tmp).iterdir()) == [p.name]


# ----------------------------------------------------------------------------- scenario files

def _base_scenario() -> dict:
    return tomllib.loads((ROOT / "scenarios" / "heckstrasse.toml").read_text())


def _paths(d, prefix=()):
    """Every (path to a value) of a nested dict/list."""
    items = d.items() if isinstance(d, dict) else enumerate(d)
    for k, v in items:
        yield prefix + (k,)
        if isinstance(v, (dict, list)):
            yield from _paths(v, prefix + (k,))


ALL_PATHS = list(_paths(_base_scenario()))
BAD_VALUES = st.one_of(
    st.none(), st.booleans(), st.integers(min_value=-(10 ** 20), max_value=10 ** 20),
    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=8),
    st.sampled_from([-1.0, 0.0, -1e9, 1e9, "", "nowhere.net.xml", "\x00", "x" * 300, [], {}, [1, 2], [[0, 0]],
                     {"a": 1}, ["left"], [float("nan"), 0.0]]),
    st.lists(st.integers(-3, 5), max_size=3), st.dictionaries(st.text(max_size=3), st.integers(), max_size=2),
)


@settings(max_examples=2 * int(os.environ.get("HYPOTHESIS_EXAMPLES", 150)), deadline=None,
          derandomize=not os.environ.get("HYPOTHESIS_EXAMPLES"))
@given(edits=st.lists(st.tuples(st.sampled_from(ALL_PATHS), st.booleans(), BAD_VALUES), min_size=1, max_size=3))
def test_bad_scenarios_raise_one_line_scenario_errors(edits):
    d = _base_scenario()
    for path, delete, value in edits:
        node = d
        try:
            for k in path[:-1]:
                node = node[k]
            if delete:
                del node[path[-1]]
            else:
                node[path[-1]] = copy.deepcopy(value)
        except (KeyError, IndexError, TypeError):
            continue  # the path went away with an earlier edit
    try:
        sc = parse_scenario(d, "bad/s.toml")
        check_network(sc)
    except ScenarioError as e:
        msg = str(e)
        assert "\n" not in msg and msg.startswith("bad/s.toml: key '"), msg
    else:
        assert sc.frame.frame_rate > 0 and sc.demand.rate_veh_h >= 0 and math.isfinite(sc.goal_threshold)
        assert all(g.prior is None or g.prior >= 0 for g in sc.goals)
