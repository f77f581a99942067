"""Base features and indicator features of OGRIT, per (target, time, goal).

Base features (``schema.BASE_FEATURES``, in that order) are computed from ground
truth: every vehicle of the frame, whatever the ego sees. Pedestrians and parked
vehicles are left out of the traffic (as in the authors' code); bicycles stay.
Indicators (``schema.INDICATOR_FEATURES``) come from the ego's occluded region.

==========================  ======  ==================================================
feature                     unit    definition (``wrap`` maps to (-pi, pi], + = left/CCW)
==========================  ======  ==================================================
speed                       m/s     ``|v|`` of the target (the reference uses norms)
acceleration                m/s^2   ``|a|``: unsigned, as the reference's vector norm
angle_in_lane               rad     wrap(heading - lane heading at the target's
                                    projection on the path's first lane)
angle_to_goal               rad     wrap(bearing from the target to the goal point - heading)
heading_change_1s           rad     wrap(heading(t) - heading(t - 1 s)), by time (heading
                                    interpolated between frames); 0 with < 1 s of history
in_correct_lane             0/1     1 when no lane change is needed on the path (no two
                                    consecutive path lanes share a section)
path_to_goal_length         m       along the path lanes from the target to the goal point;
                                    a lane left by a lane change adds nothing
junction_heading_change     rad     wrap(heading at the end - at the start of the path's
                                    junction-internal lanes of the goal's junction); 0 if none
exit_number                 int     1-based number of the roundabout exit counted from where
                                    the target entered the ring, judged from its *first
                                    observed* state; 0 if not a roundabout exit or entered unseen
vehicle_in_front_dist       m       along the path from the target to the nearest vehicle on
                                    the path lanes ahead (> 1e-4 m); NO_VEHICLE_DIST if none
vehicle_in_front_speed      m/s     that vehicle's speed; NO_VEHICLE_SPEED if none
oncoming_vehicle_dist       m       distance along its lanes of the nearest vehicle, on a lane
                                    crossing or merging into the target's junction path that does
                                    not yield to it, to the crossing point (0 < d < 100 m)
oncoming_vehicle_speed      m/s     that vehicle's speed; NO_VEHICLE_SPEED if none
roundabout_uturn            0/1     exit_number > 0 and equals the number of exits seen from the
                                    entrance (back to the entry road)
roundabout_slip_road        0/1     the goal is reached by a slip road: the path does not enter
                                    the ring yet joins a road leaving it (lane graph), or the
                                    scenario lists the goal in ``slip_road_goals`` with exit 1
==========================  ======  ==================================================

Indicators (the reference's rule, constants below): pieces of the occluded region over
the relevant lanes, larger than ``MIN_OCCLUDED_AREA`` and within ``MAX_OCCLUDED_DIST``,
make a feature missing unless the vehicle that defines it is nearer than the occlusion
(``OCCLUSION_MARGIN``). ``vehicle_in_front_missing``: pieces over the path lanes that
cover > 1 m of the path midline in the ``FRONT_LOOKAHEAD`` metres ahead of the target
(distance from the target). ``oncoming_vehicle_missing``: pieces over the lanes leading
to the crossing points (traced 100 m upstream) covering > 1 m of their centrelines before
the crossing point (distance from the nearest crossing point). ``exit_number_missing``
(exit-roundabout goals only): the exit number judged from the target's first state
*visible to the ego* is 0. ``target_1s_occluded``: the target is hidden now or 1 s ago,
or was observed for less than 1 s.

How the pieces are computed (fast, per ego): each lane's area is intersected with the
occluded region once per ego and shared by all its targets; the pieces of a set of lanes
are the lane pieces that touch (within ``PIECE_JOIN``), with the sum of their areas (path lanes
follow one another, so they hardly overlap). The occluded stretches of the centrelines
come from the shadows directly (:meth:`OcclusionResult.occluded_stretches`); a stretch
lies in the occluded part of its lane, so it is credited to the lane piece holding its
middle point. Two small departures from the authors' code, both deliberate: the 60 m of
midline are counted from the target (the reference cuts the midline at 60 m from its
start), and the oncoming chains use their centrelines up to the crossing point (the
reference's 60 m cut keeps the upstream end of the chain).
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np
import shapely

from recognizer.goals import MERGE_RADIUS, Goal, generate_goals
from recognizer.history import History, HistoryError, VehicleState
from recognizer.lanegeom import LaneGeometry, Scene, build_scene
from recognizer.map import MapError, RoadMap, angle_diff
from recognizer.schema import BASE_FEATURES, INDICATOR_FEATURES, NO_VEHICLE_DIST, NO_VEHICLE_SPEED
from recognizer.errors import OgritSimError

AHEAD_EPS = 1e-4          # [m] a vehicle in front must be at least this far ahead
ONCOMING_RANGE = 100.0    # [m]
MIN_OCCLUDED_AREA = 12.0  # [m^2] a 4 x 3 m car
MAX_OCCLUDED_DIST = 30.0  # [m]
OCCLUSION_MARGIN = 2.5    # [m] allowance for partly occluded vehicles
MIN_MIDLINE_OVERLAP = 1.0  # [m]
FRONT_LOOKAHEAD = 60.0    # [m]
MAX_OFF_LANE = 3.0        # [m] beyond half a lane width the target is off its path
ONE_SECOND = 1.0          # [s]
PIECE_JOIN = 0.5          # [m] occluded pieces of consecutive lanes closer than this are one piece

_COL = {f: i for i, f in enumerate(BASE_FEATURES)}
_ICOL = {f: i for i, f in enumerate(INDICATOR_FEATURES)}


class FeatureError(OgritSimError, ValueError):
    """Features cannot be computed: unknown target, no state at that time, target off its path."""


def wrap(a: float) -> float:
    """Angle wrapped to (-pi, pi] [rad]."""
    return float(angle_diff(0.0, a))


class FeatureExtractor:
    """Computes OGRIT's features on one road map (static geometry cached).

    Args:
        road_map: the scenario's :class:`~recognizer.map.RoadMap`.
        scenario: the :class:`~recognizer.scenario.Scenario` (for ``slip_road_goals``), or None.
    """

    def __init__(self, road_map: RoadMap, scenario=None):
        self.road_map = road_map
        self.scenario = scenario
        self.geometry = LaneGeometry.of(road_map)
        self._scenes: dict[int, tuple] = {}  # id(frame) -> (frame, scene)
        self._exit_cache: dict[tuple, list] = {}  # first state -> exits seen from it
        self._front_cache: dict[tuple, tuple[float, float]] = {}
        self._oncoming_cache: dict[tuple, tuple[float, float]] = {}
        self._occlusion = None  # the occlusion the piece cache below belongs to
        self._piece_cache: dict = {}  # per occlusion: lane pieces, stretches, components, distances

    # ------------------------------------------------------------------ inputs
    def scene(self, history: History, t: float) -> Scene:
        """Traffic at time ``t`` [s]: every usable vehicle with its best lane and position on it
        (cached per frame object)."""
        try:
            frame = history.frame_at(t)
        except HistoryError as e:
            raise FeatureError(str(e)) from None
        hit = self._scenes.get(id(frame))
        if hit is None or hit[0] is not frame:
            if len(self._scenes) > 8:
                self._scenes.clear()
                self._front_cache.clear()
                self._oncoming_cache.clear()
            hit = self._scenes[id(frame)] = (frame, build_scene(self.road_map, frame))
        return hit[1]

    def _target(self, history: History, target_id: str, t: float) -> VehicleState:
        try:
            return history.state(target_id, t)
        except HistoryError as e:
            raise FeatureError(f"target {target_id!r}: {e}") from None

    def _start_s(self, target: VehicleState, goal: Goal) -> float:
        """Position [m] of the target along the goal's path midline; FeatureError when off it."""
        info = self.geometry.path(goal.lane_path)
        lane = self.road_map.lane(goal.lane_path[0])
        _, lat, _ = self.road_map.project(lane.id, (target.x, target.y))
        if abs(lat) > lane.width / 2 + MAX_OFF_LANE:
            raise FeatureError(f"target {target.id!r} at ({target.x:.2f}, {target.y:.2f}) is off the network: "
                               f"{abs(lat):.2f} m from lane {lane.id!r}, the first lane of its goal path")
        first = info.midline_lanes[0]  # the lane changed to, when the path starts with lane changes
        return self.road_map.project(first, (target.x, target.y))[0]

    # ------------------------------------------------------------------ base
    def base(self, history: History, target_id: str, t: float, goals: Sequence[Goal]) -> np.ndarray:
        """Base features (n_goals, len(BASE_FEATURES)) of ``target_id`` at time ``t`` [s]."""
        st = self._target(history, target_id, t)
        out = np.zeros((len(goals), len(BASE_FEATURES)))
        if not len(goals):
            return out
        out[:, _COL["speed"]] = abs(st.speed)
        out[:, _COL["acceleration"]] = abs(st.acceleration)
        out[:, _COL["heading_change_1s"]] = self.heading_change_1s(history, target_id, t)
        first = history.first_state(target_id)
        scene = self.scene(history, t)
        for i, g in enumerate(goals):
            self._base_row(out[i], st, first, g, scene)
        return out

    def heading_change_1s(self, history: History, target_id: str, t: float) -> float:
        """wrap(heading(t) - heading(t - 1 s)) [rad]; 0 when observed for less than 1 s."""
        now = self._target(history, target_id, t).heading
        before = history.heading_at(target_id, t - ONE_SECOND)
        if before is None or history.observed_since(target_id, t) < ONE_SECOND - 1e-6:
            return 0.0
        return wrap(now - before)

    def _base_row(self, row: np.ndarray, st: VehicleState, first: VehicleState, g: Goal, scene: Scene) -> None:
        rm, info = self.road_map, self.geometry.path(g.lane_path)
        s0 = self._start_s(st, g)
        lane_heading = rm.project(g.lane_path[0], (st.x, st.y))[2]
        row[_COL["angle_in_lane"]] = wrap(st.heading - lane_heading)
        row[_COL["angle_to_goal"]] = wrap(math.atan2(g.y - st.y, g.x - st.x) - st.heading)
        row[_COL["in_correct_lane"]] = float(not info.has_lane_change)
        row[_COL["path_to_goal_length"]] = max(info.goal_s(rm, (g.x, g.y)) - s0, 0.0)
        row[_COL["junction_heading_change"]] = self.geometry.junction_heading_change(g.junction_lanes)
        exit_no, n_exits = self.exit_number(first, g)
        row[_COL["exit_number"]] = exit_no
        row[_COL["roundabout_uturn"]] = float(exit_no > 0 and exit_no == n_exits)
        row[_COL["roundabout_slip_road"]] = float(self.slip_road(g, exit_no))
        d, v = self.vehicle_in_front(scene, st, g, s0)
        row[_COL["vehicle_in_front_dist"]], row[_COL["vehicle_in_front_speed"]] = d, v
        d, v = self.oncoming_vehicle(scene, st, g)
        row[_COL["oncoming_vehicle_dist"]], row[_COL["oncoming_vehicle_speed"]] = d, v

    def exit_number(self, first: VehicleState | None, goal: Goal) -> tuple[int, int]:
        """(exit number of ``goal`` judged from state ``first``, number of exits from that entrance).

        The goals generated at ``first`` number the roundabout exits reached through an entrance
        (:mod:`recognizer.goals`); ``goal`` is the exit on the same exit road (or within
        ``MERGE_RADIUS``). 0 when ``first`` is None, already on the ring, or ``goal`` is no such exit.
        """
        if first is None or goal.type != "exit-roundabout":
            return 0, 0
        key = (round(first.x, 3), round(first.y, 3), round(first.heading, 4))
        exits = self._exit_cache.get(key)
        if exits is None:
            try:
                from_first = generate_goals(self.road_map, first.x, first.y, first.heading)
            except MapError:
                from_first = []
            exits = self._exit_cache[key] = [(self._section(f.exit_lane), f.x, f.y, int(f.exit_number))
                                             for f in from_first if f.type == "exit-roundabout" and f.exit_number]
        n_exits = max((e[3] for e in exits), default=0)
        sec = self._section(goal.exit_lane)
        for e_sec, x, y, n in exits:
            if (sec is not None and e_sec == sec) or math.hypot(x - goal.x, y - goal.y) < MERGE_RADIUS:
                return n, n_exits
        return 0, n_exits

    def _section(self, lane_id: str | None) -> str | None:
        return None if lane_id is None else self.road_map.lane(lane_id).section

    def slip_road(self, goal: Goal, exit_no: int) -> bool:
        """The goal is reached through a slip road bypassing the ring (see the module docstring)."""
        sc = self.scenario
        if sc is not None and exit_no == 1 and goal.scenario_goal in sc.slip_road_goals:
            return True
        return self.geometry.bypasses_ring(goal.lane_path, goal.exit_lane)

    def vehicle_in_front(self, scene: Scene, st: VehicleState, goal: Goal, s0: float) -> tuple[float, float]:
        """(distance [m] along the path, speed [m/s]) of the nearest vehicle ahead on the path lanes."""
        key = (id(scene), st.id, goal.lane_path)
        hit = self._front_cache.get(key)
        if hit is not None:
            return hit
        info = self.geometry.path(goal.lane_path)
        offs = info.lane_offset
        on = np.array([lane in offs and vid != st.id for vid, lane in zip(scene.ids, scene.lane)], bool)
        best = (NO_VEHICLE_DIST, NO_VEHICLE_SPEED)
        if on.any():
            idx = np.flatnonzero(on)
            d = np.array([offs[scene.lane[i]] for i in idx]) + scene.s[idx] - s0
            ok = d > AHEAD_EPS
            if ok.any():
                k = idx[ok][np.argmin(d[ok])]
                best = (float(d[ok].min()), float(abs(scene.speed[k])))
        self._front_cache[key] = best
        return best

    def oncoming_vehicle(self, scene: Scene, st: VehicleState, goal: Goal) -> tuple[float, float]:
        """(distance [m] to the crossing point, speed [m/s]) of the nearest oncoming vehicle."""
        crossings = self.geometry.crossings(goal.lane_path)
        key = (id(scene), st.id, tuple(id(c) for c in crossings))
        hit = self._oncoming_cache.get(key)
        if hit is not None:
            return hit
        best = (NO_VEHICLE_DIST, NO_VEHICLE_SPEED)
        for c in crossings:
            for i, (vid, lane) in enumerate(zip(scene.ids, scene.lane)):
                off = c.offsets.get(lane)
                if off is None or vid == st.id:
                    continue
                d = off - scene.s[i]
                if 0.0 < d < ONCOMING_RANGE and d < best[0]:
                    best = (float(d), float(abs(scene.speed[i])))
        self._oncoming_cache[key] = best
        return best

    # ------------------------------------------------------------------ indicators
    def indicators(self, history: History, target_id: str, t: float, goals: Sequence[Goal], occlusion,
                   target_visible_now: bool, target_visible_1s_ago: bool,
                   first_visible_state: VehicleState | None, base: np.ndarray | None = None) -> np.ndarray:
        """Indicator features (n_goals, len(INDICATOR_FEATURES)) for the ego whose view is ``occlusion``
        (a :class:`~recognizer.occlusion.OcclusionResult`). ``base``: the rows of :meth:`base`, if known."""
        st = self._target(history, target_id, t)
        out = np.zeros((len(goals), len(INDICATOR_FEATURES)))
        if not len(goals):
            return out
        if base is None:
            base = self.base(history, target_id, t, goals)
        short = history.observed_since(target_id, t) < ONE_SECOND - 1e-6
        out[:, _ICOL["target_1s_occluded"]] = float(short or not target_visible_now or not target_visible_1s_ago)
        for i, g in enumerate(goals):
            s0 = self._start_s(st, g)
            d_front = self.front_occlusion_distance(occlusion, st, g, s0)
            out[i, _ICOL["vehicle_in_front_missing"]] = float(
                d_front is not None and not base[i, _COL["vehicle_in_front_dist"]] < d_front + OCCLUSION_MARGIN)
            d_on = self.oncoming_occlusion_distance(occlusion, g)
            out[i, _ICOL["oncoming_vehicle_missing"]] = float(
                d_on is not None and d_on + OCCLUSION_MARGIN < base[i, _COL["oncoming_vehicle_dist"]])
            if g.type == "exit-roundabout":
                out[i, _ICOL["exit_number_missing"]] = float(self.exit_number(first_visible_state, g)[0] == 0)
        return out

    def front_occlusion_distance(self, occlusion, st: VehicleState, goal: Goal, s0: float) -> float | None:
        """Distance [m] from the target to the nearest relevant occluded piece of its path lanes,
        or None when there is none within ``MAX_OCCLUDED_DIST``."""
        info = self.geometry.path(goal.lane_path)
        s1 = s0 + FRONT_LOOKAHEAD
        lines = []
        for lid in info.lanes_between(s0, s1):
            off = info.lane_offset[lid]
            st_l = np.clip(self._lane_stretches(occlusion, lid), s0 - off, s1 - off)
            st_l = st_l[st_l[:, 1] - st_l[:, 0] > 1e-9]
            if len(st_l):
                lines.append((self.road_map.lane(lid).shape, self.geometry.lane_cum(lid), st_l))
        if not lines:
            return None
        return _nearest_relevant(self._components(occlusion, goal.lane_path), lines, shapely.Point(st.x, st.y))

    def oncoming_occlusion_distance(self, occlusion, goal: Goal) -> float | None:
        """Distance [m] from the nearest crossing point to the nearest relevant occluded piece on
        the oncoming lanes, or None when there is none within ``MAX_OCCLUDED_DIST``."""
        crossings = self.geometry.crossings(goal.lane_path)
        if not crossings:
            return None
        self._use(occlusion)
        points = None
        best = None
        for c in crossings:
            key = ("crossing", id(c))
            if key not in self._piece_cache:
                lines = []
                for lid, off in c.offsets.items():
                    st_l = self._lane_stretches(occlusion, lid)
                    if self.road_map.lane(lid).is_internal and lid in c.via:  # only up to the crossing point
                        st_l = np.clip(st_l, 0.0, max(off, 0.0))
                        st_l = st_l[st_l[:, 1] - st_l[:, 0] > 1e-9]
                    if len(st_l):
                        lines.append((self.road_map.lane(lid).shape, self.geometry.lane_cum(lid), st_l))
                if points is None:
                    points = shapely.multipoints([k.point for k in crossings])
                self._piece_cache[key] = _nearest_relevant(self._components(occlusion, tuple(c.offsets)), lines,
                                                           shapely.Point(c.point)) if lines else None
            d = self._piece_cache[key]
            if d is not None and (best is None or d < best):
                best = d
        return best

    # ------------------------------------------------------------------ occluded pieces
    def _use(self, occlusion) -> None:
        if occlusion is not self._occlusion:
            self._occlusion, self._piece_cache = occlusion, {}

    def _lane_stretches(self, occlusion, lane_id: str) -> np.ndarray:
        """Occluded stretches (m, 2) [m along the lane] of a lane's centreline; computed for every
        driving lane at once, once per occlusion."""
        self._use(occlusion)
        every = self._piece_cache.get("stretches")
        if every is None:
            rm = self.road_map
            lanes = self.geometry.driving_lanes
            found = occlusion.occluded_stretches_many([rm.lane(lid).shape for lid in lanes])
            every = self._piece_cache["stretches"] = dict(zip(lanes, found))
        hit = every.get(lane_id)
        if hit is None:
            hit = every[lane_id] = occlusion.occluded_stretches(self.road_map.lane(lane_id).shape)
        return hit

    def _lane_pieces(self, occlusion, lanes: tuple[str, ...]) -> list[np.ndarray]:
        """Occluded parts of each lane's area (cached per occlusion: shared by all targets of an
        ego); lanes that miss the occluded region are skipped without a polygon operation."""
        cache = self._piece_cache.setdefault("pieces", {})
        todo = [lid for lid in dict.fromkeys(lanes) if lid not in cache]
        if todo:
            polys = np.array([self.geometry.lane_polygon(lid) for lid in todo] + [None], dtype=object)[:-1]
            if not occlusion.region.is_empty and not shapely.is_prepared(occlusion.region):
                shapely.prepare(occlusion.region)
            far = ~np.array([occlusion.within_range(p) for p in polys], dtype=bool)
            near = far | (shapely.intersects(occlusion.region, polys) if not occlusion.region.is_empty else False)
            for lid in np.array(todo, dtype=object)[~near]:
                cache[lid] = np.zeros(0, dtype=object)
            ids_near, polys_near = np.array(todo, dtype=object)[near], polys[near]
            for lid, occ in zip(ids_near, occlusion.occluded_parts(polys_near)):
                cache[lid] = shapely.get_parts(occ) if not occ.is_empty else np.zeros(0, dtype=object)
        return [cache[lid] for lid in lanes]

    def _components(self, occlusion, lanes: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
        """Occluded pieces of the union of ``lanes``: (lane pieces (n,), component of each (n,)).

        Lane pieces closer than ``PIECE_JOIN`` belong to one piece of the union (lanes of a network
        join with gaps of up to ~0.15 m), whose area is the sum of theirs (path lanes follow each
        other, so they barely overlap)."""
        self._use(occlusion)
        key = ("union", lanes)
        hit = self._piece_cache.get(key)
        if hit is None:
            parts = self._lane_pieces(occlusion, lanes)
            pieces = np.concatenate(parts) if parts else np.zeros(0, object)
            comp = np.arange(len(pieces))
            if len(pieces) > 1:
                near = shapely.dwithin(pieces[:, None], pieces[None, :], PIECE_JOIN)
                for i, j in zip(*np.nonzero(np.triu(near, 1))):   # union-find on a handful of pieces
                    ci, cj = comp[i], comp[j]
                    if ci != cj:
                        comp[comp == cj] = ci
            area = np.bincount(comp, weights=shapely.area(pieces), minlength=len(pieces)) if len(pieces) else \
                np.zeros(0)
            big = area[comp] > MIN_OCCLUDED_AREA
            hit = self._piece_cache[key] = (pieces[big], comp[big])
        return hit


def _points_along(xy: np.ndarray, s: np.ndarray, cum: np.ndarray) -> np.ndarray:
    """Points (n, 2) at distances ``s`` [m] along the polyline ``xy`` (k, 2) whose vertices lie
    at distances ``cum`` (k,) [m]."""
    return np.stack([np.interp(s, cum, xy[:, 0]), np.interp(s, cum, xy[:, 1])], axis=1)


def _nearest_relevant(comps: tuple[np.ndarray, np.ndarray], lines, origin) -> float | None:
    """Distance from ``origin`` to the nearest occluded piece (a component of lane pieces larger
    than ``MIN_OCCLUDED_AREA``) covering more than ``MIN_MIDLINE_OVERLAP`` [m] of the midlines;
    None when there is none within ``MAX_OCCLUDED_DIST``.

    ``lines``: [(a lane's centreline (k, 2), distances of its vertices (k,) [m], its occluded
    stretches (m, 2) [m along it])]. An
    occluded stretch of a lane's centreline is a connected part of that lane's occluded area,
    so it lies in one lane piece: the one holding its middle point.
    """
    pieces, comp = comps
    if not len(pieces):
        return None
    mids = [_points_along(xy, st.mean(axis=1), cum) for xy, cum, st in lines if len(st)]
    if not mids:
        return None
    p = np.concatenate(mids)
    ln = np.concatenate([st[:, 1] - st[:, 0] for _, _, st in lines if len(st)])
    inside = shapely.intersects_xy(pieces[:, None], p[None, :, 0], p[None, :, 1])  # (pieces, stretches)
    hit = inside.any(axis=0)
    covered = np.bincount(comp[inside.argmax(axis=0)][hit], weights=ln[hit], minlength=int(comp.max()) + 1)
    keep = np.isin(comp, np.flatnonzero(covered > MIN_MIDLINE_OVERLAP))
    if not keep.any():
        return None
    d = float(shapely.distance(pieces[keep], origin).min())
    return d if d <= MAX_OCCLUDED_DIST else None
