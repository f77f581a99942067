"""Comparing two networks lane by lane (used by ``benchmarks/network_fidelity.py`` and the tests).

:func:`fidelity` gives the median / 95th percentile distance between the car lanes of a
reference net and ours, both ways; :func:`lane_coverage` asks, for every car lane of the
reference near the goals, how far its samples lie from our lanes (a road the reference has
and we lack shows as a lane whose 95th percentile is metres, not centimetres);
:func:`lane_crossings` / :func:`unmatched_crossings` compare the lanes per arm.
"""

from __future__ import annotations

from recognizer.map import read_net  # noqa: E402

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ogrit_sim.networks.topology import lanes_near, reachable_lanes, turnaround_links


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


def drop_reversals(shape: np.ndarray, max_turn: float = math.radians(120.0)) -> np.ndarray:
    """A polyline (n, 2) [m] without its reversals: where it turns by more than ``max_turn`` [rad]
    at a vertex, the stub is removed (the first / last vertex when the reversal is at the second /
    last-but-one vertex, else the vertex itself), until none is left. Imported RoadRunner roads
    and joins of a road to a connection shape leave such stubs; vehicles would run them backwards."""
    pts = np.asarray(shape, dtype=float)[:, :2]
    keep = np.concatenate([[True], np.hypot(*np.diff(pts, axis=0).T) > 1e-6])
    pts = pts[keep]
    while len(pts) >= 3:
        d = np.diff(pts, axis=0)
        a = np.arctan2(d[:, 1], d[:, 0])
        turn = np.abs((np.diff(a) + np.pi) % (2 * np.pi) - np.pi)
        bad = np.flatnonzero(turn > max_turn)
        if not bad.size:
            break
        i = int(bad[0]) + 1  # the vertex where it turns back
        drop = 0 if i == 1 else (len(pts) - 1 if i == len(pts) - 2 else i)
        pts = np.delete(pts, drop, axis=0)
    return pts


def lane_coverage(ref_net: Path, our_net: Path, centre, radius: float = 60.0,
                  step: float = 0.5) -> list[LaneCoverage]:
    """Per reference car lane within ``radius`` [m] of ``centre``: its distances to our car lanes.

    Left out: the reference's turnaround links (netconvert's own at dead ends, RoadRunner's
    loops at the map's edge; our networks have none by design) and internal lanes whose shape
    is detached from their lanes (see :func:`lane_lines`).
    """
    import shapely
    net = read_net(ref_net, internal=True)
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


# --------------------------------------------------------------------------- fidelity

def lane_lines(net_path: Path, *, internal: bool = True,
               max_gap: float = 1.0) -> list[tuple[str, np.ndarray, bool]]:
    """Centrelines of the lanes that passenger cars may use: ``(lane id, shape (n,2) [m], is_internal)``.

    A junction-internal lane whose ends are more than ``max_gap`` [m] away from the
    lanes it links (a broken shape of an OpenDRIVE import) is left out.
    """
    if not Path(net_path).is_file():
        raise FileNotFoundError(f"{net_path}: network file does not exist")
    net = read_net(net_path, internal=internal)
    out = []
    broken = _broken_internal(net, max_gap) if internal else set()
    for e in net.getEdges(withInternal=internal):
        is_int = e.getFunction() == "internal"
        for ln in e.getLanes():
            if ln.allows("passenger") and len(ln.getShape()) >= 2 and ln.getID() not in broken:
                out.append((ln.getID(), np.asarray(ln.getShape(), dtype=float)[:, :2], is_int))
    return out


def _broken_internal(net, max_gap: float) -> set[str]:
    """Ids of internal lanes that do not join the lanes before and after them."""
    broken = set()
    for e in net.getEdges(withInternal=True):
        for ln in e.getLanes():
            end = np.asarray(ln.getShape()[-1][:2])
            for c in ln.getOutgoing():
                via = c.getViaLaneID()
                nxt = net.getLane(via) if via else c.getToLane()
                gap = float(np.hypot(*(np.asarray(nxt.getShape()[0][:2]) - end)))
                if gap > max_gap:
                    for cand in (ln, nxt):
                        if cand.getEdge().getFunction() == "internal":
                            broken.add(cand.getID())
    return broken


