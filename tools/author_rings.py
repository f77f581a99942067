"""openDD roundabouts for ``tools/author_networks.py``: the reference's roundabout junction(s)
rebuilt as ring edges between arm nodes on a circle fitted to the ring's outermost lane.
"""

from __future__ import annotations

import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from author_plain import MAJOR, MINOR, SPEED, Plain, centreline, fmt_shape, shape_of

def roundabout_junction(net, guess):
    """The reference node holding the roundabout: most internal lanes within 30 m of ``guess`` [m]."""
    near = [n for n in net.getNodes() if np.hypot(*(np.asarray(n.getCoord()[:2]) - guess)) < 30.0]
    return max(near, key=lambda n: len(_internal_lanes(n)))


def _internal_lanes(node) -> list[str]:
    return [lid for lid in node.getInternal() if lid.startswith(":") and "_" in lid]


def fit_ring(net, nodes, guess) -> tuple[np.ndarray, list[float], bool]:
    """Circle through the ring parts of the internal lanes of ``nodes``.

    Returns (centre (2,) [m], lane-centre radii [m] from outer to inner, counter-clockwise?).
    ``guess`` (2,) [m] is a first centre (the goals' centroid). Uses the lane segments
    that run tangentially; refits on inliers (Kasa fit).
    """
    segs = []
    for lid in [lid for node in nodes for lid in _internal_lanes(node)]:
        ln = net.getLane(lid)
        if ln.allows("passenger"):
            s = np.asarray(ln.getShape())[:, :2]
            segs.append(np.column_stack([s[:-1], s[1:]]))
    segs = np.vstack(segs)
    mid, d = (segs[:, :2] + segs[:, 2:]) / 2, segs[:, 2:] - segs[:, :2]
    d = d / np.maximum(np.hypot(*d.T), 1e-9)[:, None]
    centre = np.asarray(guess, dtype=float)
    for _ in range(8):
        rad = mid - centre
        r = np.hypot(*rad.T)
        tangential = np.abs((rad * d).sum(1)) / np.maximum(r, 1e-9) < 0.15
        rr = r[tangential]
        hist, edges = np.histogram(rr, bins=np.arange(0, rr.max() + 1.0, 0.5))
        peak = edges[np.argmax(hist)] + 0.25
        sel = tangential & (np.abs(r - peak) < 3.0)
        x, y = mid[sel].T
        a = np.column_stack([x, y, np.ones_like(x)])
        sol, *_ = np.linalg.lstsq(a, x * x + y * y, rcond=None)
        centre = np.array([sol[0] / 2, sol[1] / 2])
    centre, outer = _fit_outer_envelope(mid, d, centre, peak)
    rad = mid - centre
    r = np.hypot(*rad.T)
    tangential = np.abs((rad * d).sum(1)) / np.maximum(r, 1e-9) < 0.15
    ccw = float(np.median(rad[tangential, 0] * d[tangential, 1] - rad[tangential, 1] * d[tangential, 0])) > 0
    rr = r[tangential]
    ang = np.arctan2(rad[tangential, 1], rad[tangential, 0])
    radii = [outer]
    for cand in np.arange(outer - 4.5, outer - 2.49, 0.5):
        band = np.abs(rr - cand) < 0.5
        coverage = np.unique(np.floor((ang[band] + np.pi) / (np.pi / 18))).size / 36
        if coverage >= 0.8:  # a second lane all the way round
            radii = [outer, float(cand)]
            break
    return centre, [float(v) for v in radii], ccw


