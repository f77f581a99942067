"""Turns for ``tools/author_networks.py``: despike and smooth the custom connection shapes, and write
every junction connection's speed from its tightest radius into the connection source.

Both steps build the network from the sources written so far (netconvert, the project's options) to
read the lane ends and the internal lanes netconvert made, then edit ``NAME.con.xml`` in place:

* :func:`merge_pass_through` (on the plain sources, before they are written): edges meeting at a
  node that only passes them through are joined into one (the reference's road splits, where its
  lanes end and restart metres apart or fold back);
* :func:`smooth_broken_edges` (on the plain sources, before they are written): the edge shapes
  with a fold or a step (a vertex turning them by more than ``BROKEN_TURN``) are despiked and
  smoothed the same way;
* :func:`narrow_wide_lanes`: car lanes wider than ``MAX_LANE_WIDTH`` narrowed to it, a lane alone
  keeping its centre, the lanes of one edge still abutting (cars abreast in one wide lane deadlocked
  the sublane model at the rings);
* :func:`tidy_connection_shapes`: a custom shape loses its spikes (a vertex where it turns by more
  than ``SPIKE_TURN``: stubs of other lanes the reference import leaves at a shape's ends, which made
  vehicles jump) and is smoothed (:func:`recognizer.map.turns.smooth_path`, ends kept, joining
  the incoming and outgoing lanes without a kink).
* :func:`separate_unguarded`: the custom shapes of junction links that pass closer than a car's
  width without being foes (the reference's crossing lanes) are left to netconvert, which keeps
  them apart;
* :func:`write_turn_speeds`: every connection netconvert builds is written out explicitly (the same
  lanes; :func:`explicit_connections`), a ring lane going on to the same lane of the next ring edge
  along the ring's own arc (:func:`ring_arcs`),
  and every one that runs through the junction gets ``speed = sqrt(TURN_LAT_ACC * R_min)`` (at most
  its lane's speed), ``R_min`` over its internal lanes and the few metres of lane before and after.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from author_plain import Plain, fmt_shape, shape_of  # tools/ is on sys.path (script)
from ogrit_sim.networks.build import build_network
from recognizer.map.turns import (TURN_LAT_ACC, arc_length, connection_path, despike, max_vertex_turn, smooth_path,
                                      turn_speed)

BROKEN_TURN = math.radians(30.0)  # [rad] an edge shape that turns more at one vertex is despiked and smoothed

_TAG = re.compile(r"<connection [^>]*/>")


def _attrs(tag: str) -> dict[str, str]:
    return dict(re.findall(r'(\w+)="([^"]*)"', tag))


def _direction(shape, at_end: bool) -> np.ndarray:
    s = np.asarray(shape)[:, :2]
    return s[-1] - s[-2] if at_end else s[1] - s[0]


def merge_pass_through(p: Plain) -> int:
    """Join the edges that meet at a node which only passes them through (each incoming car edge's
    connections all lead to one outgoing edge that no other edge feeds, with as many lanes, and no
    turn-around), as netconvert's ``--geometry.remove`` would: the reference's road splits, where
    RoadRunner's lanes end and restart metres apart or fold back (rdb6's roads -12/-9 and 13). The
    joined edge keeps the first edge's id and attributes and both shapes; returns the joins made."""
    joined = 0
    while True:
        pairs = _pass_through_pairs(p)
        if not pairs:
            return joined
        for a, b in pairs:  # every pair of the node at once: a road's two directions stay twins
            _join(p, a, b)
        joined += len(pairs)


def _line(p: Plain, e) -> np.ndarray:
    if e.get("shape"):
        return shape_of(e)
    n = p.nodes()
    return np.array([[float(n[e.get(k)].get("x")), float(n[e.get(k)].get("y"))] for k in ("from", "to")])


def _pass_through_pairs(p: Plain) -> list:
    edges = p.edges()
    ring = {n for r in p.edg.findall("roundabout") for n in r.get("nodes").split()}
    cons = p.connections()
    for nid, node in p.nodes().items():
        if nid in ring or node.get("type") == "dead_end":
            continue
        ins = [e for e in edges.values() if e.get("to") == nid]
        outs = [e for e in edges.values() if e.get("from") == nid]
        if not ins or len(ins) != len(outs):
            continue
        links = {a.get("id"): _targets(a, outs, cons) for a in ins}
        pairs = []
        for a in ins:
            targets = links[a.get("id")]
            if len(targets) != 1:
                break
            b = edges[next(iter(targets))]
            feeders = {f for f, ts in links.items() if b.get("id") in ts}
            if feeders != {a.get("id")} or b.get("to") == a.get("from") or not _joinable(p, a, b):
                break
            pairs.append((a, b))
        else:
            if len({b.get("id") for _, b in pairs}) == len(outs) and _twins_kept(edges, pairs):
                return pairs
    return []


