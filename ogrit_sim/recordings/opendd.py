"""openDD recordings: ``trajectories_rdbN_v3.sqlite``, one SQLite table per take.

Columns: OBJID, CLASS, TIMESTAMP [s], UTM_X, UTM_Y [m], UTM_ANGLE [rad, CCW from
east], V [m/s], ACC, ACC_TAN, ACC_LAT [m/s^2], WIDTH, LENGTH [m] and (optional)
TRAILER_ID. Positions are converted to the map frame by subtracting the scenario's
``map_center_utm``; frame numbers are ``round(TIMESTAMP / 0.033366)`` as the OGRIT
authors do (about 29.97 Hz). Reading maps V to ``lon_velocity`` (``vx = V cos a``,
``vy = V sin a``, ``lat_velocity = 0``), ACC_TAN / ACC_LAT to the longitudinal /
lateral acceleration. Writing stores ``V = |(vx, vy)|`` and ``ACC = ACC_TAN``
(signed longitudinal acceleration; the openDD documentation at hand does not say
whether ACC is signed, so this is our choice).
"""

from __future__ import annotations

import re
import shutil
import sqlite3
from pathlib import Path

import numpy as np

from recognizer.atomic import atomic_path
from ogrit_sim.recordings.model import (CLASS_MAP, OPENDD_FRAME_PERIOD, Recording, RecordingError, Track,
                                        looks_parked)
from ogrit_sim.recordings.table import header_check
from ogrit_sim.recordings.track import MAX_GOAL_DISTANCE, check_recording_id, far_from_goals

COLUMNS = {"OBJID": "int", "CLASS": "str", "TIMESTAMP": "float", "UTM_X": "float", "UTM_Y": "float",
           "UTM_ANGLE": "float", "V": "float", "ACC": "float", "ACC_TAN": "float", "ACC_LAT": "float",
           "WIDTH": "float", "LENGTH": "float"}
OPTIONAL = {"TRAILER_ID": "int"}
_WRITE_CLASS = {"car": "Car", "truck_bus": "Heavy Vehicle", "bicycle": "Bicycle", "pedestrian": "Pedestrian"}
_FILE_RE = re.compile(r"trajectories_(rdb\d+)_v3\.sqlite$")


def opendd_file_name(scenario_name: str) -> str:
    return f"trajectories_{scenario_name}_v3.sqlite"


