"""inD / rounD recordings: ``NN_recordingMeta.csv``, ``NN_tracksMeta.csv``, ``NN_tracks.csv``.

Every column of the published format is read and written, in its published units and
conventions (checked against the column list of the ika drone-dataset tools):

* ``frame``: frame index, counted from 0 at the recording's first image (``1/frameRate`` s
  apart, 25 Hz); ``trackLifetime = frame - initialFrame`` (0 at a track's first frame);
  tracksMeta ``initialFrame``/``finalFrame`` inclusive, ``numFrames`` the track's rows.
  recordingMeta ``duration`` [s] = (last frame + 1) / frameRate: the frames 0..last, so a
  loader that makes one slot per frame number (IGP2) finds every frame.
* ``xCenter, yCenter`` [m] box centre in the local frame (origin at xUtmOrigin/yUtmOrigin);
  ``heading`` [deg] CCW from +x in [0, 360); ``width, length`` [m].
* ``xVelocity, yVelocity`` [m/s], ``xAcceleration, yAcceleration`` [m/s^2] in the local frame.
* ``lonVelocity, latVelocity`` [m/s], ``lonAcceleration, latAcceleration`` [m/s^2] in the
  vehicle frame: lon along the heading, lat perpendicular to it, positive to the left (the
  right-handed vehicle frame; the format description gives no sign, this is ours). Written
  from a simulation (see :meth:`~ogrit_sim.recordings.model.Recording.from_frames`):
  latVelocity from the box-centre position differences, latAcceleration = speed * yaw rate.

Extra columns are ignored; a missing or misspelt column, an empty cell or NaN, a value
outside a plausible range (e.g. ``|xCenter| > 1e5`` m, a negative size, a zero vehicle
size in tracksMeta), a header line over 64 KiB or a row over 1 MiB, a frame that does not
increase within a track, a track whose rows are split, a class outside
:data:`~ogrit_sim.recordings.model.CLASS_MAP`, a track missing from tracksMeta or listed
there without rows, a track inconsistent with tracksMeta, and a recording made at another
location than the scenario's each raise :class:`RecordingError` with the file and row.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ogrit_sim.recordings.model import (CLASS_MAP, VEHICLE_TRACK_CLASSES, Recording, RecordingError, Track,
                                        looks_parked)
from ogrit_sim.recordings.table import read_table, write_csv_atomic
from ogrit_sim.recordings.track import MAX_GOAL_DISTANCE, check_recording_id, far_from_goals

RECORDING_META = {
    "recordingId": "int", "locationId": "int", "frameRate": "float", "speedLimit": "float",
    "weekday": "str", "startTime": "str", "duration": "float", "numTracks": "int",
    "numVehicles": "int", "numVRUs": "int", "latLocation": "float", "lonLocation": "float",
    "xUtmOrigin": "float", "yUtmOrigin": "float", "orthoPxToMeter": "float",
}
TRACKS_META = {
    "recordingId": "int", "trackId": "int", "initialFrame": "int", "finalFrame": "int",
    "numFrames": "int", "width": "float", "length": "float", "class": "str",
}
TRACKS = {
    "recordingId": "int", "trackId": "int", "frame": "int", "trackLifetime": "int",
    "xCenter": "float", "yCenter": "float", "heading": "float", "width": "float", "length": "float",
    "xVelocity": "float", "yVelocity": "float", "xAcceleration": "float", "yAcceleration": "float",
    "lonVelocity": "float", "latVelocity": "float", "lonAcceleration": "float", "latAcceleration": "float",
}
LOCATION_TOLERANCE_DEG = 0.01  # [deg] latitude/longitude of a recording's meta file may differ this much
# plausible ranges (inclusive) of the numeric columns: a value outside is an error naming file, row and column
MAX_COORD = 1e5  # [m] local positions (a recording covers a few hundred metres)
MAX_SIZE = 50.0  # [m] box width/length
MAX_SPEED = 200.0  # [m/s]
MAX_ACC = 500.0  # [m/s^2] (differentiated tracks are noisy; real values stay under ~20)
MAX_FRAME = 10 ** 9
TRACKS_LIMITS = {
    "frame": (0, MAX_FRAME), "trackLifetime": (0, MAX_FRAME), "trackId": (0, MAX_FRAME),
    "xCenter": (-MAX_COORD, MAX_COORD), "yCenter": (-MAX_COORD, MAX_COORD), "heading": (-720.0, 720.0),
    "width": (0.0, MAX_SIZE), "length": (0.0, MAX_SIZE),
    **{k: (-MAX_SPEED, MAX_SPEED) for k in ("xVelocity", "yVelocity", "lonVelocity", "latVelocity")},
    **{k: (-MAX_ACC, MAX_ACC) for k in ("xAcceleration", "yAcceleration", "lonAcceleration", "latAcceleration")},
}
TRACKS_META_LIMITS = {"trackId": (0, MAX_FRAME), "initialFrame": (0, MAX_FRAME), "finalFrame": (0, MAX_FRAME),
                      "numFrames": (1, MAX_FRAME), "width": (0.0, MAX_SIZE), "length": (0.0, MAX_SIZE)}
RECORDING_META_LIMITS = {"frameRate": (1e-3, 1e4), "duration": (0.0, 1e8), "latLocation": (-90.0, 90.0),
                         "lonLocation": (-180.0, 180.0), "numTracks": (0, MAX_FRAME)}
_ROUND_CLASS = {"truck_bus": "truck"}  # what rounD calls a class-less truck_bus when writing


def ind_paths(path: Path, recording_id: str | None = None) -> tuple[str, Path, Path, Path]:
    """(prefix, recordingMeta, tracksMeta, tracks) for a folder or one of the three files."""
    path = Path(path)
    if path.is_dir():
        if recording_id is not None:
            rid = check_recording_id(str(recording_id))
            prefix = rid.zfill(2) if rid.isdigit() else rid
        else:
            found = sorted(p.name[: -len("_tracks.csv")] for p in path.glob("*_tracks.csv"))
            if not found:
                raise RecordingError(f"{path}: no NN_tracks.csv file in this folder")
            if len(found) > 1:
                raise RecordingError(f"{path}: several recordings ({', '.join(found)}); pass recording_id")
            prefix = found[0]
        folder = path
    else:
        for suffix in ("_tracks.csv", "_tracksMeta.csv", "_recordingMeta.csv"):
            if path.name.endswith(suffix):
                prefix, folder = path.name[: -len(suffix)], path.parent
                break
        else:
            raise RecordingError(f"{path}: not an inD/rounD file (expected NN_tracks.csv or a folder)")
    return (prefix, folder / f"{prefix}_recordingMeta.csv", folder / f"{prefix}_tracksMeta.csv",
            folder / f"{prefix}_tracks.csv")


def check_location(path: Path, meta: dict[str, Any], scenario) -> None:
    """The recording's locationId and lat/lon must match the scenario frame (row 2 of recordingMeta)."""
    fr = scenario.frame
    if fr.location_id is not None and int(meta["locationId"]) != fr.location_id:
        raise RecordingError(f"{path}: row 2: locationId {meta['locationId']} does not match scenario "
                             f"{scenario.name} (location_id {fr.location_id})")
    for key, want in (("latLocation", fr.lat_origin), ("lonLocation", fr.lon_origin)):
        if want is not None and abs(float(meta[key]) - want) > LOCATION_TOLERANCE_DEG:
            raise RecordingError(f"{path}: row 2: {key} {meta[key]} is more than {LOCATION_TOLERANCE_DEG} deg "
                                 f"from scenario {scenario.name} ({want})")


