"""Turn geometry of a network's lanes: the radius along a path, the speed a turn allows, smooth shapes.

A driver takes a turn at the speed its tightest part allows: ``v = sqrt(a_lat * R_min)`` with
``a_lat`` the lateral acceleration drivers accept (about 3 m/s^2, see ``docs/guide/traffic.md``) and
``R_min`` the smallest radius of the path, measured over a chord of a few metres so that a
vertex does not count as a bend of zero radius. ``tools/author_networks.py`` uses these to
smooth the hand-authored connection shapes (:func:`smooth_path`) and to write every junction
connection's speed into the network sources (:func:`turn_speed`); :class:`ogrit_sim.bridge.Simulation`
rescales those speeds to a driver population's own lateral acceleration (:func:`turn_speeds`).

>>> import numpy as np
>>> t = np.linspace(0.0, np.pi / 2, 400)
>>> quarter = 10.0 * np.column_stack([np.cos(t), np.sin(t)])   # a quarter circle of radius 10 m
>>> round(min_radius(quarter), 1)
10.0
>>> round(turn_speed(quarter, lat_acc=3.0, limit=13.89), 2)    # sqrt(3 * 10)
5.48
"""

from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np

CHORD = 4.0  # [m] the radius at a point is that of the circle through the points CHORD/2 before and after it
SPACING = 0.5  # [m] resampling step of the shapes
SMOOTH_WINDOW = 6.0  # [m] moving-average window of :func:`smooth_path`
MIN_TURN_SPEED = 2.0  # [m/s] a turn is never limited below this (a dead-slow crawl is no driver's choice)
TURN_LAT_ACC = 3.0  # [m/s^2] the lateral acceleration the networks' turn speeds are built for
SPIKE_TURN = math.radians(45.0)  # [rad] a vertex where a connection shape turns by more is a spike


def resample(shape: np.ndarray, spacing: float = SPACING) -> np.ndarray:
    """The polyline ``shape`` (n, 2) [m] resampled at equal arc-length steps of about ``spacing`` [m]
    (both end points kept)."""
    pts = np.asarray(shape, dtype=float)[:, :2]
    seg = np.hypot(*np.diff(pts, axis=0).T)
    keep = np.concatenate([[True], seg > 1e-9])
    pts, s = pts[keep], np.concatenate([[0.0], np.cumsum(seg[seg > 1e-9])])
    if len(pts) < 2:
        return pts
    n = max(int(math.ceil(s[-1] / spacing)), 1)
    u = np.linspace(0.0, s[-1], n + 1)
    return np.column_stack([np.interp(u, s, pts[:, 0]), np.interp(u, s, pts[:, 1])])


def arc_length(shape: np.ndarray) -> np.ndarray:
    """Cumulative arc length [m] at each vertex of ``shape`` (n, 2) [m]."""
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(np.asarray(shape)[:, :2], axis=0).T))])


def radii(shape: np.ndarray, chord: float = CHORD, spacing: float = SPACING) -> tuple[np.ndarray, np.ndarray]:
    """(arc length [m], radius [m]) along ``shape``: at each resampled point, the radius of the circle
    through it and the points ``chord``/2 before and after it (inf on straight parts; points closer
    than ``chord``/2 to an end use the end point)."""
    pts = resample(shape, spacing)
    n = len(pts)
    s = arc_length(pts)
    if n < 3:
        return s, np.full(n, np.inf)
    k = max(1, int(round(chord / 2 / spacing)))
    i = np.arange(n)
    a, b = pts[np.clip(i - k, 0, n - 1)], pts[np.clip(i + k, 0, n - 1)]
    p = pts
    ab, ap, bp = np.hypot(*(b - a).T), np.hypot(*(p - a).T), np.hypot(*(p - b).T)
    cross = np.abs((p[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1]) - (p[:, 1] - a[:, 1]) * (b[:, 0] - a[:, 0]))
    with np.errstate(divide="ignore", invalid="ignore"):
        r = ab * ap * bp / (2.0 * cross)  # circumradius = abc / (4 * area), area = cross / 2
    r[(cross < 1e-9) | (ap < 1e-9) | (bp < 1e-9)] = np.inf
    return s, r


