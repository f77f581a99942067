"""Frames -> tracks: the vectorised half of :meth:`Recording.from_frames`."""

from __future__ import annotations

from typing import Iterable

import numpy as np

from ogrit_sim.recordings.track import TRACK_CLASSES, RecordingError, Track
from recognizer.frame import Frame

_FIELDS = ("x", "y", "heading", "speed", "acceleration", "length", "width")
NUMBERINGS = ("auto", "keep", "count")


def _collect(frames: Iterable[Frame], rate: float, numbering: str) -> dict[str, np.ndarray]:
    if numbering not in NUMBERINGS:
        raise RecordingError(f"numbering must be one of {', '.join(NUMBERINGS)}, got {numbering!r}")
    parts: dict[str, list[np.ndarray]] = {k: [] for k in ("frame", "ids", "cls", *_FIELDS)}
    prev = first = None
    for k, fr in enumerate(frames):
        if numbering == "count":
            num = k
        else:
            num = fr.frame if fr.frame >= 0 else int(round(fr.time * rate))
            if prev is not None and num <= prev:
                raise RecordingError(
                    f"frame stream: the Frame at t={fr.time:.4f} s has frame number {num}, not after {prev}; "
                    f"frames must be numbered 1/{rate:g} s apart (SUMO counts time in whole ms: a step "
                    f"length that is not, e.g. 1/29.97 s, repeats numbers) - or pass numbering='count'")
            prev = num
            first = num if first is None else first
            if numbering == "auto":
                num -= first
        n = len(fr)
        if not n:
            continue
        parts["frame"].append(np.full(n, num, dtype=np.int64))
        parts["ids"].append(np.asarray(fr.ids, dtype=object))
        parts["cls"].append(np.asarray(fr.cls, dtype=object))
        for key in _FIELDS:
            parts[key].append(np.asarray(getattr(fr, key), dtype=float))
    if not parts["frame"]:
        return {}
    return {key: np.concatenate(v) for key, v in parts.items()}


MAX_TRACK_SPEED = 60.0
"""[m/s] a vehicle's rows whose step between frames is faster than this start a new track (a teleport)."""


def _derivative(frame: np.ndarray, values: np.ndarray, rate: float) -> np.ndarray:
    """d(values)/dt per frame time ``frame / rate`` [s]: central differences inside, second-order
    one-sided at the ends (first order for two frames); zeros for a single frame."""
    if len(frame) < 2:
        return np.zeros(len(frame))
    return np.gradient(values, frame / rate, edge_order=2 if len(frame) > 2 else 1)


def lateral_velocity(frame: np.ndarray, x: np.ndarray, y: np.ndarray, heading: np.ndarray,
                     rate: float) -> np.ndarray:
    """Lateral velocity [m/s] in the vehicle frame: the component of the box-centre velocity
    (position differences over the frame times) perpendicular to the heading, positive to the
    left (``-sin h * dx/dt + cos h * dy/dt``). Non-zero in lane changes and, for SUMO whose
    vehicles turn about the front bumper, in turns (about ``-yaw rate * length / 2``)."""
    return -np.sin(heading) * _derivative(frame, x, rate) + np.cos(heading) * _derivative(frame, y, rate)


def tracks_from_frames(frames: Iterable[Frame], rate: float, numbering: str = "auto") -> list[Track]:
    """Group the rows of a Frame stream into tracks (see :meth:`Recording.from_frames`).

    ``rate`` [Hz] converts ``Frame.time`` to a frame number when ``Frame.frame`` is -1.
    ``numbering``: ``"auto"`` shifts those numbers so that the stream's first Frame is frame 0
    (as the datasets number frames); ``"keep"`` keeps them; ``"count"`` numbers the Frames
    0, 1, 2, ... in stream order. A vehicle whose position jumps faster than ``MAX_TRACK_SPEED``
    between two of its rows (a SUMO teleport) continues as a new track.
    """
    c = _collect(frames, rate, numbering)
    if not c:
        return []
    ids = c["ids"].astype(str)
    uniq, first, inv = np.unique(ids, return_index=True, return_inverse=True)
    rank = np.empty(len(uniq), dtype=np.int64)
    rank[np.argsort(first, kind="stable")] = np.arange(len(uniq))
    code = rank[inv]
    order = np.lexsort((c["frame"], code))
    code, fnum = code[order], c["frame"][order]
    dup = np.flatnonzero((np.diff(code) == 0) & (np.diff(fnum) == 0))
    if len(dup):
        i = order[dup[0]]
        raise RecordingError(f"vehicle {ids[i]!r} appears twice in frame {c['frame'][i]}")
    # a vehicle's rows split where it jumps (SUMO teleported it, or it left the recorded area and came
    # back elsewhere): position differences across a jump are no velocity, and a drone track never jumps;
    # the later pieces are named NAME~2, NAME~3, ...
    x, y = c["x"][order], c["y"][order]
    step = np.hypot(np.diff(x), np.diff(y)) / np.maximum(np.diff(fnum), 1) * rate
    jump = (np.diff(code) == 0) & (step > MAX_TRACK_SPEED)
    starts = np.concatenate(([0], np.flatnonzero((np.diff(code) != 0) | jump) + 1, [len(code)]))
    tracks, piece = [], {}
    for tid, (a, b) in enumerate(zip(starts[:-1], starts[1:])):
        rows = order[a:b]
        name = str(ids[rows[0]])
        k = piece[name] = piece.get(name, 0) + 1
        tracks.append(_track(tid, name if k == 1 else f"{name}~{k}", fnum[a:b],
                             {key: c[key][rows] for key in ("cls", *_FIELDS)}, rate))
    return tracks


def _track(tid: int, name: str, frame: np.ndarray, r: dict[str, np.ndarray], rate: float) -> Track:
    cls = str(r["cls"][0])
    parked = cls == "parked"
    if parked:
        cls = "car"
    if cls not in TRACK_CLASSES:
        raise RecordingError(f"vehicle {name!r}: unknown class {cls!r} (known: parked, {', '.join(TRACK_CLASSES)})")
    h = r["heading"]
    v = np.zeros(len(h)) if parked else r["speed"]
    a_lon = np.zeros(len(h)) if parked else np.nan_to_num(r["acceleration"])
    a_lat = v * _derivative(frame, np.unwrap(h), rate)
    v_lat = np.zeros(len(h)) if parked else lateral_velocity(frame, r["x"], r["y"], h, rate)
    c, s = np.cos(h), np.sin(h)
    return Track(
        id=tid, cls=cls, width=float(np.median(r["width"])), length=float(np.median(r["length"])),
        frame=frame, x=r["x"], y=r["y"], heading=h, vx=v * c - v_lat * s, vy=v * s + v_lat * c,
        ax=a_lon * c - a_lat * s, ay=a_lon * s + a_lat * c,
        lon_velocity=v, lat_velocity=v_lat, lon_acceleration=a_lon, lat_acceleration=a_lat,
        parked=parked, source_class="", name=name,
    )
