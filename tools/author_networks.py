"""Maintainer tool: measure the reference OpenDRIVE maps and write the project's network sources.

Needs ``../shared/reference/ogrit_maps`` (or ``$OGRIT_SIM_SHARED``) and SUMO. For
each scenario it imports the reference map to a temporary folder (netconvert, the
map's own frame), dumps it as plain XML, and applies the project's own modelling:

* car lanes only (restricted / sidewalk lanes dropped; where an edge loses a lane the
  others keep the reference centrelines), clean ids (``j*`` nodes, ``e<road>`` /
  ``e<road>r`` edges, ``ring<i>_<j>`` ring edges), 50 km/h (rings 30 km/h);
* right of way from the scenario's goal types: roads whose goals are reached
  ``straight-on`` are major, the others minor; Frankenburg is right-before-left;
* no turn-arounds at the map border: u-turn links dropped, RoadRunner's border
  loops split into two dead ends;
* per place fixes: Heckstrasse's side road as one edge (no u-turn: the reference junction has
  no u-turn lane); Neuweiler's four slip roads connected to their arms and the ring's
  lanes left to netconvert (the reference's internal shapes cut across the island);
* inD approaches extended (:func:`extend_approaches`): every road ending on the map's rim
  continues straight for ``APPROACH_EXTENSION`` m beyond the recorded area, so that traffic
  reaches the junction at the speed it drives, and a vehicle exists at least 8 s before it
  reaches a junction (the closed loop's cases need that; recordings and the extraction's Frame
  stream stay clipped to the scenario's ``recorded_area``);
* lanes and turns (``tools/author_turns.py``): lanes wider than 3.75 m narrowed (centre kept);
  custom connection shapes despiked and smoothed, every
  junction connection's speed from its tightest radius (``sqrt(a_lat * R_min)``), ring connections
  that shift lanes inside a ring node dropped where the lane also goes straight on;
* openDD: the roundabout, which RoadRunner exports as one (or a few) junctions, is
  rebuilt as ring edges between arm nodes on a circle fitted to the outermost ring
  lane of the reference's internal lanes (1 or 2 lanes, as measured), with a
  ``<roundabout>`` declaration; entries feed the ring only; a reference link from an
  entry straight to an exit becomes a slip road where that entry or exit has no
  other way; an arm the reference leaves unlinked is joined to the ring.

Usage::

    python tools/author_networks.py [NAME ...] [--out networks/src] [--build]
    python tools/author_networks.py NAME ... --extend-only [--build]   # extend the committed sources once
    python tools/author_networks.py NAME ... --separate-only [--build]   # keep unguarded links apart

The written sources are committed; ``ogrit-sim networks build`` turns them into nets.
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from author_plain import (MAJOR, MINOR, RING_SPEED, SPEED, Plain, centreline,  # tools/ is on sys.path (script)
                          fmt_shape, reference_plain, shape_of)
from author_rings import rebuild_ring
from author_turns import (merge_pass_through, narrow_wide_lanes, separate_unguarded, smooth_broken_edges,
                          tidy_connection_shapes, write_turn_speeds)
from ogrit_sim.networks.build import build_network
from recognizer.paths import networks_dir
from recognizer.scenario import PAPER_SCENARIOS, load_scenario

#: node ids (reference import) of the junctions whose connections are left to netconvert
GUESS_AT: dict[str, tuple[str, ...]] = {"neuweiler": ("0", "1", "2", "3")}
#: scenarios whose central junction is right-before-left
RIGHT_BEFORE_LEFT = ("frankenburg",)
#: scenarios whose roads on the rim are extended beyond the recorded area, and by how much [m]
EXTENDED = ("heckstrasse", "bendplatz", "frankenburg", "neuweiler")
APPROACH_EXTENSION = 120.0


# --------------------------------------------------------------------------- generic modelling

def car_lanes_only(p: Plain, ref_net: Path) -> None:
    """Drop lanes cars may not use and re-index lanes and connections.

    Where an edge loses a lane, the remaining lanes keep the reference's lane
    centrelines as explicit shapes (otherwise netconvert would re-spread them).
    """
    import sumolib

    net = sumolib.net.readNet(str(ref_net))
    for e in list(p.edg.findall("edge")):
        lanes = e.findall("lane")
        keep = [ln for ln in lanes if ln.get("disallow") != "all" and ln.get("type") in (None, "driving")]
        if not keep:
            p.drop_edge(e.get("id"))
            continue
        remap = {int(ln.get("index")): i for i, ln in enumerate(keep)}
        for ln in lanes:
            if ln not in keep:
                e.remove(ln)
        shift = len(keep) != len(lanes)
        for i, ln in enumerate(keep):
            if shift:
                ref_lane = net.getEdge(e.get("id")).getLane(int(ln.get("index")))
                ln.set("shape", fmt_shape(np.asarray(ref_lane.getShape())[:, :2]))
                ln.set("width", f"{ref_lane.getWidth():.2f}")
            ln.set("index", str(i))
            ln.attrib.pop("type", None)
        e.set("numLanes", str(len(keep)))
        e.attrib.pop("type", None)
        for c in p.connections():
            if c.get("from") == e.get("id"):
                if int(c.get("fromLane")) not in remap:
                    p.con.remove(c)
                else:
                    c.set("fromLane", str(remap[int(c.get("fromLane"))]))
            elif c.get("to") == e.get("id"):
                if int(c.get("toLane")) not in remap:
                    p.con.remove(c)
                else:
                    c.set("toLane", str(remap[int(c.get("toLane"))]))


def drop_border_turnarounds(p: Plain) -> None:
    """Remove u-turn links at nodes joining only one road's two directions (map borders)."""
    edges = p.edges()
    for c in p.connections():
        a, b = edges.get(c.get("from")), edges.get(c.get("to"))
        if a is None or b is None:
            continue
        node = a.get("to")
        deg = sum(1 for e in edges.values() if node in (e.get("from"), e.get("to")))
        if deg == 2 and b.get("from") == node and b.get("to") == a.get("from"):
            p.con.remove(c)


