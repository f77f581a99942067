"""IGP2's maneuvers on a :class:`~recognizer.map.road_map.RoadMap`: FollowLane, Turn, GiveWay and
the lane change, as open-loop paths with target velocities (no other vehicles).

Constants are the OGRIT paper's (point spacing 0.25 m, max speed 10 m/s, min speed
3 m/s, give-way distance 15 m, minimum switch length 10 m) and IGP2's (swerve-back
distance 3 m, give-way slow-down 2 m/s / stand-by 3 m/s, curvature speed
max(MIN_SPEED, MAX_SPEED (1 - 3 |kappa|))).

A :class:`Segment` is a path (k, 2) [m] with per-point target velocity ``v_ref`` and
speed limit ``v_max`` [m/s]. Lane centrelines are resampled every <= 0.25 m once per
lane and cached on the map (``road_map.memo``), with their curvature speed. Curvature
for the target speed is dtheta/ds of the centreline heading averaged over
``CURVATURE_WINDOW`` (SUMO centrelines are polylines; the reference fits a cubic
spline to the OpenDRIVE midline instead), per lane; a lane-change path gets its own.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from recognizer.baselines.igp2.trajectory import unwrap
from recognizer.map import RoadMap

POINT_SPACING = 0.25  # [m]
MAX_SPEED = 10.0  # [m/s]
MIN_SPEED = 3.0  # [m/s]
GIVE_WAY_DISTANCE = 15.0  # [m] the give-way stretch before a junction
SLOW_DOWN_VEL = 2.0  # [m/s] (used by the reference only when it waits for a gap; never here)
STANDBY_VEL = 3.0  # [m/s] give-way target at the junction entry for a non-straight connection
LON_SWERVE_DISTANCE = 3.0  # [m] distance to rejoin the midline from a lateral offset
MIN_SWITCH_LENGTH = 10.0  # [m]
CURVATURE_WINDOW = 2.0  # [m] heading averaging window for the curvature speed


@dataclass(frozen=True, eq=False)
class Segment:
    """One maneuver's path: ``xy`` (k, 2) [m], ``v_ref`` and ``v_max`` (k,) [m/s], its name and lanes."""

    name: str
    xy: np.ndarray
    v_ref: np.ndarray
    v_max: np.ndarray
    lanes: tuple[str, ...]

    @property
    def length(self) -> float:
        return float(np.hypot(*np.diff(self.xy, axis=0).T).sum()) if len(self.xy) > 1 else 0.0

    @property
    def end_speed(self) -> float:
        return float(self.v_ref[-1])

    def duration(self) -> float:
        """Duration [s] at the target velocities (the A* cost of the segment)."""
        if len(self.xy) < 2:
            return 0.0
        ds = np.hypot(*np.diff(self.xy, axis=0).T)
        v = np.minimum(self.v_ref, self.v_max)
        return float((ds / np.maximum(0.5 * (v[1:] + v[:-1]), 0.1)).sum())


# --------------------------------------------------------------------------- lane samples

