"""Where a sample of traffic lies on a SUMO network: in a junction, and how far from its lane's centre.

:class:`NetworkZones` answers the two questions :func:`ogrit_sim.traffic.realism.measure` asks, for
simulated and recorded samples alike (both are in the scenario's frame):

* *in a junction*: inside the shape of a junction where three or more roads meet (SUMO's junction
  polygons), or, at a roundabout, inside the ring's outer edge + ``RING_MARGIN``;
* *lane offset*: the distance [m] from the nearest centre line of a normal car lane whose direction
  is within ``LANE_ANGLE`` of the heading, NaN beyond ``LANE_RANGE``.

>>> zones = NetworkZones.from_net(load_scenario("heckstrasse").network_path)  # doctest: +SKIP
>>> zones.in_junction(np.array([40.0]), np.array([-30.0]))  # doctest: +SKIP
array([ True])
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

RING_MARGIN = 4.0  # [m] beyond the ring's outer lane edge
LANE_ANGLE = math.radians(45.0)  # [rad]
LANE_RANGE = 3.0  # [m]
_CHUNK = 2048  # samples per block of the vectorised distance


@dataclass(frozen=True, eq=False)
class NetworkZones:
    """The junction area (a shapely geometry) and the car lanes' centre-line segments of a network."""

    junctions: object  # shapely (Multi)Polygon
    seg_a: np.ndarray  # (m, 2) [m] segment starts
    seg_d: np.ndarray  # (m, 2) [m] segment vectors
    seg_heading: np.ndarray  # (m,) [rad]

    @classmethod
    def from_net(cls, path: str | Path) -> "NetworkZones":
        """The zones of the ``.net.xml`` at ``path`` (cached per file and modification time)."""
        p = Path(path)
        return _zones(str(p), p.stat().st_mtime_ns)

    def in_junction(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Bool (n,): which points (x, y) [m] lie in a junction."""
        import shapely

        return shapely.contains_xy(self.junctions, np.asarray(x, float), np.asarray(y, float))

    def lane_offset(self, x: np.ndarray, y: np.ndarray, heading: np.ndarray) -> np.ndarray:
        """(n,) [m]: distance from the nearest lane centre of matching direction (NaN: none near)."""
        pts = np.column_stack([np.asarray(x, float), np.asarray(y, float)])
        h = np.asarray(heading, float)
        out = np.full(len(pts), np.nan)
        dd = np.einsum("ij,ij->i", self.seg_d, self.seg_d)
        for lo in range(0, len(pts), _CHUNK):
            p, hh = pts[lo:lo + _CHUNK], h[lo:lo + _CHUNK]
            rel = p[:, None, :] - self.seg_a[None, :, :]  # (k, m, 2)
            u = np.clip(np.einsum("kmj,mj->km", rel, self.seg_d) / np.maximum(dd, 1e-12), 0.0, 1.0)
            near = rel - u[..., None] * self.seg_d[None]
            dist = np.hypot(near[..., 0], near[..., 1])
            turn = np.abs((hh[:, None] - self.seg_heading[None, :] + np.pi) % (2 * np.pi) - np.pi)
            dist = np.where(turn <= LANE_ANGLE, dist, np.inf)
            best = dist.min(axis=1)
            out[lo:lo + _CHUNK] = np.where(best <= LANE_RANGE, best, np.nan)
        return out


@functools.lru_cache(maxsize=16)
def _zones(path: str, mtime_ns: int) -> NetworkZones:
    import shapely
    import sumolib

    net = sumolib.net.readNet(path, withInternal=True)
    polys = []
    for node in net.getNodes():
        if node.getType() in ("dead_end", "internal") or len(node.getShape()) < 3:
            continue
        nbrs = {e.getFromNode().getID() for e in node.getIncoming()} | {e.getToNode().getID() for e in node.getOutgoing()}
        if len(nbrs - {node.getID()}) >= 3:
            polys.append(shapely.Polygon(np.asarray(node.getShape())[:, :2]).buffer(0))
    for rb in net.getRoundabouts():
        pts = np.vstack([np.asarray(ln.getShape())[:, :2] for eid in rb.getEdges() for ln in net.getEdge(eid).getLanes()])
        centre = _circle_centre(pts)
        outer = max(np.hypot(*(np.asarray(ln.getShape())[:, :2] - centre).T).max() + ln.getWidth() / 2
                    for eid in rb.getEdges() for ln in net.getEdge(eid).getLanes())
        polys.append(shapely.Point(centre).buffer(outer + RING_MARGIN))
    area = shapely.union_all(polys) if polys else shapely.Polygon()
    shapely.prepare(area)
    segs = []
    for e in net.getEdges(withInternal=False):
        for ln in e.getLanes():
            if ln.allows("passenger"):
                s = np.asarray(ln.getShape())[:, :2]
                if len(s) >= 2:
                    segs.append(np.column_stack([s[:-1], s[1:] - s[:-1]]))
    seg = np.vstack(segs) if segs else np.zeros((0, 4))
    seg = seg[np.hypot(seg[:, 2], seg[:, 3]) > 1e-6]
    return NetworkZones(area, seg[:, :2].copy(), seg[:, 2:].copy(), np.arctan2(seg[:, 3], seg[:, 2]))


def _circle_centre(pts: np.ndarray) -> np.ndarray:
    """Centre [m] of the circle through the points (n, 2) [m] (algebraic least squares, Kasa)."""
    x, y = pts.T
    sol, *_ = np.linalg.lstsq(np.column_stack([x, y, np.ones_like(x)]), x * x + y * y, rcond=None)
    return np.array([sol[0] / 2, sol[1] / 2])


__all__ = ["LANE_ANGLE", "LANE_RANGE", "RING_MARGIN", "NetworkZones"]