def sample_lines(shapes: list[np.ndarray], step: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """Points every ``step`` [m] along each polyline (ends included): ``(points (m,2), line index (m,))``."""
    import shapely

    lines = np.array([shapely.LineString(s) for s in shapes], dtype=object)
    lengths = shapely.length(lines)
    counts = np.maximum(np.ceil(lengths / step).astype(int), 1) + 1
    idx = np.repeat(np.arange(len(shapes)), counts)
    starts = np.repeat(np.cumsum(counts) - counts, counts)
    frac = (np.arange(idx.size) - starts) / np.repeat(counts - 1, counts)
    pts = shapely.line_interpolate_point(lines[idx], frac, normalized=True)
    return shapely.get_coordinates(pts), idx


def directed_distances(src: list[np.ndarray], dst: list[np.ndarray], centre: np.ndarray,
                       radius: float, step: float = 0.5, area=None) -> np.ndarray:
    """Distance [m] from each sample of ``src`` within ``radius`` of ``centre`` (and inside ``area``, an
    object with ``contains(x, y)`` such as :class:`recognizer.scenario.RecordedArea`, when given) to the
    nearest ``dst`` line."""
    import shapely

    pts, _ = sample_lines(src, step)
    pts = pts[np.hypot(*(pts - centre).T) <= radius]
    if area is not None:
        pts = pts[area.contains(pts[:, 0], pts[:, 1])]
    tree = shapely.STRtree([shapely.LineString(s) for s in dst])
    _, d = tree.query_nearest(shapely.points(pts), return_distance=True, all_matches=False)
    return d


@dataclass(frozen=True)
class MappedArea:
    """The convex hull of a net's lane centrelines: the area a reference map covers. ``contains``
    matches :meth:`recognizer.scenario.RecordedArea.contains`."""

    hull: object  # shapely Polygon

    @classmethod
    def of(cls, net_path: Path) -> "MappedArea":
        import shapely

        return cls(shapely.MultiLineString([s for _, s, _ in lane_lines(net_path, max_gap=math.inf)]).convex_hull)

    def contains(self, x, y) -> np.ndarray:
        """(n,) bool: the points (x, y) [m] lie inside the hull (or on its boundary)."""
        import shapely

        return shapely.intersects_xy(self.hull, np.asarray(x, float), np.asarray(y, float))


@dataclass(frozen=True)
class Fidelity:
    """Lane-centreline agreement [m] between a reference net and ours (both directions)."""

    ref_to_ours_median: float
    ref_to_ours_p95: float
    ours_to_ref_median: float
    ours_to_ref_p95: float
    ref_samples: int
    our_samples: int

    def within(self, median: float = 0.5, p95: float = 1.5) -> bool:
        return (self.ref_to_ours_median <= median and self.ours_to_ref_median <= median
                and self.ref_to_ours_p95 <= p95 and self.ours_to_ref_p95 <= p95)


def fidelity(ref_net: Path, our_net: Path, centre, radius: float = 60.0, step: float = 0.5,
             area=None, *, internal: bool = True) -> Fidelity:
    """Compare every car lane (normal and junction-internal; ``internal=False``: from the normal
    lanes only, to every lane of the other net) within ``radius`` [m] of ``centre`` and,
    when ``area`` is given (a :class:`MappedArea`, e.g. the reference's, or a scenario's
    ``recorded_area``), inside it: the networks' approaches may extend beyond the mapped area,
    where the reference has no lanes to compare with.

    Reference -> ours uses the reference's valid lanes (internal lanes with broken
    shapes, see :func:`lane_lines`, cannot be asked for); ours -> reference measures
    against every reference lane, so a lane of ours counts as extra only where the
    reference has no geometry at all.
    """
    ref_valid = [s for _, s, is_int in lane_lines(ref_net) if internal or not is_int]
    ref_all = [s for _, s, _ in lane_lines(ref_net, max_gap=math.inf)]
    ours_all = lane_lines(our_net)
    ours = [s for _, s, _ in ours_all]
    c = np.asarray(centre, dtype=float)
    a = directed_distances(ref_valid, ours, c, radius, step, area)
    b = directed_distances([s for _, s, is_int in ours_all if internal or not is_int], ref_all, c, radius, step, area)
    return Fidelity(float(np.median(a)), float(np.percentile(a, 95)), float(np.median(b)),
                    float(np.percentile(b, 95)), int(a.size), int(b.size))


def goal_lane_distances(net_path: Path, goals: np.ndarray) -> np.ndarray:
    """Distance [m] from each goal (n,2) to the nearest car-lane centreline of the net."""
    import shapely

    tree = shapely.STRtree([shapely.LineString(s) for _, s, _ in lane_lines(net_path)])
    _, d = tree.query_nearest(shapely.points(np.asarray(goals, float)), return_distance=True, all_matches=False)
    return d


def lane_crossings(net_path: Path, centre, radius: float, internal: bool = True,
                   max_gap: float = 1.0) -> np.ndarray:
    """Where car lanes cross the circle of ``radius`` [m] around ``centre``: rows (angle [rad], inbound 0/1).

    Crossings of one direction less than 1.5 m apart along the circle count once
    (overlapping junction-internal lanes). Sorted by angle. ``max_gap``: see :func:`lane_lines`.
    """
    import shapely

    c = np.asarray(centre, dtype=float)
    ring = shapely.Point(c).buffer(radius, quad_segs=64).exterior
    hits = []
    for _, s, _ in lane_lines(net_path, internal=internal, max_gap=max_gap):
        line = shapely.LineString(s)
        at = sorted(line.project(shapely.Point(p)) for p in shapely.get_coordinates(shapely.intersection(line, ring)))
        groups: list[list[float]] = []
        for d in at:  # a lane running along the circle may cross it back and forth: keep the net crossing
            if groups and d - groups[-1][-1] < 5.0:
                groups[-1].append(d)
            else:
                groups.append([d])
        for g in groups:
            if len(g) % 2 == 0:
                continue
            p = shapely.get_coordinates(line.interpolate(g[len(g) // 2]))[0]
            before, after = (shapely.get_coordinates(line.interpolate(min(max(d, 0.0), line.length)))[0]
                             for d in (g[0] - 0.3, g[-1] + 0.3))
            inbound = np.hypot(*(after - c)) < np.hypot(*(before - c))
            hits.append((float(np.arctan2(p[1] - c[1], p[0] - c[0])), float(inbound)))
    out = []
    for inbound in (1.0, 0.0):
        ang = np.sort([h[0] for h in hits if h[1] == inbound])
        keep = [a for i, a in enumerate(ang) if i == 0 or (a - ang[i - 1]) * radius > 1.5]
        if len(keep) > 1 and (keep[0] + 2 * np.pi - keep[-1]) * radius <= 1.5:
            keep.pop()
        out += [(a, inbound) for a in keep]
    return np.array(sorted(out), dtype=float).reshape(-1, 2)


def unmatched_crossings(crossings: np.ndarray, centre, radius: float, other: Path, *, tol: float = 1.5,
                        max_gap: float = 1.0) -> np.ndarray:
    """Rows of ``crossings`` (see :func:`lane_crossings`) with no car lane of net ``other`` within ``tol`` [m]
    that runs the same way (within 45 deg) there: a lane of one net missing from the other."""
    import shapely

    lines = [shapely.LineString(s) for _, s, _ in lane_lines(other, max_gap=max_gap)]
    tree = shapely.STRtree(lines)
    c = np.asarray(centre, dtype=float)
    miss = []
    for ang, inbound in crossings:
        p = c + radius * np.array([np.cos(ang), np.sin(ang)])
        radial = (-1.0 if inbound else 1.0) * np.array([np.cos(ang), np.sin(ang)])
        ok = False
        for i in tree.query(shapely.Point(p).buffer(tol)):
            ln = lines[i]
            at = ln.project(shapely.Point(p))
            a, b = (shapely.get_coordinates(ln.interpolate(min(max(at + d, 0.0), ln.length)))[0] for d in (-0.5, 0.5))
            v = b - a
            if ln.distance(shapely.Point(p)) <= tol and v @ radial > 0.5 * np.hypot(*v) * 0.0 + 1e-9:
                ok = True
                break
        if not ok:
            miss.append((ang, inbound))
    return np.array(miss, dtype=float).reshape(-1, 2)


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
    nets = [read_net(p, internal=True) for p in (ref_net, our_net)]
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