STUB = 5.0  # [m] a pass-through node is removed only where one of the two edges is shorter (a stub)
_SAME = ("numLanes", "spreadType", "speed", "priority", "disallow", "allow")


def _joinable(p: Plain, a, b) -> bool:
    """Two edges that may become one: the same lanes and attributes (the width may differ: the joined
    edge takes the longer one's), single-lane or without lane shapes, and one of them a stub shorter
    than ``STUB`` (elsewhere a road split is left alone)."""
    if any(a.get(k) != b.get(k) for k in _SAME):
        return False
    if a.get("numLanes", "1") != "1" and (a.find("lane") is not None or b.find("lane") is not None):
        return False
    return min(float(arc_length(_line(p, e))[-1]) for e in (a, b)) < STUB


def _targets(a, outs: list, cons: list) -> set[str]:
    """The edges incoming edge ``a`` leads to at its node: its connections in the source, or, where
    the source lists none (netconvert guesses them), every outgoing edge but its own other direction."""
    listed = {c.get("to") for c in cons if c.get("from") == a.get("id")}
    return listed or {b.get("id") for b in outs if b.get("to") != a.get("from")}


def _twin(edges: dict, e):
    """The edge that runs the other way between the same two nodes (the road's other direction)."""
    return next((t for t in edges.values() if t.get("from") == e.get("to") and t.get("to") == e.get("from")), None)


def _twins_kept(edges: dict, pairs: list) -> bool:
    """Joining ``pairs`` keeps every road's two directions between the same nodes: an edge has a twin
    exactly when its partner has one, and then the twins are joined too (netconvert tells a
    turn-around by it; joining only one direction of a divided arm's end made a dead end's u-turn
    look like a turn)."""
    joined = {(a.get("id"), b.get("id")) for a, b in pairs}
    for a, b in pairs:
        ta, tb = _twin(edges, a), _twin(edges, b)
        if (ta is None) != (tb is None) or (ta is not None and (tb.get("id"), ta.get("id")) not in joined):
            return False
    return True


def _join(p: Plain, a, b) -> None:
    line_a, line_b = _line(p, a), _line(p, b)
    if arc_length(line_b)[-1] > arc_length(line_a)[-1] and b.get("width"):
        a.set("width", b.get("width"))
    for lane_b in b.findall("lane"):
        if lane_b.get("shape"):
            lane_a = next((ln for ln in a.findall("lane") if ln.get("index") == lane_b.get("index")), None)
            if lane_a is None:
                lane_a = a.makeelement("lane", {"index": lane_b.get("index")})
                a.append(lane_a)
            head = shape_of(lane_a) if lane_a.get("shape") else line_a
            lane_a.set("shape", fmt_shape(np.vstack([head, shape_of(lane_b)])))
    for lane_a in a.findall("lane"):
        if lane_a.get("shape") and not any(ln.get("index") == lane_a.get("index") and ln.get("shape")
                                           for ln in b.findall("lane")):
            lane_a.set("shape", fmt_shape(np.vstack([shape_of(lane_a), line_b])))
    a.set("shape", fmt_shape(np.vstack([line_a, line_b])))
    node = a.get("to")
    a.set("to", b.get("to"))
    for c in p.connections():
        if c.get("from") == a.get("id") and c.get("to") == b.get("id"):
            p.con.remove(c)
        elif c.get("from") == b.get("id"):
            c.set("from", a.get("id"))
    p.edg.remove(b)
    if not any(node in (e.get("from"), e.get("to")) for e in p.edg.findall("edge")):
        for n in list(p.nod.findall("node")):
            if n.get("id") == node:
                p.nod.remove(n)


def smooth_broken_edges(p: Plain) -> int:
    """Despike and smooth the edge and lane shapes that turn by more than ``BROKEN_TURN`` at a vertex
    (the roundabout arms assembled from the reference's junction lanes, where they step or fold);
    returns how many were changed. Shapes without such a vertex are left exactly as they are."""
    changed = 0
    for el in [*p.edg.findall("edge"), *(ln for e in p.edg.findall("edge") for ln in e.findall("lane"))]:
        if el.get("shape") and max_vertex_turn(shape_of(el)) > BROKEN_TURN:
            el.set("shape", fmt_shape(smooth_path(despike(shape_of(el)))))
            changed += 1
    return changed


MAX_LANE_WIDTH = 3.75  # [m] a car lane of the reference wider than this is narrowed to it


