"""A scenario's recordings in a user's folder (inD / rounD CSV, openDD SQLite), for ``ogrit-sim realism``.

Looked for in ``DIR/SCENARIO/`` and ``DIR/`` (as :func:`experiments.data.find_recording` does):
inD/rounD every ``NN_tracks.csv`` with its two meta files, openDD every take (table) of
``trajectories_SCENARIO_v3.sqlite``. In ``DIR/`` (a dataset's own folder of every location) the
recordings of other locations are passed over; when none is of the scenario's place, the error
names one that was not (exit code 2).
"""

from __future__ import annotations

import sqlite3
from pathlib import Path
from typing import Iterator

from recognizer.errors import UserError


class NoRecordingsError(UserError):
    """The folder holds no recording of the scenario's place."""


def _ind_prefixes(folder: Path) -> list[str]:
    if not folder.is_dir():
        return []
    out = []
    for p in sorted(folder.glob("*_tracks.csv")):
        prefix = p.name[: -len("_tracks.csv")]
        if all((folder / f"{prefix}_{part}.csv").is_file() for part in ("tracksMeta", "recordingMeta")):
            out.append(prefix)
    return out


def _opendd_takes(path: Path) -> list[str]:
    con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        return [r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table' ORDER BY name")]
    finally:
        con.close()


def _other_place(err: Exception) -> bool:
    """A reader's error that says the recording is of another place (location id, lat/lon, far from the goals)."""
    text = str(err)
    return any(k in text for k in ("locationId", "latLocation", "lonLocation", "from every goal"))


def recordings(folder: str | Path, scenario, limit: int | None = None) -> Iterator:
    """The :class:`ogrit_sim.recordings.Recording` s of ``scenario`` under ``folder`` (at most ``limit``).

    Raises :class:`NoRecordingsError` when there is none; a malformed file raises the reader's
    :class:`~ogrit_sim.recordings.RecordingError` (both one line, exit code 2).
    """
    from ogrit_sim.recordings import RecordingError, read_recording

    folder = Path(folder)
    if not folder.is_dir():
        raise NoRecordingsError(f"--recordings {folder}: no such folder")
    found, other = 0, None
    candidates: list[tuple[Path, str | None, bool]] = []  # (path, recording id / take, strict place)
    if scenario.dataset == "opendd":
        name = f"trajectories_{scenario.name}_v3.sqlite"
        for d, strict in ((folder / scenario.name, True), (folder, False)):
            if (d / name).is_file():
                candidates += [(d / name, take, strict) for take in _opendd_takes(d / name)]
    else:
        for d, strict in ((folder / scenario.name, True), (folder, False)):
            candidates += [(d, prefix, strict) for prefix in _ind_prefixes(d)]
    for path, rid, strict in candidates:
        if limit is not None and found >= limit:
            return
        try:
            rec = read_recording(path, scenario, recording_id=rid)
        except RecordingError as e:
            if strict or not _other_place(e):
                raise
            other = other or e
            continue
        found += 1
        yield rec
    if not found:
        where = f"{folder / scenario.name} or {folder}"
        if other is not None:
            raise NoRecordingsError(f"--recordings {folder}: no recording of {scenario.name}'s place ({other})")
        raise NoRecordingsError(f"--recordings {folder}: no {scenario.dataset} recording of {scenario.name} in {where}")


__all__ = ["NoRecordingsError", "recordings"]