def split_border_loops(p: Plain, ref_net: Path) -> None:
    """Map-border loops (RoadRunner joins an outgoing and an incoming road by a u-turn at the
    map's edge): give each road its own dead-end node and drop the u-turn link.

    The two roads keep the reference's whole lane geometry (the plain dump gives them only a
    stub of their shape next to the inner node; rdb1's roads 35/-16 and rdb3's 21/-9 were
    otherwise cut to 2 m)."""
    import sumolib

    net = sumolib.net.readNet(str(ref_net))
    edges = p.edges()
    for nid, node in p.nodes().items():
        ins = [e for e in edges.values() if e.get("to") == nid]
        outs = [e for e in edges.values() if e.get("from") == nid]
        if len(ins) != 1 or len(outs) != 1 or road_of(ins[0].get("id")) == road_of(outs[0].get("id")):
            continue
        pa, pb = _edge_line(p, ins[0]), _edge_line(p, outs[0])
        u, v = pa[-1] - pa[-2], pb[1] - pb[0]
        if u @ v >= -0.5 * np.hypot(*u) * np.hypot(*v):  # not a turn-around (> 120 deg)
            continue
        a, b = (centreline(net.getEdge(e.get("id"))) for e in (ins[0], outs[0]))
        for c in p.connections():
            if c.get("from") == ins[0].get("id") and c.get("to") == outs[0].get("id"):
                p.con.remove(c)
        end = f"{nid}_end"
        ET.SubElement(p.nod, "node", {"id": end, "x": f"{a[-1][0]:.2f}", "y": f"{a[-1][1]:.2f}",
                                      "type": "dead_end"})
        node.set("x", f"{b[0][0]:.2f}")
        node.set("y", f"{b[0][1]:.2f}")
        node.set("type", "dead_end")
        ins[0].set("to", end)
        for e, line in ((ins[0], a), (outs[0], b)):
            _keep_reference_geometry(e, line, net.getEdge(e.get("id")))