def shift_left(shape: np.ndarray, d: float) -> np.ndarray:
    """``shape`` (n, 2) [m] moved ``d`` [m] to its left (right when negative), each vertex along the mean
    of its segments' left normals (a lane's shape is smooth, so this is its parallel at ``d``)."""
    pts = np.asarray(shape, dtype=float)[:, :2]
    if d == 0.0 or len(pts) < 2:
        return pts.copy()
    seg = np.diff(pts, axis=0)
    seg /= np.maximum(np.linalg.norm(seg, axis=1, keepdims=True), 1e-12)
    tang = np.vstack([seg[:1], seg[:-1] + seg[1:], seg[-1:]])
    tang /= np.maximum(np.linalg.norm(tang, axis=1, keepdims=True), 1e-12)
    return pts + d * np.column_stack([-tang[:, 1], tang[:, 0]])


def abutting_shifts(widths, new_widths) -> np.ndarray:
    """[m] how far to the left each lane of an edge (widths (k,), index 0 the rightmost) moves when its
    widths become ``new_widths``, so that the lanes still abut and the edge keeps its middle."""
    w, nw = np.asarray(widths, dtype=float), np.asarray(new_widths, dtype=float)
    centre = np.cumsum(w) - w / 2 - w.sum() / 2
    new_centre = np.cumsum(nw) - nw / 2 - nw.sum() / 2
    return new_centre - centre


def narrow_wide_lanes(out_root: Path, name: str, tmp: Path) -> int:
    """Narrow every car lane wider than ``MAX_LANE_WIDTH`` to it (the built lanes' shapes written as the
    lanes' own). The reference draws flared roundabout entries and some rings 4-6.5 m wide as one lane:
    the sublane model put two cars abreast in them, and at the ring the two blocked each other until
    SUMO teleported them (rdb1's entry e30, rdb2, Neuweiler's ring). A lane alone keeps its centre line;
    the lanes of an edge of several move towards its middle so that they still abut
    (:func:`abutting_shifts`): SUMO places a vehicle changing lanes by the lanes' widths, so a gap
    between their centre lines made every lane change on Neuweiler's ring jump 0.9 m sideways.
    Returns the number of lanes narrowed."""
    import sumolib

    net = sumolib.net.readNet(str(build_network(name, src_root=out_root, out_dir=tmp)))
    p = Plain(out_root / name / name)
    narrowed = 0
    for e in p.edg.findall("edge"):
        built = net.getEdge(e.get("id"))
        lanes = built.getLanes()
        wide = [ln for ln in lanes if ln.allows("passenger") and ln.getWidth() > MAX_LANE_WIDTH + 1e-6]
        if not wide:
            continue
        widths = [ln.getWidth() for ln in lanes]
        new_widths = [min(w, MAX_LANE_WIDTH) if ln.allows("passenger") else w for ln, w in zip(lanes, widths)]
        for ln, w, d in zip(lanes, new_widths, abutting_shifts(widths, new_widths)):
            el = next((x for x in e.findall("lane") if x.get("index") == str(ln.getIndex())), None)
            if el is None:
                el = e.makeelement("lane", {"index": str(ln.getIndex())})
                e.append(el)
            el.set("shape", fmt_shape(shift_left(np.asarray(ln.getShape()), float(d))))
            el.set("width", f"{w:.2f}")
        e.attrib.pop("width", None)
        narrowed += len(wide)
    p.write(out_root / name, name)
    return narrowed


def tidy_connection_shapes(out_root: Path, name: str, tmp: Path) -> None:
    """Despike and smooth every custom connection shape of ``out_root/NAME/NAME.con.xml``."""
    import sumolib

    net = sumolib.net.readNet(str(build_network(name, src_root=out_root, out_dir=tmp)))
    con = out_root / name / f"{name}.con.xml"

    def tidy(m: re.Match) -> str:
        tag = m.group(0)
        sh = re.search(r' shape="([^"]+)"', tag)
        if not sh:
            return tag
        a = _attrs(tag)
        inc = net.getEdge(a["from"]).getLanes()[int(a["fromLane"])].getShape()
        out = net.getEdge(a["to"]).getLanes()[int(a["toLane"])].getShape()
        pts = np.array([[float(v) for v in q.split(",")[:2]] for q in sh.group(1).split()])
        smooth = smooth_path(despike(pts), _direction(inc, True), _direction(out, False))
        return tag.replace(sh.group(1), fmt_shape(smooth))

    con.write_text(_TAG.sub(tidy, con.read_text(encoding="utf-8")), encoding="utf-8")