def _guess_scenario(meta: dict[str, Any]):
    """The shipped inD/rounD scenario at this lat/lon, or None."""
    from recognizer.scenario import load_scenario, scenario_names

    for name in scenario_names():
        s = load_scenario(name)
        if s.dataset in ("ind", "round") and s.frame.lat_origin is not None and s.frame.lon_origin is not None \
                and abs(meta["latLocation"] - s.frame.lat_origin) <= LOCATION_TOLERANCE_DEG \
                and abs(meta["lonLocation"] - s.frame.lon_origin) <= LOCATION_TOLERANCE_DEG:
            return s
    return None


def _read_meta(path: Path) -> dict[str, Any]:
    m = read_table(path, RECORDING_META, limits=RECORDING_META_LIMITS)
    if len(m["recordingId"]) != 1:
        raise RecordingError(f"{path}: expected exactly one data row (row 2), found {len(m['recordingId'])}")
    return {k: (v[0].item() if hasattr(v[0], "item") else v[0]) for k, v in m.items()}


def _read_tracks_meta(path: Path) -> dict[int, tuple[int, str, float, float, tuple[int, int, int]]]:
    """trackId -> (row, class name, width, length, (initialFrame, finalFrame, numFrames))."""
    tm = read_table(path, TRACKS_META, limits=TRACKS_META_LIMITS)
    out = {}
    for i, tid in enumerate(tm["trackId"]):
        row, name = i + 2, str(tm["class"][i]).strip()
        if name not in CLASS_MAP:
            raise RecordingError(f"{path}: row {row}: track {tid}: unknown class {name!r} "
                                 f"(known: {', '.join(sorted(set(CLASS_MAP)))})")
        for col in ("width", "length"):  # VRUs may have no box (0) in inD; vehicles need one
            if CLASS_MAP[name] in VEHICLE_TRACK_CLASSES and not tm[col][i] > 0:
                raise RecordingError(f"{path}: row {row}: column {col!r} is {tm[col][i]:g}: a {name} "
                                     "needs a positive size [m]")
        if int(tid) in out:
            raise RecordingError(f"{path}: row {row}: track {tid} listed twice (first at row {out[int(tid)][0]})")
        out[int(tid)] = (row, name, float(tm["width"][i]), float(tm["length"][i]),
                         (int(tm["initialFrame"][i]), int(tm["finalFrame"][i]), int(tm["numFrames"][i])))
    return out


