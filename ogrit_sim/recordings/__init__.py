"""Drone-format recordings (inD, rounD, openDD) and the one in-memory :class:`Recording`.

>>> from ogrit_sim.recordings import read_recording, write_recording
>>> rec = read_recording("data/inD/30_tracks.csv", load_scenario("heckstrasse"))  # doctest: +SKIP
>>> for frame in rec.frames():  # recognizer.frame.Frame, one per recorded frame  # doctest: +SKIP
...     ...
>>> write_recording(rec, "out/")  # doctest: +SKIP

``read_recording(path)``: ``path`` is a folder holding ``NN_tracks.csv``,
``NN_tracksMeta.csv``, ``NN_recordingMeta.csv`` (inD/rounD), one of those files, or an
openDD ``trajectories_rdbN_v3.sqlite`` (then ``recording_id`` is the take's table name).
"""

from __future__ import annotations

from pathlib import Path

from ogrit_sim.recordings.ind import MAX_COORD, MAX_SPEED, read_ind, write_ind
from ogrit_sim.recordings.model import (CLASS_MAP, DATASETS, OPENDD_FRAME_PERIOD, TRACK_CLASSES, Recording,
                                        RecordingError, Track)
from ogrit_sim.recordings.opendd import opendd_file_name, read_opendd, write_opendd
from ogrit_sim.recordings.track import SAFE_ID as SAFE_RECORDING_ID
from ogrit_sim.recordings.track import check_recording_id

__all__ = ["Recording", "Track", "RecordingError", "read_recording", "write_recording", "CLASS_MAP",
           "TRACK_CLASSES", "DATASETS", "OPENDD_FRAME_PERIOD", "opendd_file_name", "SAFE_RECORDING_ID",
           "check_recording_id", "MAX_COORD", "MAX_SPEED"]


def _is_sqlite(path: Path) -> bool:
    if path.suffix in (".sqlite", ".sqlite3", ".db"):
        return True
    if path.is_file():
        with open(path, "rb") as f:
            return f.read(16) == b"SQLite format 3\x00"
    return False


def read_recording(path: str | Path, scenario=None, *, recording_id: str | int | None = None,
                   detect_parked: bool = True) -> Recording:
    """Read a recording in any supported format (see the module docstring).

    ``scenario`` (a :class:`~recognizer.scenario.Scenario` or its name): when given, the
    recording must be of that place (inD/rounD: locationId and lat/lon; openDD: positions
    near the goals). Without it, inD/rounD files are matched to a shipped scenario by
    lat/lon when possible, and openDD files by their name (``trajectories_rdbN_v3``).
    ``detect_parked``: flag vehicle tracks that never move as parked.
    """
    if isinstance(scenario, (str, Path)):
        from recognizer.scenario import load_scenario

        scenario = load_scenario(scenario)
    path = Path(path)
    rid = None if recording_id is None else str(recording_id)
    if not path.exists():
        raise RecordingError(f"{path}: no such file or folder")
    if _is_sqlite(path):
        return read_opendd(path, scenario, recording_id=rid, detect_parked=detect_parked)
    return read_ind(path, scenario, recording_id=rid, detect_parked=detect_parked)


def write_recording(recording: Recording, out_dir: str | Path, *, scenario=None) -> list[Path]:
    """Write ``recording`` in its dataset's format into ``out_dir``; return the written files.

    inD/rounD: the three ``NN_*.csv`` files; openDD: ``trajectories_<scenario>_v3.sqlite``
    created or updated with one table for the take. Files are written atomically.
    """
    if recording.dataset == "opendd":
        return write_opendd(recording, Path(out_dir), scenario)
    return write_ind(recording, Path(out_dir))
