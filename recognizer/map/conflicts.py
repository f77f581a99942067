"""Which junction paths conflict: the one notion of "these two routes through a junction cross or merge".

Two junction paths (the internal lanes of a connection, in order) **conflict** when they belong
to the same junction, come from different roads, and either end on the same road (they merge)
or their centrelines come closer than :data:`CONFLICT_CLEARANCE` [m] (two car widths side by
side: they cross). Paths from the same road never conflict (vehicles behind one another are the
car-following model's business). This is the closed loop's definition
(``ogrit_sim.env.scene.JunctionGeometry.conflicts``), here below the recognizer so that the
stress tests' decisions and the closed loop share it.

:func:`junction_via` gives the junction path of a lane path (a goal's ``lane_path``, or a
vehicle's lanes) at one junction. Results are cached per road map (:meth:`RoadMap.memo`).

>>> from recognizer.map import RoadMap
>>> from recognizer.scenario import load_scenario
>>> rm = RoadMap.from_scenario(load_scenario("bendplatz"))
>>> left, oncoming_straight, behind = (":j0_11_0", ":j0_13_0"), (":j0_4_0",), (":j0_10_0",)
>>> paths_conflict(rm, left, oncoming_straight), paths_conflict(rm, left, behind)
(True, False)
"""

from __future__ import annotations

import numpy as np
import shapely

CONFLICT_CLEARANCE = 2.0  # [m] centrelines closer than this: the two paths conflict


def paths_conflict(road_map, a: tuple[str, ...], b: tuple[str, ...]) -> bool:
    """True when the junction paths ``a`` and ``b`` (internal lane ids, in order) cross or merge
    (see the module docstring); False when either is empty or they are in different junctions."""
    a, b = tuple(a), tuple(b)
    if not a or not b:
        return False
    key = (a, b) if a <= b else (b, a)
    memo = road_map.memo("paths_conflict")
    hit = memo.get(key)
    if hit is None:
        ca, cb = road_map.connection_of(a[0]), road_map.connection_of(b[0])
        if ca is None or cb is None or ca.junction != cb.junction:
            hit = False
        elif road_map.lane(ca.from_lane).edge == road_map.lane(cb.from_lane).edge:
            hit = False
        elif road_map.lane(ca.to_lane).edge == road_map.lane(cb.to_lane).edge:
            hit = True
        else:
            hit = bool(_centreline(road_map, a).distance(_centreline(road_map, b)) < CONFLICT_CLEARANCE)
        memo[key] = hit
    return hit


def _centreline(road_map, via: tuple[str, ...]):
    memo = road_map.memo("junction_centreline")
    hit = memo.get(via)
    if hit is None:
        hit = memo[via] = shapely.LineString(np.vstack([road_map.lane(v).shape for v in via]))
    return hit


def junction_via(road_map, lanes, junction: str) -> tuple[str, ...]:
    """The junction path (its connection's internal lanes, in order) that ``lanes`` (lane ids in
    driving order, e.g. a goal's ``lane_path``) take through ``junction``; () when they do not
    pass it."""
    for lid in lanes:
        ln = road_map.lane(lid)
        if ln.is_internal:
            conn = road_map.connection_of(lid)
            if conn is not None and conn.junction == junction:
                return tuple(conn.via) or (lid,)
    return ()


__all__ = ["CONFLICT_CLEARANCE", "junction_via", "paths_conflict"]
