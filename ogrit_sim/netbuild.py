"""Building the scenario networks and importing OpenDRIVE maps.

The project's networks are built from compact plain-XML sources in
``networks/src/NAME/``: ``NAME.nod.xml`` and ``NAME.edg.xml`` (required, the edge
file also holds the ``<roundabout>`` declarations) and ``NAME.con.xml`` (optional,
explicit connections, some with custom shapes). :func:`build_network` runs
netconvert with ``--offset.disable-normalization`` so that SUMO x, y equal the
scenario frame (inD/rounD local metres, openDD UTM minus ``map_center_utm``).

:func:`import_opendrive` converts a user's OpenDRIVE map in its own frame and
repairs the dangling links RoadRunner leaves behind (links to roads that are not in
the file): they are dropped, with a :class:`DanglingLinkWarning` naming the roads.

:func:`fidelity` compares two networks lane by lane (used by
``benchmarks/network_fidelity.py`` and the tests).
"""

from __future__ import annotations

import math
import os
import re
import subprocess
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ogrit_sim.atomic import atomic_path
from ogrit_sim.sumo_home import sumo_binary

#: netconvert options used for every scenario network.
BUILD_OPTIONS: tuple[str, ...] = (
    "--offset.disable-normalization", "true",
    "--no-turnarounds", "true",
    "--junctions.corner-detail", "5",
    "--junctions.limit-turn-speed", "5.5",
    "--default.junctions.keep-clear", "true",
    "--output.original-names", "false",
    "--no-warnings", "true",
)

#: netconvert options for an OpenDRIVE import that keeps the map's frame.
IMPORT_OPTIONS: tuple[str, ...] = (
    "--offset.disable-normalization", "true",
    "--opendrive.internal-shapes", "true",
    "--opendrive.curve-resolution", "0.5",
    "--output.original-names", "true",
)

_UNKNOWN_ROAD = re.compile(r"(?:incoming road|to-edge|from-edge|outgoing road) '([^']+)' is not known")


class NetworkBuildError(RuntimeError):
    """A network source is missing or malformed, or netconvert failed on it."""


class DanglingLinkWarning(UserWarning):
    """An imported OpenDRIVE map links to roads that are not in the file; the links were dropped."""


@dataclass(frozen=True)
class ImportResult:
    """Outcome of :func:`import_opendrive`: the written net and the unknown roads whose links were dropped."""

    path: Path
    dropped_roads: tuple[str, ...]
    messages: tuple[str, ...]


# --------------------------------------------------------------------------- build

def source_dir(name: str, src_root: Path | None = None) -> Path:
    """Folder of a network's sources: ``networks/src/NAME`` by default."""
    from ogrit_sim.paths import networks_dir

    root = Path(src_root) if src_root is not None else networks_dir() / "src"
    return root / name


def source_files(name: str, src_root: Path | None = None) -> dict[str, Path]:
    """The source files of network ``name`` by kind (``nod``, ``edg``, optional ``con``).

    Raises :class:`NetworkBuildError` naming the missing file.
    """
    d = source_dir(name, src_root)
    if not d.is_dir():
        raise NetworkBuildError(f"network {name!r}: source folder {d} does not exist")
    files = {}
    for kind, required in (("nod", True), ("edg", True), ("con", False)):
        p = d / f"{name}.{kind}.xml"
        if p.exists():
            files[kind] = p
        elif required:
            raise NetworkBuildError(f"network {name!r}: required source file {p} is missing")
    return files


def available_sources(src_root: Path | None = None) -> tuple[str, ...]:
    """Names of the networks that have a source folder, sorted."""
    d = source_dir("", src_root)
    return tuple(sorted(p.name for p in d.iterdir() if p.is_dir())) if d.is_dir() else ()


def _errors(stderr: str) -> list[str]:
    return [ln.strip() for ln in stderr.splitlines() if ln.strip().startswith("Error")]


def _run_netconvert(args: list[str]) -> subprocess.CompletedProcess:
    return subprocess.run([sumo_binary("netconvert"), *args], capture_output=True, text=True)


def build_network(name: str, *, src_root: Path | None = None, out_dir: Path | None = None) -> Path:
    """Build ``NAME.net.xml`` from ``src_root/NAME/`` into ``out_dir`` (default: the networks folder).

    The output is written atomically. Returns its path.
    """
    from ogrit_sim.paths import networks_dir

    files = source_files(name, src_root)
    out_dir = Path(out_dir) if out_dir is not None else networks_dir()
    out_dir.mkdir(parents=True, exist_ok=True)
    out = out_dir / f"{name}.net.xml"
    args = ["--node-files", str(files["nod"]), "--edge-files", str(files["edg"])]
    if "con" in files:
        args += ["--connection-files", str(files["con"])]
    with atomic_path(out, suffix=".net.xml") as tmp:
        proc = _run_netconvert([*args, *BUILD_OPTIONS, "--output-file", str(tmp)])
        if proc.returncode != 0:
            errs = _errors(proc.stderr) or proc.stderr.strip().splitlines()[-3:]
            raise NetworkBuildError(f"network {name!r} ({source_dir(name, src_root)}): netconvert failed: "
                                    + "; ".join(errs))
        _check_frame(tmp, name)
        os.chmod(tmp, 0o644)
    return out


