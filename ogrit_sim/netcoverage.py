"""Lane-by-lane comparison of our networks with the reference maps (used by
``benchmarks/network_fidelity.py`` and the tests).

:func:`lane_coverage` asks, for every car lane of the reference near the goals, how far
its samples lie from our lanes (a road the reference has and we lack shows as a lane whose
95th percentile is metres, not centimetres). :func:`entry_routes` checks that every lane
entering the goals' circle in the reference reaches, in our net, every scenario goal the
reference lets it reach without turning around.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ogrit_sim.netbuild import (lane_crossings, lane_lines, lanes_near, reachable_lanes, sample_lines,
                                turnaround_links)



@dataclass(frozen=True)
class LaneCoverage:
    """How well one reference lane is covered by ours: 95th percentile and largest distance [m]
    of its samples within the radius, and the worst sample (x, y) [m]."""

    lane: str
    internal: bool
    p95: float
    worst: float
    at: tuple[float, float]
    samples: int


def forward_shape(shape: np.ndarray) -> np.ndarray:
    """A normal lane's shape from where it stops doubling back: the vertices that lie ahead (along
    the lane's start-to-end direction) of a later vertex are dropped. RoadRunner exports start
    some roads with such a stub (rdb1's road 35 runs 3.5 m the wrong way before it turns)."""
    chord = shape[-1] - shape[0]
    if len(shape) < 3 or not np.any(chord):
        return shape
    along = (shape - shape[0]) @ chord / np.hypot(*chord)
    keep = along <= np.minimum.accumulate(along[::-1])[::-1] + 1e-9
    out = shape[keep]
    return out if len(out) >= 2 else shape


def lane_coverage(ref_net: Path, our_net: Path, centre, radius: float = 60.0,
                  step: float = 0.5) -> list[LaneCoverage]:
    """Per reference car lane within ``radius`` [m] of ``centre``: its distances to our car lanes.

    Left out: the reference's turnaround links (netconvert's own at dead ends, RoadRunner's
    loops at the map's edge; our networks have none by design) and internal lanes whose shape
    is detached from their lanes (see :func:`ogrit_sim.netbuild.lane_lines`).
    """
    import shapely
    import sumolib

    net = sumolib.net.readNet(str(ref_net), withInternal=True)
    turn_vias = {c.getViaLaneID() for e in net.getEdges(withInternal=False) for ln in e.getLanes()
                 for c in ln.getOutgoing() if (ln.getID(), c.getToLane().getID()) in turnaround_links(net)}
    ref = [(lid, (s if internal else forward_shape(s)), internal) for lid, s, internal in lane_lines(ref_net)
           if lid not in turn_vias]
    ours = shapely.STRtree([shapely.LineString(s) for _, s, _ in lane_lines(our_net)])
    pts, idx = sample_lines([s for _, s, _ in ref], step)
    near = np.hypot(*(pts - np.asarray(centre, float)).T) <= radius
    pts, idx = pts[near], idx[near]
    _, d = ours.query_nearest(shapely.points(pts), return_distance=True, all_matches=False)
    out = []
    for i in np.unique(idx):
        di, pi = d[idx == i], pts[idx == i]
        k = int(np.argmax(di))
        out.append(LaneCoverage(ref[i][0], ref[i][2], float(np.percentile(di, 95)), float(di[k]),
                                (float(pi[k, 0]), float(pi[k, 1])), int(di.size)))
    return out


def entry_points(net_path: Path, centre, radius: float) -> list[tuple[float, float]]:
    """Where car lanes of a net cross the circle of ``radius`` [m] around ``centre`` inbound."""
    c = np.asarray(centre, dtype=float)
    return [tuple(c + radius * np.array([math.cos(a), math.sin(a)])) for a, inbound
            in lane_crossings(net_path, c, radius) if inbound]


def _reach(net, xy, skip, max_dist: float) -> set[str]:
    out: set[str] = set()
    for lid in lanes_near(net, xy, max_dist):
        out |= reachable_lanes(net, lid, skip)
    return out


def entry_routes(ref_net: Path, our_net: Path, centre, radius: float, goals: np.ndarray,
                 max_dist: float = 2.0) -> tuple[int, list[tuple[tuple[float, float], tuple[float, float]]]]:
    """Check the reference's entry lanes (inbound crossings of the circle of ``radius`` [m]).

    For each entry point and each goal (n, 2) [m] the reference reaches from it without a
    turnaround link, our net must reach the goal too (without turnarounds). Returns (number of
    such entry-goal pairs, the pairs our net does not route).
    """
    import sumolib

    nets = [sumolib.net.readNet(str(p), withInternal=True) for p in (ref_net, our_net)]
    skips = [turnaround_links(n) for n in nets]
    required, missing = 0, []
    for start in entry_points(ref_net, centre, radius):
        reach = [_reach(n, start, s, max_dist) for n, s in zip(nets, skips)]
        for g in np.asarray(goals, dtype=float):
            in_ref, in_ours = (bool(r & set(lanes_near(n, g, max_dist))) for r, n in zip(reach, nets))
            if in_ref:
                required += 1
                if not in_ours:
                    missing.append(((round(float(start[0]), 1), round(float(start[1]), 1)), (float(g[0]), float(g[1]))))
    return required, missing
