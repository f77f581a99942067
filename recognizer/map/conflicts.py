"""Which junction paths conflict: the one notion of "these two routes through a junction cross or merge".

:func:`paths_conflict` is :meth:`recognizer.map.RoadMap.conflicts`: SUMO's foe matrix of the junction
(what SUMO's drivers and its SSM device take as conflicting links; at a junction without one, the
centrelines within ``CONFLICT_CLEARANCE`` or the same road after it). The closed loop
(``ogrit_sim.env.scene.JunctionGeometry.conflicts``) and the stress tests' decisions both ask it, so
they cannot disagree. :func:`junction_via` gives the junction path of a lane path (a goal's
``lane_path``, or a vehicle's lanes) at one junction.

>>> from recognizer.map import RoadMap
>>> from recognizer.scenario import load_scenario
>>> rm = RoadMap.from_scenario(load_scenario("bendplatz"))
>>> left, oncoming_straight, behind = (":j0_11_0", ":j0_13_0"), (":j0_4_0",), (":j0_10_0",)
>>> paths_conflict(rm, left, oncoming_straight), paths_conflict(rm, left, behind)
(True, False)
"""

from __future__ import annotations


from recognizer.map.right_of_way import CONFLICT_CLEARANCE


def paths_conflict(road_map, a: tuple[str, ...], b: tuple[str, ...]) -> bool:
    """True when the junction paths ``a`` and ``b`` (internal lane ids, in order) cross or merge
    (:meth:`recognizer.map.RoadMap.conflicts`); False when either is empty or they are in different
    junctions."""
    return road_map.conflicts(tuple(a), tuple(b))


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
