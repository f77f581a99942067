"""How humanly the traffic drives: the kinematic statistics the features read, each held against a
human reference band (pure numpy; the sources of the bands are in ``docs/guide/traffic.md``).

The statistics are computed the same way on simulated and on recorded tracks (any object with a
track's arrays: ``frame``, ``x``, ``y``, ``heading``, ``lon_velocity``, ``lon_acceleration``, and
``length``, ``width``, ``cls``, ``parked``, e.g. :class:`ogrit_sim.recordings.Track`), so a user's
inD / rounD / openDD files and a SUMO run are compared sample for sample. Only vehicle tracks (class
``car`` / ``truck_bus``, not parked) count. Where a sample lies (in a junction, its offset from
the lane centre) is asked of two callables, so this module knows no map
(:class:`ogrit_sim.traffic.zones.NetworkZones` answers both from a SUMO network).

Definitions (``t = frame / rate`` [s]; derivatives are central differences over the frame times,
no smoothing, so noise in a signal shows in its derivative):

* ``speed`` [m/s]: every sample; ``speed_junction``: the samples in a junction.
* ``lon_acc`` [m/s^2]: longitudinal acceleration of moving samples (speed >= ``MOVING``);
  ``accel``: its positive part above ``ACCEL_MIN``; ``braking``: its samples <= ``-BRAKING_MIN``.
* ``jerk_abs`` [m/s^3]: ``|d lon_acc / dt|`` from one frame to the next (a one-step difference: the
  central one is blind to noise that flips sign every step) while moving.
* ``yaw_rate`` [rad/s]: ``|d heading / dt|`` (unwrapped heading) of moving samples.
* ``lat_acc`` [m/s^2]: ``|speed * yaw rate|`` of moving samples; ``lat_acc_junction``: those in a
  junction; ``lat_acc_curvature``: ``|speed^2 * path curvature|`` of the box centre's path
  ``|x' y'' - y' x''| / |(x', y')|`` (speed >= ``CURVATURE_MIN_SPEED``).
* ``heading_change_1s`` [rad]: ``|heading(t + 1 s) - heading(t)|`` (wrapped) of moving samples.
* A *passage* is a maximal run of one track's samples in a junction; a *turn* is a passage whose
  net heading change is at least ``TURN_MIN_ANGLE``. ``turn_max_lat_acc``: per turn, the maximum
  ``|speed * yaw rate|``; ``turn_peak_speed``: per turn, the maximum speed in the middle half of the
  heading change (from 25 % to 75 % of the turn: the apex).
* Following (every ``FOLLOW_PERIOD``): the nearest vehicle ahead whose centre is within
  ``FOLLOW_LATERAL`` of the follower's axis, heading within ``FOLLOW_ANGLE``, at most
  ``FOLLOW_RANGE`` ahead; ``gap_m`` [m] = bumper-to-bumper distance, ``headway_s`` [s] = gap /
  follower speed, counted while the follower moves and the headway is at most ``FOLLOW_MAX_HEADWAY``.
* Car following proper, from the same pairs: ``following_headway_s`` [s], the headways of *steady*
  following (follower at ``STEADY_MIN_SPEED`` or faster, within ``STEADY_REL_SPEED`` of its leader's
  speed, headway at most ``STEADY_MAX_HEADWAY``: the desired time headway, without free drivers far
  behind); ``standstill_gap_m`` [m], the gaps of a stopped follower behind a stopped leader at most
  ``STANDSTILL_MAX_GAP`` ahead (a queue: the standstill distance).
* Per stop inside the track (as for ``stop_duration``): ``stop_approach_decel`` [m/s^2], the most
  negative longitudinal acceleration in the ``STOP_WINDOW`` before the vehicle stops, when it drove at
  ``STOP_FROM_SPEED`` or faster at the window's start (a stop from speed, not a queue's creep), and
  ``launch_accel`` [m/s^2], the largest in the ``STOP_WINDOW`` after it moves off, when it drives at
  ``STOP_FROM_SPEED`` or faster at the window's end (a window the track does not cover whole counts not).
* ``free_speed`` [m/s], one a track: its highest speed among its moving samples (every ``FOLLOW_PERIOD``)
  outside junctions with no vehicle ahead within ``FREE_HEADWAY`` (or none within ``FOLLOW_RANGE``), for tracks with
  at least ``FREE_MIN_SAMPLES`` such samples: the speed the driver chooses when nothing holds it back, the
  observable side of SUMO's ``speedFactor``. It has no human band (it depends on the place's speed limit),
  so it is one of :data:`CALIBRATION_SAMPLES`, measured for calibration, not in :data:`STAT_NAMES`.
* ``stop_duration`` [s]: runs of speed < ``STOP_SPEED`` lasting at least ``STOP_MIN`` that begin
  and end inside the track (not cut by its start or end); ``stop_share``: per track (at least
  ``STOP_MIN_TRACK`` long) the share of its time spent stopped.
* ``lane_offset_abs`` [m]: distance of moving samples outside junctions from the nearest lane
  centre line of matching direction (every ``FOLLOW_PERIOD``).
* Shares: ``hard_braking`` = share of braking samples at or below ``HARD_BRAKING``;
  ``stopped`` = share of vehicle samples with speed < ``STOP_SPEED``.
* Track gaps: a missing frame inside a track, or a step longer than the speed allows
  (``> max speed * dt + JUMP_TOLERANCE``): a teleport or a jump of the geometry.

>>> import numpy as np
>>> summary(np.arange(101.0))["median"], summary(np.arange(101.0))["p95"]
(50.0, 95.0)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Iterable, Mapping, Sequence

import numpy as np

from recognizer.errors import OgritSimError

MOVING = 1.0  # [m/s] a sample at this speed or more is moving
ACCEL_MIN = 0.1  # [m/s^2]
BRAKING_MIN = 0.5  # [m/s^2] a braking sample decelerates at least this much
HARD_BRAKING = -4.4  # [m/s^2] (the old Krauss ``decel`` of cars was 4.5)
CURVATURE_MIN_SPEED = 2.0  # [m/s]
TURN_MIN_ANGLE = math.radians(45.0)  # [rad]
TURN_MIN_SAMPLES = 5
FOLLOW_PERIOD = 0.2  # [s]
FOLLOW_LATERAL = 1.0  # [m]
FOLLOW_ANGLE = math.radians(30.0)  # [rad]
FOLLOW_RANGE = 80.0  # [m]
FOLLOW_MAX_HEADWAY = 6.0  # [s]
STOP_SPEED = 0.3  # [m/s]
STOP_MIN = 1.0  # [s]
STOP_MIN_TRACK = 5.0  # [s]
STOP_WINDOW = 5.0  # [s] before a stop (its approach) and after it (the launch)
STOP_FROM_SPEED = 5.0  # [m/s] the speed a stop's approach starts from / its launch reaches
STEADY_MIN_SPEED = 5.0  # [m/s]
STEADY_REL_SPEED = 1.0  # [m/s]
STEADY_MAX_HEADWAY = 4.0  # [s]
STANDSTILL_MAX_GAP = 10.0  # [m]
FREE_HEADWAY = 5.0  # [s] a sample with no vehicle ahead this close in time (or none in FOLLOW_RANGE) drives free
FREE_MIN_SAMPLES = 5  # free samples (every FOLLOW_PERIOD) a track needs for its free speed
JUMP_TOLERANCE = 1.0  # [m]
VEHICLE_CLASSES = ("car", "truck_bus")

InJunction = Callable[[np.ndarray, np.ndarray], np.ndarray]
"""``(x, y) [m] -> bool array``: which samples lie in a junction."""
LaneOffset = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]
"""``(x, y [m], heading [rad]) -> array [m]``: distance from the nearest lane centre of matching
direction, NaN where no lane is near."""


@dataclass(frozen=True)
class Band:
    """The human reference band of a statistic: ``quantity`` (``median``, ``p5``, ``p95``, ``p99``,
    or ``share`` for the shares) in ``[low, high]``; ``source`` names the reference (see the docs)."""

    stat: str
    quantity: str
    low: float
    high: float
    unit: str
    source: str

    def holds(self, value: float | None) -> bool | None:
        """Whether ``value`` lies in the band (None when there is no value)."""
        if value is None or not math.isfinite(value):
            return None
        return self.low <= value <= self.high


BANDS: tuple[Band, ...] = (
    Band("lat_acc_junction", "p95", 1.5, 4.0, "m/s^2", "lateral-comfort"),
    Band("turn_max_lat_acc", "median", 1.5, 4.0, "m/s^2", "lateral-comfort"),
    Band("turn_peak_speed", "median", 3.5, 7.0, "m/s", "turn-speed"),
    Band("lat_acc", "p95", 0.5, 4.0, "m/s^2", "lateral-comfort"),
    Band("lat_acc_curvature", "p95", 0.5, 4.0, "m/s^2", "lateral-comfort"),
    Band("jerk_abs", "p95", 0.0, 5.0, "m/s^3", "jerk"),
    Band("braking", "p5", -3.5, -1.5, "m/s^2", "braking"),
    Band("accel", "p95", 1.0, 2.5, "m/s^2", "acceleration"),
    Band("lon_acc", "p95", 0.5, 2.5, "m/s^2", "acceleration"),
    Band("speed", "p95", 8.0, 16.5, "m/s", "speed"),
    Band("speed_junction", "median", 3.0, 11.0, "m/s", "turn-speed"),
    Band("yaw_rate", "p95", 0.1, 0.8, "rad/s", "turn-speed"),
    Band("heading_change_1s", "p95", 0.1, 0.8, "rad", "turn-speed"),
    Band("headway_s", "median", 0.8, 2.5, "s", "headway"),
    Band("gap_m", "median", 2.0, 25.0, "m", "headway"),
    Band("lane_offset_abs", "median", 0.05, 0.5, "m", "lane-keeping"),
    Band("following_headway_s", "median", 0.8, 2.5, "s", "headway"),
    Band("standstill_gap_m", "median", 1.0, 5.0, "m", "standstill"),
    Band("stop_approach_decel", "median", -3.4, -1.0, "m/s^2", "braking"),
    Band("launch_accel", "median", 1.0, 3.0, "m/s^2", "acceleration"),
    Band("stop_duration", "median", 1.0, 20.0, "s", "stops"),
    Band("stop_share", "median", 0.0, 0.4, "-", "stops"),
    Band("hard_braking", "share", 0.0, 0.01, "-", "braking"),
)
"""Every statistic's band (its quantity, limits and source key; ``docs/guide/traffic.md`` cites them)."""