def _check_order(path: Path, tid: np.ndarray, frame: np.ndarray) -> np.ndarray:
    """Start index of each track block; raise for split blocks and non-increasing frames."""
    same = tid[1:] == tid[:-1]
    bad = np.flatnonzero(same & (frame[1:] <= frame[:-1]))
    if len(bad):
        i = int(bad[0]) + 1
        raise RecordingError(f"{path}: row {i + 2}: frame {frame[i]} of track {tid[i]} does not increase "
                             f"(previous row has frame {frame[i - 1]})")
    starts = np.concatenate(([0], np.flatnonzero(~same) + 1))
    block_ids = tid[starts]
    _, first = np.unique(block_ids, return_index=True)
    if len(first) != len(block_ids):
        seen = np.zeros(len(block_ids), bool)
        seen[first] = True
        i = int(starts[np.flatnonzero(~seen)[0]])
        raise RecordingError(f"{path}: row {i + 2}: rows of track {tid[i]} are not contiguous "
                             f"(track appeared earlier in the file)")
    return starts


def read_ind(path: Path, scenario=None, *, recording_id: str | None = None,
             detect_parked: bool = True) -> Recording:
    """Read one inD/rounD recording (a folder with ``NN_*.csv`` or one of the three files)."""
    prefix, meta_p, tmeta_p, tracks_p = ind_paths(path, recording_id)
    meta = _read_meta(meta_p)
    if scenario is not None:
        if scenario.dataset not in ("ind", "round"):
            raise RecordingError(f"{meta_p}: scenario {scenario.name} is {scenario.dataset}; "
                                 "inD/rounD CSV files need an inD or rounD scenario")
        check_location(meta_p, meta, scenario)
    else:
        scenario = _guess_scenario(meta)
    tmeta = _read_tracks_meta(tmeta_p)
    t = read_table(tracks_p, TRACKS, limits=TRACKS_LIMITS)
    rid = meta["recordingId"]
    if np.any(t["recordingId"] != rid):
        i = int(np.flatnonzero(t["recordingId"] != rid)[0])
        raise RecordingError(f"{tracks_p}: row {i + 2}: recordingId {t['recordingId'][i]} differs from "
                             f"{meta_p.name} ({rid})")
    if scenario is not None:
        far = far_from_goals(t["xCenter"], t["yCenter"], scenario.goal_points)
        if far is not None:  # the right locationId, but the positions of another place or frame
            i, dist = far
            raise RecordingError(f"{tracks_p}: row {i + 2}: position ({t['xCenter'][i]:.1f}, {t['yCenter'][i]:.1f}) m "
                                 f"is {dist:.0f} m from every goal of {scenario.name}, and half the positions are "
                                 f"farther than {MAX_GOAL_DISTANCE:.0f} m: off the scenario's network (another place "
                                 f"or coordinate frame?)")
    tracks = []
    if len(t["trackId"]):
        starts = _check_order(tracks_p, t["trackId"], t["frame"])
        ends = np.concatenate((starts[1:], [len(t["trackId"])]))
        tracks = [_track(tracks_p, tmeta_p, tmeta, t, a, b, detect_parked) for a, b in zip(starts, ends)]
    absent = sorted(set(tmeta) - {tr.id for tr in tracks}, key=lambda k: tmeta[k][0])
    if absent:
        raise RecordingError(f"{tmeta_p}: row {tmeta[absent[0]][0]}: track {absent[0]} has no rows in "
                             f"{tracks_p.name} ({len(absent)} of {len(tmeta)} listed tracks missing)")
    tracks.sort(key=lambda tr: tr.id)
    dataset = scenario.dataset if scenario is not None else "ind"
    meta["file"] = tracks_p.name
    return Recording(dataset, prefix, float(meta["frameRate"]), tracks, meta,
                     scenario.name if scenario is not None else None)


