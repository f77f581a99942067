"""The start of an episode and what it keeps: the ego's route and insertion, the case's scripted
vehicles, the traffic, and the lookups the measures and policies need.

:class:`EpisodeSetup` is the part of :class:`ogrit_sim.env.environment.GoalRecognitionEnv` that sets
an episode up (its ``reset`` calls these hooks): :meth:`EpisodeSetup._make_traffic` (the agents,
:mod:`ogrit_sim.env.agents`), :meth:`EpisodeSetup._pick_route` (a case's fixed route or one drawn from
the demand), :meth:`EpisodeSetup._plan_scripted` (the case's scripted vehicles, timed for the ego's
entry: :mod:`ogrit_sim.env.cases`) and :meth:`EpisodeSetup._add_ego` (``EGO_LEAD`` before the stop
line on a case's route, its approach cleared of vehicles ahead of it; the ego and the scripted
vehicles keep to the lanes of their planned connection). Reactive drivers ignore the ego only when
they have right of way over it (:meth:`EpisodeSetup._has_priority`).
"""

from __future__ import annotations

import numpy as np

from recognizer.frame import TARGET_CLASSES

from ogrit_sim.env.agents import DemandTraffic, ReplayTraffic
from ogrit_sim.env.scene import entry_speed

EGO_ID = "ego"
EGO_TYPE = "ogrit_ego"
ACTION_LOW, ACTION_HIGH = -8.0, 2.0  # [m/s^2] the ego's acceleration (the action space)
EGO_DECEL = 4.5  # [m/s^2] the ego's vType decel
EGO_TAU = 0.2  # [s] the ego's vType reaction time (SUMO does not drive the ego: speed mode 34)
EGO_COMFORT_DECEL = 3.0  # [m/s^2] the ego enters at a speed from which it stops at its stop line braking this hard
RECOGNITION_RADIUS = 70.0  # [m] recognize="junction": targets this close to the ego's junction
ENTRY_WAIT = 30.0  # [s] the ego must get onto the network within this time