STAT_NAMES: tuple[str, ...] = tuple(b.stat for b in BANDS if b.quantity != "share")
SHARE_NAMES: tuple[str, ...] = ("hard_braking", "stopped")
CALIBRATION_SAMPLES: tuple[str, ...] = ("free_speed",)
"""Samples :func:`measure` takes beside the banded statistics, for calibration (no human band)."""


def band(stat: str) -> Band:
    """The :class:`Band` of statistic or share ``stat`` (:class:`UnknownStatisticError`, a KeyError, when it
    has none)."""
    for b in BANDS:
        if b.stat == stat:
            return b
    raise UnknownStatisticError(f"no human reference band for {stat!r} (bands: {', '.join(b.stat for b in BANDS)})")


class UnknownStatisticError(OgritSimError, KeyError):
    """A statistic that has no band (one line, exit code 2 from the CLI)."""

    def __str__(self) -> str:  # KeyError's own would quote the message
        return str(self.args[0]) if self.args else ""


# --------------------------------------------------------------------------- summaries

def summary(values: np.ndarray) -> dict[str, float | int | None]:
    """``{"median", "p5", "p95", "p99", "n"}`` of the finite ``values`` (None for each when empty)."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if not len(v):
        return {"median": None, "p5": None, "p95": None, "p99": None, "n": 0}
    p5, med, p95, p99 = np.percentile(v, [5, 50, 95, 99])
    return {"median": _r(med), "p5": _r(p5), "p95": _r(p95), "p99": _r(p99), "n": int(len(v))}


def _r(x: float) -> float:
    return round(float(x), 4)


# --------------------------------------------------------------------------- per-track signals

def wrap(a: np.ndarray) -> np.ndarray:
    """Angles [rad] wrapped to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def derivative(t: np.ndarray, values: np.ndarray) -> np.ndarray:
    """d values / dt [unit/s] by central differences over the times ``t`` [s] (first order at the ends)."""
    if len(t) < 2:
        return np.zeros(len(t))
    return np.gradient(np.asarray(values, dtype=float), t)


