"""Recorded trajectories driven through SUMO, streamed as the same :class:`Frame` s.

Every recorded road user is added with ``vehicle.add`` when it first appears and put
where the recording says each frame with ``vehicle.moveToXY`` (front bumper = centre
+ length/2 along the heading, SUMO angle = (90 - heading_deg) % 360), with
``setSpeedMode(0)`` and ``setLaneChangeMode(0)``; it is removed after its last frame.
A frame missing inside a track (a gap) is filled by linear interpolation so the
vehicle stays in SUMO, but it is left out of the streamed Frame (recordings say it
was not seen). SUMO runs at step length 1 / frame rate and is locked to the recording
frame by frame: frame k of the stream is recording frame ``first + k`` with the
recording's time.

``keep_route`` (the moveToXY bitset):
    2 (default): the exact position, off-road if the recording says so; no route needed.
    1: mapped onto a route built from the lanes the track passes (nearest lane by point
       and heading, joined by shortest lane paths); cheaper per call but snaps to the lane
       centre and fails off the route: a vehicle whose moveToXY raises, or whose position
       after the step is more than ``ROUTE_FALLBACK_ERROR`` off, falls back to 2.
See ``benchmarks/bench_replay.py`` for the cost and error of each.
Pedestrians and bicycles are either obstacles (``vru="obstacles"``: moveToXY with
keepRoute 6, exact and ignoring lane permissions) or dropped (``vru="drop"``).
Tracks in ``sumo_driven`` are inserted at their first recorded pose on their recorded
route and then driven by SUMO; ``ego`` adds an extra SUMO-driven vehicle.

Never calls ``vehicle.getRoadID`` (SUMO 1.28 crashes on it for off-road vehicles).
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass
from typing import Any, Iterator, Sequence

import numpy as np

from ogrit_sim.recordings import Recording, Track
from ogrit_sim.replay.dense import append_recorded, check_replayable, dense_tracks
from ogrit_sim.replay.errors import ReplayError
from ogrit_sim.replay.report import FidelityMeter, ReplayReport
from recognizer.frame import Frame

VRU_CLASSES = ("pedestrian", "bicycle")
# VRUs become vehicles of vClass "ignoring" (allowed on every lane: networks without sidewalks
# or bike lanes cannot give a pedestrian or bicycle a route); the GUI draws them by shape
_VCLASS = {"car": "passenger", "truck_bus": "truck", "bicycle": "ignoring", "pedestrian": "ignoring"}
_SHAPE = {"car": "passenger", "truck_bus": "truck", "bicycle": "bicycle", "pedestrian": "pedestrian"}
ROUTE_FALLBACK_ERROR = 1.0  # [m] keepRoute 1 error above which a vehicle switches to keepRoute 2
_PARKED_KEEP_ROUTE = 6  # parked cars and VRUs may stand off the driving lanes


MIN_SIZE = {"car": (1.0, 0.5), "truck_bus": (2.0, 1.0), "bicycle": (1.6, 0.6), "pedestrian": (0.5, 0.5)}


def sumo_size(t: Track) -> tuple[float, float]:
    """(length, width) [m] given to SUMO: the recorded size, but at least ``MIN_SIZE`` of the class
    (inD may leave the boxes of pedestrians and bicycles at 0; a zero-size SUMO vehicle would be
    no obstacle at all). The streamed Frames keep the recorded size."""
    lo_l, lo_w = MIN_SIZE[t.cls]
    return max(float(t.length), lo_l), max(float(t.width), lo_w)


@dataclass(frozen=True)
class EgoSpec:
    """An extra vehicle driven by SUMO from ``start`` to ``goal`` (points [m]), inserted at
    ``depart`` [s] after the first frame with id ``vid``."""

    start: tuple[float, float]
    goal: tuple[float, float]
    depart: float = 0.0
    vid: str = "ego"


class Replayer:
    """Drive ``recording`` through SUMO on ``scenario``'s network; iterate :meth:`frames`.

    Args:
        scenario: the :class:`~recognizer.scenario.Scenario` the recording belongs to.
        recording: a :class:`~ogrit_sim.recordings.Recording`.
        vru: ``"obstacles"`` or ``"drop"`` (pedestrians and bicycles).
        keep_route: 2 or 1 (see the module docstring).
        duration: replay at most this many seconds [s] from the first frame.
        sumo_driven: track ids that SUMO drives after inserting them.
        ego: an extra SUMO-driven vehicle.
        seed, gui, backend, extra_args: passed to :class:`ogrit_sim.bridge.simulation.Simulation`
            (``extra_args``: more SUMO options, e.g. an SSM device).
        check_lanes: compare SUMO's lane with the road map's nearest lane (costs a query per frame).
    """

    def __init__(self, scenario, recording: Recording, *, vru: str = "obstacles", keep_route: int = 2,
                 duration: float | None = None, sumo_driven: Sequence[int] = (), ego: EgoSpec | None = None,
                 seed: int = 0, gui: bool = False, backend: str = "libsumo", check_lanes: bool = True,
                 extra_args: Sequence[str] = ()):
        if vru not in ("obstacles", "drop"):
            raise ReplayError(f"vru must be 'obstacles' or 'drop', got {vru!r}")
        if keep_route not in (1, 2):
            raise ReplayError(f"keep_route must be 1 or 2, got {keep_route!r}")
        if recording.scenario is not None and recording.scenario != scenario.name:
            raise ReplayError(f"recording {recording.recording_id} is of {recording.scenario}, not {scenario.name}")
        check_replayable(recording, duration)
        known = {t.id for t in recording.tracks}
        bad = [i for i in sumo_driven if i not in known]
        if bad:
            raise ReplayError(f"recording {recording.recording_id}: no track {bad[0]} to hand to SUMO")
        self.scenario, self.recording = scenario, recording
        self.vru, self.keep_route, self.ego = vru, keep_route, ego
        self.sumo_driven = set(int(i) for i in sumo_driven)
        self.seed, self.gui, self.backend, self.check_lanes = seed, gui, backend, check_lanes
        self.extra_args = tuple(extra_args)
        self.tracks = [t for t in recording.tracks if vru == "obstacles" or t.cls not in VRU_CLASSES]
        self.dropped = [str(t.id) for t in recording.tracks if vru == "drop" and t.cls in VRU_CLASSES]
        if not self.tracks:
            raise ReplayError(f"recording {recording.recording_id}: every track is a pedestrian or bicycle and "
                              "vru='drop' leaves nothing to replay")
        first = recording.first_frame
        self.stop = recording.last_frame + 1
        if duration is not None:
            self.stop = min(self.stop, first + int(round(duration * recording.frame_rate)))
        self.first = first
        self.report = ReplayReport(recording_id=recording.recording_id, scenario=scenario.name,
                                   keep_route=keep_route, vru=vru, dropped=list(self.dropped))
        self.simulation = None
        self._road_map = None
        self._ego_edges = self._ego_route() if ego is not None else []

    # ------------------------------------------------------------------ setup
    def road_map(self):
        if self._road_map is None:
            from recognizer.map import RoadMap

            self._road_map = RoadMap.from_scenario(self.scenario)
        return self._road_map

    def _type_id(self, api, t: Track) -> str:
        length, width = sumo_size(t)
        tid = f"rec_{t.cls}_{length:.2f}x{width:.2f}"
        if tid not in self._types:
            api.vehicletype.copy("DEFAULT_VEHTYPE", tid)
            api.vehicletype.setVehicleClass(tid, _VCLASS[t.cls])
            api.vehicletype.setShapeClass(tid, _SHAPE[t.cls])
            api.vehicletype.setLength(tid, length)
            api.vehicletype.setWidth(tid, width)
            api.vehicletype.setMinGap(tid, 0.0)
            self._types.add(tid)
        return tid

    def route_edges(self, t: Track) -> list[str]:
        """Normal edges the track drives along (nearest lane by point and heading, joined by shortest paths)."""
        from ogrit_sim.replay.routes import track_route

        return track_route(self.road_map(), t)

    # ------------------------------------------------------------------ driving
    def _add(self, api, vid: str, t: Track) -> int | None:
        """Insert track ``t``; return the keepRoute to use, None when it cannot be added."""
        kr = _PARKED_KEEP_ROUTE if (t.parked or t.cls in VRU_CLASSES) else self.keep_route
        route = ""
        if kr == 1 or t.id in self.sumo_driven:
            edges = self.route_edges(t)
            if edges:
                route = f"rec_route_{vid}"
                api.route.add(route, edges)
            elif t.id in self.sumo_driven:
                self.report.unplaced[vid] = "no route along the network for a SUMO-driven vehicle"
                return None
            else:
                kr = 2
        try:
            api.vehicle.add(vid, route, typeID=self._type_id(api, t), depart="now", departSpeed="0")
        except Exception as e:  # noqa: BLE001 - TraCIException of libsumo or traci
            if not route or t.id in self.sumo_driven:
                self.report.unplaced[vid] = f"vehicle.add failed: {e}"
                return None
            self.report.route_fallbacks.append(vid)  # SUMO refused the built route: exact positions
            return self._add_without_route(api, vid, t)
        if t.id not in self.sumo_driven:
            api.vehicle.setSpeedMode(vid, 0)
            api.vehicle.setLaneChangeMode(vid, 0)
        return kr

    def _add_without_route(self, api, vid: str, t: Track) -> int | None:
        try:
            api.vehicle.add(vid, "", typeID=self._type_id(api, t), depart="now", departSpeed="0")
        except Exception as e:  # noqa: BLE001
            self.report.unplaced[vid] = f"vehicle.add failed: {e}"
            return None
        api.vehicle.setSpeedMode(vid, 0)
        api.vehicle.setLaneChangeMode(vid, 0)
        return 2

    def _move(self, api, vid: str, kr: int, x: float, y: float, h: float, length: float, speed: float) -> bool:
        xf, yf = x + length / 2 * math.cos(h), y + length / 2 * math.sin(h)
        angle = (90.0 - math.degrees(h)) % 360.0
        try:
            api.vehicle.moveToXY(vid, "", -1, xf, yf, angle, kr)
            api.vehicle.setSpeed(vid, speed)  # SUMO's own speed = displacement/step, 0 on the first
            return True
        except Exception as e:  # noqa: BLE001
            if kr == 1:  # off the route: fall back to the exact position
                self._keep[vid] = 2
                self.report.route_fallbacks.append(vid)
                return self._move(api, vid, 2, x, y, h, length, speed)
            self.report.unplaced.setdefault(vid, f"moveToXY failed: {e}")
            return False

    def _remove(self, api, vid: str) -> None:
        if vid in self._in_sim:
            self._in_sim.discard(vid)
            try:
                api.vehicle.remove(vid)
            except Exception:  # noqa: BLE001 - already gone (arrived, or never inserted)
                pass

    def frames(self) -> Iterator[Frame]:
        """Run the replay, yielding one Frame per recording frame (see the module docstring).

        Rows of replayed vehicles carry the recorded class (``parked`` included), length,
        width, speed, acceleration and lateral acceleration, and SUMO's position, heading and lane. A vehicle SUMO could not place is streamed at its
        recorded pose with lane ''. The report is in :attr:`report` (complete when the
        iteration ends).
        """
        from ogrit_sim.bridge import Simulation

        _rec, rate = self.recording, self.recording.frame_rate
        dense = dense_tracks(self.tracks)
        fr = dense["frame"]
        cuts = np.searchsorted(fr, np.arange(self.first, self.stop + 1))
        last_of = {i: t.final_frame for i, t in enumerate(self.tracks)}
        self._types: set[str] = set()
        self._keep: dict[str, int] = {}
        self._in_sim: set[str] = set()
        self._released: set[str] = set()
        meter = FidelityMeter(self.road_map() if self.check_lanes else None)
        started = _time.perf_counter()
        try:
            with Simulation(self.scenario, seed=self.seed, step_length=1.0 / rate, gui=self.gui,
                            backend=self.backend, parked=False, lateral_resolution=None,
                            extra_args=self.extra_args) as sim:
                self.simulation = sim
                yield from self._run(sim, dense, cuts, last_of, meter)
        finally:  # also when the caller stops iterating early
            self.simulation = None
            self.report.seconds = _time.perf_counter() - started
            meter.fill(self.report)

    def _run(self, sim, dense: dict[str, np.ndarray], cuts: np.ndarray, last_of: dict[int, int],
             meter: FidelityMeter) -> Iterator[Frame]:
        api, rate = sim.traci, self.recording.frame_rate
        ego_frame = None if self.ego is None else self.first + int(round(self.ego.depart * rate))
        for k, fnum in enumerate(range(self.first, self.stop)):
            rows = np.arange(cuts[k], cuts[k + 1])
            if fnum == ego_frame:
                self._add_ego(sim)
            t0 = _time.perf_counter()
            moved = self._drive(api, dense, rows)
            t1 = _time.perf_counter()
            sumo_frame = sim.step()
            self.report.drive_seconds += t1 - t0
            self.report.step_seconds += _time.perf_counter() - t1
            out = self._output(fnum / rate, fnum, sumo_frame, dense, rows, moved, meter)
            for i in set(dense["track"][rows].tolist()):
                if last_of[i] == fnum and self.tracks[i].id not in self.sumo_driven:
                    self._remove(api, str(self.tracks[i].id))
            yield out

    def _drive(self, api, dense: dict[str, np.ndarray], rows: np.ndarray) -> set[str]:
        """Add newcomers and send every replayed vehicle its pose; return the ids placed."""
        moved = set()
        for r in rows.tolist():
            t = self.tracks[dense["track"][r]]
            vid = str(t.id)
            if vid in self.report.unplaced:
                continue
            if t.id in self.sumo_driven:
                self._sumo_driven_step(api, vid, t, dense, r)
                continue
            if vid not in self._in_sim:
                kr = self._add(api, vid, t)
                if kr is None:
                    continue
                self._in_sim.add(vid)
                self._keep[vid] = kr
            if self._move(api, vid, self._keep[vid], dense["x"][r], dense["y"][r], dense["heading"][r],
                          sumo_size(t)[0], dense["speed"][r]):
                moved.add(vid)
            else:
                self._remove(api, vid)
        self.report.steps += 1
        self.report.vehicle_steps += len(moved)
        return moved

    def _sumo_driven_step(self, api, vid: str, t: Track, dense: dict[str, np.ndarray], r: int) -> None:
        """First frame: insert on the recorded route at the recorded pose and speed; second
        frame: hand the speed back to SUMO; later: nothing (SUMO drives, and removes it on arrival)."""
        if vid in self.report.unplaced:
            return
        if vid not in self._in_sim:
            if vid in self.report.sumo_driven or self._add(api, vid, t) is None:
                return
            self._in_sim.add(vid)
            self.report.sumo_driven.append(vid)
            x, y, h, half = dense["x"][r], dense["y"][r], dense["heading"][r], sumo_size(t)[0] / 2
            try:  # keepRoute 1: on its route (any other value would replace the route)
                api.vehicle.moveToXY(vid, "", -1, x + half * math.cos(h), y + half * math.sin(h),
                                     (90.0 - math.degrees(h)) % 360.0, 1)
                api.vehicle.setSpeed(vid, float(dense["speed"][r]))
            except Exception as e:  # noqa: BLE001
                self.report.unplaced[vid] = f"cannot put the SUMO-driven vehicle on its route: {e}"
                self._remove(api, vid)
        elif vid not in self._released:
            self._released.add(vid)
            try:
                api.vehicle.setSpeed(vid, -1)  # SUMO's car-following model from now on
            except Exception:  # noqa: BLE001 - it may have arrived already
                pass

    def _output(self, t: float, fnum: int, sf: Frame, dense: dict[str, np.ndarray], rows: np.ndarray,
                moved: set[str], meter: "FidelityMeter") -> Frame:
        """SUMO's frame with recorded classes/sizes, gaps left out and unplaced vehicles at their recorded pose."""
        by_id = {str(self.tracks[dense["track"][r]].id): r for r in rows.tolist()}
        keep = np.ones(len(sf), bool)
        cls, length, width = sf.cls.copy(), sf.length.copy(), sf.width.copy()
        speed, acc, lat_acc = sf.speed.copy(), sf.acceleration.copy(), sf.lat_acceleration.copy()
        for j, vid in enumerate(sf.ids.tolist()):
            r = by_id.get(vid)
            if r is None or self.tracks[dense["track"][r]].id in self.sumo_driven:
                continue
            tr = self.tracks[dense["track"][r]]
            cls[j] = "parked" if tr.parked else tr.cls
            length[j], width[j] = tr.length, tr.width
            speed[j], acc[j], lat_acc[j] = dense["speed"][r], dense["acceleration"][r], dense["lat_acceleration"][r]
            keep[j] = bool(dense["recorded"][r])
            if self._keep.get(vid) == 1 and math.hypot(sf.x[j] - dense["x"][r], sf.y[j] - dense["y"][r]) > \
                    ROUTE_FALLBACK_ERROR:
                self._keep[vid] = 2  # mapped somewhere else on its route: exact positions from now on
                self.report.route_fallbacks.append(vid)
        present = set(sf.ids.tolist())
        for vid in moved - present:
            self.report.unplaced.setdefault(vid, "placed by moveToXY but absent from SUMO after the step")
        meter.add_speed(sf, dense, by_id, moved & present)
        frame = Frame(t, sf.ids, sf.x, sf.y, sf.heading, speed, acc, length, width, cls, sf.lane, fnum,
                      lat_acc).subset(keep)
        missing = [r for vid, r in by_id.items() if vid not in present and dense["recorded"][r]
                   and self.tracks[dense["track"][r]].id not in self.sumo_driven]
        frame = append_recorded(frame, self.tracks, dense, missing)
        meter.add(frame, self.tracks, dense, by_id, moved & present, self.sumo_driven)
        return frame

    def _ego_route(self) -> list[str]:
        from ogrit_sim.replay.routes import route_between

        e = self.ego
        edges = route_between(self.road_map(), e.start, e.goal)
        if not edges:
            raise ReplayError(f"ego: no route on {self.scenario.name} from {e.start} to {e.goal}")
        return edges

    def _add_ego(self, sim) -> None:
        sim.add_vehicle(self.ego.vid, self._ego_edges)
        self.report.sumo_driven.append(self.ego.vid)


def replay(scenario, recording: Recording, **kwargs: Any) -> ReplayReport:
    """Replay ``recording`` through SUMO to the end (or ``duration``); return the fidelity report.

    Keyword arguments are those of :class:`Replayer`.
    """
    r = Replayer(scenario, recording, **kwargs)
    for _ in r.frames():
        pass
    return r.report
