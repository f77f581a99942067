"""Base features and indicator features of OGRIT, per (target, time, goal).

Base features (``schema.BASE_FEATURES``, in that order) are computed from ground
truth: every vehicle of the frame, whatever the ego sees. Pedestrians and parked
vehicles are left out of the traffic (as in the authors' code); bicycles stay.
Traffic is placed on the lane the frame gives (SUMO's own lane) when the map knows it,
else on the nearest lane within 3 m and pi/4 (:func:`recognizer.map.lane_geometry.build_scene`).
Indicators (``schema.INDICATOR_FEATURES``) come from the ego's occluded region, and the
as-seen values of the possibly-missing features (``schema.SEEN_FEATURES``, :meth:`FeatureExtractor.seen`)
from what the ego sees: a vehicle hidden from it is absent.

==========================  ======  ==================================================
feature                     unit    definition (``wrap`` maps to (-pi, pi], + = left/CCW)
==========================  ======  ==================================================
speed                       m/s     ``|v|`` of the target (the reference uses norms)
acceleration                m/s^2   norm of the acceleration vector, hypot(longitudinal,
                                    lateral), never negative (the reference's); lateral from
                                    the frame, else speed x yaw rate (:meth:`acceleration`)
angle_in_lane               rad     wrap(heading - lane heading at the target's projection
                                    on the path's first lane), the lane heading taken over a
                                    car length (:meth:`LaneGeometry.lane_heading`)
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
                                    the path lanes ahead (> 1e-4 m), as far as the goal, with
                                    no range limit (the reference's); NO_VEHICLE_DIST if none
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

What the model sees of the vehicle in front: its distance whatever it is (80 m ahead
counts), while ``vehicle_in_front_missing`` only looks for occlusions within
``MAX_OCCLUDED_DIST`` (30 m) of the target. So a vehicle 50 m ahead behind a clear road
is known, and one 50 m ahead behind an occlusion 20 m ahead is missing (the occlusion
is nearer), as in the reference.

Indicators (the reference's rule, :mod:`recognizer.occlusion.lane_pieces`): pieces of the occluded
region over the relevant lanes, larger than ``MIN_OCCLUDED_AREA`` and within
``MAX_OCCLUDED_DIST``, make a feature missing unless the vehicle that defines it is nearer
than the occlusion (``OCCLUSION_MARGIN``). ``vehicle_in_front_missing``: pieces over the
path lanes ahead of the target. ``oncoming_vehicle_missing``: pieces over the lanes leading
to the crossing points (traced 100 m upstream), united over all crossings, distance from the
nearest crossing point. ``exit_number_missing`` (exit-roundabout goals only): the exit
number judged from the target's first state *visible to the ego* is 0.
``target_1s_occluded``: the target is hidden now or 1 s ago, or was observed for less than 1 s.

Agreement with the authors' code (their code on their heckstrasse.xodr, ours on our
network, same trajectories): where theirs departs from the paper we keep ours.

* path_to_goal_length: their east arm is two roads meeting start to start (``sub_road``,
  15 m, driven against its reference line, then ``east_entry``, 16.1 m); on the first,
  theirs comes out 15.09 m short (about that lane's length) and jumps up when the target
  moves on (where our e0 ends and our junction starts). A path length cannot grow as the
  target drives along it: ours decreases 1 m per metre (kept).
* junction_heading_change (their ``road_heading``): the turn from the lane before the
  junction path to the lane after it (:meth:`LaneGeometry.junction_heading_change`), which is
  their connecting lane's end - start heading on a map whose connecting lanes are tangent to
  the roads, as theirs are. SUMO's internal lanes need not be (our enter-right ``:j3_0_0``:
  -0.694 rad from its own end segments for a -0.983 rad turn, theirs -0.98), and a SUMO
  connection may be two internal lanes (exit-left, u-turn; the u-turn is +pi). Their
  exit-right, whose lane matches ours within 0.02 m and turns -2.157 rad by its geometry,
  gives -1.560 in their code: a quirk, ours -2.157.
* oncoming vehicle: lanes whose areas overlap ours only where they pass in the opposite
  direction are not crossings (fixed: ours counted exit-left into the east arm for
  enter-right, as heckstrasse's junction lanes overlap at the arm; now heckstrasse's crossing
  sets are theirs but one). Kept: right of way from SUMO (links), theirs from the junction's
  five ``priority`` pairs (none for exit-right over exit-left, so theirs counts exit-left
  traffic for exit-right); vehicles in the junction stand on SUMO's lane, theirs on the
  best of overlapping connecting lanes; our enter-left lane cuts the corner (below).
* vehicle in front: theirs counts vehicles inside their path lanes' outline; our enter-left
  ``:j3_1_0`` cuts the corner, 2.9 m outside their lanes 12 m into the junction (6.2 m at
  16 m), so a vehicle on our lane there is outside theirs.
* angle_in_lane: ``:j3_1_0`` turns by up to 0.77 rad at a vertex; a car straddling it points
  half-way (-0.38 rad off either segment, where their smooth lane gives -0.07): hence the
  lane heading over a car length.
* oncoming_vehicle_missing: ours dropped occluded pieces under 12 m^2 per crossing and
  measured each from its own crossing point; theirs unites the pieces of all crossings first
  and measures from any crossing point (more often missing); ours now does the same.
"""

