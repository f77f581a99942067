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
* openDD: the roundabout, which RoadRunner exports as one (or a few) junctions, is
  rebuilt as ring edges between arm nodes on a circle fitted to the outermost ring
  lane of the reference's internal lanes (1 or 2 lanes, as measured), with a
  ``<roundabout>`` declaration; entries feed the ring only; a reference link from an
  entry straight to an exit becomes a slip road where that entry or exit has no
  other way; an arm the reference leaves unlinked is joined to the ring.

Usage::

    python tools/author_networks.py [NAME ...] [--out networks/src] [--build]

The written sources are committed; ``ogrit-sim networks build`` turns them into nets.
"""

from __future__ import annotations

import argparse
import math
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from ogrit_sim.netbuild import build_network, import_opendrive
from recognizer.paths import networks_dir, shared_reference_dir
from recognizer.scenario import PAPER_SCENARIOS, load_scenario
from ogrit_sim.sumo_home import sumo_binary

SPEED = 13.89  # [m/s] 50 km/h
RING_SPEED = 8.33  # [m/s] 30 km/h
MAJOR, MINOR = 3, 1  # edge priorities

#: node ids (reference import) of the junctions whose connections are left to netconvert
GUESS_AT: dict[str, tuple[str, ...]] = {"neuweiler": ("0", "1", "2", "3")}
#: scenarios whose central junction is right-before-left
RIGHT_BEFORE_LEFT = ("frankenburg",)


class Plain:
    """The plain-XML form of a network (nodes, edges, connections) as ElementTrees."""

    def __init__(self, prefix: Path):
        self.nod = ET.parse(f"{prefix}.nod.xml").getroot()
        self.edg = ET.parse(f"{prefix}.edg.xml").getroot()
        self.con = ET.parse(f"{prefix}.con.xml").getroot()

    def edges(self) -> dict[str, ET.Element]:
        return {e.get("id"): e for e in self.edg.findall("edge")}

    def nodes(self) -> dict[str, ET.Element]:
        return {n.get("id"): n for n in self.nod.findall("node")}

    def connections(self) -> list[ET.Element]:
        return self.con.findall("connection")

    def drop_edge(self, eid: str) -> None:
        for e in self.edg.findall("edge"):
            if e.get("id") == eid:
                self.edg.remove(e)
        for c in self.connections():
            if eid in (c.get("from"), c.get("to")):
                self.con.remove(c)

    def add_connection(self, frm: str, to: str, from_lane: int, to_lane: int) -> None:
        ET.SubElement(self.con, "connection", {"from": frm, "to": to, "fromLane": str(from_lane),
                                               "toLane": str(to_lane)})

    def write(self, out_dir: Path, name: str) -> None:
        out_dir.mkdir(parents=True, exist_ok=True)
        for kind, root in (("nod", self.nod), ("edg", self.edg), ("con", self.con)):
            _strip(root)
            ET.indent(root, space="    ")
            text = ET.tostring(root, encoding="unicode")
            head = (f'<?xml version="1.0" encoding="UTF-8"?>\n<!-- {name}: project network source, written by '
                    f'tools/author_networks.py from facts measured on the reference map; edit by hand or '
                    f're-run the tool -->\n')
            tmp = out_dir / f".{name}.{kind}.xml.tmp"
            tmp.write_text(head + text + "\n", encoding="utf-8")
            tmp.replace(out_dir / f"{name}.{kind}.xml")


def _strip(root: ET.Element) -> None:
    for k in list(root.attrib):
        if k.startswith("{"):
            del root.attrib[k]
    for el in list(root.iter()):
        for p in el.findall("param"):
            el.remove(p)
        for ln in el.findall("lane"):
            if set(ln.attrib) == {"index"} and not len(ln):
                el.remove(ln)
        if not len(el):
            el.text = None


def shape_of(el: ET.Element) -> np.ndarray:
    return np.array([[float(v) for v in p.split(",")[:2]] for p in el.get("shape").split()])


def fmt_shape(pts) -> str:
    return " ".join(f"{x:.2f},{y:.2f}" for x, y in pts)


# --------------------------------------------------------------------------- measuring

def reference_plain(name: str, tmp: Path) -> tuple[Path, Plain]:
    """Import the reference map of ``name`` and dump it as plain XML in ``tmp``."""
    ref = shared_reference_dir()
    if ref is None:
        raise SystemExit("author_networks: ../shared/reference is not present (set OGRIT_SIM_SHARED)")
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        net = import_opendrive(ref / "ogrit_maps" / f"{name}.xodr", tmp / f"{name}.ref.net.xml").path
    subprocess.run([sumo_binary("netconvert"), "-s", str(net), "--plain-output-prefix", str(tmp / name),
                    "--offset.disable-normalization", "true", "--no-warnings", "true"],
                   check=True, capture_output=True)
    return net, Plain(tmp / name)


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
        a, b = (_centreline(net.getEdge(e.get("id"))) for e in (ins[0], outs[0]))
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
    from ogrit_sim.netcoverage import forward_shape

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
    :func:`ogrit_sim.netcoverage.drop_reversals`)."""
    from ogrit_sim.netcoverage import drop_reversals

    elements = [*p.edg.findall("edge"), *(ln for e in p.edg.findall("edge") for ln in e.findall("lane")),
                *p.connections()]
    for el in elements:
        if el.get("shape"):
            pts = shape_of(el)
            clean = drop_reversals(pts)
            if len(clean) != len(pts):
                el.set("shape", fmt_shape(clean))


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
    no_reversals(p)
    rename(p)
    p.write(out_root / name, name)
    attach_connection_shapes(out_root, name, tmp)
    return out_root / name


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("names", nargs="*", default=list(PAPER_SCENARIOS))
    ap.add_argument("--out", type=Path, default=None, help="sources root (default networks/src)")
    ap.add_argument("--build", action="store_true", help="also build the nets into the networks folder")
    args = ap.parse_args(argv)
    out_root = args.out or networks_dir() / "src"
    with tempfile.TemporaryDirectory() as t:
        for name in args.names:
            d = author(name, out_root, Path(t))
            print(f"{name}: wrote {d}")
            if args.build:
                print(f"{name}: built {build_network(name, src_root=out_root, out_dir=out_root.parent)}")
    return 0