def _track(tracks_p: Path, tmeta_p: Path, tmeta: dict, t: dict[str, np.ndarray], a: int, b: int,
           detect_parked: bool) -> Track:
    tid = int(t["trackId"][a])
    if tid not in tmeta:
        raise RecordingError(f"{tracks_p}: row {a + 2}: track {tid} is not listed in {tmeta_p.name}")
    row, name, width, length, (f0, f1, nf) = tmeta[tid]
    fr = t["frame"][a:b]
    if (f0, f1, nf) != (int(fr[0]), int(fr[-1]), b - a):
        raise RecordingError(f"{tmeta_p}: row {row}: track {tid} has initialFrame/finalFrame/numFrames "
                             f"{f0}/{f1}/{nf} but {tracks_p.name} has {fr[0]}/{fr[-1]}/{b - a}")
    cls = CLASS_MAP[name]
    h = np.deg2rad(t["heading"][a:b])
    h = np.arctan2(np.sin(h), np.cos(h))
    cols = {k: t[k][a:b] for k in ("xCenter", "yCenter", "xVelocity", "yVelocity")}
    parked = detect_parked and looks_parked(cls, cols["xCenter"], cols["yCenter"], cols["xVelocity"],
                                            cols["yVelocity"])
    return Track(tid, cls, width, length, fr, cols["xCenter"], cols["yCenter"], h, cols["xVelocity"],
                 cols["yVelocity"], t["xAcceleration"][a:b], t["yAcceleration"][a:b], t["lonVelocity"][a:b],
                 t["latVelocity"][a:b], t["lonAcceleration"][a:b], t["latAcceleration"][a:b],
                 parked=parked, source_class=name)


def _class_name(track: Track, dataset: str) -> str:
    src = track.source_class
    if src and src.islower() and CLASS_MAP.get(src) == track.cls:
        return src
    return _ROUND_CLASS.get(track.cls, track.cls) if dataset == "round" else track.cls


