"""The in-memory recording: tracks with per-frame arrays, meta data, dataset kind.

One :class:`Recording` serves the three drone formats (inD, rounD, openDD) and the
simulator: readers build it from files, :meth:`Recording.from_frames` builds it from a
stream of :class:`~recognizer.frame.Frame` (SUMO), :meth:`Recording.frames` streams
it back as Frames. Positions are box centres in the scenario frame [m], headings
mathematical [rad] (CCW from +x), velocities and accelerations in the map frame
(``vx, vy`` [m/s], ``ax, ay`` [m/s^2]) and in the vehicle frame (``lon_*``, ``lat_*``).

Classes: a track's ``cls`` is one of ``car, truck_bus, bicycle, pedestrian`` (the
inD names). rounD's truck, bus, trailer and van become ``truck_bus`` and motorcycle
becomes ``car``; openDD's Medium Vehicle, Heavy Vehicle, Bus and Trailer become
``truck_bus`` and Motorcycle ``car``. The original name is kept in ``source_class``
and written back by the writer of the same format.

Parked vehicles: a track with ``parked=True`` is stored with class ``car`` (the
formats have no parked class) and streamed by :meth:`Recording.frames` with class
``parked``. Readers flag a vehicle track as parked when it never moves (speed
<= ``PARKED_SPEED`` and total displacement <= ``PARKED_DISPLACEMENT``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Iterable, Iterator

import numpy as np

from recognizer.frame import Frame

from ogrit_sim.recordings.frames_in import tracks_from_frames
from ogrit_sim.recordings.track import (  # noqa: F401  (the recording model's names)
    CLASS_MAP, DATASETS, OPENDD_FRAME_PERIOD, PARKED_DISPLACEMENT, PARKED_SPEED, TRACK_ARRAYS, TRACK_CLASSES,
    VEHICLE_TRACK_CLASSES, RecordingError, Track, looks_parked)


@dataclass(eq=False)
class Recording:
    """A recording: ``dataset`` kind (``ind``/``round``/``opendd``), ``recording_id``,
    ``frame_rate`` [Hz], ``meta`` (recordingMeta columns for inD/rounD; for openDD the
    take's table name and the UTM origin ``xUtmOrigin, yUtmOrigin`` [m]), ``tracks`` in
    id order and the ``scenario`` name it belongs to (or None)."""

    dataset: str
    recording_id: str
    frame_rate: float
    tracks: list[Track]
    meta: dict[str, Any] = field(default_factory=dict)
    scenario: str | None = None
    _columns: dict[str, np.ndarray] | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        if self.dataset not in DATASETS:
            raise RecordingError(f"recording {self.recording_id}: unknown dataset kind {self.dataset!r}")
        if not self.frame_rate > 0:
            raise RecordingError(f"recording {self.recording_id}: frame rate must be positive, got {self.frame_rate}")
        ids = [t.id for t in self.tracks]
        if len(set(ids)) != len(ids):
            dup = next(i for i in ids if ids.count(i) > 1)
            raise RecordingError(f"recording {self.recording_id}: track id {dup} appears twice")

    # ------------------------------------------------------------------ access
    def track(self, track_id: int) -> Track:
        """The track with id ``track_id``; KeyError if absent."""
        for t in self.tracks:
            if t.id == track_id:
                return t
        raise KeyError(f"recording {self.recording_id}: no track {track_id}")

    @property
    def first_frame(self) -> int:
        return min(t.initial_frame for t in self.tracks) if self.tracks else 0

    @property
    def last_frame(self) -> int:
        return max(t.final_frame for t in self.tracks) if self.tracks else -1

    @property
    def duration(self) -> float:
        """Time from the first to the last frame, plus one frame [s]."""
        return (self.last_frame - self.first_frame + 1) / self.frame_rate if self.tracks else 0.0

    @property
    def n_rows(self) -> int:
        return sum(len(t) for t in self.tracks)

    # ------------------------------------------------------------------ streaming
    def columns(self) -> dict[str, np.ndarray]:
        """All rows of all tracks as columns sorted by (frame, track order); cached."""
        if self._columns is None:
            self._columns = _stack_columns(self.tracks)
        return self._columns

    def frames(self, start: int | None = None, stop: int | None = None) -> Iterator[Frame]:
        """Yield one :class:`Frame` per frame number that has rows, in time order.

        ``start``/``stop`` bound the frame numbers (``start <= frame < stop``).
        ``Frame.time = frame / frame_rate`` [s]; ``Frame.ids`` are the track ids as
        strings; ``speed = |(vx, vy)|``; ``acceleration`` the longitudinal and
        ``lat_acceleration`` the lateral acceleration; ``lane`` is '' (recordings carry no lanes).
        """
        c = self.columns()
        fr = c["frame"]
        if not len(fr):
            return
        lo = 0 if start is None else int(np.searchsorted(fr, start, side="left"))
        hi = len(fr) if stop is None else int(np.searchsorted(fr, stop, side="left"))
        if lo >= hi:
            return
        seg = fr[lo:hi]
        cuts = np.flatnonzero(np.diff(seg)) + 1
        bounds = np.concatenate(([0], cuts, [len(seg)])) + lo
        for a, b in zip(bounds[:-1], bounds[1:]):
            f = int(fr[a])
            yield Frame(f / self.frame_rate, c["ids"][a:b], c["x"][a:b], c["y"][a:b], c["heading"][a:b],
                        c["speed"][a:b], c["acceleration"][a:b], c["length"][a:b], c["width"][a:b],
                        c["cls"][a:b], c["lane"][a:b], f, c["lat_acceleration"][a:b])

    # ------------------------------------------------------------------ building
    @classmethod
    def from_frames(cls, frames: Iterable[Frame], scenario, recording_id: str | int, *,
                    speed_limit: float | None = None, weekday: str = "monday", start_time: int = 0,
                    ortho_px_to_meter: float = 0.1, numbering: str = "auto") -> "Recording":
        """Build a recording from a stream of Frames (e.g. SUMO at step length 1/frame_rate).

        Frame numbers are ``Frame.frame`` when >= 0, else ``round(time * frame_rate)``
        (openDD: ``round(time / OPENDD_FRAME_PERIOD)``); they must increase along the stream.
        ``numbering="auto"`` (default) shifts them so that the first Frame of the stream is
        frame 0, as inD/rounD number frames (a SUMO run's first Frame, after one step, has
        ``Frame.frame`` 1); ``"keep"`` keeps them; ``"count"`` numbers the Frames 0, 1, 2, ...
        in stream order (for a SUMO run at a step length that is not a whole number of ms).
        Track ids are 0, 1, ... in order of first appearance; the original id is kept in
        ``Track.name``. From each row's heading ``h`` [rad], speed ``v`` [m/s] and longitudinal
        acceleration ``a``: ``lon_velocity = v``; ``lat_velocity`` = the component of the
        box-centre velocity (central position differences) perpendicular to ``h``, positive to
        the left (see :func:`~ogrit_sim.recordings.frames_in.lateral_velocity`); ``vx, vy`` the
        rotation of (lon, lat) velocity into the map frame; ``lon_acceleration = a``,
        ``lat_acceleration = v * dh/dt`` (centripetal, positive to the left, from the unwrapped
        heading), and ``ax, ay`` the rotation of (lon, lat) acceleration.
        Rows with class ``parked`` become class-``car`` tracks with ``parked=True`` and
        zero speed. ``weekday``, ``start_time`` [h] and ``ortho_px_to_meter`` [m/px]
        only fill the inD/rounD recordingMeta (simulations have no background image).
        """
        dataset = scenario.dataset
        rate = 1.0 / OPENDD_FRAME_PERIOD if dataset == "opendd" else float(scenario.frame.frame_rate)
        tracks = tracks_from_frames(frames, rate, numbering)
        rid = str(recording_id)
        if dataset == "opendd":
            cx, cy = scenario.frame.map_center_utm
            meta: dict[str, Any] = {"table": rid, "xUtmOrigin": cx, "yUtmOrigin": cy}
        else:
            meta = simulated_meta(scenario, rid, tracks, rate, speed_limit, weekday, start_time,
                                  ortho_px_to_meter)
        return cls(dataset, rid, rate, tracks, meta, scenario.name)


def _stack_columns(tracks: list[Track]) -> dict[str, np.ndarray]:
    n = [len(t) for t in tracks]
    if not tracks:
        z, s = np.zeros(0), np.zeros(0, dtype=object)
        return {"frame": np.zeros(0, np.int64), "ids": s, "x": z, "y": z, "heading": z, "speed": z,
                "acceleration": z, "lat_acceleration": z, "length": z, "width": z, "cls": s, "lane": s}
    frame = np.concatenate([t.frame for t in tracks])
    order = np.argsort(frame, kind="stable")
    rep = lambda vals, dtype=float: np.repeat(np.asarray(vals, dtype=dtype), n)[order]  # noqa: E731
    cat = lambda name: np.concatenate([getattr(t, name) for t in tracks])[order]  # noqa: E731
    speed = np.hypot(cat("vx"), cat("vy"))
    parked_row = rep([t.parked for t in tracks], bool)
    speed[parked_row] = 0.0
    lat_acc = cat("lat_acceleration")
    lat_acc[parked_row] = 0.0
    return {
        "frame": frame[order],
        "ids": rep([str(t.id) for t in tracks], object),
        "x": cat("x"), "y": cat("y"), "heading": cat("heading"), "speed": speed,
        "acceleration": cat("lon_acceleration"), "lat_acceleration": lat_acc,
        "length": rep([t.length for t in tracks]), "width": rep([t.width for t in tracks]),
        "cls": rep(["parked" if t.parked else t.cls for t in tracks], object),
        "lane": np.full(len(frame), "", dtype=object),
    }


def simulated_meta(scenario, rid: str, tracks: list[Track], rate: float, speed_limit: float | None,
                   weekday: str, start_time: int, ortho: float) -> dict[str, Any]:
    """recordingMeta for a recording made by the simulator (inD/rounD columns)."""
    from ogrit_sim.recordings.utm import latlon_to_utm

    lat, lon = scenario.frame.lat_origin, scenario.frame.lon_origin
    if lat is None or lon is None:
        raise RecordingError(f"scenario {scenario.name}: frame.lat_origin/lon_origin needed for {scenario.dataset} meta")
    ux, uy = latlon_to_utm(lat, lon)
    first = min((t.initial_frame for t in tracks), default=0)
    last = max((t.final_frame for t in tracks), default=-1)
    n_veh = sum(t.is_vehicle for t in tracks)
    return {
        "recordingId": int(rid) if rid.isdigit() else rid,
        "locationId": scenario.frame.location_id if scenario.frame.location_id is not None else 0,
        "frameRate": rate,
        "speedLimit": float(scenario.demand.speed_limit if speed_limit is None else speed_limit),
        "weekday": weekday, "startTime": int(start_time),
        "duration": (last + 1) / rate if first >= 0 else (last - first + 1) / rate,
        "numTracks": len(tracks), "numVehicles": n_veh, "numVRUs": len(tracks) - n_veh,
        "latLocation": lat, "lonLocation": lon, "xUtmOrigin": ux, "yUtmOrigin": uy,
        "orthoPxToMeter": ortho,
    }