def _fit_outer_envelope(mid, d, centre, radius, sectors: int = 36) -> tuple[np.ndarray, float]:
    """Refit the circle on the outermost ring lane: per angular sector, the tangential point
    farthest out within 3 m of ``radius`` [m] (inner short-cuts of the reference then do not count)."""
    for _ in range(5):
        rad = mid - centre
        r = np.hypot(*rad.T)
        ok = (np.abs((rad * d).sum(1)) / np.maximum(r, 1e-9) < 0.15) & (np.abs(r - radius) < 3.0)
        sector = np.floor((np.arctan2(rad[:, 1], rad[:, 0]) + np.pi) / (2 * np.pi / sectors)).astype(int)
        pts = [mid[ok & (sector == k)][np.argmax(r[ok & (sector == k)])] for k in range(sectors)
               if np.any(ok & (sector == k))]
        if len(pts) < sectors // 2:
            break
        x, y = np.asarray(pts).T
        sol, *_ = np.linalg.lstsq(np.column_stack([x, y, np.ones_like(x)]), x * x + y * y, rcond=None)
        centre = np.array([sol[0] / 2, sol[1] / 2])
        radius = float(np.sqrt(sol[2] + centre @ centre))
    return centre, round(radius * 4) / 4


def inner_arcs(net, nodes, centre, outer: float, sectors: int = 72):
    """Where the reference has a second, inner ring lane 2-4.5 m inside ``outer`` [m].

    Returns (inner lane-centre radius [m], covered flag per angular sector) or None.
    """
    segs = [np.asarray(net.getLane(lid).getShape())[:, :2] for n in nodes for lid in _internal_lanes(n)]
    segs = np.vstack([np.column_stack([s[:-1], s[1:]]) for s in segs if len(s) > 1])
    mid, d = (segs[:, :2] + segs[:, 2:]) / 2, segs[:, 2:] - segs[:, :2]
    rad = mid - centre
    r = np.hypot(*rad.T)
    ok = (np.abs((rad * d).sum(1)) / np.maximum(r * np.hypot(*d.T), 1e-9) < 0.15)
    inner = ok & (r > outer - 4.5) & (r < outer - 2.0)
    if inner.sum() < 10:
        return None
    sector = np.floor((np.arctan2(rad[inner, 1], rad[inner, 0]) + np.pi) / (2 * np.pi / sectors)).astype(int)
    flags = np.zeros(sectors, dtype=bool)
    flags[np.clip(sector, 0, sectors - 1)] = True
    return float(np.median(r[inner])), flags


def _on_band(shape: np.ndarray, centre: np.ndarray, radii: list[float], tol: float = 2.5) -> np.ndarray:
    r = np.hypot(*(shape - centre).T)
    return (r >= min(radii) - tol) & (r <= max(radii) + tol)


def ring_cluster(net, start, centre, radii) -> tuple[set[str], set[str]]:
    """Reference nodes and normal edges that make up the ring (joined by edges lying on the ring)."""
    nodes, ring_edges = {start.getID()}, set()
    changed = True
    while changed:
        changed = False
        for e in net.getEdges(withInternal=False):
            if e.getID() in ring_edges:
                continue
            ends = {e.getFromNode().getID(), e.getToNode().getID()}
            if not ends & nodes:
                continue
            s = np.asarray(e.getLane(0).getShape())[:, :2]
            if _on_band(s, centre, radii, 1.5).all():
                ring_edges.add(e.getID())
                nodes |= ends
                changed = True
    return nodes, ring_edges


def _ring_attach(shape: np.ndarray, centre, r_join: float, from_end: bool) -> tuple[float, np.ndarray]:
    """Angle [rad] where a connection shape joins (entry) / leaves (exit) the ring, and the approach part."""
    r = np.hypot(*(shape - centre).T)
    inside = np.flatnonzero(r <= r_join)
    if inside.size == 0:  # the link ends on a ring edge just outside the band of lane centres
        k = 0 if from_end else len(shape) - 1
        if r[k] > r_join + 2.0:
            return math.nan, shape
        inside = np.array([k])
    k = inside[-1] if from_end else inside[0]
    p = shape[k] - centre
    part = shape[k + 1:] if from_end else shape[:k]
    return math.atan2(p[1], p[0]), part