def min_radius(shape: np.ndarray, chord: float = CHORD, *, within: tuple[float, float] | None = None) -> float:
    """The smallest radius [m] along ``shape`` (see :func:`radii`); ``within`` = (start, stop) [m] of
    arc length limits where it is looked for (the chord may reach beyond them)."""
    s, r = radii(shape, chord)
    if within is not None:
        r = r[(s >= within[0] - 1e-9) & (s <= within[1] + 1e-9)]
    return float(r.min()) if len(r) else math.inf


def turn_speed(shape: np.ndarray, *, lat_acc: float, limit: float, chord: float = CHORD,
               within: tuple[float, float] | None = None) -> float:
    """``min(limit, max(MIN_TURN_SPEED, sqrt(lat_acc * R_min)))`` [m/s] for the path ``shape`` [m]."""
    r = min_radius(shape, chord, within=within)
    return float(min(limit, max(MIN_TURN_SPEED, math.sqrt(lat_acc * r)) if math.isfinite(r) else limit))


def max_vertex_turn(shape: np.ndarray) -> float:
    """The largest turn [rad] of the polyline ``shape`` (n, 2) [m] at one of its vertices (0 for a segment)."""
    pts = np.asarray(shape, dtype=float)[:, :2]
    pts = pts[np.concatenate([[True], np.hypot(*np.diff(pts, axis=0).T) > 1e-6])]
    if len(pts) < 3:
        return 0.0
    d = np.diff(pts, axis=0)
    a = np.arctan2(d[:, 1], d[:, 0])
    return float(np.abs((np.diff(a) + np.pi) % (2 * np.pi) - np.pi).max())


def despike(shape: np.ndarray, max_turn: float = SPIKE_TURN) -> np.ndarray:
    """``shape`` (n, 2) [m] without its spikes: while some interior vertex turns the path by more
    than ``max_turn`` [rad], the vertex that turns it most is removed (the end points stay). A smooth
    path sampled every metre or so turns by a few degrees a vertex; the stubs of other lanes that an
    OpenDRIVE import leaves at a shape's ends turn it by 60-180 degrees."""
    pts = np.asarray(shape, dtype=float)[:, :2]
    pts = pts[np.concatenate([[True], np.hypot(*np.diff(pts, axis=0).T) > 1e-6])]
    while len(pts) >= 3:
        d = np.diff(pts, axis=0)
        a = np.arctan2(d[:, 1], d[:, 0])
        turn = np.abs((np.diff(a) + np.pi) % (2 * np.pi) - np.pi)
        i = int(np.argmax(turn))
        if turn[i] <= max_turn:
            break
        pts = np.delete(pts, i + 1, axis=0)
    return pts


def smooth_path(shape: np.ndarray, before: np.ndarray | None = None, after: np.ndarray | None = None, *,
                window: float = SMOOTH_WINDOW, spacing: float = SPACING) -> np.ndarray:
    """``shape`` (n, 2) [m] smoothed by a centred moving average over ``window`` [m] of arc length,
    with its end points kept where they are.

    ``before`` / ``after``: unit directions [-] of the lane that leads in (at the shape's start) and
    out (at its end); the shape is extended straight along them by half a window before averaging,
    so the smoothed path leaves and joins those lanes without a kink. The end points then are
    moved back onto the originals by a correction that fades out linearly along the path.
    """
    pts = resample(shape, spacing)
    if len(pts) < 3:
        return pts
    half = max(1, int(round(window / 2 / spacing)))
    d0 = _unit(before) if before is not None else _unit(pts[1] - pts[0])
    d1 = _unit(after) if after is not None else _unit(pts[-1] - pts[-2])
    steps = np.arange(half, 0, -1)[:, None] * spacing
    ext = np.vstack([pts[0] - steps * d0, pts, pts[-1] + steps[::-1] * d1])
    kernel = np.ones(2 * half + 1) / (2 * half + 1)
    sm = np.column_stack([np.convolve(ext[:, j], kernel, mode="same") for j in range(2)])[half:-half]
    s = arc_length(sm)
    w = s / s[-1] if s[-1] > 0 else np.linspace(0.0, 1.0, len(sm))
    sm += (1.0 - w)[:, None] * (pts[0] - sm[0]) + w[:, None] * (pts[-1] - sm[-1])
    return sm