def _keep_reference_geometry(e: ET.Element, line: np.ndarray, ref_edge) -> None:
    """Give edge ``e`` the centre line ``line`` [m] and its lanes the reference's lane shapes,
    without the stubs that double back (rdb1's road 35 starts 3.5 m the wrong way)."""
    from ogrit_sim.networks.coverage import forward_shape

    e.set("shape", fmt_shape(forward_shape(line)))
    e.set("spreadType", "center")
    ref_lanes = ref_edge.getLanes()
    for ln in e.findall("lane"):
        i = int(ln.get("index"))
        if i < len(ref_lanes):
            ln.set("shape", fmt_shape(forward_shape(np.asarray(ref_lanes[i].getShape())[:, :2])))


def _edge_line(p: Plain, e: ET.Element) -> np.ndarray:
    """An edge's shape [m], or the straight line between its nodes when it has none."""
    if e.get("shape"):
        return shape_of(e)
    n = p.nodes()
    return np.array([[float(n[e.get(k)].get("x")), float(n[e.get(k)].get("y"))] for k in ("from", "to")])


def road_of(edge_id: str) -> str:
    return edge_id.lstrip("-").split("#")[0]


def set_priorities(p: Plain, name: str) -> None:
    """Major roads: those whose scenario goals are reached straight on; all others minor."""
    sc = load_scenario(name)
    lines = {eid: shape_of(e) for eid, e in p.edges().items() if e.get("shape")}
    major, minor = set(), set()
    for g in sc.goals:
        eid = min(lines, key=lambda k: _dist(lines[k], np.array([g.x, g.y])))
        (major if "straight-on" in g.types else minor).add(road_of(eid))
    for eid, e in p.edges().items():
        e.set("priority", str(MAJOR if road_of(eid) in major and major != minor else MINOR))
        e.set("speed", f"{SPEED:.2f}")


def _dist(line: np.ndarray, pt: np.ndarray) -> float:
    import shapely

    return float(shapely.LineString(line).distance(shapely.Point(pt)))


def guess_connections_at(p: Plain, nodes: tuple[str, ...]) -> None:
    """Let netconvert compute the connections (and their shapes) of the given nodes."""
    edges = p.edges()
    for c in p.connections():
        e = edges.get(c.get("from"))
        if e is not None and e.get("to") in nodes:
            p.con.remove(c)