def step_jerk(frame: np.ndarray, t: np.ndarray, acc: np.ndarray, moving: np.ndarray) -> np.ndarray:
    """``|a[i+1] - a[i]| / (t[i+1] - t[i])`` [m/s^3] over consecutive frames where both samples move."""
    ok = (np.diff(frame) == 1) & moving[1:] & moving[:-1]
    return (np.abs(np.diff(acc)) / np.diff(t))[ok]


def yaw_rate(t: np.ndarray, heading: np.ndarray) -> np.ndarray:
    """Yaw rate [rad/s] of headings [rad] (unwrapped first)."""
    return derivative(t, np.unwrap(heading))


def path_lateral_acceleration(t: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Signed ``speed^2 * curvature`` [m/s^2] of the path (x, y) [m]: ``(x' y'' - y' x'') / |(x', y')|``."""
    dx, dy = derivative(t, x), derivative(t, y)
    ddx, ddy = derivative(t, dx), derivative(t, dy)
    v = np.hypot(dx, dy)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(v > 0, (dx * ddy - dy * ddx) / v, 0.0)


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """``[(start, stop), ...]`` of the maximal runs of True in ``mask`` (stop exclusive)."""
    m = np.concatenate(([False], np.asarray(mask, dtype=bool), [False]))
    edges = np.flatnonzero(np.diff(m.astype(np.int8)))
    return list(zip(edges[::2].tolist(), edges[1::2].tolist()))


def turns(heading: np.ndarray, speed: np.ndarray, lat_acc: np.ndarray, in_junction: np.ndarray,
          moving: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per turn (see the module docstring): (maximum ``|lat_acc|`` [m/s^2], apex peak speed [m/s])."""
    h = np.unwrap(heading)
    max_lat, peak = [], []
    for a, b in runs(in_junction):
        if b - a < TURN_MIN_SAMPLES:
            continue
        total = h[b - 1] - h[a]
        if abs(total) < TURN_MIN_ANGLE or not moving[a:b].any():
            continue
        frac = (h[a:b] - h[a]) / total
        apex = (frac >= 0.25) & (frac <= 0.75)
        max_lat.append(float(np.max(np.abs(lat_acc[a:b][moving[a:b]]))))
        peak.append(float(speed[a:b][apex].max()) if apex.any() else math.nan)
    return np.asarray(max_lat), np.asarray(peak)


def inner_stops(t: np.ndarray, speed: np.ndarray) -> list[tuple[int, int]]:
    """The stops inside the track: ``(start, stop)`` index runs of speed < ``STOP_SPEED`` that begin and
    end inside it (not cut by its start or end) and last at least ``STOP_MIN`` (the last sample's
    period included)."""
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    return [(a, b) for a, b in runs(speed < STOP_SPEED)
            if a > 0 and b < len(t) and t[b - 1] - t[a] + dt >= STOP_MIN]


def stops(t: np.ndarray, speed: np.ndarray) -> tuple[np.ndarray, float]:
    """(durations [s] of the stops inside the track, share of its time stopped)."""
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    durations = [t[b - 1] - t[a] + dt for a, b in inner_stops(t, speed)]
    return np.asarray(durations), float((speed < STOP_SPEED).mean()) if len(t) else math.nan


def stop_windows(t: np.ndarray, speed: np.ndarray, acc: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per stop of :func:`inner_stops`: (the most negative ``acc`` [m/s^2] in the ``STOP_WINDOW``
    before it, the largest in the ``STOP_WINDOW`` after it); a window that reaches past the track's
    start or end, or whose outer end is slower than ``STOP_FROM_SPEED`` (a creep in a queue), gives no
    value."""
    approach, launch = [], []
    for a, b in inner_stops(t, speed):
        if t[a] - t[0] >= STOP_WINDOW:
            w = (t >= t[a] - STOP_WINDOW) & (t < t[a])
            if w.any() and speed[np.argmax(w)] >= STOP_FROM_SPEED:  # (empty across a gap in the frames)
                approach.append(float(acc[w].min()))
        if t[-1] - t[b] >= STOP_WINDOW:
            w = (t >= t[b]) & (t <= t[b] + STOP_WINDOW)
            if w.any() and speed[len(w) - 1 - np.argmax(w[::-1])] >= STOP_FROM_SPEED:
                launch.append(float(acc[w].max()))
    return np.asarray(approach), np.asarray(launch)


def track_gaps(frame: np.ndarray, x: np.ndarray, y: np.ndarray, speed: np.ndarray, rate: float) -> int:
    """Missing frames inside a track plus steps longer than its speed allows (see the module docstring)."""
    if len(frame) < 2:
        return 0
    df = np.diff(frame)
    step = np.hypot(np.diff(x), np.diff(y))
    vmax = np.maximum(np.abs(speed[1:]), np.abs(speed[:-1]))
    jump = (df == 1) & (step > vmax / rate + JUMP_TOLERANCE)
    return int(np.count_nonzero(df > 1) + np.count_nonzero(jump))


def heading_change(frame: np.ndarray, heading: np.ndarray, rate: float, seconds: float = 1.0) -> np.ndarray:
    """``|heading(t + seconds) - heading(t)|`` [rad] where the track has both frames (NaN elsewhere)."""
    k = max(1, int(round(seconds * rate)))
    out = np.full(len(frame), np.nan)
    if len(frame) > k:
        ok = frame[k:] - frame[:-k] == k
        out[:-k][ok] = np.abs(wrap(heading[k:] - heading[:-k]))[ok]
    return out


# --------------------------------------------------------------------------- following

def leaders(frame: np.ndarray, x: np.ndarray, y: np.ndarray, heading: np.ndarray, speed: np.ndarray,
            length: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(bumper-to-bumper gap [m], follower speed [m/s], leader speed [m/s]) of every row that has a vehicle
    ahead (see the module docstring: within ``FOLLOW_LATERAL`` of its axis, heading within
    ``FOLLOW_ANGLE``, at most ``FOLLOW_RANGE`` ahead), the rows grouped by ``frame``; all arrays (n,),
    one row per vehicle and frame."""
    _, gap, v_f, v_l = leader_rows(frame, x, y, heading, speed, length)
    return gap, v_f, v_l


def leader_rows(frame: np.ndarray, x: np.ndarray, y: np.ndarray, heading: np.ndarray, speed: np.ndarray,
                length: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """:func:`leaders` with, first, the index of each follower's row in the given arrays (n,) int."""
    order = np.argsort(frame, kind="stable")
    f = frame[order]
    cuts = np.flatnonzero(np.diff(f)) + 1
    rows, gaps, v_f, v_l = [], [], [], []
    for idx in np.split(order, cuts):
        if len(idx) < 2:
            continue
        px, py, h, v, ln = x[idx], y[idx], heading[idx], speed[idx], length[idx]
        c, s = np.cos(h), np.sin(h)
        dx, dy = px[None, :] - px[:, None], py[None, :] - py[:, None]  # (follower, leader)
        lon = dx * c[:, None] + dy * s[:, None]
        lat = -dx * s[:, None] + dy * c[:, None]
        ok = (lon > 0) & (lon <= FOLLOW_RANGE) & (np.abs(lat) <= FOLLOW_LATERAL) \
            & (np.abs(wrap(h[None, :] - h[:, None])) <= FOLLOW_ANGLE)
        lon = np.where(ok, lon, np.inf)
        j = np.argmin(lon, axis=1)
        i = np.flatnonzero(np.isfinite(lon[np.arange(len(idx)), j]))
        if not len(i):
            continue
        rows.append(idx[i])
        gaps.append(lon[i, j[i]] - (ln[i] + ln[j[i]]) / 2)
        v_f.append(v[i])
        v_l.append(v[j[i]])
    cat = lambda parts: np.concatenate(parts) if parts else np.zeros(0)  # noqa: E731
    return (np.concatenate(rows) if rows else np.zeros(0, int)), cat(gaps), cat(v_f), cat(v_l)


def free_speeds(track: np.ndarray, speed: np.ndarray, outside: np.ndarray, follower: np.ndarray,
                gap: np.ndarray) -> np.ndarray:
    """Per track (in order of first appearance in ``track``), its ``free_speed`` [m/s] (see the module
    docstring): rows (n,) of ``track`` ids, ``speed`` [m/s] and ``outside`` (not in a junction, bool); the
    :func:`leader_rows` ``follower`` indices with their ``gap`` [m]."""
    free = np.asarray(outside, bool) & (speed >= MOVING)
    held = gap < FREE_HEADWAY * speed[follower]
    free[follower[held]] = False
    ids, first, inverse = np.unique(track, return_index=True, return_inverse=True)
    count = np.bincount(inverse[free], minlength=len(ids))
    top = np.full(len(ids), -np.inf)
    np.maximum.at(top, inverse[free], speed[free])
    order = np.argsort(first)
    return top[order][count[order] >= FREE_MIN_SAMPLES]


def following(frame: np.ndarray, track: np.ndarray, x: np.ndarray, y: np.ndarray, heading: np.ndarray,
              speed: np.ndarray, length: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(gaps [m], time headways [s]) of every moving follower at the given rows (:func:`leaders`),
    headways at most ``FOLLOW_MAX_HEADWAY``. ``track`` tells vehicles apart (kept for callers; the
    rows of one frame are distinct vehicles)."""
    gap, v, _ = leaders(frame, x, y, heading, speed, length)
    return _following(gap, v)


def _following(gap: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    moving = v >= MOVING
    gap, v = gap[moving], v[moving]
    hw = gap / v
    keep = (gap > 0) & (hw <= FOLLOW_MAX_HEADWAY)
    return gap[keep], hw[keep]


def car_following(gap: np.ndarray, v_follower: np.ndarray, v_leader: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(steady-following headways [s], standstill gaps [m]) of :func:`leaders`' pairs (see the module docstring)."""
    hw = gap / np.maximum(v_follower, 1e-9)  # (only read where the follower drives STEADY_MIN_SPEED or faster)
    steady = (v_follower >= STEADY_MIN_SPEED) & (np.abs(v_follower - v_leader) <= STEADY_REL_SPEED) \
        & (gap > 0) & (hw <= STEADY_MAX_HEADWAY)
    queued = (v_follower < STOP_SPEED) & (v_leader < STOP_SPEED) & (gap > 0) & (gap <= STANDSTILL_MAX_GAP)
    return hw[steady], gap[queued]


# --------------------------------------------------------------------------- the statistics

@dataclass(frozen=True)
class Measured:
    """The samples behind every statistic (``values[name]`` arrays), the shares and the counts."""

    values: Mapping[str, np.ndarray]
    shares: Mapping[str, float | None]
    track_gaps: int
    vehicles: int
    duration_s: float

    def stats(self) -> dict[str, dict[str, Any]]:
        """``{name: summary(values)}`` in :data:`STAT_NAMES` order."""
        return {name: summary(self.values[name]) for name in STAT_NAMES}


def is_vehicle(track) -> bool:
    """A moving road user the statistics count: class car / truck_bus, not parked, two frames or more."""
    return track.cls in VEHICLE_CLASSES and not track.parked and len(track.frame) >= 2


def measure(tracks: Iterable, rate: float, in_junction: InJunction, lane_offset: LaneOffset) -> Measured:
    """Every statistic's samples from ``tracks`` recorded at ``rate`` [Hz] (see the module docstring)."""
    vals: dict[str, list[np.ndarray]] = {name: [] for name in STAT_NAMES}
    stopped_n = samples_n = gaps = vehicles = 0
    first, last = math.inf, -math.inf
    k_follow = max(1, int(round(FOLLOW_PERIOD * rate)))
    vals.update({name: [] for name in CALIBRATION_SAMPLES})
    rows: dict[str, list[np.ndarray]] = {k: [] for k in ("frame", "track", "x", "y", "heading", "speed", "length",
                                                         "outside")}
    for n, tr in enumerate(tracks):
        if not is_vehicle(tr):
            continue
        vehicles += 1
        fr = np.asarray(tr.frame)
        t = fr / rate
        first, last = min(first, t[0]), max(last, t[-1])
        x, y, h = np.asarray(tr.x, float), np.asarray(tr.y, float), np.asarray(tr.heading, float)
        v = np.abs(np.asarray(tr.lon_velocity, float))
        a = np.asarray(tr.lon_acceleration, float)
        moving = v >= MOVING
        junction = np.asarray(in_junction(x, y), dtype=bool)
        psi = yaw_rate(t, h)
        lat = v * psi
        vals["speed"].append(v)
        vals["speed_junction"].append(v[junction])
        vals["lon_acc"].append(a[moving])
        vals["accel"].append(a[moving & (a > ACCEL_MIN)])
        vals["braking"].append(a[moving & (a <= -BRAKING_MIN)])
        vals["jerk_abs"].append(step_jerk(fr, t, a, moving))
        vals["yaw_rate"].append(np.abs(psi)[moving])
        vals["lat_acc"].append(np.abs(lat)[moving])
        vals["lat_acc_junction"].append(np.abs(lat)[moving & junction])
        vals["lat_acc_curvature"].append(np.abs(path_lateral_acceleration(t, x, y))[v >= CURVATURE_MIN_SPEED])
        vals["heading_change_1s"].append(heading_change(fr, h, rate)[moving])
        tmax, tpeak = turns(h, v, lat, junction, moving)
        vals["turn_max_lat_acc"].append(tmax)
        vals["turn_peak_speed"].append(tpeak)
        durations, share = stops(t, v)
        vals["stop_duration"].append(durations)
        approach, launch = stop_windows(t, v, a)
        vals["stop_approach_decel"].append(approach)
        vals["launch_accel"].append(launch)
        if t[-1] - t[0] >= STOP_MIN_TRACK:
            vals["stop_share"].append(np.array([share]))
        stopped_n += int(np.count_nonzero(v < STOP_SPEED))
        samples_n += len(v)
        gaps += track_gaps(fr, x, y, v, rate)
        sub = (fr % k_follow) == 0
        off = sub & moving & ~junction
        if off.any():
            vals["lane_offset_abs"].append(np.abs(lane_offset(x[off], y[off], h[off])))
        for key, arr in (("frame", fr), ("x", x), ("y", y), ("heading", h), ("speed", v)):
            rows[key].append(arr[sub])
        rows["track"].append(np.full(int(sub.sum()), n))
        rows["outside"].append(~junction[sub])
        rows["length"].append(np.full(int(sub.sum()), float(tr.length)))
    if rows["frame"]:
        cat = {k: np.concatenate(v) for k, v in rows.items()}
        follower, gap, v_f, v_l = leader_rows(cat["frame"], cat["x"], cat["y"], cat["heading"], cat["speed"],
                                              cat["length"])
        vals["free_speed"].append(free_speeds(cat["track"], cat["speed"], cat["outside"], follower, gap))
        gap_m, headway = _following(gap, v_f)
        vals["gap_m"].append(gap_m)
        vals["headway_s"].append(headway)
        steady, standstill = car_following(gap, v_f, v_l)
        vals["following_headway_s"].append(steady)
        vals["standstill_gap_m"].append(standstill)
    values = {name: (np.concatenate(parts) if parts else np.zeros(0)) for name, parts in vals.items()}
    braking = values["braking"]
    shares = {"hard_braking": _r(np.mean(braking <= HARD_BRAKING)) if len(braking) else None,
              "stopped": _r(stopped_n / samples_n) if samples_n else None}
    duration = (last - first + 1.0 / rate) if vehicles else 0.0
    return Measured(values, shares, gaps, vehicles, float(duration))


def combine(parts: Sequence[Measured]) -> Measured:
    """One :class:`Measured` of several recordings (their samples pooled, counts and durations summed;
    the shares weighted by their samples)."""
    if not parts:
        raise ValueError("combine: no measurements")
    values = {name: np.concatenate([m.values[name] for m in parts]) for name in parts[0].values}
    braking = values["braking"]
    stopped = [(m.shares["stopped"], len(m.values["speed"])) for m in parts if m.shares.get("stopped") is not None]
    n = sum(w for _, w in stopped)
    shares = {"hard_braking": _r(np.mean(braking <= HARD_BRAKING)) if len(braking) else None,
              "stopped": _r(sum(v * w for v, w in stopped) / n) if n else None}
    return Measured(values, shares, sum(m.track_gaps for m in parts), sum(m.vehicles for m in parts),
                    float(sum(m.duration_s for m in parts)))


def checks(stats: Mapping[str, Mapping[str, Any]], shares: Mapping[str, Any]) -> list[tuple[Band, float | None, bool | None]]:
    """Every band with the value it is held against and whether it holds (None: no value)."""
    out = []
    for b in BANDS:
        value = shares.get(b.stat) if b.quantity == "share" else stats.get(b.stat, {}).get(b.quantity)
        out.append((b, value, b.holds(value)))
    return out


def bands_json(names: Sequence[str] | None = None) -> dict[str, list[float]]:
    """``{name: [low, high]}`` of every band (or of ``names``), as ``realism.json`` carries them."""
    for n in names or ():
        band(n)  # an unknown name is an error, not left out
    return {b.stat: [b.low, b.high] for b in BANDS if names is None or b.stat in names}


__all__ = ["BANDS", "CALIBRATION_SAMPLES", "Band", "InJunction", "LaneOffset", "Measured", "SHARE_NAMES", "STAT_NAMES", "UnknownStatisticError", "band", "bands_json",
           "car_following", "checks", "combine", "derivative", "following", "leaders", "heading_change", "is_vehicle", "measure", "path_lateral_acceleration",
           "inner_stops", "runs", "step_jerk", "stop_windows", "stops", "summary", "track_gaps", "turns", "wrap", "yaw_rate"]