class EpisodeSetup:
    """The episode hooks of :class:`~ogrit_sim.env.environment.GoalRecognitionEnv` (see the module docstring)."""

    def _make_traffic(self):
        if self.agents == "replay":
            recording, slot = self.recording
            return ReplayTraffic(self.scenario, slot.replay_recording(recording, self.max_episode_seconds),
                                 ego=EGO_ID, road_map=self.road_map)
        horizon = self.warmup + self.max_episode_seconds + ENTRY_WAIT + 30.0
        return DemandTraffic(self.scenario, agents=self.agents, duration=horizon, step_length=self.step_length,
                             rate=self.rate, ego=EGO_ID, has_priority=self._has_priority)

    def _has_priority(self, vid: str) -> bool:
        """Vehicle ``vid``'s route crosses the ego's junction on a link the ego must yield to (SUMO's
        response matrix): a reactive driver of it does not give way to the ego."""
        route = self.route_of(vid)
        if not route or not self.ego_via:
            return False
        m = self.road_map
        for a, b in zip(route[:-1], route[1:]):
            lanes = m.edge_lanes(a)
            if lanes and m.lane(lanes[0]).to_junction == self.junction:
                c = self.geometry.connection_to(lanes[0], b)
                return bool(c is not None and c.via and m.must_yield(self.ego_via[0], c.via[0]))
        return False

    def _pick_route(self) -> None:
        self._choose_route()
        from ogrit_sim.env.cases import route_offsets

        self._edge_start, self._to_line = route_offsets(self.road_map, self.route.edges, self.junction)

    def _choose_route(self) -> None:
        from types import SimpleNamespace

        if self.case_plan is not None:
            edges = self.case_plan.ego.edges
            if self.agents == "replay":
                edges = self.recording[1].edges
            self.route = SimpleNamespace(edges=tuple(edges), goal=None, entry=edges[0])
            self.junction = self.case_plan.junction
            self.ego_via = self.case_plan.ego.via
            return
        shares = np.array([r.share for r in self._routes], dtype=float)
        self.route = self._routes[int(self.np_random.choice(len(self._routes), p=shares / shares.sum()))]
        first = self.road_map.lane(self.road_map.edge_lanes(self.route.edges[0])[0])
        self.junction = first.to_junction
        c = self.geometry.connection_to(first.id, self.route.edges[1])
        self.ego_via = c.via if c is not None else ()

    def _add_ego(self) -> None:
        api = self._sim.traci
        vt = api.vehicletype
        vt.copy("DEFAULT_VEHTYPE", EGO_TYPE)
        vt.setDecel(EGO_TYPE, EGO_DECEL)
        vt.setEmergencyDecel(EGO_TYPE, 9.0)
        vt.setAccel(EGO_TYPE, ACTION_HIGH)
        vt.setColor(EGO_TYPE, (255, 140, 0, 255))
        vt.setSpeedFactor(EGO_TYPE, 1.0)  # the ego drives at the speed limits the policies read from the map
        vt.setSpeedDeviation(EGO_TYPE, 0.0)
        vt.setTau(EGO_TYPE, EGO_TAU)
        first = self.road_map.lane(self.road_map.edge_lanes(self.route.edges[0])[0])
        if self.agents == "replay":
            slot = self.recording[1]
            v0 = min(slot.speed, first.speed)  # SUMO refuses a departure above the lane's limit
            self._sim.add_vehicle(EGO_ID, self.route.edges, type_id=EGO_TYPE, depart_speed=f"{v0:.2f}",
                                  depart_pos=f"{min(slot.pos, first.length - 1.0):.2f}")
            return
        if self.case_plan is not None:  # a case's ego approaches its junction unobstructed
            self._clear_approach(api)
            edges, pos, v0 = self._ego_entry()
            self._sim.add_vehicle(EGO_ID, edges, type_id=EGO_TYPE, depart_speed=f"{v0:.2f}", depart_pos=f"{pos:.2f}",
                                  depart_lane=self._planned_lane(edges, self.case_plan.ego.edges))
            self._keep_lanes.add(EGO_ID)
            self._traffic.on_depart = self._on_depart
            return
        v0 = entry_speed(api, first, EGO_COMFORT_DECEL)
        self._sim.add_vehicle(EGO_ID, self.route.edges, type_id=EGO_TYPE, depart_speed=f"{v0:.2f}")

    def _clear_approach(self, api) -> None:
        """Remove the vehicles on the ego's route before its junction (they would be its leaders)."""
        m = self.road_map
        for e in self.route.edges:
            for lid in m.edge_lanes(e):
                for vid in api.lane.getLastStepVehicleIDs(lid):
                    api.vehicle.remove(vid)
            if m.lane(m.edge_lanes(e)[0]).to_junction == self.junction:
                break

    def _ego_entry(self) -> tuple[tuple[str, ...], float, float]:
        """(route edges from where the ego enters, position on the first [m], speed [m/s]) of a case's ego."""
        from ogrit_sim.env.cases import depart_on_route

        plan = self.case_plan
        edges, pos = depart_on_route(self.road_map, plan.ego.edges, plan.ego_start)
        lane = self.road_map.lane(self.road_map.edge_lanes(edges[0])[0])
        return edges, min(pos, lane.length - 1.0), lane.speed

    def _plan_scripted(self, enters: float, force: bool | None) -> None:
        """Draw and insert (with their departure times) the case's scripted vehicles for an ego that
        enters at ``enters`` [s] (:meth:`ogrit_sim.env.cases.CasePlan.schedule`)."""
        plan = self.case_plan
        if plan is None or self.agents == "replay":
            return
        from dataclasses import replace

        from ogrit_sim.env.cases import SCRIPTED_ID, SCRIPTED_TYPE, add_scripted_type, depart_on_route
        from ogrit_sim.env.policies import go_profile, go_times

        _, _, v0 = self._ego_entry()
        to_line = plan.ego.to_line - plan.ego_start
        v_j = min(self.road_map.lane(v).speed for v in plan.ego.via)
        prof = go_profile(v0, to_line, plan.ego.speed, v_j, to_line + plan.s_ego + 1.0)
        ego_time = float(go_times(prof, [to_line + plan.s_ego])[0]) + self.step_length  # it departs a step later
        rng = np.random.default_rng(self.np_random.integers(0, 2**63 - 1))
        now = float(self._sim.traci.simulation.getTime())
        sched = plan.schedule(rng, enters, ego_time, now=now)
        if force is not None and sched.conflict != force:  # the two routes are timed alike: swap the route
            dep = dict(sched.departures)
            t, pos, _ = dep[SCRIPTED_ID]
            dep[SCRIPTED_ID] = (t, pos, (plan.conflicting if force else plan.other).edges)
            sched = replace(sched, conflict=force, departures=dep)
        add_scripted_type(self._sim.traci)
        for vid, (t, pos, edges) in sched.departures.items():
            cut, p = depart_on_route(self.road_map, edges, pos)
            depart = "now" if t <= now + 1e-9 else f"{t:.3f}"
            self._sim.add_vehicle(vid, cut, type_id=SCRIPTED_TYPE, depart=depart, depart_speed="max",
                                  depart_pos=f"{p:.2f}", depart_lane=self._planned_lane(cut, edges))
            self._keep_lanes.add(vid)  # no lane changes once it departs (and ignoreIDs when reactive)
        self._traffic.on_depart = self._on_depart
        self.schedule = sched

    def _planned_lane(self, cut: tuple[str, ...], edges: tuple[str, ...]) -> str:
        """The departure lane (index) on ``cut``'s first edge that leads into the route's planned
        connection at the case's junction without a lane change ("best" without one)."""
        from ogrit_sim.env.cases import lane_chain, route_connections

        conn = next((c for c in route_connections(self.road_map, edges) if c.junction == self.junction), None)
        if conn is None:
            return "best"
        chain = lane_chain(self.road_map, cut, conn.from_lane)
        if not chain or self.road_map.lane(chain[0]).edge != cut[0]:
            return "best"
        return str(self.road_map.lane(chain[0]).index)

    def _on_depart(self, api, vid: str) -> None:
        if vid in self._keep_lanes:
            api.vehicle.setLaneChangeMode(vid, 0)

    def route_of(self, vid: str) -> tuple[str, ...]:
        """The route (edges) of vehicle ``vid``: its SUMO route, or for a replayed vehicle the roads it
        was recorded on (read once per episode: routes do not change)."""
        hit = self._route_cache.get(vid)
        if hit is None:
            hit = self._traffic.route_of(vid) if self._traffic is not None else ()
            self._route_cache[vid] = hit
        return hit

    def _recognition_targets(self, frame) -> list[str] | None:
        """None (every visible target) or, with ``recognize="junction"``, the visible targets within
        ``RECOGNITION_RADIUS`` of the ego's junction while the ego has not cleared it."""
        if self.recognize == "visible":
            return None
        if self._cleared_at is not None:
            return []
        jx, jy = self.road_map.junction_xy(self.junction)
        near = (~self._occlusion.hidden & (frame.ids != EGO_ID) & np.isin(frame.cls, list(TARGET_CLASSES))
                & (np.hypot(frame.x - jx, frame.y - jy) < RECOGNITION_RADIUS))
        skip = self._not_approaching()
        return [str(v) for v, lane in zip(frame.ids[near], frame.lane[near]) if lane not in skip]

    def _not_approaching(self) -> frozenset:
        """Lanes whose vehicles cannot cross the ego's path: those leaving its junction and those of its
        own approach (cached per route)."""
        key = (self.route.edges, self.junction)
        hit = getattr(self, "_skip_lanes", (None, None))
        if hit[0] != key:
            m, skip = self.road_map, set()
            for c in m.connections_at(self.junction):
                skip.update(m.edge_lanes(m.lane(c.to_lane).edge))
            for e in self.route.edges:
                skip.update(m.edge_lanes(e))
                if m.lane(m.edge_lanes(e)[0]).to_junction == self.junction:
                    break
            hit = self._skip_lanes = (key, frozenset(skip))
        return hit[1]

    def scene_distance_to(self, s_on_via: float) -> float | None:
        """[m] from the ego's front to arc length ``s_on_via`` of its junction path (None once past the
        junction or off its route)."""
        f, m = self._frame, self.road_map
        i = f.index(EGO_ID)
        lane = str(f.lane[i])
        if lane not in m or self._cleared_at is not None:
            return None
        ln = m.lane(lane)
        s = m.project(lane, (f.x[i], f.y[i]))[0] + f.length[i] / 2
        if ln.is_internal:
            if lane not in self.ego_via:
                return None
            return s_on_via - (sum(m.lane(v).length for v in self.ego_via[:self.ego_via.index(lane)]) + s)
        start = self._edge_start.get(ln.edge)
        if start is None or self._to_line is None:
            return None
        return self._to_line - (start + s) + s_on_via



__all__ = ["EpisodeSetup", "EGO_ID", "EGO_TYPE", "ACTION_LOW", "ACTION_HIGH", "EGO_COMFORT_DECEL", "ENTRY_WAIT",
           "RECOGNITION_RADIUS"]