# --------------------------------------------------------------------------- on a built network

def connection_path(net, conn) -> tuple[np.ndarray, tuple[float, float], float]:
    """The way through a junction of a sumolib connection ``conn`` of ``net`` (read with internal lanes).

    Returns (path (n, 2) [m]: the last ``CHORD`` metres of the incoming lane, the connection's internal
    lanes (two where an internal junction splits it), the first ``CHORD`` metres of the outgoing lane;
    (start, stop) [m] of the internal part along the path; the lowest internal lane speed [m/s]).
    """
    parts, speeds = [], []
    lane = net.getLane(conn.getViaLaneID())
    while lane is not None:
        parts.append(np.asarray(lane.getShape())[:, :2])
        speeds.append(lane.getSpeed())
        nxt = lane.getOutgoing()
        lane = net.getLane(nxt[0].getViaLaneID()) if nxt and nxt[0].getViaLaneID() else None
    inside = np.vstack(parts)
    before = _piece(np.asarray(conn.getFromLane().getShape())[:, :2], CHORD, at_end=True)
    after = _piece(np.asarray(conn.getToLane().getShape())[:, :2], CHORD, at_end=False)
    path = np.vstack([before[:-1], inside, after[1:]])
    s0 = float(arc_length(before)[-1])
    return path, (s0, s0 + float(arc_length(inside)[-1])), min(speeds)


def _piece(shape: np.ndarray, length: float, at_end: bool) -> np.ndarray:
    """The last (``at_end``) or first ``length`` [m] of a polyline [m]."""
    away = shape[::-1] if at_end else shape  # starts at the junction
    acc = arc_length(away)
    if acc[-1] > length:
        k = int(np.searchsorted(acc, length))
        f = (length - acc[k - 1]) / (acc[k] - acc[k - 1])
        away = np.vstack([away[:k], away[k - 1] + f * (away[k] - away[k - 1])])
    return away[::-1] if at_end else away


def internal_lanes(net, conn) -> list[str]:
    """Ids of the internal lanes of connection ``conn`` (the way through the junction, in order)."""
    out, lid = [], conn.getViaLaneID()
    while lid:
        out.append(lid)
        nxt = net.getLane(lid).getOutgoing()
        lid = nxt[0].getViaLaneID() if nxt else ""
    return out


def turn_speeds(net_path: str | Path, lat_acc: float) -> dict[str, float]:
    """Internal lane id -> the speed [m/s] its turn allows at ``lat_acc`` [m/s^2] (at most the speed of
    the lane it comes from): how :class:`ogrit_sim.bridge.Simulation` drives a network built for
    ``TURN_LAT_ACC`` at a driver population's own ``turn_lat_acc``. Cached per file and mtime."""
    p = Path(net_path)
    return dict(_turn_speeds(str(p), p.stat().st_mtime_ns, float(lat_acc)))


@functools.lru_cache(maxsize=32)
def _turn_speeds(path: str, mtime_ns: int, lat_acc: float) -> tuple[tuple[str, float], ...]:
    import sumolib

    net = sumolib.net.readNet(path, withInternal=True)
    out = {}
    for e in net.getEdges(withInternal=False):
        for ln in e.getLanes():
            for c in ln.getOutgoing():
                if c.getViaLaneID():
                    shape, within, _ = connection_path(net, c)
                    v = turn_speed(shape, lat_acc=lat_acc, limit=ln.getSpeed(), within=within)
                    for lid in internal_lanes(net, c):
                        out[lid] = min(out.get(lid, math.inf), v)
    return tuple(sorted(out.items()))


def _unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)[:2]
    n = float(np.hypot(*v))
    return v / n if n > 1e-12 else np.array([1.0, 0.0])


__all__ = ["connection_path", "internal_lanes", "turn_speeds", "CHORD", "MIN_TURN_SPEED", "SMOOTH_WINDOW", "SPACING", "SPIKE_TURN", "TURN_LAT_ACC", "arc_length", "despike", "max_vertex_turn",
           "min_radius", "radii", "resample", "smooth_path", "turn_speed"]