def separate_unguarded(out_root: Path, name: str, tmp: Path) -> list[tuple[str, str]]:
    """Give netconvert back the shapes of the junction links that pass too close without being foes.

    A custom connection shape follows the reference's internal lane, and where the reference's links
    of one junction cross or touch although its logic does not make them foes (Frankenburg's through
    road: its two directions' lanes cross inside the junction), two SUMO vehicles drive through each
    other unseen (:func:`ogrit_sim.networks.topology.unguarded_overlaps`). netconvert's own shapes run
    from lane end to lane start and keep the lanes of such links apart, so the custom shapes of the
    two links of the pair that overlaps most are dropped, then the network is built again and the
    next pair still found is taken (a dropped shape often frees the other pairs of its link). Returns
    the ``(from, to)`` edge pairs whose shape was dropped; raises ``RuntimeError`` when the pair that
    overlaps most has no custom shape left to drop (the lanes themselves are too close)."""
    import sumolib

    from ogrit_sim.networks.topology import unguarded_overlaps

    con = out_root / name / f"{name}.con.xml"
    dropped: list[tuple[str, str]] = []
    while True:
        net = sumolib.net.readNet(str(build_network(name, src_root=out_root, out_dir=tmp)), withInternal=True,
                                  withFoes=True)
        found = unguarded_overlaps(net)
        if not found:
            return dropped
        links = {c.getViaLaneID(): c for n in net.getNodes() for e in n.getIncoming() for ln in e.getLanes()
                 for c in ln.getOutgoing() if c.getViaLaneID()}
        keys = {(c.getFrom().getID(), c.getTo().getID(), str(c.getFromLane().getIndex()),
                 str(c.getToLane().getIndex())) for r in found[:1] for c in (links[r["a"]], links[r["b"]])}
        text = con.read_text(encoding="utf-8")
        tags = [_TAG.sub(lambda m: re.sub(r' shape="[^"]*"', "", m.group(0)), t)
                if (a := _attrs(t)) and (a["from"], a["to"], a["fromLane"], a["toLane"]) in keys else t
                for t in _TAG.findall(text)]
        gone = [(a["from"], a["to"]) for old, t in zip(_TAG.findall(text), tags) if old != t for a in [_attrs(t)]]
        if not gone:
            raise RuntimeError(f"{name}: junction links pass closer than a car's width without a custom shape "
                               f"to drop: {found}")
        _rewrite(con, text, tags)
        dropped += gone


def _ring_edges(net) -> set[str]:
    return {e for r in net.getRoundabouts() for e in r.getEdges()}


def _tags(text: str) -> dict[tuple[str, str, str, str], str]:
    return {(a["from"], a["to"], a["fromLane"], a["toLane"]): tag for tag in _TAG.findall(text)
            for a in [_attrs(tag)]}


def _plain_tag(key: tuple[str, str, str, str]) -> str:
    return f'<connection from="{key[0]}" to="{key[1]}" fromLane="{key[2]}" toLane="{key[3]}" />'


def _rewrite(con: Path, text: str, tags: list[str]) -> None:
    head = text[: text.index("<connections")]
    opening = re.search(r"<connections[^>]*>", text).group(0)
    body = "".join(f"    {t}\n" for t in tags)
    con.write_text(f"{head}{opening}\n{body}</connections>\n", encoding="utf-8")


def explicit_connections(out_root: Path, name: str, tmp: Path) -> int:
    """Write every connection netconvert builds into ``NAME.con.xml`` (so each can carry a speed),
    with the ring kept lane by lane: a ring lane ``i`` goes on to lane ``min(i, n - 1)`` of the next
    ring edge (netconvert's guess at a ring that widens moved it sideways onto the inner lane, which
    left the entry there without a conflict with the ring). Returns the number written."""
    import sumolib

    net = sumolib.net.readNet(str(build_network(name, src_root=out_root, out_dir=tmp)), withInternal=True)
    ring = _ring_edges(net)
    con = out_root / name / f"{name}.con.xml"
    text = con.read_text(encoding="utf-8")
    given = _tags(text)
    keys: list[tuple[str, str, str, str]] = []
    for e in sorted(net.getEdges(withInternal=False), key=lambda e: e.getID()):
        for ln in e.getLanes():
            for c in ln.getOutgoing():
                key = (e.getID(), c.getTo().getID(), str(ln.getIndex()), str(c.getToLane().getIndex()))
                if key not in given and e.getID() in ring and c.getTo().getID() in ring:
                    key = (*key[:3], str(min(ln.getIndex(), c.getTo().getLaneNumber() - 1)))
                if key not in keys:
                    keys.append(key)
    _rewrite(con, text, [given.get(k) or _plain_tag(k) for k in keys])
    return len(keys)


