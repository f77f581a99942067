"""Hand-made heckstrasse traffic for the experiments tests: three cars driven along the
centrelines of generated goal paths (no lane or edge id is hard-coded), a parked car and
a pedestrian."""

import numpy as np

from recognizer.scenario import load_scenario
from recognizer.frame import Frame
from recognizer.goals.generation import generate_goals
from recognizer.map.road_map import RoadMap

DT = 0.04  # [s]
SPEED = 10.0  # [m/s]


def heck_map():
    sc = load_scenario("heckstrasse")
    return sc, RoadMap.from_scenario(sc)


def _route(m, sc, start, scenario_goal):
    """Centreline points from ``start`` along the generated goal matched to ``scenario_goal``, past it."""
    lane = m.nearest_lanes(np.array([start]), None)[0][0]
    s0, _, h = m.project(lane, start)
    goal = next(g for g in generate_goals(m, *start, h, scenario=sc) if g.scenario_goal == scenario_goal)
    sections = [m.lane(l).section for l in goal.lane_path]
    assert len(set(sections)) == len(sections), "route with a lane change: pick another start"
    first = m.lane(goal.lane_path[0]).shape
    ahead = [p for p in first if m.project(goal.lane_path[0], tuple(p))[0] > s0 + 0.5]
    pts = [np.asarray(start)] + ahead
    for lid in goal.lane_path[1:] + (goal.exit_lane,):
        pts += list(m.lane(lid).shape)
    return np.array(pts, dtype=float)


def _resample(poly, step):
    seg = np.hypot(*np.diff(poly, axis=0).T)
    keep = np.concatenate([[True], seg > 1e-6])
    poly = poly[keep]
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(poly, axis=0).T))])
    q = np.arange(0.0, s[-1], step)
    xy = np.column_stack([np.interp(q, s, poly[:, 0]), np.interp(q, s, poly[:, 1])])
    d = np.gradient(xy, axis=0)
    return xy, np.arctan2(d[:, 1], d[:, 0])


def traffic(heck):
    sc, m = heck
    spec = {"A": ((9.5, -6.2), 1, 0.0), "B": ((67.28, -12.94), 0, 1.0), "C": ((82.04, -54.101), 0, 2.0)}
    tracks = {}
    for vid, (start, goal, t0) in spec.items():
        xy, h = _resample(_route(m, sc, start, goal), SPEED * DT)
        tracks[vid] = (int(round(t0 / DT)) + 1, xy, h)
    n_frames = max(k0 + len(xy) for k0, xy, _ in tracks.values())
    frames = []
    for k in range(1, n_frames):
        rows = [("parked", 30.0, -12.0, 0.0, "parked"), ("walker", 40.0, -5.0, 1.0, "pedestrian")]
        for vid, (k0, xy, h) in tracks.items():
            if k0 <= k < k0 + len(xy):
                rows.append((vid, xy[k - k0, 0], xy[k - k0, 1], h[k - k0], "car"))
        ids, x, y, hd, cls = zip(*rows)
        n = len(rows)
        frames.append(Frame(round(k * DT, 6), np.array(ids, object), np.array(x), np.array(y), np.array(hd),
                            np.full(n, SPEED), np.zeros(n), np.full(n, 4.5), np.full(n, 1.8),
                            np.array(cls, object), np.array([""] * n, object), frame=k))
    return frames