@dataclass(frozen=True, eq=False)
class LaneSamples:
    """A lane centreline resampled every <= POINT_SPACING: ``s`` (m,) [m], ``xy`` (m, 2) [m],
    unit direction ``tangent`` (m, 2), ``speed`` limit [m/s]."""

    s: np.ndarray
    xy: np.ndarray
    tangent: np.ndarray
    speed: float
    v_curv: np.ndarray  # curvature speed at each sample [m/s]

    @property
    def length(self) -> float:
        return float(self.s[-1])

    def between(self, s0: float, s1: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Sample indices k, points xy and curvature speeds from ``s0`` to ``s1`` [m]: the
        samples strictly inside plus both ends (interpolated; k of an end = its segment)."""
        m = len(self.s)
        s0, s1 = max(0.0, s0), min(self.length, s1)
        if s0 <= 1e-6 and s1 >= self.length - 1e-6:  # the whole lane (the common case)
            return np.arange(m), self.xy, self.v_curv
        a = int(np.searchsorted(self.s, s0 + 1e-6, side="left"))
        if s1 <= s0 + 1e-6:
            k = min(a, m - 1)
            return np.array([k]), self._point(s0, max(a - 1, 0))[None, :], self.v_curv[[k]]
        b = int(np.searchsorted(self.s, s1 - 1e-6, side="right"))
        idx = np.concatenate([[max(a - 1, 0)], np.arange(a, b), [min(b, m - 1)]])
        xy = np.vstack([self._point(s0, max(a - 1, 0)), self.xy[a:b], self._point(s1, max(b - 1, 0))])
        return idx, xy, self.v_curv[idx]

    def _point(self, s: float, k: int) -> np.ndarray:
        """The point at ``s`` [m] on the segment from sample k to k + 1."""
        k = min(k, len(self.s) - 2)
        w = (s - self.s[k]) / max(self.s[k + 1] - self.s[k], 1e-12)
        w = min(max(w, 0.0), 1.0)
        return self.xy[k] + w * (self.xy[k + 1] - self.xy[k])

    def tangent_at(self, s: float) -> np.ndarray:
        k = int(np.clip(np.searchsorted(self.s, s) - 1, 0, len(self.s) - 2))
        return self.tangent[k]


def lane_samples(road_map: RoadMap, lane_id: str) -> LaneSamples:
    """The cached :class:`LaneSamples` of ``lane_id``."""
    cache = road_map.memo("igp2_lane_samples")
    hit = cache.get(lane_id)
    if hit is None:
        lane = road_map.lane(lane_id)
        shape = lane.shape
        seg = np.hypot(*np.diff(shape, axis=0).T)
        keep = np.concatenate([[True], seg > 1e-9])
        shape, cum = shape[keep], np.concatenate([[0.0], np.cumsum(seg[seg > 1e-9])])
        if len(shape) < 2:  # a degenerate lane: a point
            shape, cum = np.vstack([shape[:1], shape[:1] + [1e-3, 0.0]]), np.array([0.0, 1e-3])
        n = max(2, int(np.ceil(cum[-1] / POINT_SPACING)) + 1)
        s = np.linspace(0.0, cum[-1], n)
        xy = np.stack([np.interp(s, cum, shape[:, 0]), np.interp(s, cum, shape[:, 1])], axis=1)
        d = np.diff(xy, axis=0)
        t = d / np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-12)[:, None]
        hit = cache[lane_id] = LaneSamples(s, xy, np.vstack([t, t[-1:]]), float(lane.speed), curvature_speed(xy))
    return hit


# --------------------------------------------------------------------------- target velocities

def curvature_speed(xy: np.ndarray) -> np.ndarray:
    """max(MIN_SPEED, MAX_SPEED (1 - 3 |kappa|)) at each point of a path (k, 2)."""
    k = len(xy)
    if k < 3:
        return np.full(k, MAX_SPEED)
    d = np.diff(xy, axis=0)
    ds = np.hypot(d[:, 0], d[:, 1])
    theta = unwrap(np.arctan2(d[:, 1], d[:, 0]))
    w = max(1, int(round(CURVATURE_WINDOW / POINT_SPACING)))
    if len(theta) > w:
        kern = np.ones(w) / w
        pad = np.concatenate([np.full(w, theta[0]), theta, np.full(w, theta[-1])])
        theta = np.convolve(pad, kern, mode="same")[w:-w]
    dtheta = np.diff(theta)
    kappa = dtheta / np.maximum(0.5 * (ds[1:] + ds[:-1]), 1e-6)
    kappa = np.concatenate([[kappa[0]], kappa, [kappa[-1]]])
    return np.maximum(MIN_SPEED, MAX_SPEED * (1.0 - 3.0 * np.abs(kappa)))


def linear_ramp(xy: np.ndarray, v_start: float, v_end: float) -> np.ndarray:
    """Velocity changing linearly with distance from ``v_start`` to ``v_end`` (IGP2's constant acceleration)."""
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
    if s[-1] <= 0:
        return np.full(len(xy), float(v_end))
    return v_start + s / s[-1] * (v_end - v_start)


# --------------------------------------------------------------------------- paths

def follow_lanes(road_map: RoadMap, lanes: tuple[str, ...], s0: float, s_end: float | None = None,
                 lateral: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Centreline points along ``lanes`` from ``s0`` on the first to ``s_end`` on the last
    (its end when None), the speed limit and the (per-lane cached) curvature speed of each
    point. A ``lateral`` offset [m, + left] at the start decays linearly to 0 over
    LON_SWERVE_DISTANCE (the reference's swerve back to the midline)."""
    parts, limits, vcs, normals = [], [], [], []
    for i, lid in enumerate(lanes):
        ls = lane_samples(road_map, lid)
        a = s0 if i == 0 else 0.0
        b = s_end if (i == len(lanes) - 1 and s_end is not None) else ls.length
        idx, xy, vc = ls.between(a, b)
        if parts and len(xy) and abs(xy[0, 0] - parts[-1][-1, 0]) + abs(xy[0, 1] - parts[-1][-1, 1]) < 1e-3:
            idx, xy, vc = idx[1:], xy[1:], vc[1:]
        if not len(xy):
            continue
        parts.append(xy)
        vcs.append(vc)
        limits.append(np.full(len(xy), ls.speed))
        if lateral:
            normals.append(np.stack([-ls.tangent[idx, 1], ls.tangent[idx, 0]], axis=1))
    xy, vmax, vcurv = np.concatenate(parts), np.concatenate(limits), np.concatenate(vcs)
    if lateral:
        along = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
        fade = np.clip(1.0 - along / LON_SWERVE_DISTANCE, 0.0, 1.0)
        xy = xy + (lateral * fade)[:, None] * np.concatenate(normals)
    return xy, vmax, vcurv


def hermite(p0: np.ndarray, d0: np.ndarray, p1: np.ndarray, d1: np.ndarray) -> np.ndarray:
    """Cubic Hermite curve from ``p0`` (unit direction ``d0``) to ``p1`` (``d1``), tangents
    scaled by the chord length, with floor(chord / POINT_SPACING) + 1 points (IGP2's lane change)."""
    dist = float(np.hypot(*(p1 - p0)))
    n = max(2, int(dist / POINT_SPACING) + 1)
    t = np.linspace(0.0, 1.0, n)[:, None]
    h00, h10, h01, h11 = 2 * t**3 - 3 * t**2 + 1, t**3 - 2 * t**2 + t, -2 * t**3 + 3 * t**2, t**3 - t**2
    return h00 * p0 + h10 * (d0 * dist) + h01 * p1 + h11 * (d1 * dist)


def follow_lane_segment(road_map: RoadMap, lanes: tuple[str, ...], s0: float, s_end: float | None = None,
                        lateral: float = 0.0, name: str = "FollowLane") -> Segment:
    """FollowLane: the centreline with the curvature speed."""
    xy, vmax, vcurv = follow_lanes(road_map, lanes, s0, s_end, lateral)
    return Segment(name, xy, vcurv, vmax, lanes)


def give_way_segment(road_map: RoadMap, lane: str, s0: float, v_start: float, straight: bool,
                     lateral: float = 0.0) -> Segment:
    """GiveWay over the rest of ``lane`` (the stretch before the junction) with no traffic to
    wait for: the curvature speed for a straight connection, else a linear ramp from
    ``v_start`` to STANDBY_VEL (as the reference does when it need not stop)."""
    xy, vmax, vcurv = follow_lanes(road_map, (lane,), s0, None, lateral)
    v = vcurv if straight else linear_ramp(xy, v_start, STANDBY_VEL)
    return Segment("GiveWay", xy, v, vmax, (lane,))


def turn_segment(road_map: RoadMap, via: tuple[str, ...], v_start: float, s0: float = 0.0,
                 lateral: float = 0.0) -> Segment:
    """Turn through the junction lanes ``via``: curvature speed capped by a linear ramp
    from ``v_start`` to MAX_SPEED."""
    xy, vmax, vcurv = follow_lanes(road_map, via, s0, None, lateral)
    v = np.minimum(vcurv, linear_ramp(xy, v_start, MAX_SPEED))
    return Segment("Turn", xy, v, vmax, via)


def lane_change_segment(road_map: RoadMap, from_lane: str, s0: float, to_lane: str, length: float,
                        start_xy: np.ndarray | None = None, name: str = "ChangeLane") -> tuple[Segment, float]:
    """Lane change from ``s0`` on ``from_lane`` to ``to_lane`` over ``length`` [m]
    (cubic Hermite curve). Returns the segment and the end position s on ``to_lane``."""
    src, dst = lane_samples(road_map, from_lane), lane_samples(road_map, to_lane)
    p0 = road_map.point_at(from_lane, s0) if start_xy is None else start_xy
    p0 = np.asarray(p0, dtype=float)
    s_dst = float(road_map.project(to_lane, p0)[0]) + length
    s_dst = min(s_dst, dst.length)
    p1 = np.asarray(road_map.point_at(to_lane, s_dst))
    xy = hermite(p0, src.tangent_at(s0), p1, dst.tangent_at(s_dst))
    vmax = np.full(len(xy), min(src.speed, dst.speed))
    return Segment(name, xy, curvature_speed(xy), vmax, (from_lane, to_lane)), s_dst


__all__ = ["Segment", "LaneSamples", "lane_samples", "curvature_speed", "linear_ramp", "follow_lanes", "hermite",
           "follow_lane_segment", "give_way_segment", "turn_segment", "lane_change_segment", "POINT_SPACING",
           "MAX_SPEED", "MIN_SPEED", "GIVE_WAY_DISTANCE", "STANDBY_VEL", "MIN_SWITCH_LENGTH", "LON_SWERVE_DISTANCE"]
