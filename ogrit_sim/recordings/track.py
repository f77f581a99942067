"""One road user's track in a recording (:class:`Track`), the classes and constants of the
recording model, and :class:`RecordingError`.

The bottom of :mod:`ogrit_sim.recordings`: :mod:`~ogrit_sim.recordings.model` (the
:class:`~ogrit_sim.recordings.model.Recording`) and :mod:`~ogrit_sim.recordings.frames_in`
(Frames to tracks) both build on it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np
from recognizer.errors import OgritSimError

MAX_GOAL_DISTANCE = 300.0  # [m] a recording whose median position is farther than this from every goal is the wrong place
_PLACE_SAMPLE = 100_000  # rows looked at for the median (evenly spaced)


def far_from_goals(x: np.ndarray, y: np.ndarray, goals: np.ndarray) -> tuple[int, float] | None:
    """(index of the first far row, its distance [m]) when the median distance of the positions ``x, y``
    [m] (shape (N,)) to the nearest of ``goals`` (shape (G, 2)) exceeds :data:`MAX_GOAL_DISTANCE`: a
    recording of another place or in another frame; None otherwise. Single rows may lie far out on a long
    arm (rdb2 and rdb7 reach 400-600 m from their goals), so the test is on the median."""
    if not len(x) or not len(goals):
        return None
    idx = np.linspace(0, len(x) - 1, min(len(x), _PLACE_SAMPLE)).astype(np.int64)
    dist = np.min(np.hypot(x[idx, None] - goals[None, :, 0], y[idx, None] - goals[None, :, 1]), axis=1)
    if np.median(dist) <= MAX_GOAL_DISTANCE:
        return None
    k = int(np.flatnonzero(dist > MAX_GOAL_DISTANCE)[0])
    return int(idx[k]), float(dist[k])


TRACK_CLASSES = ("car", "truck_bus", "bicycle", "pedestrian")
VEHICLE_TRACK_CLASSES = ("car", "truck_bus")
CLASS_MAP: dict[str, str] = {
    # inD / rounD (lower case)
    "car": "car", "truck_bus": "truck_bus", "truck": "truck_bus", "bus": "truck_bus",
    "trailer": "truck_bus", "van": "truck_bus", "motorcycle": "car", "bicycle": "bicycle",
    "pedestrian": "pedestrian",
    # openDD
    "Car": "car", "Medium Vehicle": "truck_bus", "Heavy Vehicle": "truck_bus", "Bus": "truck_bus",
    "Trailer": "truck_bus", "Motorcycle": "car", "Bicycle": "bicycle", "Pedestrian": "pedestrian",
}
DATASETS = ("ind", "round", "opendd")
PARKED_SPEED = 0.1  # [m/s]
PARKED_DISPLACEMENT = 0.5  # [m]
OPENDD_FRAME_PERIOD = 0.033366  # [s] frame = round(TIMESTAMP / period), as the OGRIT authors do

TRACK_ARRAYS = ("frame", "x", "y", "heading", "vx", "vy", "ax", "ay",
                "lon_velocity", "lat_velocity", "lon_acceleration", "lat_acceleration")


SAFE_ID = re.compile(r"[A-Za-z0-9_-]{1,64}")


class RecordingError(OgritSimError, ValueError):
    """A recording file is malformed or does not belong to the scenario (names file and row)."""


def check_recording_id(rid: str, what: str = "recording id") -> str:
    """``rid`` if it is a safe file-name part (``[A-Za-z0-9_-]{1,64}``), else RecordingError."""
    if not isinstance(rid, str) or not SAFE_ID.fullmatch(rid):
        raise RecordingError(f"{what} {rid!r} is not a safe name: use 1 to 64 of A-Z a-z 0-9 _ -")
    return rid


@dataclass(eq=False)
class Track:
    """One road user's trajectory: per-frame arrays of equal length, frames strictly increasing.

    ``frame`` int64; ``x, y`` box centre [m]; ``heading`` [rad]; ``vx, vy`` [m/s];
    ``ax, ay`` [m/s^2]; ``lon_velocity, lat_velocity`` [m/s];
    ``lon_acceleration, lat_acceleration`` [m/s^2]. ``width, length`` [m].
    """

    id: int
    cls: str
    width: float
    length: float
    frame: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    ax: np.ndarray
    ay: np.ndarray
    lon_velocity: np.ndarray
    lat_velocity: np.ndarray
    lon_acceleration: np.ndarray
    lat_acceleration: np.ndarray
    parked: bool = False
    source_class: str = ""
    name: str = ""  # the id the track had where it came from (e.g. the SUMO vehicle id)
    trailer_id: int | None = None  # openDD TRAILER_ID (the track towing/towed by this one)

    def __post_init__(self) -> None:
        if self.cls not in TRACK_CLASSES:
            raise RecordingError(f"track {self.id}: unknown class {self.cls!r} (known: {', '.join(TRACK_CLASSES)})")
        self.frame = np.asarray(self.frame, dtype=np.int64)
        n = len(self.frame)
        for name in TRACK_ARRAYS[1:]:
            a = np.asarray(getattr(self, name), dtype=float)
            if a.shape != (n,):
                raise RecordingError(f"track {self.id}: {name} has shape {a.shape}, frame has ({n},)")
            setattr(self, name, a)
        if n == 0:
            raise RecordingError(f"track {self.id}: no frames")
        if n > 1 and np.any(np.diff(self.frame) <= 0):
            i = int(np.flatnonzero(np.diff(self.frame) <= 0)[0]) + 1
            raise RecordingError(f"track {self.id}: frame {self.frame[i]} at index {i} does not increase "
                                 f"(previous {self.frame[i - 1]})")

    def __len__(self) -> int:
        return len(self.frame)

    @property
    def speed(self) -> np.ndarray:
        """Speed [m/s]: norm of (vx, vy)."""
        return np.hypot(self.vx, self.vy)

    @property
    def initial_frame(self) -> int:
        return int(self.frame[0])

    @property
    def final_frame(self) -> int:
        return int(self.frame[-1])

    @property
    def is_vehicle(self) -> bool:
        return self.cls in VEHICLE_TRACK_CLASSES


def looks_parked(cls: str, x: np.ndarray, y: np.ndarray, vx: np.ndarray, vy: np.ndarray) -> bool:
    """True for a vehicle track that never moves (see module docstring)."""
    if cls not in VEHICLE_TRACK_CLASSES:
        return False
    moved = np.hypot(x - x[0], y - y[0]).max()
    return bool(np.hypot(vx, vy).max() <= PARKED_SPEED and moved <= PARKED_DISPLACEMENT)