def _tables(con: sqlite3.Connection) -> list[str]:
    return [r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table' ORDER BY name")]


def _quote(table: str) -> str:
    if '"' in table or "\x00" in table:
        raise RecordingError(f"table name {table!r} contains a quote or NUL")
    return f'"{table}"'


def _scenario_for(path: Path, scenario):
    if scenario is None:
        m = _FILE_RE.search(path.name)
        if not m:
            raise RecordingError(f"{path}: cannot tell the roundabout from the file name; pass the scenario")
        from recognizer.scenario import load_scenario

        scenario = load_scenario(m.group(1))
    if scenario.dataset != "opendd" or scenario.frame.map_center_utm is None:
        raise RecordingError(f"{path}: scenario {scenario.name} is not an openDD scenario with map_center_utm")
    return scenario


def _fetch(path: Path, con: sqlite3.Connection, table: str) -> dict[str, np.ndarray]:
    where = f"{path} table {table}"
    header = [r[1] for r in con.execute(f"PRAGMA table_info({_quote(table)})")]
    header_check(Path(where), header, COLUMNS)
    cols = list(COLUMNS) + [c for c in OPTIONAL if c in header]
    rows = con.execute(f"SELECT rowid, {', '.join(cols)} FROM {_quote(table)} ORDER BY rowid").fetchall()
    data = list(zip(*rows)) if rows else [()] * (len(cols) + 1)
    out = {"rowid": np.asarray(data[0], dtype=np.int64)}
    for c, vals in zip(cols, data[1:]):
        kind = COLUMNS.get(c) or OPTIONAL[c]
        a = np.asarray(vals, dtype=object)
        if kind == "str":
            out[c] = a
            continue
        if c in OPTIONAL:
            out[c] = np.array([-1 if v is None else v for v in a], dtype=object)
            a = out[c]
        try:
            num = a.astype(float)
        except (TypeError, ValueError):
            i = next(i for i, v in enumerate(a) if not _is_number(v))
            raise RecordingError(f"{where}: row {out['rowid'][i]}: {c} is {a[i]!r}, not a number") from None
        bad = ~np.isfinite(num)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise RecordingError(f"{where}: row {out['rowid'][i]}: {c} is {a[i]!r} (NULL or NaN)")
        if kind == "int":
            bad = (num != np.round(num)) | (np.abs(num) > 2 ** 53)
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                raise RecordingError(f"{where}: row {out['rowid'][i]}: {c} is {a[i]!r}, not an integer id")
            num = num.astype(np.int64)
        out[c] = num
    return out


LIMITS = {"TIMESTAMP": (0.0, 1e7), "V": (-200.0, 200.0), "ACC": (-500.0, 500.0), "ACC_TAN": (-500.0, 500.0),
          "ACC_LAT": (-500.0, 500.0), "WIDTH": (0.0, 50.0), "LENGTH": (0.0, 50.0), "UTM_ANGLE": (-20.0, 20.0)}
MAX_COORD = 1e5  # [m] from map_center_utm


def _check_ranges(where: str, d: dict[str, np.ndarray], x: np.ndarray, y: np.ndarray) -> None:
    """A value outside a plausible range (inclusive) is an error naming the row (rowid) and column."""
    cols = {**{c: d[c] for c in LIMITS}, "UTM_X": x, "UTM_Y": y}
    for c, a in cols.items():
        lo, hi = LIMITS.get(c, (-MAX_COORD, MAX_COORD))
        bad = (a < lo) | (a > hi)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            extra = " after subtracting map_center_utm" if c in ("UTM_X", "UTM_Y") else ""
            raise RecordingError(f"{where}: row {d['rowid'][i]}: {c} is {a[i]:.6g}{extra}, outside [{lo:g}, {hi:g}]")


def _is_number(v) -> bool:
    try:
        float(v)
        return True
    except (TypeError, ValueError):
        return False


def _check_location(where: str, d: dict[str, np.ndarray], x: np.ndarray, y: np.ndarray, scenario) -> None:
    """A take of another roundabout lies far from every goal of this one (:func:`far_from_goals`); the
    error names the first far row."""
    far = far_from_goals(x, y, scenario.goal_points)
    if far is None:
        return
    i, dist = far
    raise RecordingError(f"{where}: row {d['rowid'][i]}: position ({x[i]:.1f}, {y[i]:.1f}) m after subtracting "
                         f"map_center_utm is {dist:.0f} m from every goal of {scenario.name}, and half the "
                         f"positions are farther than {MAX_GOAL_DISTANCE:.0f} m: a recording of another roundabout?")


def read_opendd(path: Path, scenario=None, *, recording_id: str | None = None,
                detect_parked: bool = True) -> Recording:
    """Read one take (table ``recording_id``; the only table when None) of an openDD SQLite file."""
    path = Path(path)
    if not path.is_file():
        raise RecordingError(f"{path}: file does not exist")
    scenario = _scenario_for(path, scenario)
    try:
        # a URI from the quoted absolute path ('#', '?' and '%' in folder names), read-only: never creates a file
        con = sqlite3.connect(f"{path.resolve().as_uri()}?mode=ro", uri=True)
        try:
            tables = _tables(con)
            if recording_id is None:
                if len(tables) != 1:
                    raise RecordingError(f"{path}: {len(tables)} tables ({', '.join(tables)}); pass the take name")
                recording_id = tables[0]
            if recording_id not in tables:
                raise RecordingError(f"{path}: no table {recording_id!r} (tables: {', '.join(tables)})")
            d = _fetch(path, con, recording_id)
        finally:
            con.close()
    except sqlite3.DatabaseError as e:
        raise RecordingError(f"{path}: not a readable SQLite file ({e})") from None
    where = f"{path} table {recording_id}"
    cx, cy = scenario.frame.map_center_utm
    x, y = d["UTM_X"] - cx, d["UTM_Y"] - cy
    _check_ranges(where, d, x, y)
    _check_location(where, d, x, y, scenario)
    frame = np.round(d["TIMESTAMP"] / OPENDD_FRAME_PERIOD).astype(np.int64)
    tracks = _tracks(where, d, frame, x, y, detect_parked)
    meta = {"table": recording_id, "xUtmOrigin": cx, "yUtmOrigin": cy, "file": path.name}
    return Recording("opendd", str(recording_id), 1.0 / OPENDD_FRAME_PERIOD, tracks, meta, scenario.name)


def _tracks(where: str, d: dict[str, np.ndarray], frame: np.ndarray, x: np.ndarray, y: np.ndarray,
            detect_parked: bool) -> list[Track]:
    unknown = [i for i, c in enumerate(d["CLASS"]) if c not in CLASS_MAP]
    if unknown:
        i = unknown[0]
        raise RecordingError(f"{where}: row {d['rowid'][i]}: unknown CLASS {d['CLASS'][i]!r} "
                             f"(known: {', '.join(k for k in CLASS_MAP if not k.islower())})")
    oid = d["OBJID"]
    if not len(oid):
        return []
    order = np.argsort(oid, kind="stable")
    so, sf = oid[order], frame[order]
    same = so[1:] == so[:-1]
    bad = np.flatnonzero(same & (sf[1:] <= sf[:-1]))
    if len(bad):
        i, p = order[bad[0] + 1], order[bad[0]]
        raise RecordingError(f"{where}: row {d['rowid'][i]}: TIMESTAMP {d['TIMESTAMP'][i]} of OBJID {oid[i]} "
                             f"(frame {frame[i]}) does not increase after TIMESTAMP {d['TIMESTAMP'][p]} "
                             f"(row {d['rowid'][p]})")
    starts = np.concatenate(([0], np.flatnonzero(~same) + 1, [len(so)]))
    h_all = np.arctan2(np.sin(d["UTM_ANGLE"]), np.cos(d["UTM_ANGLE"]))
    out = []
    for a, b in zip(starts[:-1], starts[1:]):
        r = order[a:b]
        names = set(d["CLASS"][r])
        if len(names) > 1:
            i = r[[c != d["CLASS"][r[0]] for c in d["CLASS"][r]].index(True)]
            raise RecordingError(f"{where}: row {d['rowid'][i]}: CLASS {d['CLASS'][i]!r} of OBJID {oid[i]} "
                                 f"differs from its first row ({d['CLASS'][r[0]]!r})")
        name = str(d["CLASS"][r[0]])
        cls = CLASS_MAP[name]
        h, v, at, al = h_all[r], d["V"][r], d["ACC_TAN"][r], d["ACC_LAT"][r]
        c, s = np.cos(h), np.sin(h)
        vx, vy = v * c, v * s
        trailer = d.get("TRAILER_ID")
        tid = int(np.max(trailer[r])) if trailer is not None else -1
        out.append(Track(int(oid[r[0]]), cls, float(np.median(d["WIDTH"][r])), float(np.median(d["LENGTH"][r])),
                         frame[r], x[r], y[r], h, vx, vy, at * c - al * s, at * s + al * c, v, np.zeros(len(r)),
                         at, al, parked=detect_parked and looks_parked(cls, x[r], y[r], vx, vy),
                         source_class=name, trailer_id=tid if tid >= 0 else None))
    return out


def _class_name(track: Track) -> str:
    src = track.source_class
    return src if src and not src.islower() and CLASS_MAP.get(src) == track.cls else _WRITE_CLASS[track.cls]


def _rows(rec: Recording, cx: float, cy: float) -> list[tuple]:
    rows: list[tuple] = []
    for t in sorted(rec.tracks, key=lambda tr: tr.id):
        n = len(t)
        cols = (np.full(n, t.id), np.full(n, _class_name(t), dtype=object), t.frame * OPENDD_FRAME_PERIOD,
                t.x + cx, t.y + cy, t.heading, np.hypot(t.vx, t.vy), t.lon_acceleration, t.lon_acceleration,
                t.lat_acceleration, np.full(n, t.width), np.full(n, t.length),
                np.full(n, t.trailer_id, dtype=object))
        for k, a in zip(COLUMNS, cols[:12]):
            if k != "CLASS" and not np.all(np.isfinite(a)):
                i = int(np.flatnonzero(~np.isfinite(a))[0])
                raise RecordingError(f"recording {rec.recording_id}: track {t.id} frame {t.frame[i]}: "
                                     f"{k} is not finite")
        rows.extend(zip(*(c.tolist() for c in cols)))
    return rows


def write_opendd(rec: Recording, out_dir: Path, scenario=None) -> list[Path]:
    """Create or update ``out_dir/trajectories_<scenario>_v3.sqlite`` with the take as one table.

    The table is named ``rec.meta['table']`` (default the recording id) and replaced if it
    exists; other tables are kept. The file is rewritten atomically (copy, edit, replace).
    """
    name = rec.scenario or (scenario.name if scenario is not None else None)
    if name is None:
        raise RecordingError(f"recording {rec.recording_id}: no scenario name for the openDD file name")
    if "xUtmOrigin" in rec.meta:
        cx, cy = float(rec.meta["xUtmOrigin"]), float(rec.meta["yUtmOrigin"])
    elif scenario is not None and scenario.frame.map_center_utm is not None:
        cx, cy = scenario.frame.map_center_utm
    else:
        raise RecordingError(f"recording {rec.recording_id}: no UTM origin (meta xUtmOrigin/yUtmOrigin)")
    table = _quote(check_recording_id(str(rec.meta.get("table", rec.recording_id)), "openDD table name"))
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / opendd_file_name(name)
    with atomic_path(path) as tmp:
        if path.exists():
            shutil.copyfile(path, tmp)
        con = sqlite3.connect(str(tmp))
        try:
            con.execute(f"DROP TABLE IF EXISTS {table}")
            con.execute(f"CREATE TABLE {table} (OBJID INTEGER, CLASS TEXT, TIMESTAMP REAL, UTM_X REAL, "
                        "UTM_Y REAL, UTM_ANGLE REAL, V REAL, ACC REAL, ACC_TAN REAL, ACC_LAT REAL, WIDTH REAL, "
                        "LENGTH REAL, TRAILER_ID INTEGER)")
            con.executemany(f"INSERT INTO {table} VALUES ({', '.join('?' * 13)})", _rows(rec, cx, cy))
            con.commit()
        finally:
            con.close()
    return [path]