def rename(p: Plain) -> None:
    """Clean ids: nodes ``j0..``, edges ``e<road>[r][_<part>]``, everywhere they are referenced."""
    nodes = sorted(p.nodes(), key=lambda s: [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", s)])
    nmap = {n: (n if n.startswith("ring") else f"j{i}") for i, n in enumerate(nodes)}
    def clean(eid: str) -> str:
        if eid.startswith("ring"):
            return eid
        if "_to_" in eid:  # slip road between an entry and an exit
            return "_to_".join(clean(part) for part in eid.split("_to_"))
        if eid.endswith("_ring"):  # approach between a split arm and the ring
            return clean(eid[: -len("_ring")]) + "_ring"
        base = "e" + road_of(eid) + ("r" if eid.startswith("-") else "")
        return base + ("_" + eid.split("#")[1] if "#" in eid else "")

    emap = {eid: clean(eid) for eid in p.edges()}
    if len(set(emap.values())) != len(emap):
        raise RuntimeError("author_networks: cleaned edge ids collide")
    for n in p.nod.findall("node"):
        n.set("id", nmap[n.get("id")])
    for e in p.edg.findall("edge"):
        e.set("id", emap[e.get("id")])
        e.set("from", nmap[e.get("from")])
        e.set("to", nmap[e.get("to")])
    for r in p.edg.findall("roundabout"):
        r.set("nodes", " ".join(nmap[n] for n in r.get("nodes").split()))
        r.set("edges", " ".join(emap[e] for e in r.get("edges").split()))
    for c in p.connections():
        c.set("from", emap[c.get("from")])
        c.set("to", emap[c.get("to")])


# --------------------------------------------------------------------------- per place

def heckstrasse(p: Plain) -> None:
    """Side road: the reference splits it into road 0 and a loop through the junction (road 9).

    Merge ``0 -> -9#0 -> -9#1`` into one incoming edge, keep the direct links of road 0
    (their shapes start where road 9 ends), drop the links of road 9 (the reference's
    shapes for them run backwards). No u-turn link is added: the reference junction offers none
    (its connections from the south-east arm lead to roads 0 and 1 only), so no u-turn goal is
    generated from any approach.
    """
    e = p.edges()
    merged = np.vstack([shape_of(e["0"]), shape_of(e["-9#0"])[1:], shape_of(e["-9#1"])[1:]])
    for c in p.connections():
        if c.get("from") == "-9#1":
            p.con.remove(c)
    e["0"].set("shape", fmt_shape(merged))
    e["0"].set("to", e["-9#1"].get("to"))
    for eid in ("-9#0", "-9#1"):
        p.drop_edge(eid)
    for n in list(p.nod.findall("node")):
        if n.get("id") == "9#1":
            p.nod.remove(n)


def neuweiler(p: Plain) -> None:
    """Connect the four slip roads (dead ends in the reference import) to their arms.

    W->S and E->N leave the rightmost approach lane; S->E and N->W merge into the
    rightmost exit lane (the ring exit then uses the lane beside it).
    """
    e = p.edges()
    e["-2"].set("from", "1.0")
    e["-9"].set("to", "1.0")
    e["-7"].set("from", "6.5")
    e["-4"].set("to", "6.5")
    for c in p.connections():
        if c.get("from") in ("0", "5"):
            p.con.remove(c)
    for frm, straight, slip in (("0", "1", "-2"), ("5", "6", "-7")):
        p.add_connection(frm, slip, 0, 0)
        p.add_connection(frm, straight, 1, 0)
        p.add_connection(frm, straight, 2, 1)
    p.add_connection("-9", "-0", 0, 0)
    p.add_connection("-4", "-5", 0, 0)
    for n in list(p.nod.findall("node")):
        if n.get("id") in ("2.0", "9.0", "7.5", "5.4"):
            p.nod.remove(n)


def right_before_left(p: Plain) -> None:
    """The central node (most edges) is a right-before-left junction."""
    edges = p.edges().values()
    deg = {n: sum(1 for e in edges if n in (e.get("from"), e.get("to"))) for n in p.nodes()}
    centre = max(deg, key=deg.get)
    p.nodes()[centre].set("type", "right_before_left")


# --------------------------------------------------------------------------- driver

DETACHED_SHAPE = 6.0  # [m] a custom connection shape whose end is farther from its lane is dropped


def _fix_connection_shape(tag: str, net) -> str:
    """One ``<connection .../>`` of a source, its custom shape made to run from the incoming
    lane's end to the outgoing lane's start (see :func:`attach_connection_shapes`)."""
    sh = re.search(r' shape="([^"]+)"', tag)
    if not sh:
        return tag
    attr = dict(re.findall(r'(\w+)="([^"]*)"', tag))
    end_in = np.asarray(net.getEdge(attr["from"]).getLanes()[int(attr["fromLane"])].getShape()[-1][:2])
    start_out = np.asarray(net.getEdge(attr["to"]).getLanes()[int(attr["toLane"])].getShape()[0][:2])
    pts = np.array([[float(v) for v in q.split(",")[:2]] for q in sh.group(1).split()])
    fwd = (np.hypot(*(pts[0] - end_in)), np.hypot(*(pts[-1] - start_out)))
    rev = (np.hypot(*(pts[-1] - end_in)), np.hypot(*(pts[0] - start_out)))
    if sum(rev) < sum(fwd):
        pts, fwd = pts[::-1], rev
    if max(fwd) > DETACHED_SHAPE:
        return tag.replace(sh.group(0), "")
    body = pts[1:] if fwd[0] < 0.5 else pts
    body = body[:-1] if fwd[1] < 0.5 else body
    return tag.replace(sh.group(1), fmt_shape(np.vstack([end_in[None], body, start_out[None]])))


def attach_connection_shapes(out_root: Path, name: str, tmp: Path) -> None:
    """netconvert's plain output of an OpenDRIVE import gives some custom junction shapes
    backwards (lanes left of a road's reference line) or detached from their lanes, which
    makes vehicles jump metres. Build the sources once, then reverse backwards shapes, add
    the exact lane ends, and drop shapes detached by more than ``DETACHED_SHAPE`` (netconvert
    then computes that junction lane)."""
    import sumolib

    net = sumolib.net.readNet(str(build_network(name, src_root=out_root, out_dir=tmp)))
    con = out_root / name / f"{name}.con.xml"
    text = re.sub(r"<connection [^>]*/>", lambda m: _fix_connection_shape(m.group(0), net),
                  con.read_text(encoding="utf-8"))
    con.write_text(text, encoding="utf-8")


def no_reversals(p: Plain) -> None:
    """Remove the stubs where an edge, lane or connection shape turns back on itself (see
    :func:`ogrit_sim.networks.coverage.drop_reversals`)."""
    from ogrit_sim.networks.coverage import drop_reversals

    elements = [*p.edg.findall("edge"), *(ln for e in p.edg.findall("edge") for ln in e.findall("lane")),
                *p.connections()]
    for el in elements:
        if el.get("shape"):
            pts = shape_of(el)
            clean = drop_reversals(pts)
            if len(clean) != len(pts):
                el.set("shape", fmt_shape(clean))


def _unit(v: np.ndarray) -> np.ndarray:
    return v / max(float(np.hypot(*v)), 1e-9)


ARM_RADIUS = 20.0  # [m] rim nodes this close to each other belong to one arm (slip roads beside the road)


def extend_approaches(p: Plain, length: float = APPROACH_EXTENSION) -> list[str]:
    """Move every node on the map's rim (a node joined to one other node only) ``length`` [m]
    outwards and extend the edges (and explicit lane shapes) that start or end there straight on,
    all nodes of one arm (within ``ARM_RADIUS``) along the arm's mean direction, so that the roads
    of an arm stay side by side; returns the moved nodes. Edge ids stay the same."""
    edges, nodes = p.edges(), p.nodes()
    xy = {n: np.array([float(el.get("x")), float(el.get("y"))]) for n, el in nodes.items()}
    neighbours: dict[str, set[str]] = {}
    for e in edges.values():
        neighbours.setdefault(e.get("from"), set()).add(e.get("to"))
        neighbours.setdefault(e.get("to"), set()).add(e.get("from"))
    rim = sorted(n for n, nb in neighbours.items() if len(nb) == 1 and n in nodes)
    for e in edges.values():  # an edge without a shape runs straight between its nodes: make it explicit
        if not e.get("shape") and (e.get("from") in rim or e.get("to") in rim):
            e.set("shape", fmt_shape([xy[e.get("from")], xy[e.get("to")]]))
    out_dir: dict[str, np.ndarray] = {}
    for nid in rim:
        dirs = [_unit(shape_of(e)[0] - shape_of(e)[1]) for e in edges.values() if e.get("from") == nid]
        dirs += [_unit(shape_of(e)[-1] - shape_of(e)[-2]) for e in edges.values() if e.get("to") == nid]
        out_dir[nid] = _unit(np.mean(dirs, axis=0))
    arm = {n: _unit(np.mean([out_dir[m] for m in rim if np.hypot(*(xy[m] - xy[n])) < ARM_RADIUS], axis=0))
           for n in rim}
    for e in edges.values():
        for el in [e, *e.findall("lane")]:
            if not el.get("shape"):
                continue
            pts = shape_of(el)
            if e.get("from") in rim:
                pts = np.vstack([pts[0] + length * arm[e.get("from")], pts])
            if e.get("to") in rim:
                pts = np.vstack([pts, pts[-1] + length * arm[e.get("to")]])
            el.set("shape", fmt_shape(pts))
    for nid in rim:
        moved = xy[nid] + length * arm[nid]
        nodes[nid].set("x", f"{moved[0]:.2f}")
        nodes[nid].set("y", f"{moved[1]:.2f}")
    loc = p.nod.find("location")
    if loc is not None:  # the boundary of every node and shape point
        pts = [shape_of(el) for e in edges.values() for el in [e, *e.findall("lane")] if el.get("shape")]
        pts.append(np.array([[float(n.get("x")), float(n.get("y"))] for n in nodes.values()]))
        allp = np.vstack(pts)
        box = f"{allp[:, 0].min():.2f},{allp[:, 1].min():.2f},{allp[:, 0].max():.2f},{allp[:, 1].max():.2f}"
        loc.set("convBoundary", box)
        loc.set("origBoundary", box)
    return rim


def author(name: str, out_root: Path, tmp: Path) -> Path:
    """Write ``out_root/NAME/NAME.{nod,edg,con}.xml`` for scenario ``name``."""
    ref_net, p = reference_plain(name, tmp)
    car_lanes_only(p, ref_net)
    drop_border_turnarounds(p)
    split_border_loops(p, ref_net)
    if name == "heckstrasse":
        heckstrasse(p)
    elif name == "neuweiler":
        neuweiler(p)
    set_priorities(p, name)
    if name in RIGHT_BEFORE_LEFT:
        right_before_left(p)
    if name in GUESS_AT:
        guess_connections_at(p, GUESS_AT[name])
    if name.startswith("rdb"):
        rebuild_ring(p, ref_net, load_scenario(name), ring_speed=RING_SPEED)
        drop_border_turnarounds(p)
    if name == "neuweiler":
        for r in p.edg.findall("roundabout"):
            for eid in r.get("edges").split():
                p.edges()[eid].set("speed", f"{RING_SPEED:.2f}")
    merge_pass_through(p)
    no_reversals(p)
    smooth_broken_edges(p)
    rename(p)
    if name in EXTENDED:
        extend_approaches(p)
    p.write(out_root / name, name)
    attach_connection_shapes(out_root, name, tmp)
    narrow_wide_lanes(out_root, name, tmp)
    tidy_connection_shapes(out_root, name, tmp)
    separate_unguarded(out_root, name, tmp)
    write_turn_speeds(out_root, name, tmp)
    return out_root / name


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("names", nargs="*", default=list(PAPER_SCENARIOS))
    ap.add_argument("--out", type=Path, default=None, help="sources root (default networks/src)")
    ap.add_argument("--build", action="store_true", help="also build the nets into the networks folder")
    ap.add_argument("--extend-only", action="store_true",
                    help="only extend the approaches of the existing sources (once: it extends again if rerun)")
    ap.add_argument("--separate-only", action="store_true",
                    help="only leave the shapes of unguarded overlapping junction links of the existing sources to "
                         "netconvert and write the turn speeds again (a no-op where there are none)")
    args = ap.parse_args(argv)
    out_root = args.out or networks_dir() / "src"
    with tempfile.TemporaryDirectory() as t:
        for name in args.names:
            if args.extend_only:
                d = out_root / name
                p = Plain(d / name)
                moved = extend_approaches(p)
                p.write(d, name)
                print(f"{name}: extended the roads at {', '.join(moved)} by {APPROACH_EXTENSION:g} m in {d}")
            elif args.separate_only:
                dropped = separate_unguarded(out_root, name, Path(t))
                if dropped:
                    write_turn_speeds(out_root, name, Path(t))
                print(f"{name}: left {len(dropped)} connection shape(s) to netconvert"
                      + (f" ({', '.join(f'{a}->{b}' for a, b in dropped)})" if dropped else ""))
            else:
                d = author(name, out_root, Path(t))
                print(f"{name}: wrote {d}")
            if args.build:
                print(f"{name}: built {build_network(name, src_root=out_root, out_dir=out_root.parent)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