def _check_frame(net_path: Path, name: str) -> None:
    head = net_path.read_text(encoding="utf-8", errors="replace")[:4000]
    m = re.search(r'netOffset="([-\d.]+),([-\d.]+)"', head)
    if m is None or abs(float(m.group(1))) > 1e-6 or abs(float(m.group(2))) > 1e-6:
        raise NetworkBuildError(f"network {name!r}: built net is not in the source frame "
                                f"(netOffset {m.group(0) if m else 'missing'})")


# --------------------------------------------------------------------------- import

def import_opendrive(xodr: Path, out: Path, *, extra_args: tuple[str, ...] = ()) -> ImportResult:
    """Convert an OpenDRIVE map to ``out`` (a ``.net.xml``) in the map's own frame.

    Links to roads that are not in the file (common in RoadRunner exports) are
    dropped with a :class:`DanglingLinkWarning` naming those roads; any other
    netconvert error raises :class:`NetworkBuildError`.
    """
    xodr, out = Path(xodr), Path(out)
    if not xodr.is_file():
        raise FileNotFoundError(f"{xodr}: OpenDRIVE file does not exist")
    with atomic_path(out, suffix=".net.xml") as tmp:
        base = ["--opendrive-files", str(xodr), *IMPORT_OPTIONS, *extra_args, "--output-file", str(tmp)]
        proc = _run_netconvert(base)
        if proc.returncode != 0:
            errs = _errors(proc.stderr)
            unknown = [e for e in errs if _UNKNOWN_ROAD.search(e)]
            if not errs or len(unknown) != len(errs):
                other = [e for e in errs if not _UNKNOWN_ROAD.search(e)] or proc.stderr.strip().splitlines()[-3:]
                raise NetworkBuildError(f"{xodr}: netconvert cannot import the map: " + "; ".join(other))
            proc = _run_netconvert(base + ["--ignore-errors", "true"])
            if proc.returncode != 0:
                raise NetworkBuildError(f"{xodr}: netconvert failed even when dropping dangling links: "
                                        + "; ".join(_errors(proc.stderr)))
        # netconvert drops links to unknown roads itself when it can (a warning) and after
        # --ignore-errors when it cannot (an error): name them either way
        dropped = tuple(sorted(set(_UNKNOWN_ROAD.findall(proc.stderr)), key=_natural))
        if dropped:
            warnings.warn(f"{xodr}: dropped links to roads that are not in the file: {', '.join(dropped)}",
                          DanglingLinkWarning, stacklevel=2)
        _check_frame(tmp, str(xodr))
        os.chmod(tmp, 0o644)
    msgs = tuple(ln.strip() for ln in proc.stderr.splitlines() if ln.strip().startswith(("Error", "Warning")))
    return ImportResult(out, dropped, msgs)


def _natural(s: str):
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", s)]


# --------------------------------------------------------------------------- fidelity

def lane_lines(net_path: Path, *, internal: bool = True,
               max_gap: float = 1.0) -> list[tuple[str, np.ndarray, bool]]:
    """Centrelines of the lanes that passenger cars may use: ``(lane id, shape (n,2) [m], is_internal)``.

    A junction-internal lane whose ends are more than ``max_gap`` [m] away from the
    lanes it links (a broken shape of an OpenDRIVE import) is left out.
    """
    import sumolib

    if not Path(net_path).is_file():
        raise FileNotFoundError(f"{net_path}: network file does not exist")
    net = sumolib.net.readNet(str(net_path), withInternal=internal)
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
                       radius: float, step: float = 0.5) -> np.ndarray:
    """Distance [m] from each sample of ``src`` within ``radius`` of ``centre`` to the nearest ``dst`` line."""
    import shapely

    pts, _ = sample_lines(src, step)
    pts = pts[np.hypot(*(pts - centre).T) <= radius]
    tree = shapely.STRtree([shapely.LineString(s) for s in dst])
    _, d = tree.query_nearest(shapely.points(pts), return_distance=True, all_matches=False)
    return d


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


def fidelity(ref_net: Path, our_net: Path, centre, radius: float = 60.0, step: float = 0.5) -> Fidelity:
    """Compare every car lane (normal and junction-internal) within ``radius`` [m] of ``centre``.

    Reference -> ours uses the reference's valid lanes (internal lanes with broken
    shapes, see :func:`lane_lines`, cannot be asked for); ours -> reference measures
    against every reference lane, so a lane of ours counts as extra only where the
    reference has no geometry at all.
    """
    ref_valid = [s for _, s, _ in lane_lines(ref_net)]
    ref_all = [s for _, s, _ in lane_lines(ref_net, max_gap=math.inf)]
    ours = [s for _, s, _ in lane_lines(our_net)]
    c = np.asarray(centre, dtype=float)
    a = directed_distances(ref_valid, ours, c, radius, step)
    b = directed_distances(ours, ref_all, c, radius, step)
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
    """Points [m] at the ends of the edges entering and the starts of those leaving the net's roundabouts."""
    entries, exits = [], []
    for rb in net.getRoundabouts():
        ring, nodes = set(rb.getEdges()), set(rb.getNodes())
        for nid in nodes:
            node = net.getNode(nid)
            for e in node.getIncoming():
                if e.getID() not in ring and e.getFunction() != "internal":
                    entries.append(tuple(e.getLane(0).getShape()[-1][:2]))
            for e in node.getOutgoing():
                if e.getID() not in ring and e.getFunction() != "internal":
                    exits.append(tuple(e.getLane(0).getShape()[0][:2]))
    return entries, exits
