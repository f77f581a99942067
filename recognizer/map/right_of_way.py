"""Right of way and roundabouts of a :class:`recognizer.map.road_map.RoadMap`.

:class:`RightOfWay` is a base class of ``RoadMap``: its methods read the lanes,
connections and SUMO request/response matrices that ``RoadMap`` builds from the
network file (``_lanes``, ``_conns``, ``_conn_by_lane``, ``_link_state``, ``_response``, ``_foes``,
``_junction_*``, ``_roundabout_*``), and ``RoadMap`` supplies ``lane``, ``connections``,
``connection_of`` and ``edge_priority``.
"""

from __future__ import annotations

import math

import numpy as np

from recognizer.map.lanes import MINOR_STATES, Connection, MapError

CONFLICT_CLEARANCE = 2.0  # [m] without a foe matrix: centrelines closer than this conflict


class RightOfWay:
    """Who yields to whom at a junction, and which lanes form roundabouts."""

    # ------------------------------------------------------------------ right of way
    def link_state(self, from_lane: str, via_lane: str) -> str:
        """SUMO link state of the connection ``from_lane`` -> ``via_lane`` (the first
        internal lane, or the next normal lane): 'M' major, 'm' minor, '=' equal,
        's' stop, 'w' allway stop, 'o'/'O' off; MapError when not connected."""
        self.lane(from_lane), self.lane(via_lane)
        try:
            return self._link_state[(from_lane, via_lane)]
        except KeyError:
            raise MapError(f"{self.path}: lane {from_lane!r} is not connected to {via_lane!r}") from None

    def is_minor(self, internal_lane: str) -> bool:
        """The connection through ``internal_lane`` has to yield (link state m/s/w)."""
        conn = self.connection_of(internal_lane)
        return conn is not None and conn.state in MINOR_STATES

    def has_priority_over(self, lane_a: str, lane_b: str) -> bool:
        """True if the connection through internal lane ``lane_a`` has right of way over
        the one through ``lane_b`` (same junction: SUMO's request/response matrix; else
        by road priority). For normal lanes the edge priorities are compared."""
        ca, cb = self._conn_by_lane.get(self.lane(lane_a).id), self._conn_by_lane.get(self.lane(lane_b).id)
        if ca is not None and cb is not None and ca.junction == cb.junction:
            if ca.index >= 0 and cb.index >= 0:
                prohibits = self._response.get(ca.junction, {}).get(cb.index, "")
                if prohibits and len(prohibits) > ca.index and prohibits[-(ca.index + 1)] == "1":
                    return True
                return ca.state == "M" and cb.state in MINOR_STATES
        return self.edge_priority(lane_a) > self.edge_priority(lane_b)

    def must_yield(self, lane_a: str, lane_b: str) -> bool:
        """SUMO's response matrix alone: the connection through internal lane ``lane_a`` must
        yield to the one through ``lane_b`` (False for different junctions or normal lanes)."""
        ca, cb = self._conn_by_lane.get(self.lane(lane_a).id), self._conn_by_lane.get(self.lane(lane_b).id)
        if ca is None or cb is None or ca.junction != cb.junction or ca.index < 0 or cb.index < 0:
            return False
        prohibits = self._response.get(ca.junction, {}).get(ca.index, "")
        return bool(prohibits) and len(prohibits) > cb.index and prohibits[-(cb.index + 1)] == "1"

    def conflicts(self, via_a: tuple[str, ...], via_b: tuple[str, ...]) -> bool:
        """The junction paths through the internal lanes ``via_a`` and ``via_b`` (in order) cross or
        merge: SUMO's foe matrix of their junction (the ``foes`` of the network's ``<request>``
        elements: what SUMO's drivers and its SSM device take as conflicting links). Paths at
        different junctions, an empty path, or the same path never conflict. At a junction without
        a foe matrix (``unregulated``): the centrelines come closer than ``CONFLICT_CLEARANCE``
        or the paths end on the same road. Cached per pair.

        >>> from recognizer.map import RoadMap                                  # doctest: +SKIP
        >>> m.conflicts(m.connection("e1_0", "e3r").via, m.connection("e0_0", "e2r").via)   # doctest: +SKIP
        True
        """
        if not via_a or not via_b or via_a == via_b:
            return False
        key = (via_a, via_b) if via_a <= via_b else (via_b, via_a)
        memo = self.memo("conflicts")
        hit = memo.get(key)
        if hit is None:
            hit = memo[key] = self._conflicts(via_a, via_b)
        return hit

    def _conflicts(self, via_a: tuple[str, ...], via_b: tuple[str, ...]) -> bool:
        ca, cb = self._conn_by_lane.get(via_a[0]), self._conn_by_lane.get(via_b[0])
        if ca is None or cb is None or ca.junction != cb.junction:
            return False
        foes = self._foes.get(ca.junction, {})
        if ca.index >= 0 and cb.index >= 0 and ca.index in foes:
            row = foes[ca.index]
            return len(row) > cb.index and row[-(cb.index + 1)] == "1"
        if self.lane(ca.to_lane).edge == self.lane(cb.to_lane).edge:
            return True
        import shapely

        line = lambda via: shapely.LineString(np.vstack([self.lane(v).shape for v in via]))  # noqa: E731
        return bool(line(via_a).distance(line(via_b)) < CONFLICT_CLEARANCE)

    # ------------------------------------------------------------------ roundabouts
    def _find_roundabouts(self, net) -> tuple[frozenset[str], frozenset[str]]:
        edges: set[str] = set()
        junctions: set[str] = set()
        for r in net.getRoundabouts():
            edges.update(r.getEdges())
            junctions.update(r.getNodes())
        if not junctions:
            junctions.update(j for j in self._junction_type if self._is_ring_junction(j))
            self._single_junction_rings = frozenset(junctions)
        return frozenset(edges), frozenset(junctions)

    def _is_ring_junction(self, junction: str) -> bool:
        """An rdb-style roundabout modelled as one junction: its internal lanes keep
        clear of the junction centre (the island) and some sweep more than pi around it."""
        internal = [lid for lid, ln in self._lanes.items() if ln.junction == junction]
        if self._junction_n_incoming[junction] < 3 or len(internal) < 3:
            return False
        c = np.asarray(self._junction_xy[junction], dtype=float)
        sweeps, clear = [], []
        for lid in internal:
            rel = self._lanes[lid].shape - c
            ang = np.unwrap(np.arctan2(rel[:, 1], rel[:, 0]))
            sweeps.append(abs(ang[-1] - ang[0]))
            clear.append(np.hypot(rel[:, 0], rel[:, 1]).min())
        return min(clear) > 3.0 and max(sweeps) > math.pi

    def in_roundabout(self, lane_id: str) -> bool:
        """The lane is on a roundabout ring or inside one of its junctions."""
        lane = self.lane(lane_id)
        if lane.is_internal:
            return lane.junction in self._roundabout_junctions
        return lane.edge in self._roundabout_edges

    @property
    def roundabout_junctions(self) -> frozenset[str]:
        return self._roundabout_junctions

    def roundabout_exits(self, lane_id: str | None = None) -> list[Connection]:
        """Connections that leave a roundabout: at a roundabout junction, from a ring lane
        to a road off the ring (for a roundabout modelled as one junction, every
        connection through it). With ``lane_id``, only those leaving from that lane."""
        out = []
        for c in (self._conns if lane_id is None else self.connections(lane_id)):
            if c.junction not in self._roundabout_junctions or self.in_roundabout(c.to_lane):
                continue
            if self.in_roundabout(c.from_lane) or c.junction in self._single_junction_rings:
                out.append(c)
        return out
