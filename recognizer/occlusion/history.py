"""Observation history: the Frames seen so far, with per-vehicle state lookup by time.

Frames arrive from SUMO (25 Hz) or from recordings (25 Hz inD/rounD, ~30 Hz openDD);
lookups are by time [s], never by frame count. Rows are stored column-wise in growing
numpy buffers; each vehicle keeps the row numbers of its states. Appending a frame
copies its arrays once; per-vehicle bookkeeping is done in batches when a lookup
needs it. With ``max_age`` [s] only the last ``max_age`` seconds are kept (online
use); the first state of each vehicle still in the window is kept regardless.

>>> import numpy as np
>>> from recognizer.frame import Frame
>>> def f(t, x):
...     return Frame(t, np.array(["a"], object), np.array([x]), np.zeros(1), np.zeros(1), np.ones(1),
...                  np.zeros(1), np.full(1, 4.5), np.full(1, 1.8), np.array(["car"], object), np.array([""], object))
>>> h = History()
>>> for k in range(30):
...     h.add(f(k * 0.04, k * 0.4))
>>> round(h.state_at_or_before("a", 1.16 - 1.0).x, 2), h.first_state("a").x
(1.6, 0.0)
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Iterator

import numpy as np

from recognizer.angles import wrap_to_pi
from recognizer.frame import Frame
from recognizer.errors import OgritSimError

_NUM = ("time", "x", "y", "heading", "speed", "acceleration", "length", "width")
_STR = ("cls", "lane")
_OPT = ("lat_acceleration",)  # Frame columns that may be absent (or None): stored as NaN then
_TIME_TOL = 1e-6  # [s] two times this close are the same frame




class HistoryError(OgritSimError, LookupError):
    """A vehicle or time is not in the history, or frames arrive out of order."""


@dataclass(frozen=True)
class VehicleState:
    """One vehicle at one time: centre ``x, y`` [m], ``heading`` [rad], ``speed`` [m/s],
    ``acceleration`` [m/s^2] (signed, longitudinal), box ``length, width`` [m], class, lane id,
    ``lat_acceleration`` [m/s^2] (signed, + = left; NaN when the frame did not give it)."""

    id: str
    time: float
    x: float
    y: float
    heading: float
    speed: float
    acceleration: float
    length: float
    width: float
    cls: str
    lane: str
    lat_acceleration: float = float("nan")

    @property
    def xy(self) -> np.ndarray:
        return np.array([self.x, self.y])


@dataclass(frozen=True)
class Trajectory:
    """States of one vehicle in time order: arrays (n,) ``time`` [s], ``x, y`` [m],
    ``heading`` [rad], ``speed`` [m/s], ``acceleration`` [m/s^2]."""

    id: str
    time: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    speed: np.ndarray
    acceleration: np.ndarray

    def __len__(self) -> int:
        return len(self.time)


class History:
    """Accumulates :class:`Frame` s (times strictly increasing).

    Args:
        max_age: keep only states at most this old [s] relative to the newest frame
            (None: keep everything).
    """

    def __init__(self, max_age: float | None = None):
        if max_age is not None and not max_age > 0:
            raise HistoryError(f"max_age must be positive, got {max_age!r}")
        self.max_age = max_age
        self._cap = 1024
        self._num = {c: np.empty(self._cap) for c in _NUM + _OPT}
        self._str = {c: np.empty(self._cap, dtype=object) for c in _STR}
        self._ids = np.empty(self._cap, dtype=object)
        self._base = 0      # absolute row number of physical row 0
        self._n = 0         # physical rows in use
        self._done = 0      # physical rows already indexed per vehicle
        self._rows: dict[str, list[np.ndarray]] = {}   # vehicle -> chunks of absolute row numbers
        self._first: dict[str, VehicleState] = {}
        self._frames: deque[Frame] = deque()
        self._newest: dict[str, VehicleState] = {}  # states at the newest frame, as asked (immutable)

    # ------------------------------------------------------------------ adding
    def add(self, frame: Frame) -> None:
        """Append one frame (its time must exceed the last one's)."""
        if self._frames and frame.time <= self._frames[-1].time + _TIME_TOL:
            raise HistoryError(f"frame at t={frame.time} s does not follow the last frame at "
                               f"t={self._frames[-1].time} s")
        m = len(frame)
        if self._n + m > self._cap:
            self._grow(self._n + m)
        sl = slice(self._n, self._n + m)
        self._num["time"][sl] = frame.time
        for c in _NUM[1:]:
            self._num[c][sl] = getattr(frame, c)
        for c in _OPT:
            v = getattr(frame, c, None)
            self._num[c][sl] = np.nan if v is None else v
        for c in _STR:
            self._str[c][sl] = getattr(frame, c)
        self._ids[sl] = frame.ids
        self._n += m
        self._frames.append(frame)
        self._newest = {}
        if self.max_age is not None:
            self._prune(frame.time - self.max_age)

    observe = add

    def extend(self, frames) -> None:
        for f in frames:
            self.add(f)

    def _grow(self, need: int) -> None:
        cap = max(need, 2 * self._cap)
        for d in (self._num, self._str):
            for c, a in d.items():
                b = np.empty(cap, dtype=a.dtype)
                b[:self._n] = a[:self._n]
                d[c] = b
        ids = np.empty(cap, dtype=object)
        ids[:self._n] = self._ids[:self._n]
        self._ids = ids
        self._cap = cap

    def _index(self) -> None:
        """Index rows added since the last lookup, one batch per vehicle."""
        if self._done == self._n:
            return
        lo, hi = self._done, self._n
        ids = self._ids[lo:hi]
        uniq, inv = np.unique(ids.astype(str), return_inverse=True)
        order = np.argsort(inv, kind="stable")
        bounds = np.searchsorted(inv[order], np.arange(len(uniq) + 1))
        for k, vid in enumerate(uniq):
            new = order[bounds[k]:bounds[k + 1]] + lo + self._base
            chunks = self._rows.get(vid)
            if chunks is None:
                self._rows[vid] = [new]
            else:
                chunks.append(new)
            if vid not in self._first:
                self._first[vid] = self._state_at_row(int(new[0]))
        self._done = hi

    def _prune(self, oldest: float) -> None:
        while self._frames and self._frames[0].time < oldest - _TIME_TOL:
            self._frames.popleft()
        t = self._num["time"][:self._n]
        drop = int(np.searchsorted(t, oldest - _TIME_TOL))
        if drop < max(256, self._n // 2):  # compact only now and then
            return
        self._index()
        for c in _NUM + _OPT:
            self._num[c][:self._n - drop] = self._num[c][drop:self._n]
        for c in _STR:
            self._str[c][:self._n - drop] = self._str[c][drop:self._n]
        self._ids[:self._n - drop] = self._ids[drop:self._n]
        self._base += drop
        self._n -= drop
        self._done -= drop
        for vid in list(self._rows):
            rows = np.concatenate(self._rows[vid])
            rows = rows[rows >= self._base]
            if len(rows):
                self._rows[vid] = [rows]
            else:
                del self._rows[vid]
                self._first.pop(vid, None)

    # ------------------------------------------------------------------ lookups
    def _state_at_row(self, row: int) -> VehicleState:
        i = row - self._base
        return VehicleState(str(self._ids[i]), *(float(self._num[c][i]) for c in _NUM),
                            *(str(self._str[c][i]) for c in _STR),
                            **{c: float(self._num[c][i]) for c in _OPT})

    def _rows_of(self, vid: str) -> np.ndarray:
        self._index()
        chunks = self._rows.get(vid)
        if chunks is None:
            raise HistoryError(f"vehicle {vid!r} is not in the history")
        rows = chunks[0] if len(chunks) == 1 else np.concatenate(chunks)
        if rows[0] < self._base:
            rows = rows[rows >= self._base]
        chunks[:] = [rows]
        return rows

    def _times(self, rows: np.ndarray) -> np.ndarray:
        return self._num["time"][rows - self._base]

    def __contains__(self, vid: str) -> bool:
        self._index()
        return vid in self._rows

    @property
    def vehicle_ids(self) -> tuple[str, ...]:
        self._index()
        return tuple(self._rows)

    @property
    def latest_time(self) -> float:
        if not self._frames:
            raise HistoryError("the history is empty")
        return self._frames[-1].time

    @property
    def latest_frame(self) -> Frame:
        if not self._frames:
            raise HistoryError("the history is empty")
        return self._frames[-1]

    def frame_at(self, t: float) -> Frame:
        """The frame observed at time ``t`` [s] (the newest one in O(1), others by binary search)."""
        if self._frames and abs(self._frames[-1].time - t) <= _TIME_TOL:
            return self._frames[-1]
        times = np.fromiter((f.time for f in self._frames), float, len(self._frames))
        k = int(np.searchsorted(times, t - _TIME_TOL))
        if k >= len(times) or abs(times[k] - t) > _TIME_TOL:
            raise HistoryError(f"no frame at t={t} s in the history")
        return self._frames[k]

    def frames(self) -> Iterator[Frame]:
        return iter(self._frames)

    def state(self, vid: str, t: float) -> VehicleState:
        """State of ``vid`` at exactly time ``t`` [s] (a frame time); states at the newest frame
        are remembered (queries ask for them many times)."""
        newest = self._frames and abs(self._frames[-1].time - t) <= _TIME_TOL
        if newest:
            hit = self._newest.get(vid)
            if hit is not None:
                return hit
        rows = self._rows_of(vid)
        times = self._times(rows)
        k = int(np.searchsorted(times, t - _TIME_TOL))
        if k >= len(rows) or abs(times[k] - t) > _TIME_TOL:
            raise HistoryError(f"vehicle {vid!r} has no state at t={t} s "
                               f"(observed {times[0]:.3f}..{times[-1]:.3f} s)")
        st = self._state_at_row(int(rows[k]))
        if newest:
            self._newest[vid] = st
        return st

    def state_at_or_before(self, vid: str, t: float) -> VehicleState | None:
        """Latest state of ``vid`` at a time <= ``t`` [s], or None if it was not yet observed."""
        rows = self._rows_of(vid)
        k = int(np.searchsorted(self._times(rows), t + _TIME_TOL, side="right")) - 1
        return None if k < 0 else self._state_at_row(int(rows[k]))

    def heading_at(self, vid: str, t: float) -> float | None:
        """Heading [rad] of ``vid`` at time ``t`` [s], linearly interpolated (the shorter way
        round) between the two states around ``t``; None if ``t`` is outside the kept states.
        Used for changes over a fixed time, whatever the frame rate."""
        rows = self._rows_of(vid)
        times = self._times(rows)
        k = int(np.searchsorted(times, t + _TIME_TOL, side="right")) - 1
        if k < 0 or (k == len(rows) - 1 and t > times[k] + _TIME_TOL):
            return None
        h0 = float(self._num["heading"][rows[k] - self._base])
        if abs(times[k] - t) <= _TIME_TOL:
            return wrap_to_pi(h0)
        h1 = float(self._num["heading"][rows[k + 1] - self._base])
        w = (t - times[k]) / (times[k + 1] - times[k])
        return wrap_to_pi(h0 + w * wrap_to_pi(h1 - h0))

    def first_state(self, vid: str) -> VehicleState:
        """The first state of ``vid`` ever observed (kept even when older than ``max_age``)."""
        self._rows_of(vid)
        return self._first[vid]

    def observed_since(self, vid: str, t: float) -> float:
        """How long [s] ``vid`` had been observed at time ``t``: t - time of its first state."""
        return t - self.first_state(vid).time

    def trajectory(self, vid: str, t0: float = -np.inf, t1: float = np.inf) -> Trajectory:
        """States of ``vid`` with ``t0 <= time <= t1`` [s] (within the kept window)."""
        rows = self._rows_of(vid)
        times = self._times(rows)
        sel = rows[(times >= t0 - _TIME_TOL) & (times <= t1 + _TIME_TOL)] - self._base
        n = self._num
        return Trajectory(vid, n["time"][sel].copy(), n["x"][sel].copy(), n["y"][sel].copy(),
                          n["heading"][sel].copy(), n["speed"][sel].copy(), n["acceleration"][sel].copy())
