"""What an episode measures: collisions, SSM encounters, the braking the ego forces, the scripted vehicle.

:class:`EpisodeMeter` is fed by :class:`ogrit_sim.env.environment.GoalRecognitionEnv`: every SUMO
step (:meth:`EpisodeMeter.on_step`: SUMO's collision list, the paths the fronts of the ego and the
vehicles near it take and, at the step that ends a decision period, the cross-check: the overlap of
their bodies bent along those paths, :class:`~ogrit_sim.env.safety.Footprints`) and every decision frame
(:meth:`EpisodeMeter.on_decision`: the parked cars' boxes, which vehicles' true paths conflict
with the ego's, the braking of vehicles with right of way over the ego, whether the scripted
vehicle is hidden, when the ego and the scripted vehicle reach their conflict point).
:meth:`EpisodeMeter.finish` reads the ego's SSM file and returns the episode's record (a plain
dict, JSON-ready; see :meth:`EpisodeMeter.finish`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ogrit_sim.bridge import from_sumo_pose
from ogrit_sim.env.safety import Footprints, at_fault, collides, committed, frame_rows, read_ssm, unsafe

NEAR_JUNCTION = 80.0  # [m] vehicles this close to the ego's junction are checked for conflicting paths
CLOSE = 15.0  # [m] boxes whose centres are farther apart cannot overlap (vehicles up to 12 m long)
TRAILED = 25.0  # [m] the bodies of vehicles this close to the ego at a decision are followed (:class:`Footprints`)


def _none_if_inf(x: float) -> float | None:
    return None if not math.isfinite(x) else float(x)


class EpisodeMeter:
    """The measures of one episode of ``env`` (see the module docstring)."""

    def __init__(self, env) -> None:
        self.env = env
        self.sumo_collisions: list[dict[str, Any]] = []
        self.box_collision: dict[str, Any] | None = None
        self.footprints = Footprints()  # the vehicles' bodies, followed every SUMO step
        self._watch: dict[str, tuple[float, float]] = {}  # id -> (length, width) [m] of the vehicles followed
        self._decisions = 0
        self.conflicting: dict[str, bool] = {}  # vehicle id -> its true path conflicts with the ego's
        self.priority: set[str] = set()  # ... and it has right of way over the ego
        self.braking = 0.0  # [m/s^2] the lowest acceleration of a watched priority vehicle
        self.braking_by: str | None = None
        self.hidden = [0, 0]  # decisions with the scripted vehicle hidden, decisions it was approaching
        self.ego_at: float | None = None  # [s] when the ego's front reached the scripted conflict point
        self.committed_at: float | None = None  # [s] the first decision at which the ego could not stop at its line
        self.scripted_at: float | None = None

    # ------------------------------------------------------------------ feeding
    def on_step(self, api, decision: bool = True) -> bool:
        """SUMO's collisions of the ego after a step, and (``decision``: the step ends a decision period)
        the body cross-check; True when there is one."""
        hit = False
        for c in api.simulation.getCollisions():
            if "ego" not in (c.collider, c.victim):
                continue
            hit = True
            other = c.victim if c.collider == "ego" else c.collider
            ego_speed = float(c.colliderSpeed if c.collider == "ego" else c.victimSpeed)
            rear = c.victim == "ego" and c.type == "collision"  # SUMO: the follower runs into its leader
            self.sumo_collisions.append({"time": float(api.simulation.getTime()), "other": str(other),
                                         "type": str(c.type), "lane": str(c.lane), "ego_speed": ego_speed,
                                         "at_fault": not (rear or ego_speed < 0.5)})
        return self._bodies(api, decision) or hit

    def _bodies(self, api, check: bool) -> bool:
        """Extend the trails of the watched vehicles (those near the ego at the last decision) from
        SUMO's front positions after this step; with ``check``, True when the ego's body overlaps another's."""
        if "ego" not in self._watch:
            return False
        present = set(api.vehicle.getIDList())
        ids = [v for v in self._watch if v in present]
        xy = [api.vehicle.getPosition(v) for v in ids]
        angle = [api.vehicle.getAngle(v) for v in ids]  # [deg] SUMO's, clockwise from north
        self.footprints.update(ids, [p[0] for p in xy], [p[1] for p in xy], [math.pi / 2 - math.radians(a) for a in angle])
        if not check or "ego" not in present:
            return False
        e = ids.index("ego")
        size = self._watch
        le, we = size["ego"]  # a body lies within its length plus half its width of its front, so fronts
        near = [k for k in range(len(ids)) if k != e  # farther apart than both of that cannot meet
                and math.dist(xy[k], xy[e]) <= le + we / 2 + size[ids[k]][0] + size[ids[k]][1] / 2]
        if not near:
            return False
        hit = self.footprints.overlap("ego", *size["ego"], [ids[k] for k in near],
                                      [size[ids[k]][0] for k in near], [size[ids[k]][1] for k in near])
        if hit.any() and self.box_collision is None:
            k = near[int(np.flatnonzero(hit)[0])]
            rows = [np.array([*from_sumo_pose(*xy[j], angle[j], size[ids[j]][0]), api.vehicle.getSpeed(ids[j]),
                              *size[ids[j]]]) for j in (e, k)]
            self.box_collision = {"time": float(api.simulation.getTime()), "other": str(ids[k]),
                                  "at_fault": bool(at_fault(*rows))}
        return bool(hit.any())

    def on_decision(self, frame, occlusion) -> bool:
        """The decision frame's measures (and which vehicles' bodies to follow until the next one);
        True when the ego's box overlaps a parked car's."""
        env = self.env
        i = frame.index("ego")
        dist = np.hypot(frame.x - frame.x[i], frame.y - frame.y[i])
        parked = frame.cls == "parked"
        near = np.flatnonzero((dist < TRAILED) & ~parked)
        self._watch = {str(v): (float(ln), float(w)) for v, ln, w in
                       zip(frame.ids[near], frame.length[near], frame.width[near])}
        self._decisions += 1
        if self._decisions % 25 == 0:
            self.footprints.forget(self._watch)
        cars = np.flatnonzero(parked & (dist < CLOSE))
        hit = collides(frame_rows(frame, i), frame_rows(frame, cars))  # parked cars stand straight
        if hit.any() and self.box_collision is None:
            k = int(cars[np.flatnonzero(hit)[0]])
            self.box_collision = {"time": float(frame.time), "other": str(frame.ids[k]),
                                  "at_fault": bool(at_fault(frame_rows(frame, i), frame_rows(frame, k)))}
        if env.ego_via:
            self._paths(frame)
        if self.committed_at is None and (env.ego_via or env.cleared_after is not None):
            if committed(env.scene_distance_to(0.0), float(frame.speed[i])):
                self.committed_at = float(frame.time)
        self._scripted(frame, occlusion)
        return bool(hit.any())

    def _paths(self, frame) -> None:
        env, geo, m = self.env, self.env.geometry, self.env.road_map
        jx, jy = m.junction_xy(env.junction)
        near = np.flatnonzero(np.hypot(frame.x - jx, frame.y - jy) < NEAR_JUNCTION)
        for k in near.tolist():
            vid, lane = str(frame.ids[k]), str(frame.lane[k])
            if vid == "ego" or lane not in m or frame.cls[k] == "parked":
                continue
            if vid not in self.conflicting:
                route = env.route_of(vid)
                path = geo.route_path(lane, route, env.junction) if route else ()
                run = geo.junction_run(path, env.junction) if path else None
                self.conflicting[vid] = bool(run is not None and geo.conflicts(env.ego_via, run[1]))
                if self.conflicting[vid] and m.must_yield(env.ego_via[0], run[1][0]):
                    self.priority.add(vid)
            if vid in self.priority and env.cleared_after is None and frame.acceleration[k] < self.braking:
                self.braking, self.braking_by = float(frame.acceleration[k]), vid

    def _scripted(self, frame, occlusion) -> None:
        env = self.env
        plan, sched = env.case_plan, env.schedule
        if plan is None or sched is None:
            return
        t = float(frame.time)
        i = frame.index("ego")
        if self.ego_at is None and env.ego_via:
            d = env.scene_distance_to(plan.s_ego)
            if d is not None and d <= 0.0:
                self.ego_at = t
        try:
            k = frame.index("scripted")
        except KeyError:
            return
        if self.scripted_at is None:
            m = env.road_map
            lane = str(frame.lane[k])
            if lane in m:
                route = env.route_of("scripted")
                path = env.geometry.route_path(lane, route, env.junction) if route else ()
                run = env.geometry.junction_run(path, env.junction) if path else None
                if run is not None:
                    s = m.project(path[0], (frame.x[k], frame.y[k]))[0] + frame.length[k] / 2
                    if run[0] + plan.s_scripted - s <= 0.0:
                        self.scripted_at = t
            if env.cleared_after is None and i >= 0:
                self.hidden[1] += 1
                self.hidden[0] += int(bool(occlusion.hidden[k]))

    # ------------------------------------------------------------------ the record
    def finish(self, ssm_file) -> dict[str, Any]:
        """The episode's record: ``collision`` (SUMO's or the body check), ``at_fault_collision``,
        ``collisions`` (SUMO's list), ``box_collision``, ``encounters`` (SSM, each with
        ``conflicting``), ``unsafe`` (SSM values counted from ``committed_at_s``, see
        :mod:`ogrit_sim.env.safety`), ``min_ttc_s``, ``min_pet_s``, ``max_drac_mps2`` (against
        vehicles whose paths conflict, whenever measured), ``priority_braking_mps2``, ``scripted``
        (when a case runs)."""
        enc = read_ssm(ssm_file) if ssm_file is not None else []
        conflicting = {v for v, c in self.conflicting.items() if c}
        first = self.sumo_collisions[0] if self.sumo_collisions else None
        collided = first is not None or self.box_collision is not None
        fault = (first["at_fault"] if first is not None else
                 bool(self.box_collision["at_fault"]) if self.box_collision is not None else False)
        mine = [e for e in enc if e.foe in conflicting]
        out: dict[str, Any] = {
            "collision": collided, "at_fault_collision": bool(collided and fault),
            "collisions": self.sumo_collisions[:5], "box_collision": self.box_collision,
            "encounters": [{**e.to_dict(), "conflicting": e.foe in conflicting} for e in enc],
            "unsafe": unsafe(collided, enc, conflicting,
                             math.inf if self.committed_at is None else self.committed_at),
            "committed_at_s": self.committed_at,
            "min_ttc_s": min((e.ttc for e in mine if e.ttc is not None), default=None),
            "min_pet_s": min((e.pet for e in mine if e.pet is not None), default=None),
            "max_drac_mps2": max((e.drac for e in mine if e.drac is not None), default=None),
            "priority_braking_mps2": float(self.braking), "priority_braking_by": self.braking_by,
            "conflicting_vehicles": len(conflicting)}
        env = self.env
        if env.schedule is not None:
            s = env.schedule
            meet = (None if self.ego_at is None or self.scripted_at is None else
                    round(self.scripted_at - self.ego_at, 3))
            dep = s.departures.get("scripted", (None, None, None))
            out["scripted"] = {"conflict": s.conflict, "offset_s": round(s.offset, 3), "meet_s": meet,
                               "depart_s": None if dep[0] is None else round(dep[0], 3),
                               "depart_pos_m": None if dep[1] is None else round(dep[1], 2),
                               "hidden_share": (self.hidden[0] / self.hidden[1]) if self.hidden[1] else None,
                               "ego_at_s": _none_if_inf(self.ego_at if self.ego_at is not None else math.inf),
                               "scripted_at_s": _none_if_inf(self.scripted_at if self.scripted_at is not None
                                                             else math.inf)}
        return out


__all__ = ["EpisodeMeter", "NEAR_JUNCTION", "CLOSE", "TRAILED"]
