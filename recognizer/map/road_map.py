"""The road map: lanes, the lane graph through junctions, roundabouts, right of way
and fast nearest-lane queries, read from a SUMO ``.net.xml`` with sumolib (no SUMO
process is started).

Lanes are polylines in the scenario frame [m]. The lane graph runs through the
junction-internal lanes (``:J_0_0``): a normal lane's successors are the internal
lanes it feeds, an internal lane's successor is the next internal lane or the normal
lane after the junction. Lane changes stay within an edge (a *section*).

>>> from recognizer.scenario import load_scenario
>>> m = RoadMap.from_scenario(load_scenario("heckstrasse"))
>>> lane = m.locate(86.2, -56.4, 2.5)       # south-east arm, driving towards the junction
>>> s, lateral, heading = m.project(lane, (86.2, -56.4))
>>> round(lateral, 1), round(heading, 2), m.lane(lane).allows_cars
(0.0, 2.5, True)
>>> all(m.lane(n).is_internal for n in m.successors(lane))
True
"""

from __future__ import annotations

import math
import os
from functools import lru_cache
from pathlib import Path

import numpy as np

from recognizer.angles import angle_diff  # noqa: F401  (re-exported: recognizer.map.road_map.angle_diff)
from recognizer.map.graph import shortest_path
from recognizer.map.netfile import NetworkFileError, read_net
from recognizer.map.index import (PackedShapes, SegmentIndex, ShapeData, heading_along, point_along,
                                  project_point, project_polyline, simplified)
from recognizer.map.lanes import MINOR_STATES, Connection, Lane, MapError  # noqa: F401  (re-exported)
from recognizer.map.right_of_way import RightOfWay



def _junction_of_internal(edge_id: str) -> str:
    """``:cluster_0_9.0_3`` -> ``cluster_0_9.0`` (internal edge ids are ``:JUNCTION_INDEX``)."""
    return edge_id[1:].rsplit("_", 1)[0]


def read_map_net(path: Path):
    """The network file at ``path`` with its internal lanes; a bad file raises :class:`MapError`."""
    try:
        return read_net(path, internal=True)
    except NetworkFileError as e:
        raise MapError(str(e)) from None