# --------------------------------------------------------------------------- openDD rings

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


def rebuild_ring(p: Plain, ref_net: Path, scenario, *, ring_speed: float) -> None:
    """Replace the reference's roundabout junction(s) by ring edges between arm nodes."""
    import sumolib

    net = sumolib.net.readNet(str(ref_net), withInternal=True)
    guess = scenario.goal_points.mean(0)
    junction = roundabout_junction(net, guess)
    centre, radii, ccw = fit_ring(net, [junction], guess)
    cluster, ring_edges = ring_cluster(net, junction, centre, radii)
    if len(cluster) > 1:  # the ring spans several reference junctions: refit on all of them
        centre, radii, ccw = fit_ring(net, [net.getNode(n) for n in cluster], centre)
        cluster, ring_edges = ring_cluster(net, junction, centre, radii)
    r_mid, r_join = float(np.mean(radii)), max(radii) + 2.0
    edges = p.edges()
    shapes = {}  # connection shapes by (from, to)
    for c in p.connections():
        if c.get("shape"):
            shapes.setdefault(c.get("from"), []).append((c.get("to"), shape_of(c)))
    attach = []  # (angle, approach points, kind, edge id)
    entries = [k for k, e in edges.items() if k not in ring_edges and e.get("to") in cluster]
    exits = [k for k, e in edges.items() if k not in ring_edges and e.get("from") in cluster]
    def joins_ring(s: np.ndarray, from_end: bool) -> bool:
        return not math.isnan(_ring_attach(s, centre, r_join, from_end)[0])

    on_ring_in = {f for f in entries for _, s in shapes.get(f, []) if joins_ring(s, False)}
    on_ring_out = {t for lst in shapes.values() for t, s in lst if t in exits and joins_ring(s, True)}
    # a link from an entry straight to an exit is kept as a slip road only where the entry or
    # the exit has no other way (a separate slip road); otherwise the right turn uses the ring
    bypasses = [(f, t, s) for f in entries for t, s in shapes.get(f, [])
                if t in exits and not joins_ring(s, False) and (f not in on_ring_in or t not in on_ring_out)]
    split_in = {f for f, _, _ in bypasses}
    split_out = {t for _, t, _ in bypasses}
    base: dict[str, np.ndarray] = {}
    for eid in entries:
        cands = [c for c in (_ring_attach(s, centre, r_join, False) for _, s in shapes.get(eid, []))
                 if not math.isnan(c[0])]
        target = _split(p, eid, "in", net) if eid in split_in else eid
        if cands:
            attach.append((*max(cands, key=lambda c: len(c[1])), "in", target))
        elif eid not in split_in:  # the reference gives it no link: join it to the ring just downstream
            end = _centreline(net.getEdge(eid))[-1]
            ang = math.atan2(*(end - centre)[::-1]) + (0.25 if ccw else -0.25)
            attach.append((ang, np.empty((0, 2)), "in", eid))
            print(f"{scenario.name}: entry {eid} has no link in the reference; joined to the ring", file=sys.stderr)
        if target != eid and cands:
            base[target] = np.asarray([_end(p, eid, "in")])
        elif target != eid:
            p.drop_edge(target)
    for eid in exits:
        cands = [c for c in (_ring_attach(s, centre, r_join, True) for lst in shapes.values() for t, s in lst
                             if t == eid) if not math.isnan(c[0])]
        target = _split(p, eid, "out", net) if eid in split_out else eid
        if cands:
            attach.append((*max(cands, key=lambda c: len(c[1])), "out", target))
        elif eid not in split_out:  # the reference gives it no link: leave the ring just upstream
            start = _centreline(net.getEdge(eid))[0]
            ang = math.atan2(*(start - centre)[::-1]) - (0.25 if ccw else -0.25)
            attach.append((ang, np.empty((0, 2)), "out", eid))
            print(f"{scenario.name}: exit {eid} has no link in the reference; joined to the ring", file=sys.stderr)
        if target != eid and cands:
            base[target] = np.asarray([_end(p, eid, "out")])
        elif target != eid:
            p.drop_edge(target)
    for f, to, s in bypasses:  # links that leave an entry straight for an exit (right-turn bypass)
        a, b = _end(p, f, "in"), _end(p, to, "out")
        ET.SubElement(p.edg, "edge", {"id": f"{f}_to_{to}", "from": f"div_{f}", "to": f"mrg_{to}",
                                      "priority": str(MINOR), "numLanes": "1", "speed": f"{SPEED:.2f}",
                                      "spreadType": "center", "shape": fmt_shape(np.vstack([a, s, b]))})
        shapes.pop(f, None)
    for eid in ring_edges:
        p.drop_edge(eid)
    for c in p.connections():
        e = p.edges().get(c.get("from"))
        if e is None or e.get("to") in cluster or c.get("from") in entries:
            p.con.remove(c)
    for n in list(p.nod.findall("node")):
        if n.get("id") in cluster:
            p.nod.remove(n)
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
    s = _centreline(net.getEdge(eid))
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


def _centreline(ref_edge) -> np.ndarray:
    """Centre line [m] of a reference edge: the mean of its outer lane centrelines (same point count)."""
    a = np.asarray(ref_edge.getLanes()[0].getShape())[:, :2]
    b = np.asarray(ref_edge.getLanes()[-1].getShape())[:, :2]
    return (a + b) / 2 if a.shape == b.shape else a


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
            s = base[eid] if eid in base else _centreline(net.getEdge(eid))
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


if __name__ == "__main__":
    sys.exit(main())
