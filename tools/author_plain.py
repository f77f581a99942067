"""The plain-XML form of a network (read from the reference map) and its shape helpers, for ``tools/author_networks.py``
and ``tools/author_rings.py`` (``tools/`` is on ``sys.path`` when they run as scripts).
"""

from __future__ import annotations

import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from ogrit_sim.networks.build import import_opendrive
from ogrit_sim.bridge.sumo_home import sumo_binary
from recognizer.paths import shared_reference_dir

SPEED = 13.89  # [m/s] 50 km/h
RING_SPEED = 8.33  # [m/s] 30 km/h
MAJOR, MINOR = 3, 1  # edge priorities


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


def centreline(ref_edge) -> np.ndarray:
    """Centre line [m] of a reference edge: the mean of its outer lane centrelines (same point count)."""
    a = np.asarray(ref_edge.getLanes()[0].getShape())[:, :2]
    b = np.asarray(ref_edge.getLanes()[-1].getShape())[:, :2]
    return (a + b) / 2 if a.shape == b.shape else a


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