def _ring_centre(net, ring: set[str]) -> np.ndarray:
    """Centre [m] of the circle through a ring's lane shapes (algebraic least squares)."""
    pts = np.vstack([np.asarray(ln.getShape())[:, :2] for e in ring for ln in net.getEdge(e).getLanes()])
    x, y = pts.T
    sol, *_ = np.linalg.lstsq(np.column_stack([x, y, np.ones_like(x)]), x * x + y * y, rcond=None)
    return np.array([sol[0] / 2, sol[1] / 2])


def arc_between(centre: np.ndarray, a: np.ndarray, b: np.ndarray, spacing: float = 0.5) -> np.ndarray:
    """The way from ``a`` to ``b`` [m] around ``centre`` [m] the short way, its radius going linearly
    from ``|a - centre|`` to ``|b - centre|`` (n, 2) [m]."""
    ra, rb = np.hypot(*(a - centre)), np.hypot(*(b - centre))
    ta = math.atan2(*(a - centre)[::-1])
    sweep = (math.atan2(*(b - centre)[::-1]) - ta + math.pi) % (2 * math.pi) - math.pi
    n = max(2, int(math.ceil(abs(sweep) * max(ra, rb) / spacing)) + 1)
    f = np.linspace(0.0, 1.0, n)
    r, t = ra + f * (rb - ra), ta + f * sweep
    return centre + np.column_stack([r * np.cos(t), r * np.sin(t)])


def ring_arcs(out_root: Path, name: str, tmp: Path) -> int:
    """Give every ring-to-ring connection of a roundabout the ring's own arc as its shape: netconvert
    cuts the corner at a ring node with a curve tighter than the ring (rdb5's 9 m ring drove like a
    6 m one, and its entries queued). Returns the number of shapes written."""
    import sumolib

    net = sumolib.net.readNet(str(build_network(name, src_root=out_root, out_dir=tmp)), withInternal=True)
    con = out_root / name / f"{name}.con.xml"
    text = con.read_text(encoding="utf-8")
    shapes = {}
    for rb in net.getRoundabouts():
        ring = set(rb.getEdges())
        centre = _ring_centre(net, ring)
        for eid in ring:
            for ln in net.getEdge(eid).getLanes():
                for c in ln.getOutgoing():
                    if c.getTo().getID() in ring and c.getViaLaneID():
                        key = (eid, c.getTo().getID(), str(ln.getIndex()), str(c.getToLane().getIndex()))
                        a, b = np.asarray(ln.getShape())[-1, :2], np.asarray(c.getToLane().getShape())[0, :2]
                        shapes[key] = arc_between(centre, a, b)
    out = []
    for key, tag in _tags(text).items():
        if key in shapes:
            tag = re.sub(r' shape="[^"]*"', "", tag).replace(" />", f' shape="{fmt_shape(shapes[key])}" />')
        out.append(tag)
    _rewrite(con, text, out)
    return len(shapes)


def write_turn_speeds(out_root: Path, name: str, tmp: Path, lat_acc: float = TURN_LAT_ACC) -> int:
    """Make every connection explicit (:func:`explicit_connections`), then give each one through a
    junction its turn speed (see the module docstring); returns the number of connections."""
    import sumolib

    explicit_connections(out_root, name, tmp)
    ring_arcs(out_root, name, tmp)
    con = out_root / name / f"{name}.con.xml"
    # the speeds of an earlier run go first: built with them, an internal lane's speed (the limit
    # below) would be the cap itself, and a rerun would drop every cap as "at the lane's speed"
    con.write_text(re.sub(r' speed="[^"]*"', "", con.read_text(encoding="utf-8")), encoding="utf-8")
    net = sumolib.net.readNet(str(build_network(name, src_root=out_root, out_dir=tmp)), withInternal=True)
    text = con.read_text(encoding="utf-8")
    given = _tags(text)
    lines = []
    for key, tag in given.items():
        tag = re.sub(r' speed="[^"]*"', "", tag)
        c = next((c for c in net.getEdge(key[0]).getLanes()[int(key[2])].getOutgoing()
                  if c.getTo().getID() == key[1] and c.getToLane().getIndex() == int(key[3])), None)
        if c is None or not c.getViaLaneID():
            lines.append(tag)
            continue
        path, within, limit = connection_path(net, c)
        v = math.floor(turn_speed(path, lat_acc=lat_acc, limit=limit, within=within) * 100) / 100
        lines.append(tag.replace(" />", f' speed="{v:.2f}" />') if v < limit - 1e-6 else tag)
    _rewrite(con, text, lines)
    return len(lines)