def _meta_row(rec: Recording) -> dict[str, Any]:
    m = dict(rec.meta)
    missing = [k for k in ("locationId", "speedLimit", "weekday", "startTime", "latLocation", "lonLocation",
                           "xUtmOrigin", "yUtmOrigin", "orthoPxToMeter") if k not in m]
    if missing:
        raise RecordingError(f"recording {rec.recording_id}: meta lacks {', '.join(missing)} "
                             "needed for the inD/rounD format")
    n_veh = sum(t.is_vehicle for t in rec.tracks)
    m.update(recordingId=int(rec.recording_id) if rec.recording_id.isdigit() else rec.recording_id,
             frameRate=rec.frame_rate, duration=(rec.last_frame + 1) / rec.frame_rate, numTracks=len(rec.tracks),
             numVehicles=n_veh, numVRUs=len(rec.tracks) - n_veh)
    return {k: [m[k]] for k in RECORDING_META}


def write_ind(rec: Recording, out_dir: Path) -> list[Path]:
    """Write the three CSV files of ``rec`` into ``out_dir`` (atomically); return their paths."""
    out_dir = Path(out_dir)
    prefix = check_recording_id(rec.recording_id)
    prefix = prefix.zfill(2) if prefix.isdigit() else prefix
    if rec.tracks and rec.first_frame < 0:
        raise RecordingError(f"recording {rec.recording_id}: frame {rec.first_frame} < 0; inD/rounD number "
                             "frames from 0")
    meta = _meta_row(rec)
    rid = meta["recordingId"][0]
    tr = sorted(rec.tracks, key=lambda x: x.id)
    n = np.array([len(x) for x in tr], dtype=np.int64)
    rep = lambda vals: np.repeat(np.asarray(vals), n)  # noqa: E731
    cat = lambda name: np.concatenate([getattr(x, name) for x in tr]) if tr else np.zeros(0)  # noqa: E731
    frame = cat("frame").astype(np.int64)
    tracks = {
        "recordingId": np.full(len(frame), rid), "trackId": rep([x.id for x in tr]).astype(np.int64),
        "frame": frame, "trackLifetime": frame - rep([x.initial_frame for x in tr]).astype(np.int64),
        "xCenter": cat("x"), "yCenter": cat("y"), "heading": np.mod(np.rad2deg(cat("heading")), 360.0),
        "width": rep([x.width for x in tr]).astype(float), "length": rep([x.length for x in tr]).astype(float),
        "xVelocity": cat("vx"), "yVelocity": cat("vy"), "xAcceleration": cat("ax"), "yAcceleration": cat("ay"),
        "lonVelocity": cat("lon_velocity"), "latVelocity": cat("lat_velocity"),
        "lonAcceleration": cat("lon_acceleration"), "latAcceleration": cat("lat_acceleration"),
    }
    for k, v in tracks.items():
        if v.dtype.kind == "f" and not np.all(np.isfinite(v)):
            i = int(np.flatnonzero(~np.isfinite(v))[0])
            raise RecordingError(f"recording {rec.recording_id}: track {tracks['trackId'][i]} frame "
                                 f"{frame[i]}: {k} is not finite")
    tmeta = {
        "recordingId": [rid] * len(tr), "trackId": [x.id for x in tr],
        "initialFrame": [x.initial_frame for x in tr], "finalFrame": [x.final_frame for x in tr],
        "numFrames": [len(x) for x in tr], "width": [float(x.width) for x in tr],
        "length": [float(x.length) for x in tr], "class": [_class_name(x, rec.dataset) for x in tr],
    }
    return [write_csv_atomic(out_dir / f"{prefix}_tracks.csv", tracks),
            write_csv_atomic(out_dir / f"{prefix}_tracksMeta.csv", tmeta),
            write_csv_atomic(out_dir / f"{prefix}_recordingMeta.csv", meta)]

