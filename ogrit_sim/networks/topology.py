"""Routes through a network's lane graph (sumolib nets, junction-internal lanes included).

:func:`route_exists` follows connections and lane changes; :func:`turnaround_links` finds the
links that turn back (u-turns, dead-end turnarounds, map-edge loops) so that routes can be asked
for without them; :func:`entry_routes` checks a net's routes against a reference's.
"""

from __future__ import annotations


import math

import numpy as np


# --------------------------------------------------------------------------- topology checks

def lanes_near(net, xy, max_dist: float = 2.0) -> list[str]:
    """Ids of the car lanes (junction-internal ones too, if ``net`` has them) within ``max_dist`` [m] of ``xy``."""
    import shapely

    p = shapely.Point(float(xy[0]), float(xy[1]))
    out = []
    for e in net.getEdges(withInternal=True):
        for ln in e.getLanes():
            if ln.allows("passenger") and shapely.LineString(np.asarray(ln.getShape())[:, :2]).distance(p) <= max_dist:
                out.append(ln.getID())
    return out


def turnaround_links(net) -> set[tuple[str, str]]:
    """(from lane id, to lane id) of the links that turn around: into an edge leading back to the
    node the incoming edge came from (a u-turn at a junction, netconvert's turnaround at a dead
    end), or turning by more than 135 deg at a node joining only those two edges (RoadRunner's
    loop joining a road's two directions at the map's edge)."""
    out = set()
    for e in net.getEdges(withInternal=False):
        node = e.getToNode()
        loop_node = all(sum(x.getFunction() != "internal" for x in side) == 1
                        for side in (node.getIncoming(), node.getOutgoing()))
        for ln in e.getLanes():
            for c in ln.getOutgoing():
                back = c.getTo().getToNode() == e.getFromNode()
                if back or (loop_node and abs(_turn(ln.getShape(), c.getToLane().getShape())) > math.radians(135)):
                    out.add((ln.getID(), c.getToLane().getID()))
    return out


def _turn(a, b, span: float = 3.0) -> float:
    """Heading change [rad] from the last ``span`` [m] of polyline ``a`` to the first ``span`` [m]
    of polyline ``b`` (chords, so a short zig-zag of an imported shape does not count)."""
    def chord(pts: np.ndarray) -> np.ndarray:
        d = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
        k = int(np.searchsorted(d, min(span, d[-1])))
        return pts[min(k, len(pts) - 1)] - pts[0]

    u = -chord(np.asarray(a, float)[::-1, :2])
    v = chord(np.asarray(b, float)[:, :2])
    return math.atan2(u[0] * v[1] - u[1] * v[0], u @ v)


def reachable_lanes(net, start_lane: str, skip: set[tuple[str, str]] | frozenset = frozenset()) -> set[str]:
    """Lanes reachable from ``start_lane`` following connections (through junction-internal lanes)
    and lane changes within a normal edge; links (from lane, to lane) in ``skip`` are not taken."""
    seen = {start_lane}
    todo = [start_lane]
    while todo:
        ln = net.getLane(todo.pop())
        outs = [c for c in ln.getOutgoing() if (ln.getID(), c.getToLane().getID()) not in skip]
        nxt = [c.getToLane() for c in outs]
        nxt += [net.getLane(c.getViaLaneID()) for c in outs if c.getViaLaneID()]
        if ln.getEdge().getFunction() != "internal":
            nxt += list(ln.getEdge().getLanes())
        for n in nxt:
            if n.getID() not in seen and n.allows("passenger"):
                seen.add(n.getID())
                todo.append(n.getID())
    return seen


def route_exists(net, start_xy, goal_xy, max_dist: float = 2.0, *, turnarounds: bool = True) -> bool:
    """True if some car lane near ``start_xy`` leads to some car lane near ``goal_xy`` (points [m]);
    with ``turnarounds=False`` without taking a :func:`turnaround_links` link."""
    skip = frozenset() if turnarounds else turnaround_links(net)
    starts, goals = lanes_near(net, start_xy, max_dist), set(lanes_near(net, goal_xy, max_dist))
    return any(reachable_lanes(net, s, skip) & goals for s in starts)


def roundabout_arms(net) -> tuple[list[tuple[float, float]], list[tuple[float, float]]]:
    """Points [m] at the ends of the edges entering and the starts of those leaving the net's roundabouts,
    in a fixed order (nodes by id: a set's order would change with the interpreter's hash seed)."""
    entries, exits = [], []
    for rb in net.getRoundabouts():
        ring, nodes = set(rb.getEdges()), sorted(set(rb.getNodes()))
        for nid in nodes:
            node = net.getNode(nid)
            for e in node.getIncoming():
                if e.getID() not in ring and e.getFunction() != "internal":
                    entries.append(tuple(e.getLane(0).getShape()[-1][:2]))
            for e in node.getOutgoing():
                if e.getID() not in ring and e.getFunction() != "internal":
                    exits.append(tuple(e.getLane(0).getShape()[0][:2]))
    return entries, exits


# --------------------------------------------------------------------------- lanes that overlap unguarded

CAR_WIDTH = 1.8  # [m] SUMO's passenger car


def unguarded_overlaps(net, width: float = CAR_WIDTH, min_area: float = 0.05) -> list[dict]:
    """The pairs of junction-internal lanes on which two vehicles ``width`` [m] wide, each on its lane's
    centre line, overlap (by more than ``min_area`` [m^2]) although the junction's logic does not make
    their links foes. SUMO's drivers do not yield to each other there, and its collision check on
    junctions (``--collision.check-junctions``), which looks at foe lanes, does not look, so the two
    vehicles drive through each other unseen. netconvert decides foes by the links' directions (two
    opposite straight or left-turn links, a right turn and the opposite left turn into the same road
    pass each other), not by how far apart the lanes are. Pairs sharing their from- or to-lane (a
    diverge, a merge) and lanes of one internal edge (side by side) are left out. ``net``: a sumolib
    net read with ``withInternal=True, withFoes=True``.

    Returns ``[{"junction", "a", "b", "overlap_m2", "gap_m"}]`` (``gap_m``: the lanes' centre lines'
    least distance [m]), the largest overlap first.
    """
    import itertools

    import shapely

    out = []
    for node in net.getNodes():
        conns = [c for e in node.getIncoming() for ln in e.getLanes() for c in ln.getOutgoing() if c.getViaLaneID()]
        line = {c: shapely.LineString(np.asarray(net.getLane(c.getViaLaneID()).getShape())[:, :2]) for c in conns}
        body = {c: ln.buffer(width / 2, cap_style="flat") for c, ln in line.items()}
        for a, b in itertools.combinations(conns, 2):
            if a.getFromLane() == b.getFromLane() or a.getToLane() == b.getToLane():
                continue
            va, vb = a.getViaLaneID(), b.getViaLaneID()
            if va.rsplit("_", 1)[0] == vb.rsplit("_", 1)[0]:
                continue
            ia, ib = node.getLinkIndex(a), node.getLinkIndex(b)
            if ia < 0 or ib < 0 or node.areFoes(ia, ib) or node.areFoes(ib, ia):
                continue
            overlap = float(body[a].intersection(body[b]).area)
            if overlap > min_area:
                out.append({"junction": node.getID(), "a": va, "b": vb, "overlap_m2": round(overlap, 2),
                            "gap_m": round(float(line[a].distance(line[b])), 2)})
    return sorted(out, key=lambda r: -r["overlap_m2"])