def _ring_and_cluster(net, guess):
    """(centre, radii, ccw, cluster node ids, ring edge ids) of the reference roundabout near ``guess`` [m]."""
    junction = roundabout_junction(net, guess)
    centre, radii, ccw = fit_ring(net, [junction], guess)
    cluster, ring_edges = ring_cluster(net, junction, centre, radii)
    if len(cluster) > 1:  # the ring spans several reference junctions: refit on all of them
        centre, radii, ccw = fit_ring(net, [net.getNode(n) for n in cluster], centre)
        cluster, ring_edges = ring_cluster(net, junction, centre, radii)
    return centre, radii, ccw, cluster, ring_edges


def _attach_arm(p: Plain, net, eid: str, kind: str, cands: list, split: bool, ring: tuple, attach: list,
                base: dict, place: str) -> None:
    """Record where entry (``kind`` "in") / exit ("out") ``eid`` joins the ring: the longest approach among
    ``cands``, else (no reference link) just downstream / upstream of its end; ``split``: it gets an
    approach edge of its own (see :func:`_split`). ``ring``: (centre, ccw)."""
    centre, ccw = ring
    target = _split(p, eid, kind, net) if split else eid
    if cands:
        road = _end(p, eid, kind) if target != eid else centreline(net.getEdge(eid))[-1 if kind == "in" else 0]
        attach.append((*_best_approach(cands, road, kind), kind, target))
    elif not split:  # the reference gives it no link: join it to the ring next to its end
        line = centreline(net.getEdge(eid))
        pt = line[-1] if kind == "in" else line[0]
        turn = (0.25 if ccw else -0.25) if kind == "in" else -(0.25 if ccw else -0.25)
        attach.append((math.atan2(*(pt - centre)[::-1]) + turn, np.empty((0, 2)), kind, eid))
        word = "entry" if kind == "in" else "exit"
        print(f"{place}: {word} {eid} has no link in the reference; joined to the ring", file=sys.stderr)
    if target != eid and cands:
        base[target] = np.asarray([_end(p, eid, kind)])
    elif target != eid:
        p.drop_edge(target)


JOIN_TOLERANCE = 1.5  # [m] an approach shape whose far end lies farther from its road's end leaves a step


def _best_approach(cands: list, road: np.ndarray, kind: str) -> tuple:
    """Of the reference's connection shapes of an arm, (angle, approach points) of the longest one that
    meets the arm's road (within ``JOIN_TOLERANCE`` of ``road`` [m], where the road ends (entry,
    ``kind`` "in") or starts (exit)), else of the one that comes nearest. RoadRunner draws some
    junction lanes to another lane of the arm (rdb7's exit e12 stepped 3.4 m sideways)."""
    def gap(c) -> float:
        part = c[1]
        return float(np.hypot(*((part[0] if kind == "in" else part[-1]) - road))) if len(part) else 0.0

    meeting = [c for c in cands if gap(c) <= JOIN_TOLERANCE]
    return max(meeting, key=lambda c: len(c[1])) if meeting else min(cands, key=gap)


def _drop_reference_ring(p: Plain, ring_edges, cluster, entries) -> None:
    """Remove the reference's ring edges, the cluster's nodes and the connections into it."""
    for eid in ring_edges:
        p.drop_edge(eid)
    for c in p.connections():
        e = p.edges().get(c.get("from"))
        if e is None or e.get("to") in cluster or c.get("from") in entries:
            p.con.remove(c)
    for n in list(p.nod.findall("node")):
        if n.get("id") in cluster:
            p.nod.remove(n)


