"""Per-frame arrays of a replay: every track densified over its life (gaps interpolated), the
recorded rows SUMO lost, and the check that a recording can be replayed at all."""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from ogrit_sim.recordings import Recording, Track
from ogrit_sim.replay.errors import ReplayError
from recognizer.frame import Frame


def dense_tracks(tracks: Sequence[Track]) -> dict[str, np.ndarray]:
    """Every track on every frame of its life (gaps interpolated), sorted by frame."""
    parts: dict[str, list[np.ndarray]] = {k: [] for k in ("frame", "track", "x", "y", "heading", "speed",
                                                          "acceleration", "lat_acceleration", "recorded")}
    for i, t in enumerate(tracks):
        fr = np.arange(t.initial_frame, t.final_frame + 1)
        parts["frame"].append(fr)
        parts["track"].append(np.full(len(fr), i))
        parts["x"].append(np.interp(fr, t.frame, t.x))
        parts["y"].append(np.interp(fr, t.frame, t.y))
        parts["heading"].append(np.interp(fr, t.frame, np.unwrap(t.heading)))
        parts["speed"].append(np.zeros(len(fr)) if t.parked else np.interp(fr, t.frame, t.speed))
        parts["acceleration"].append(np.zeros(len(fr)) if t.parked else np.interp(fr, t.frame, t.lon_acceleration))
        parts["lat_acceleration"].append(np.zeros(len(fr)) if t.parked else np.interp(fr, t.frame, t.lat_acceleration))
        rec = np.zeros(len(fr), bool)
        rec[t.frame - t.initial_frame] = True
        parts["recorded"].append(rec)
    if not tracks:
        return {k: np.zeros(0) for k in parts}
    c = {k: np.concatenate(v) for k, v in parts.items()}
    order = np.argsort(c["frame"], kind="stable")
    return {k: v[order] for k, v in c.items()}


def check_replayable(recording: Recording, duration: float | None) -> None:
    """A recording without tracks, or a duration that is not a positive number of frames, would
    replay 0 steps and report NaN statistics: refuse them instead."""
    where = recording.meta.get("file") or f"recording {recording.recording_id}"
    if not recording.tracks:
        raise ReplayError(f"{where}: recording {recording.recording_id} has no tracks (no data rows): "
                          "nothing to replay")
    if duration is not None:
        if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration > 0):
            raise ReplayError(f"replay duration must be a positive number of seconds, got {duration!r}")
        if int(round(duration * recording.frame_rate)) < 1:
            raise ReplayError(f"replay duration {duration:g} s is shorter than one frame "
                              f"({1 / recording.frame_rate:.4g} s)")


def append_recorded(frame: Frame, tracks: Sequence[Track], dense: dict[str, np.ndarray], rows: list[int]) -> Frame:
    if not rows:
        return frame
    tr = [tracks[dense["track"][r]] for r in rows]
    obj = lambda v: np.array(v, dtype=object)  # noqa: E731
    extra = [obj([str(t.id) for t in tr]), dense["x"][rows], dense["y"][rows],
             np.arctan2(np.sin(dense["heading"][rows]), np.cos(dense["heading"][rows])), dense["speed"][rows],
             dense["acceleration"][rows], np.array([t.length for t in tr]), np.array([t.width for t in tr]),
             obj(["parked" if t.parked else t.cls for t in tr]), obj([""] * len(rows))]
    cols = [frame.ids, frame.x, frame.y, frame.heading, frame.speed, frame.acceleration, frame.length,
            frame.width, frame.cls, frame.lane]
    return Frame(frame.time, *[np.concatenate([a, b]) for a, b in zip(cols, extra)], frame.frame,
                 np.concatenate([frame.lat_acceleration, dense["lat_acceleration"][rows]]))