from __future__ import annotations

import math
from typing import Collection, Sequence

import numpy as np

from recognizer.angles import angle_diff
from recognizer.goals import MERGE_RADIUS, Goal, generate_goals
from recognizer.occlusion import History, HistoryError, VehicleState
from recognizer.map import LaneGeometry, Scene, build_scene
from recognizer.map import MapError, RoadMap
from recognizer.occlusion import (FRONT_LOOKAHEAD, MAX_OCCLUDED_DIST, MIN_MIDLINE_OVERLAP,  # noqa: F401
                                        MIN_OCCLUDED_AREA, PIECE_JOIN, OccludedPieces, may_be_relevant)
from recognizer.features.scene_rows import SceneRows
from recognizer.schema import BASE_FEATURES, INDICATOR_FEATURES, SEEN_FEATURES, SEEN_PREFIX
from recognizer.errors import OgritSimError

AHEAD_EPS = 1e-4          # [m] a vehicle in front must be at least this far ahead
ONCOMING_RANGE = 100.0    # [m]
OCCLUSION_MARGIN = 2.5    # [m] allowance for partly occluded vehicles
MAX_OFF_LANE = 3.0        # [m] beyond half a lane width the target is off its path
ONE_SECOND = 1.0          # [s]
MAX_YAW_GAP = 0.5         # [s] a yaw rate needs a previous state at most this old

_COL = {f: i for i, f in enumerate(BASE_FEATURES)}
_ICOL = {f: i for i, f in enumerate(INDICATOR_FEATURES)}
_SCOL = {f: i for i, f in enumerate(SEEN_FEATURES)}
_SEEN_BASE = [_COL[f[len(SEEN_PREFIX):]] for f in SEEN_FEATURES]  # the base column of each as-seen column


def _wanted(reads: Sequence[Collection[str]] | None, i: int) -> tuple[bool, bool]:
    """Whether goal ``i``'s (vehicle_in_front_missing, oncoming_vehicle_missing) are to be computed."""
    if reads is None:
        return True, True
    r = reads[i]
    return "vehicle_in_front_missing" in r, "oncoming_vehicle_missing" in r


class FeatureError(OgritSimError, ValueError):
    """Features cannot be computed: unknown target, no state at that time, target off its path."""


def wrap(a: float) -> float:
    """Angle wrapped to (-pi, pi] [rad]."""
    return float(angle_diff(0.0, a))