def rebuild_ring(p: Plain, ref_net: Path, scenario, *, ring_speed: float) -> None:
    """Replace the reference's roundabout junction(s) by ring edges between arm nodes."""
    import sumolib

    net = sumolib.net.readNet(str(ref_net), withInternal=True)
    centre, radii, ccw, cluster, ring_edges = _ring_and_cluster(net, scenario.goal_points.mean(0))
    r_mid, r_join = float(np.mean(radii)), max(radii) + 2.0
    edges = p.edges()
    shapes = {}  # connection shapes by (from, to)
    for c in p.connections():
        if c.get("shape"):
            shapes.setdefault(c.get("from"), []).append((c.get("to"), shape_of(c)))
    attach = []  # (angle, approach points, kind, edge id)
    entries = [k for k, e in edges.items() if k not in ring_edges and e.get("to") in cluster]
    exits = [k for k, e in edges.items() if k not in ring_edges and e.get("from") in cluster]

    def joins(ss, from_end: bool) -> list:
        return [c for c in (_ring_attach(s, centre, r_join, from_end) for s in ss) if not math.isnan(c[0])]

    on_ring_in = {f for f in entries for _, s in shapes.get(f, []) if joins([s], False)}
    on_ring_out = {t for lst in shapes.values() for t, s in lst if t in exits and joins([s], True)}
    # a link from an entry straight to an exit is kept as a slip road only where the entry or
    # the exit has no other way (a separate slip road); otherwise the right turn uses the ring
    bypasses = [(f, t, s) for f in entries for t, s in shapes.get(f, [])
                if t in exits and not joins([s], False) and (f not in on_ring_in or t not in on_ring_out)]
    split_in = {f for f, _, _ in bypasses}
    split_out = {t for _, t, _ in bypasses}
    base: dict[str, np.ndarray] = {}
    for eid in entries:
        _attach_arm(p, net, eid, "in", joins((s for _, s in shapes.get(eid, [])), False), eid in split_in,
                    (centre, ccw), attach, base, scenario.name)
    for eid in exits:
        _attach_arm(p, net, eid, "out", joins((s for lst in shapes.values() for t, s in lst if t == eid), True),
                    eid in split_out, (centre, ccw), attach, base, scenario.name)
    for f, to, s in bypasses:  # links that leave an entry straight for an exit (right-turn bypass)
        a, b = _end(p, f, "in"), _end(p, to, "out")
        ET.SubElement(p.edg, "edge", {"id": f"{f}_to_{to}", "from": f"div_{f}", "to": f"mrg_{to}",
                                      "priority": str(MINOR), "numLanes": "1", "speed": f"{SPEED:.2f}",
                                      "spreadType": "center", "shape": fmt_shape(np.vstack([a, s, b]))})
        shapes.pop(f, None)
    _drop_reference_ring(p, ring_edges, cluster, entries)
    inner = inner_arcs(net, [net.getNode(n) for n in cluster], centre, radii[0]) if len(radii) == 1 else None
    _ring_edges(p, attach, centre, r_mid, radii, ccw, ring_speed, net, base, inner)


def _end(p: Plain, eid: str, kind: str) -> np.ndarray:
    """Position [m] of the node where entry ``eid`` now ends / exit ``eid`` now starts."""
    e = p.edges()[eid]
    n = p.nodes()[e.get("to") if kind == "in" else e.get("from")]
    return np.array([float(n.get("x")), float(n.get("y"))])


def _split(p: Plain, eid: str, kind: str, net) -> str:
    """End entry (start exit) ``eid`` at a new node where its reference lane ends (starts); return the
    id of the new approach edge between that node and the ring."""
    e = p.edges()[eid]
    s = centreline(net.getEdge(eid))
    pos = s[-1] if kind == "in" else s[0]
    nid = f"{'div' if kind == 'in' else 'mrg'}_{eid}"
    ET.SubElement(p.nod, "node", {"id": nid, "x": f"{pos[0]:.2f}", "y": f"{pos[1]:.2f}", "type": "priority"})
    e.set("to" if kind == "in" else "from", nid)
    e.set("shape", fmt_shape(s))
    e.set("spreadType", "center")
    for ln in e.findall("lane"):
        ln.attrib.pop("shape", None)
    approach = f"{eid}_ring"
    attrs = {k: e.get(k) for k in ("priority", "numLanes", "speed", "width") if e.get(k)}
    ET.SubElement(p.edg, "edge", {"id": approach, "from": nid if kind == "in" else "x",
                                  "to": "x" if kind == "in" else nid, "spreadType": "center", **attrs})
    return approach