class RoadMap(RightOfWay):
    """Static road map of one network. Build with :meth:`from_net` / :meth:`from_scenario` (cached)."""

    def __init__(self, net, path: str = "<net>"):
        self.path = path
        self._lanes: dict[str, Lane] = {}
        self._edge_lanes: dict[str, list[str]] = {}
        self._edge_priority: dict[str, int] = {}
        self._succ: dict[str, list[str]] = {}
        self._pred: dict[str, list[str]] = {}
        self._conns: list[Connection] = []
        self._conn_by_lane: dict[str, Connection] = {}   # internal lane -> its connection
        self._conns_from: dict[str, list[Connection]] = {}
        self._link_state: dict[tuple[str, str], str] = {}
        self._read_junctions(net)
        self._memo: dict[str, dict] = {}
        self._single_junction_rings: frozenset[str] = frozenset()
        self._read_lanes(net)
        self._read_connections(net)
        if not self._lanes:
            raise MapError(f"{path}: the network has no lanes")
        self.lane_ids: tuple[str, ...] = tuple(self._lanes)
        self._roundabout_edges, self._roundabout_junctions = self._find_roundabouts(net)
        self._index = SegmentIndex([simplified(self._lanes[i].shape) for i in self.lane_ids])
        self._cars = np.array([self._lanes[i].allows_cars for i in self.lane_ids], dtype=bool)
        self._seg_cars = self._cars[self._index.lane]
        b = self._index.bounds
        self.bounds: tuple[float, float, float, float] = (float(b[0]), float(b[1]), float(b[2]), float(b[3]))

    # ------------------------------------------------------------------ building
    @classmethod
    def from_net(cls, path: str | os.PathLike) -> "RoadMap":
        """Read ``path`` (a ``.net.xml``); cached per resolved path and modification time."""
        p = Path(path).resolve()
        if not p.exists():
            raise MapError(f"{p}: network file does not exist")
        return _cached_map(str(p), p.stat().st_mtime_ns)

    @classmethod
    def from_scenario(cls, scenario) -> "RoadMap":
        """Map of a :class:`~recognizer.scenario.Scenario` (its ``network_path``)."""
        if not hasattr(scenario, "network_path"):
            raise TypeError(f"RoadMap.from_scenario takes a Scenario (recognizer.scenario.load_scenario(name)), "
                            f"got {type(scenario).__name__} {scenario!r}")
        return cls.from_net(scenario.network_path)

    def _read_junctions(self, net) -> None:
        """Junction types, positions, neighbours and SUMO response matrices (no sumolib objects are kept)."""
        self._junction_type: dict[str, str] = {}
        self._junction_xy: dict[str, tuple[float, float]] = {}
        self._junction_neighbours: dict[str, frozenset[str]] = {}
        self._junction_n_incoming: dict[str, int] = {}
        self._response: dict[str, dict[int, str]] = {}
        self._foes: dict[str, dict[int, str]] = {}
        for n in net.getNodes():
            j = n.getID()
            self._junction_type[j] = str(n.getType())
            self._junction_xy[j] = (float(n.getCoord()[0]), float(n.getCoord()[1]))
            nb = {e.getFromNode().getID() for e in n.getIncoming()} | {e.getToNode().getID() for e in n.getOutgoing()}
            self._junction_neighbours[j] = frozenset(nb - {j})
            self._junction_n_incoming[j] = len(n.getIncoming())
            self._response[j] = dict(getattr(n, "_prohibits", {}) or {})
            self._foes[j] = dict(getattr(n, "_foes", {}) or {})

    def memo(self, name: str) -> dict:
        """A dict for derived data that the static map allows to cache (e.g. goal searches per lane)."""
        return self._memo.setdefault(name, {})

    def _read_lanes(self, net) -> None:
        for edge in net.getEdges(withInternal=True):
            fn = edge.getFunction()
            if fn not in ("", "normal", "internal"):
                continue  # walking areas, crossings
            internal = fn == "internal"
            eid = edge.getID()
            junction = _junction_of_internal(eid) if internal else None
            fj = junction if internal else edge.getFromNode().getID()
            tj = junction if internal else edge.getToNode().getID()
            self._edge_priority[eid] = int(edge.getPriority())
            ids = []
            for lane in edge.getLanes():
                shape = np.asarray(lane.getShape(), dtype=float)[:, :2]
                if len(shape) < 2:
                    continue
                lid = lane.getID()
                self._lanes[lid] = Lane(
                    id=lid, edge=eid, index=int(lane.getIndex()), shape=shape,
                    length=float(np.hypot(*np.diff(shape, axis=0).T).sum()), width=float(lane.getWidth()),
                    is_internal=internal, junction=junction, allows_cars=bool(lane.allows("passenger")),
                    section=lid if internal else eid, speed=float(lane.getSpeed()),
                    from_junction=fj, to_junction=tj)
                ids.append(lid)
            self._edge_lanes[eid] = sorted(ids, key=lambda i: self._lanes[i].index)

    def _add_edge(self, a: str, b: str) -> None:
        if a in self._lanes and b in self._lanes and b not in self._succ.setdefault(a, []):
            self._succ[a].append(b)
            self._pred.setdefault(b, []).append(a)

    def _read_connections(self, net) -> None:
        for lid, lane in self._lanes.items():
            for c in net.getLane(lid).getOutgoing():
                to = c.getToLane().getID()
                via = c.getViaLaneID() or ""
                nxt = via if via else to
                self._add_edge(lid, nxt)
                self._link_state[(lid, nxt)] = c.getState()
                if not lane.is_internal:
                    self._link_state[(lid, to)] = c.getState()
                    self._record_connection(net, c, lid, to, via)

    def _record_connection(self, net, c, lid: str, to: str, via: str) -> None:
        chain: list[str] = []
        while via and via in self._lanes and via not in chain:
            chain.append(via)
            nxt = [o.getViaLaneID() for o in net.getLane(via).getOutgoing()]
            via = nxt[0] if nxt else ""
        junction = self._lanes[chain[0]].junction if chain else self._lanes[lid].to_junction
        conn = Connection(lid, to, tuple(chain), c.getState(), c.getDirection(), junction or "",
                          int(c.getJunctionIndex()))
        self._conns.append(conn)
        self._conns_from.setdefault(lid, []).append(conn)
        for v in chain:
            self._conn_by_lane.setdefault(v, conn)

    # ------------------------------------------------------------------ lanes
    def lane(self, lane_id: str) -> Lane:
        """The :class:`Lane` ``lane_id``; :class:`MapError` if unknown."""
        try:
            return self._lanes[lane_id]
        except KeyError:
            raise MapError(f"{self.path}: unknown lane id {lane_id!r}") from None

    def __contains__(self, lane_id: str) -> bool:
        return lane_id in self._lanes

    def edge_lanes(self, edge_id: str) -> list[str]:
        """Lanes of an edge, rightmost first."""
        if edge_id not in self._edge_lanes:
            raise MapError(f"{self.path}: unknown edge id {edge_id!r}")
        return list(self._edge_lanes[edge_id])

    def edge_priority(self, lane_id: str) -> int:
        """SUMO priority of the lane's road; for an internal lane, of the road it comes from."""
        lane = self.lane(lane_id)
        if lane.is_internal and lane_id in self._conn_by_lane:
            return self._edge_priority[self._lanes[self._conn_by_lane[lane_id].from_lane].edge]
        return self._edge_priority[lane.edge]

    # ------------------------------------------------------------------ graph
    def successors(self, lane_id: str) -> list[str]:
        """Lanes entered from the end of ``lane_id`` (through junction-internal lanes)."""
        self.lane(lane_id)
        return list(self._succ.get(lane_id, ()))

    def predecessors(self, lane_id: str) -> list[str]:
        """Lanes whose end leads into ``lane_id``."""
        self.lane(lane_id)
        return list(self._pred.get(lane_id, ()))

    def _neighbour(self, lane_id: str, step: int) -> str | None:
        lane = self.lane(lane_id)
        if lane.is_internal:
            return None
        lanes = self._edge_lanes[lane.edge]
        j = lane.index + step
        for other in lanes:
            if self._lanes[other].index == j:
                return other
        return None

    def left_neighbour(self, lane_id: str) -> str | None:
        """The lane to the left on the same edge, or None."""
        return self._neighbour(lane_id, +1)

    def right_neighbour(self, lane_id: str) -> str | None:
        """The lane to the right on the same edge, or None."""
        return self._neighbour(lane_id, -1)

    def connections(self, from_lane: str | None = None) -> list[Connection]:
        """All junction connections, or those leaving normal lane ``from_lane``."""
        if from_lane is None:
            return list(self._conns)
        self.lane(from_lane)
        return list(self._conns_from.get(from_lane, ()))

    def junction_xy(self, junction: str) -> tuple[float, float]:
        """The junction's position [m] (MapError when unknown)."""
        try:
            return self._junction_xy[junction]
        except KeyError:
            raise MapError(f"{self.path}: unknown junction {junction!r}") from None

    def junction_type(self, junction: str) -> str:
        """SUMO junction type ('priority', 'right_before_left', 'traffic_light', ...)."""
        try:
            return self._junction_type[junction]
        except KeyError:
            raise MapError(f"{self.path}: unknown junction id {junction!r}") from None

    def connections_at(self, junction: str) -> list[Connection]:
        """All connections through ``junction`` (empty for an unknown id)."""
        by_j = self.memo("connections_at")
        if not by_j:
            for c in self._conns:
                by_j.setdefault(c.junction, []).append(c)
        return list(by_j.get(junction, ()))

    def connection_of(self, internal_lane: str) -> Connection | None:
        """The connection an internal lane belongs to (None for normal lanes)."""
        self.lane(internal_lane)
        return self._conn_by_lane.get(internal_lane)

    def is_dead_end_turn(self, internal_lane: str) -> bool:
        """True for a turnaround inside a dead-end junction (the map's edge): a junction
        whose roads all lead to one neighbouring junction."""
        conn = self.connection_of(internal_lane)
        if conn is None or conn.direction not in ("t", "T"):
            return False
        return len(self._junction_neighbours.get(conn.junction, ())) <= 1

    def shortest_path(self, start: str, goal: str, *, lane_changes: bool = True,
                      lane_change_cost: float = 5.0) -> list[str] | None:
        """Cheapest lane sequence from ``start`` to ``goal`` (cost = lane length [m];
        a lane change costs ``lane_change_cost`` [m]), or None when unreachable."""
        self.lane(start), self.lane(goal)

        def steps(cur: str):
            out = [(n, self._lanes[cur].length) for n in self._succ.get(cur, ())]
            if lane_changes:
                out += [(n, lane_change_cost) for n in (self.left_neighbour(cur), self.right_neighbour(cur)) if n]
            return out

        return shortest_path(start, goal, steps)

    # ------------------------------------------------------------------ geometry
    def nearest_lanes(self, xy, heading=None, max_dist: float = 3.0, max_angle: float = math.pi / 4,
                      *, cars_only: bool = True) -> list[list[str]]:
        """For each point of ``xy`` (n, 2) [m], the lanes whose centreline is within
        ``max_dist`` [m], nearest first; with ``heading`` (n,) [rad], only lanes whose
        direction at the closest point is within ``max_angle`` [rad]. Points farther from
        every lane get an empty list."""
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        if xy.ndim != 2 or xy.shape[1] != 2:
            raise MapError(f"{self.path}: nearest_lanes: xy must have shape (n, 2), got {xy.shape}")
        hd = None if heading is None else np.broadcast_to(np.asarray(heading, dtype=float), (len(xy),))
        pts, lanes, dist, _ = self._index.nearest(xy, hd, max_dist, max_angle,
                                                  self._seg_cars if cars_only else None)
        out: list[list[str]] = [[] for _ in range(len(xy))]
        for p, li in zip(pts.tolist(), lanes.tolist()):
            out[p].append(self.lane_ids[li])
        return out

    def locate(self, x: float, y: float, heading: float | None = None, max_dist: float = 3.0,
               max_angle: float = math.pi / 4) -> str:
        """The best lane at (x, y) [m] with ``heading`` [rad]; MapError with the distance
        to the nearest lane when none is within ``max_dist``/``max_angle``."""
        found = self.nearest_lanes([(x, y)], None if heading is None else [heading], max_dist, max_angle)[0]
        if found:
            return found[0]
        d = self.distance_to_network(x, y)
        raise MapError(f"{self.path}: point ({x:.2f}, {y:.2f})"
                       + ("" if heading is None else f" heading {math.degrees(heading):.1f} deg")
                       + f" is off the network: nearest driving lane is {d:.2f} m away "
                       + f"(limit {max_dist} m, {math.degrees(max_angle):.0f} deg)")

    def distance_to_network(self, x: float, y: float) -> float:
        """Distance [m] from (x, y) to the nearest driving-lane centreline."""
        return float(self._index.min_distance(np.array([x, y], dtype=float), self._seg_cars))

    def project(self, lane_id: str, xy) -> tuple[float, float, float]:
        """Project a point (2,) [m] on ``lane_id``: (s along the lane [m] clamped to
        [0, length], lateral offset [m, + = left of the driving direction], lane heading [rad])."""
        return project_point(self._shape_data(lane_id), np.asarray(xy, dtype=float).reshape(2))

    def project_many(self, lane_id: str, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Vectorised :meth:`project` for points (n, 2); returns three (n,) arrays."""
        return project_polyline(self._shape_data(lane_id), np.asarray(xy, dtype=float).reshape(-1, 2))

    def project_each(self, lane_ids, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(s along the lane [m], lateral offset [m, + = left]) of each point: point ``xy[i]`` (n, 2)
        projected on lane ``lane_ids[i]``, in one vectorised pass (:meth:`project_many`'s numbers);
        MapError for an unknown lane."""
        packed, index = self._packed()
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        if len(xy) != len(lane_ids):
            raise MapError(f"{self.path}: project_each: {len(lane_ids)} lanes for {len(xy)} points")
        try:
            which = np.fromiter((index[lid] for lid in lane_ids), dtype=np.int64, count=len(lane_ids))
        except KeyError as e:
            raise MapError(f"{self.path}: unknown lane {e.args[0]!r}") from None
        return packed.project_each(which, xy)

    def _packed(self) -> tuple[PackedShapes, dict[str, int]]:
        """Every lane's segments packed for :meth:`project_each`, and lane id -> position (static: cached)."""
        memo = self.memo("packed_shapes")
        if not memo:
            memo["packed"] = PackedShapes([self._shape_data(lid) for lid in self.lane_ids])
            memo["index"] = {lid: i for i, lid in enumerate(self.lane_ids)}
        return memo["packed"], memo["index"]

    def point_at(self, lane_id: str, s: float) -> tuple[float, float]:
        """Point [m] at distance ``s`` [m] along the lane (clamped to the lane)."""
        x, y = point_along(self._shape_data(lane_id), s)
        return float(x), float(y)

    def heading_at(self, lane_id: str, s: float) -> float:
        """Lane direction [rad] at distance ``s`` [m] along the lane."""
        return float(heading_along(self._shape_data(lane_id), s))

    def _shape_data(self, lane_id: str) -> ShapeData:
        return _shape_data(self, lane_id)


def _shape_data(m: RoadMap, lane_id: str) -> ShapeData:
    cache = m.memo("shape_data")
    sd = cache.get(lane_id)
    if sd is None:
        sd = cache[lane_id] = ShapeData.of(m.lane(lane_id).shape)
    return sd


@lru_cache(maxsize=32)
def _cached_map(path: str, mtime_ns: int) -> RoadMap:
    return RoadMap(read_map_net(Path(path)), path)


__all__ = ["RoadMap", "Lane", "Connection", "MapError", "angle_diff", "MINOR_STATES"]