class FeatureExtractor:
    """Computes OGRIT's features on one road map (static geometry cached).

    Args:
        road_map: the scenario's :class:`~recognizer.map.road_map.RoadMap`.
        scenario: the :class:`~recognizer.scenario.Scenario` (for ``slip_road_goals``), or None.
    """

    def __init__(self, road_map: RoadMap, scenario=None):
        self.road_map = road_map
        self.scenario = scenario
        self.geometry = LaneGeometry.of(road_map)
        self._scenes: dict[int, tuple] = {}  # id(frame) -> (frame, scene)
        self._exit_cache: dict[tuple, list] = {}  # first state -> exits seen from it
        self._exit_of: dict[tuple, tuple[int, int]] = {}  # (first state, goal) -> exit_number()
        self._front_cache: dict[tuple, tuple[float, float]] = {}
        self._oncoming_cache: dict[tuple, tuple[float, float]] = {}
        self._groups: dict[int, SceneRows] = {}  # id(scene) -> its vehicles by lane
        self._defining: dict[tuple, list] = {}  # (target, time, lane paths) -> per goal (front id, oncoming id)
        self._s0_cache: dict[tuple, tuple[float, float]] = {}  # (target, time, lane path) -> (s0, s on lane 0)
        self._goal_s: dict[tuple, float] = {}  # (lane path, goal x, goal y) -> goal along the midline [m] (static)
        self.pieces = OccludedPieces(self.geometry)  # occluded lane pieces, cached per occlusion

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
                self._defining.clear()
                self._oncoming_cache.clear()
                self._groups.clear()
                self._s0_cache.clear()
            hit = self._scenes[id(frame)] = (frame, build_scene(self.road_map, frame))
        return hit[1]

    def _target(self, history: History, target_id: str, t: float) -> VehicleState:
        try:
            return history.state(target_id, t)
        except HistoryError as e:
            raise FeatureError(f"target {target_id!r}: {e}") from None

    def _start_s(self, target: VehicleState, goal: Goal) -> float:
        """Position [m] of the target along the goal's path midline; FeatureError when off it."""
        return self._positions(target, goal)[0]

    def _positions(self, target: VehicleState, goal: Goal) -> tuple[float, float]:
        """(position [m] along the goal's path midline, position [m] along the path's first lane)
        of the target (cached per target state and lane path); FeatureError when off the path."""
        key = (target.id, target.time, target.x, target.y, goal.lane_path)
        hit = self._s0_cache.get(key)
        if hit is not None:
            return hit
        info = self.geometry.path(goal.lane_path)
        lane = self.road_map.lane(goal.lane_path[0])
        s_lane, lat = self._project(target, lane.id)
        if abs(lat) > lane.width / 2 + MAX_OFF_LANE:
            raise FeatureError(f"target {target.id!r} at ({target.x:.2f}, {target.y:.2f}) is off the network: "
                               f"{abs(lat):.2f} m from lane {lane.id!r}, the first lane of its goal path")
        first = info.midline_lanes[0]  # the lane changed to, when the path starts with lane changes
        s0 = s_lane if first == lane.id else self._project(target, first)[0]
        if len(self._s0_cache) > 50_000:
            self._s0_cache.clear()
        hit = self._s0_cache[key] = (float(s0), float(s_lane))
        return hit

    def _project(self, target: VehicleState, lane_id: str) -> tuple[float, float]:
        """(s [m], lateral offset [m]) of the target on a lane (cached per target state and lane)."""
        key = (target.id, target.time, target.x, target.y, lane_id)
        hit = self._s0_cache.get(key)
        if hit is None:
            self._project_on((target, lane_id))
            hit = self._s0_cache[key]
        return hit

    def _project_on(self, *pairs: tuple[VehicleState, str]) -> None:
        """Cache :meth:`_project` of each (target state, lane id) in one vectorised projection
        (:meth:`RoadMap.project_each`: the same numbers whether projected alone or together)."""
        todo = list(dict.fromkeys((st.id, st.time, st.x, st.y, lid) for st, lid in pairs))
        todo = [k for k in todo if k not in self._s0_cache]
        if not todo:
            return
        s, lat = self.road_map.project_each([k[4] for k in todo], np.array([k[2:4] for k in todo], dtype=float))
        for k, a, b in zip(todo, s.tolist(), lat.tolist()):
            self._s0_cache[k] = (a, b)

    def _goal_along(self, info, goal: Goal) -> float:
        """The goal's position [m] along its path midline (static: cached per path and goal point)."""
        key = (goal.lane_path, goal.x, goal.y)
        hit = self._goal_s.get(key)
        if hit is None:
            hit = self._goal_s[key] = float(info.goal_s(self.road_map, (goal.x, goal.y)))
        return hit

    def _scene_rows(self, scene: Scene) -> SceneRows:
        """The scene's vehicles grouped by lane (cached per scene)."""
        hit = self._groups.get(id(scene))
        if hit is None or hit.scene is not scene:
            hit = self._groups[id(scene)] = SceneRows(scene)
        return hit

    # ------------------------------------------------------------------ base
    def base(self, history: History, target_id: str, t: float, goals: Sequence[Goal]) -> np.ndarray:
        """Base features (n_goals, len(BASE_FEATURES)) of ``target_id`` at time ``t`` [s]."""
        st = self._target(history, target_id, t)
        out = np.zeros((len(goals), len(BASE_FEATURES)))
        if not len(goals):
            return out
        out[:, _COL["speed"]] = abs(st.speed)
        out[:, _COL["acceleration"]] = self.acceleration(history, target_id, t)
        out[:, _COL["heading_change_1s"]] = self.heading_change_1s(history, target_id, t)
        first = history.first_state(target_id)
        scene = self.scene(history, t)
        self._project_on(*((st, lid) for g in goals
                           for lid in (g.lane_path[0], self.geometry.path(g.lane_path).midline_lanes[0])))
        self._defining[(target_id, st.time, tuple(g.lane_path for g in goals))] = \
            [self._base_row(out[i], st, first, g, scene) for i, g in enumerate(goals)]
        return out

    def acceleration(self, history: History, target_id: str, t: float) -> float:
        """|a| = hypot(longitudinal, lateral acceleration) [m/s^2] of the target at ``t`` [s].

        The lateral part is the frame's ``lat_acceleration`` when it gives one (inD/rounD);
        otherwise speed x yaw rate, the yaw rate from the heading change since the previous
        state (what SUMO's would be); 0 without a previous state within ``MAX_YAW_GAP``."""
        st = self._target(history, target_id, t)
        lat = st.lat_acceleration
        if not math.isfinite(lat):
            lat = self._lateral_from_headings(history, st)
        return math.hypot(st.acceleration, lat)

    @staticmethod
    def _lateral_from_headings(history: History, st: VehicleState) -> float:
        """speed x yaw rate [m/s^2] (+ = left), the yaw rate over the last two states."""
        prev = history.state_at_or_before(st.id, st.time - 1e-3)
        if prev is None or not 0 < st.time - prev.time <= MAX_YAW_GAP:
            return 0.0
        return st.speed * wrap(st.heading - prev.heading) / (st.time - prev.time)

    def heading_change_1s(self, history: History, target_id: str, t: float) -> float:
        """wrap(heading(t) - heading(t - 1 s)) [rad]; 0 when observed for less than 1 s."""
        now = self._target(history, target_id, t).heading
        before = history.heading_at(target_id, t - ONE_SECOND)
        if before is None or history.observed_since(target_id, t) < ONE_SECOND - 1e-6:
            return 0.0
        return wrap(now - before)

    def _base_row(self, row: np.ndarray, st: VehicleState, first: VehicleState, g: Goal,
                  scene: Scene) -> tuple[str | None, str | None]:
        """Fill one goal's base row; returns the ids of its vehicle in front and oncoming vehicle (None: none)."""
        info = self.geometry.path(g.lane_path)
        s0, s_lane0 = self._positions(st, g)
        lane_heading = self.geometry.lane_heading(g.lane_path[0], s_lane0)
        row[_COL["angle_in_lane"]] = wrap(st.heading - lane_heading)
        row[_COL["angle_to_goal"]] = wrap(math.atan2(g.y - st.y, g.x - st.x) - st.heading)
        row[_COL["in_correct_lane"]] = float(not info.has_lane_change)
        row[_COL["path_to_goal_length"]] = max(self._goal_along(info, g) - s0, 0.0)
        row[_COL["junction_heading_change"]] = self.geometry.junction_heading_change(g.junction_lanes)
        exit_no, n_exits = self.exit_number(first, g)
        row[_COL["exit_number"]] = exit_no
        row[_COL["roundabout_uturn"]] = float(exit_no > 0 and exit_no == n_exits)
        row[_COL["roundabout_slip_road"]] = float(self.slip_road(g, exit_no))
        d, v, front = self._front(scene, st, g, s0)
        row[_COL["vehicle_in_front_dist"]], row[_COL["vehicle_in_front_speed"]] = d, v
        d, v, oncoming = self._oncoming(scene, st, g)
        row[_COL["oncoming_vehicle_dist"]], row[_COL["oncoming_vehicle_speed"]] = d, v
        return front, oncoming

    def exit_number(self, first: VehicleState | None, goal: Goal) -> tuple[int, int]:
        """(exit number of ``goal`` judged from state ``first``, number of exits from that entrance).

        The goals generated at ``first`` number the roundabout exits reached through an entrance
        (:mod:`recognizer.goals.generation`); ``goal`` is the exit on the same exit road (or within
        ``MERGE_RADIUS``). 0 when ``first`` is None, already on the ring, or ``goal`` is no such exit.
        """
        if first is None or goal.type != "exit-roundabout":
            return 0, 0
        memo_key = (first.id, first.time, first.x, first.y, first.heading, goal.exit_lane, goal.x, goal.y)
        hit = self._exit_of.get(memo_key)
        if hit is None:
            if len(self._exit_of) > 50_000:
                self._exit_of.clear()
            hit = self._exit_of[memo_key] = self._exit_number(first, goal)
        return hit

    def _exit_number(self, first: VehicleState, goal: Goal) -> tuple[int, int]:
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
        return self._front(scene, st, goal, s0)[:2]

    def _front(self, scene: Scene, st: VehicleState, goal: Goal, s0: float,
               unseen: Collection[str] = ()) -> tuple[float, float, str | None]:
        """:meth:`vehicle_in_front` and the vehicle's id (None: none); ``unseen``: ids left out
        (cached only without them)."""
        if unseen:
            return self._scene_rows(scene).front(self.geometry.path(goal.lane_path).lane_offset, st.id, s0,
                                                 AHEAD_EPS, unseen)
        key = (id(scene), st.id, goal.lane_path)
        hit = self._front_cache.get(key)
        if hit is None:
            hit = self._front_cache[key] = self._scene_rows(scene).front(
                self.geometry.path(goal.lane_path).lane_offset, st.id, s0, AHEAD_EPS)
        return hit

    def oncoming_vehicle(self, scene: Scene, st: VehicleState, goal: Goal) -> tuple[float, float]:
        """(distance [m] to the crossing point, speed [m/s]) of the nearest oncoming vehicle."""
        return self._oncoming(scene, st, goal)[:2]

    def _oncoming(self, scene: Scene, st: VehicleState, goal: Goal,
                  unseen: Collection[str] = ()) -> tuple[float, float, str | None]:
        """:meth:`oncoming_vehicle` and the vehicle's id (None: none); ``unseen``: ids left out."""
        crossings = self.geometry.crossings(goal.lane_path)
        if unseen:
            return self._scene_rows(scene).oncoming(crossings, st.id, ONCOMING_RANGE, unseen)
        key = (id(scene), st.id, tuple(id(c) for c in crossings))
        hit = self._oncoming_cache.get(key)
        if hit is None:
            hit = self._oncoming_cache[key] = self._scene_rows(scene).oncoming(crossings, st.id, ONCOMING_RANGE)
        return hit

    # ------------------------------------------------------------------ as seen
    def seen(self, history: History, target_id: str, t: float, goals: Sequence[Goal], base: np.ndarray,
             unseen: Collection[str], target_visible_1s_ago: bool,
             first_visible_state: VehicleState | None) -> np.ndarray:
        """The as-seen values (n_goals, len(SEEN_FEATURES)) of the possibly-missing features of
        ``target_id`` at ``t`` [s] for an ego that does not see the vehicles ``unseen`` (ids),
        from the target's ``base`` rows (:meth:`base`); definitions in :mod:`recognizer.schema`.
        A defining vehicle the ego sees gives the true value, so the scene is searched again
        only when the true front or oncoming vehicle is one of ``unseen``."""
        out = np.array(base[:, _SEEN_BASE], dtype=float)
        if not len(goals):
            return out
        if not target_visible_1s_ago:
            out[:, _SCOL["seen_heading_change_1s"]] = 0.0
        for i, g in enumerate(goals):
            if g.type == "exit-roundabout":
                out[i, _SCOL["seen_exit_number"]] = self.exit_number(first_visible_state, g)[0]
        if not unseen:
            return out
        st = self._target(history, target_id, t)
        ids = self._defining.get((target_id, st.time, tuple(g.lane_path for g in goals)))
        for i, g in enumerate(goals):
            if ids is None:
                scene = self.scene(history, t)
                front, oncoming = self._front(scene, st, g, self._start_s(st, g))[2], self._oncoming(scene, st, g)[2]
            else:
                front, oncoming = ids[i]
            if front in unseen:
                d, v, _ = self._front(self.scene(history, t), st, g, self._start_s(st, g), unseen)
                out[i, _SCOL["seen_vehicle_in_front_dist"]], out[i, _SCOL["seen_vehicle_in_front_speed"]] = d, v
            if oncoming in unseen:
                d, v, _ = self._oncoming(self.scene(history, t), st, g, unseen)
                out[i, _SCOL["seen_oncoming_vehicle_dist"]], out[i, _SCOL["seen_oncoming_vehicle_speed"]] = d, v
        return out

    # ------------------------------------------------------------------ indicators
    def indicators(self, history: History, target_id: str, t: float, goals: Sequence[Goal], occlusion,
                   target_visible_now: bool, target_visible_1s_ago: bool,
                   first_visible_state: VehicleState | None, base: np.ndarray | None = None,
                   reads: Sequence[Collection[str]] | None = None, seen: np.ndarray | None = None) -> np.ndarray:
        """Indicator features (n_goals, len(INDICATOR_FEATURES)) for the ego whose view is ``occlusion``
        (a :class:`~recognizer.occlusion.detector.OcclusionResult`). ``base``: the rows of :meth:`base`, if known.
        ``reads``: per goal, the features the model reads; the :data:`~recognizer.schema.OPTIONAL_FEATURES`
        not among them are left NaN (not computed). None: compute all. ``seen``: the rows of :meth:`seen`
        for the same ego, if known (``exit_number_missing`` is then its exit number being 0)."""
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
            front, oncoming = _wanted(reads, i)
            if front:
                d_front = self.front_occlusion_distance(occlusion, st, g, s0)
                out[i, _ICOL["vehicle_in_front_missing"]] = float(
                    d_front is not None and not base[i, _COL["vehicle_in_front_dist"]] < d_front + OCCLUSION_MARGIN)
            else:
                out[i, _ICOL["vehicle_in_front_missing"]] = np.nan
            if oncoming:
                d_on = self.oncoming_occlusion_distance(occlusion, g)
                out[i, _ICOL["oncoming_vehicle_missing"]] = float(
                    d_on is not None and d_on + OCCLUSION_MARGIN < base[i, _COL["oncoming_vehicle_dist"]])
            else:
                out[i, _ICOL["oncoming_vehicle_missing"]] = np.nan
            if g.type == "exit-roundabout":
                seen_exit = self.exit_number(first_visible_state, g)[0] if seen is None \
                    else seen[i, _SCOL["seen_exit_number"]]
                out[i, _ICOL["exit_number_missing"]] = float(seen_exit == 0)
        return out

    def prepare(self, occlusion, targets: Sequence[tuple[VehicleState, Sequence[Goal]]],
                reads: Sequence[Sequence[Collection[str]] | None] | None = None) -> None:
        """Compute at once, for the ego whose view is ``occlusion``, the occluded stretches of every
        lane the indicators of these (target state, goals) will look at, and the occluded pieces
        of the path lanes whose stretch ahead of the target is partly occluded (an optional
        speed-up before several :meth:`indicators` calls; the results are the same). ``reads``:
        per target, what :meth:`indicators` gets as its ``reads`` (lanes of indicators it leaves
        uncomputed are skipped)."""
        fronts: dict[tuple, None] = {}  # (lane path, s0) of the goals whose front indicator is wanted
        crossings: dict[int, object] = {}  # the crossings of the goals whose oncoming indicator is wanted
        for k, (st, goals) in enumerate(targets):
            for i, g in enumerate(goals):
                front, oncoming = _wanted(None if reads is None else reads[k], i)
                if front:
                    try:
                        fronts[(g.lane_path, self._start_s(st, g))] = None
                    except FeatureError:  # off its path: indicators() refuses the target
                        pass
                if oncoming:
                    crossings.update((id(c), c) for c in self.geometry.crossings(g.lane_path))
        lanes = [lid for lp, _ in fronts for lid in lp] + [lid for c in crossings.values() for lid in c.offsets]
        pieces = self.pieces
        if not lanes:
            return
        pieces.prefetch(occlusion, lanes)
        needed = [lid for lp, s0 in fronts if may_be_relevant(pieces.front_lines(occlusion, lp, s0)) for lid in lp]
        needed += [lid for c in crossings.values() if may_be_relevant(pieces.crossing_lines(occlusion, c))
                   for lid in c.offsets]
        if needed:
            pieces.lane_pieces(occlusion, tuple(dict.fromkeys(needed)))

    def front_occlusion_distance(self, occlusion, st: VehicleState, goal: Goal, s0: float) -> float | None:
        """Distance [m] from the target to the nearest relevant occluded piece of its path lanes,
        or None when there is none within ``MAX_OCCLUDED_DIST`` (:mod:`recognizer.occlusion.lane_pieces`)."""
        return self.pieces.front_distance(occlusion, (st.x, st.y), goal.lane_path, s0)

    def oncoming_occlusion_distance(self, occlusion, goal: Goal) -> float | None:
        """Distance [m] from the nearest crossing point to the nearest relevant occluded piece on
        the oncoming lanes, or None when there is none within ``MAX_OCCLUDED_DIST``."""
        return self.pieces.oncoming_distance(occlusion, self.geometry.crossings(goal.lane_path))