def _ring_edges(p: Plain, attach, centre, r_mid, radii, ccw, ring_speed, net, base, inner) -> None:
    sign = 1.0 if ccw else -1.0
    attach.sort(key=lambda a: (sign * a[0]) % (2 * math.pi))
    groups: list[list] = []
    for a in attach:
        if groups and ((sign * (a[0] - groups[-1][-1][0])) % (2 * math.pi)) * r_mid < 4.0:
            groups[-1].append(a)
        else:
            groups.append([a])
    if len(groups) > 1 and ((sign * (groups[0][0][0] - groups[-1][-1][0])) % (2 * math.pi)) * r_mid < 4.0:
        groups[0] = groups.pop() + groups[0]
    angles = []
    edges = p.edges()
    for i, g in enumerate(groups):
        ang = math.atan2(np.mean([math.sin(a[0]) for a in g]), np.mean([math.cos(a[0]) for a in g]))
        angles.append(ang)
        nid = f"ring{i}"
        pos = centre + r_mid * np.array([math.cos(ang), math.sin(ang)])
        ET.SubElement(p.nod, "node", {"id": nid, "x": f"{pos[0]:.2f}", "y": f"{pos[1]:.2f}", "type": "priority"})
        for _, part, kind, eid in g:
            e = edges[eid]
            s = base[eid] if eid in base else centreline(net.getEdge(eid))
            if kind == "in":
                new = np.vstack([s, part, pos[None]])
                e.set("to", nid)
            else:
                new = np.vstack([pos[None], part, s])
                e.set("from", nid)
            e.set("shape", fmt_shape(new))
            e.set("spreadType", "center")
            for ln in e.findall("lane"):
                ln.attrib.pop("shape", None)
    ids, lanes = [], []
    for i, a0 in enumerate(angles):
        a1 = angles[(i + 1) % len(angles)]
        sweep = (sign * (a1 - a0)) % (2 * math.pi)
        ts = a0 + sign * np.linspace(0.0, sweep, max(int(sweep * r_mid / 2.0), 2) + 1)
        seg_radii = list(radii)
        if inner is not None:  # a second lane on the segments where the reference has one
            flags = inner[1][np.floor(((ts + np.pi) % (2 * np.pi)) / (2 * np.pi / len(inner[1]))).astype(int)
                             % len(inner[1])]
            if flags.mean() >= 0.3:
                seg_radii = [radii[0], inner[0]]
        r_seg = float(np.mean(seg_radii))
        width = 4.0 if len(seg_radii) == 1 else abs(seg_radii[0] - seg_radii[1])
        pts = centre + r_seg * np.column_stack([np.cos(ts), np.sin(ts)])
        eid = f"ring{i}_{(i + 1) % len(angles)}"
        ids.append(eid)
        lanes.append(len(seg_radii))
        ET.SubElement(p.edg, "edge", {"id": eid, "from": f"ring{i}", "to": f"ring{(i + 1) % len(angles)}",
                                      "priority": str(MAJOR), "numLanes": str(len(seg_radii)),
                                      "speed": f"{ring_speed:.2f}", "width": f"{width:.2f}",
                                      "spreadType": "center", "shape": fmt_shape(pts)})
    ET.SubElement(p.edg, "roundabout", {"nodes": " ".join(f"ring{i}" for i in range(len(angles))),
                                        "edges": " ".join(ids)})
    for i, g in enumerate(groups):  # entries feed the ring only (no short cut into an exit at a shared node)
        for _, _, kind, eid in g:
            if kind == "in":
                for lane in range(int(edges[eid].get("numLanes", "1"))):
                    p.add_connection(eid, ids[i], lane, min(lane, lanes[i] - 1))
