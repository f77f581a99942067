"""The SUMO bridge: start SUMO, step it, stream every vehicle's state as a :class:`Frame`.

:class:`Simulation` runs SUMO in-process through **libsumo** by default (fast, no
subprocess, no port) or through **TraCI** (a separate ``sumo``/``sumo-gui`` process)
when ``gui=True``, ``backend="traci"`` or a second client is wanted.

.. warning:: libsumo allows **one simulation per process**. A second ``libsumo.start``
   silently replaces the running one, so :class:`Simulation` refuses to start a second
   libsumo simulation while one is running (:class:`SimulationError`). Close the first,
   use ``backend="traci"`` for the second, or run each in its own process.

Conversions (exact, see :func:`from_sumo_pose` / :func:`to_sumo_pose`): SUMO reports
the centre of the *front bumper* and a *navigational* angle (0 = north, clockwise,
[deg]); frames hold the *box centre* and a *mathematical* heading (counter-clockwise
from +x, [rad], in (-pi, pi]). A network's ``netOffset`` is subtracted (the shipped ones,
built with ``--offset.disable-normalization``, have none).

Streaming (measured in ``benchmarks/bench_bridge.py``): libsumo uses plain per-vehicle
getters (~1.5 us a vehicle, as fast as subscriptions); TraCI uses ``vehicle.subscribe``
on departures and ``getAllSubscriptionResults`` (getters cost a socket round trip each).

>>> from_sumo_pose(10.0, 0.0, 90.0, 4.0)   # heading east, front at x=10
(8.0, 0.0, 0.0)
>>> to_sumo_pose(8.0, 0.0, 0.0, 4.0)
(10.0, 0.0, 90.0)
"""

from __future__ import annotations

import contextlib
import itertools
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any, Iterator, Sequence

import numpy as np

from recognizer.scenario import Scenario, load_scenario
from ogrit_sim.sumo_home import sumo_binary
from recognizer.angles import wrap_to_pi
from recognizer.frame import Frame
from recognizer.errors import OgritSimError

DEFAULT_STEP_LENGTH = 0.04  # [s]: one frame of inD/rounD (25 Hz)
DEFAULT_LATERAL_RESOLUTION = 0.8  # [m] sublane width when lateral variation is wanted
# Deadlocks at SUMO's roundabout junctions (vehicles on the ring and at an entry waiting for
# each other) are broken first by letting vehicles ignore a junction blocker that has stood
# for 10 s, then by teleporting a vehicle stuck for 60 s (rdb6: 8 of 479 vehicles in 30 min,
# the other scenarios none). Pass time_to_teleport=-1 to forbid teleports.
DEFAULT_TIME_TO_TELEPORT = 60.0  # [s]
IGNORE_JUNCTION_BLOCKER = 10.0  # [s]

_VCLASS_TO_CLS = {"truck": "truck_bus", "trailer": "truck_bus", "bus": "truck_bus", "coach": "truck_bus",
                  "bicycle": "bicycle", "scooter": "bicycle", "pedestrian": "pedestrian"}  # others: car

_running_libsumo: "Simulation | None" = None  # libsumo: one simulation per process


class SimulationError(OgritSimError, RuntimeError):
    """The simulation cannot be started, is not running, or a request to it is invalid."""


# --------------------------------------------------------------------------- conversions

def from_sumo_pose(x_front: Any, y_front: Any, angle_deg: Any, length: Any) -> tuple[Any, Any, Any]:
    """SUMO front bumper [m] and navigational angle [deg] -> box centre [m] and heading [rad].

    heading = pi/2 - radians(angle) wrapped to (-pi, pi];
    centre = front - (length/2) * (cos heading, sin heading). Works on scalars or arrays.
    """
    h = wrap_to_pi(np.pi / 2 - np.radians(angle_deg))
    half = np.asarray(length, dtype=float) / 2
    x = np.asarray(x_front, dtype=float) - half * np.cos(h)
    y = np.asarray(y_front, dtype=float) - half * np.sin(h)
    if np.ndim(x) == 0 and np.ndim(h) == 0:
        return float(x), float(y), float(h)
    return x, y, h


def to_sumo_pose(x: Any, y: Any, heading: Any, length: Any) -> tuple[Any, Any, Any]:
    """Box centre [m] and heading [rad] -> SUMO front bumper [m] and navigational angle [deg in [0, 360)].

    The inverse of :func:`from_sumo_pose`. Works on scalars or arrays.
    """
    h = np.asarray(heading, dtype=float)
    half = np.asarray(length, dtype=float) / 2
    xf = np.asarray(x, dtype=float) + half * np.cos(h)
    yf = np.asarray(y, dtype=float) + half * np.sin(h)
    ang = np.mod(90.0 - np.degrees(h), 360.0)
    if np.ndim(xf) == 0:
        return float(xf), float(yf), float(ang) + 0.0
    return xf, yf, ang


def vclass_to_cls(vclass: str) -> str:
    """Map a SUMO vClass to a frame class (``car``, ``truck_bus``, ``bicycle``, ``pedestrian``)."""
    return _VCLASS_TO_CLS.get(vclass, "car")


def net_offset(net_file: str | Path) -> tuple[float, float]:
    """The ``netOffset`` [m] of a ``.net.xml`` (SUMO coords = data coords + offset)."""
    try:
        for _, el in ET.iterparse(str(net_file), events=("start",)):
            if el.tag == "location":
                dx, dy = (float(v) for v in el.get("netOffset", "0,0").split(","))
                return dx, dy
            if el.tag in ("edge", "junction"):
                break
    except (ET.ParseError, ValueError) as e:
        raise SimulationError(f"{net_file}: cannot read <location netOffset>: {e}") from None
    return 0.0, 0.0


# --------------------------------------------------------------------------- command line

def sumo_command(net_file: str | Path, *, seed: int, step_length: float = DEFAULT_STEP_LENGTH,
                 gui: bool = False, route_files: Sequence[str | Path] = (),
                 additional_files: Sequence[str | Path] = (), time_to_teleport: float = DEFAULT_TIME_TO_TELEPORT,
                 lateral_resolution: float | None = None, no_warnings: bool = False,
                 extra_args: Sequence[str] = ()) -> list[str]:
    """The SUMO command line (binary from :func:`ogrit_sim.sumo_home.sumo_binary`).

    Always passes ``--seed``; ``time_to_teleport=-1`` disables teleports [s] (default
    ``DEFAULT_TIME_TO_TELEPORT``, with ``--ignore-junction-blocker`` to break junction deadlocks);
    ``lateral_resolution`` [m] turns on the sublane model. SUMO writes no files.
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise SimulationError(f"seed must be an integer, got {seed!r}")
    if not step_length > 0:
        raise SimulationError(f"step_length must be positive [s], got {step_length!r}")
    net = Path(net_file)
    if not net.exists():
        raise FileNotFoundError(f"{net}: SUMO network does not exist")
    cmd = [sumo_binary("sumo-gui" if gui else "sumo"), "--net-file", str(net),
           "--seed", str(int(seed)), "--step-length", repr(float(step_length)),
           "--no-step-log", "true", "--duration-log.disable", "true",
           "--time-to-teleport", repr(float(time_to_teleport)), "--collision.action", "warn"]
    if "--ignore-junction-blocker" not in extra_args:  # the caller's value wins
        cmd += ["--ignore-junction-blocker", repr(IGNORE_JUNCTION_BLOCKER)]
    for p in route_files:
        if not Path(p).exists():
            raise FileNotFoundError(f"{p}: route file does not exist")
    if route_files:
        cmd += ["--route-files", ",".join(str(p) for p in route_files)]
    if additional_files:
        cmd += ["--additional-files", ",".join(str(p) for p in additional_files)]
    if lateral_resolution is not None:
        cmd += ["--lateral-resolution", repr(float(lateral_resolution))]
    if no_warnings:
        cmd += ["--no-warnings", "true"]
    if gui:
        cmd += ["--start", "true", "--quit-on-end", "true"]
    return cmd + [str(a) for a in extra_args]


def _import_libsumo():
    with contextlib.redirect_stdout(sys.stderr):  # libsumo prints a pyarrow warning at import
        import libsumo
    return libsumo


# --------------------------------------------------------------------------- simulation

class Simulation:
    """One SUMO run streaming :class:`recognizer.frame.Frame` s.

    Args:
        net_or_scenario: a :class:`Scenario`, a scenario name, or a ``.net.xml`` path.
        seed: SUMO's random seed (always passed).
        step_length: [s], 0.04 = one inD/rounD frame.
        gui: run ``sumo-gui`` (implies the TraCI backend).
        backend: ``"libsumo"`` (in-process, one per process) or ``"traci"``.
        route_files: ``.rou.xml`` files (e.g. from :func:`ogrit_sim.demand.write_routes`).
        demand: when given with a scenario, seconds [s] of the scenario's traffic demand to
            generate (seeded by ``seed``) into a private temporary folder removed by :meth:`close`.
        rate: insertion rate [veh/h] of that demand (default: the scenario's).
        parked: add the scenario's parked vehicles to every frame with class ``parked``.
        lateral_resolution: sublane width [m]; ``"auto"`` = 0.8 m with a scenario whose demand
            has lateral variation, else off.
        time_to_teleport: [s] a vehicle stuck this long is teleported (default 60 s, see
            ``DEFAULT_TIME_TO_TELEPORT``); -1 = never teleport.
        num_clients: TraCI only: total clients; this one gets order 1, others connect to :attr:`port`.
        label: TraCI connection label (default: unique per instance).

    Frames: every SUMO vehicle (and person) after the step, then the parked vehicles;
    ``Frame.frame`` is the step number (``time / delta_t``). Length, width and class are
    read once per vehicle from its vType. Usable as a context manager; :meth:`close` is
    idempotent; SUMO writes no files.

    >>> with Simulation("heckstrasse", seed=1, demand=60.0) as sim:  # doctest: +SKIP
    ...     for frame in sim.frames(30.0):
    ...         print(frame.time, len(frame), frame.ids[:3])
    """

    def __init__(self, net_or_scenario: Scenario | str | Path, *, seed: int,
                 step_length: float = DEFAULT_STEP_LENGTH, gui: bool = False,
                 backend: str = "libsumo", route_files: Sequence[str | Path] = (),
                 extra_args: Sequence[str] = (), label: str | None = None,
                 demand: float | None = None, rate: float | None = None, parked: bool = True,
                 lateral_resolution: float | str | None = "auto",
                 time_to_teleport: float = DEFAULT_TIME_TO_TELEPORT,
                 no_warnings: bool = True, num_clients: int = 1, stream: str = "auto") -> None:
        if backend not in ("libsumo", "traci"):
            raise SimulationError(f"unknown backend {backend!r} (libsumo, traci)")
        if stream not in ("auto", "getters", "subscriptions"):
            raise SimulationError(f"unknown stream mode {stream!r} (auto, getters, subscriptions)")
        self.scenario, self.net_file = _resolve_net(net_or_scenario)
        self.seed = seed
        self.step_length = float(step_length)
        self.gui = bool(gui)
        self.backend = "traci" if (gui or num_clients > 1) else backend
        self.route_files = [Path(p) for p in route_files]
        self.extra_args = tuple(extra_args)
        self.label = label or f"ogrit_sim_{id(self):x}"
        self.demand, self.rate, self.parked = demand, rate, parked
        self.time_to_teleport, self.no_warnings, self.num_clients = time_to_teleport, no_warnings, num_clients
        if lateral_resolution == "auto":
            lat = self.scenario is not None and self.scenario.demand.lat_variation > 0
            lateral_resolution = DEFAULT_LATERAL_RESOLUTION if lat else None
        self.lateral_resolution = lateral_resolution
        if stream == "auto":  # measured in benchmarks/bench_bridge.py
            stream = "getters" if self.backend == "libsumo" else "subscriptions"
        self.stream = stream
        if demand is not None and self.scenario is None:
            raise SimulationError("demand= needs a scenario, not a bare network file")
        self._api: Any = None
        self._tmp: tempfile.TemporaryDirectory | None = None
        self._types: dict[str, tuple[float, float, str]] = {}  # per type id
        self._info: dict[str, tuple[float, float, str]] = {}  # per vehicle id
        self._getters: tuple | None = None
        self._offset = net_offset(self.net_file)
        self._static = _parked_arrays(self.scenario) if (parked and self.scenario) else None
        self.port: int | None = None
        self._dt = self.step_length
        # (time, vehicle id -> heading [rad]) of the current and of the last earlier frame (yaw rates)
        self._heading_now: tuple[float, dict[str, float]] | None = None
        self._heading_before: tuple[float, dict[str, float]] | None = None

    # ------------------------------------------------------------------ lifecycle
    def start(self) -> "Simulation":
        """Start SUMO; returns ``self``. Raises :class:`SimulationError` on a second libsumo start."""
        global _running_libsumo
        if self._api is not None:
            return self
        if self.backend == "libsumo" and _running_libsumo is not None:
            raise SimulationError(
                f"libsumo allows one simulation per process and {_running_libsumo.label!r} "
                f"({_running_libsumo.net_file.name}) is running: close it first, use "
                f"backend='traci', or run the second simulation in another process")
        routes = list(self.route_files)
        if self.demand is not None:
            from ogrit_sim.demand import write_routes

            self._tmp = tempfile.TemporaryDirectory(prefix="ogrit_sim_")
            routes.append(write_routes(self.scenario, self._tmp.name, duration=self.demand,
                                       seed=self.seed, rate=self.rate))
        cmd = sumo_command(self.net_file, seed=self.seed, step_length=self.step_length, gui=self.gui,
                           route_files=routes, time_to_teleport=self.time_to_teleport,
                           lateral_resolution=self.lateral_resolution, no_warnings=self.no_warnings,
                           extra_args=self.extra_args)
        try:
            if self.backend == "libsumo":
                libsumo = _import_libsumo()
                libsumo.start(cmd)
                self._api = libsumo
                _running_libsumo = self
            else:
                self._api = self._start_traci(cmd)
            if self.stream == "subscriptions":
                self._subscribe_departures()
            self._dt = float(self._api.simulation.getDeltaT())  # SUMO counts time in whole ms
        except Exception as e:  # SUMO refuses the input (bad route file, ...)
            self._cleanup()
            raise SimulationError(f"SUMO failed to start on {self.net_file}: {e}") from e
        return self

    def _start_traci(self, cmd: list[str]):
        import traci
        from sumolib.miscutils import getFreeSocketPort

        self.port = getFreeSocketPort()
        if self.num_clients > 1:
            cmd = cmd + ["--num-clients", str(self.num_clients)]
        traci.start(cmd, port=self.port, label=self.label, doSwitch=False)
        conn = traci.getConnection(self.label)
        if self.num_clients > 1:
            conn.setOrder(1)
        return conn

    def _subscribe_departures(self) -> None:
        from traci import constants as tc

        self._tc = tc
        self._api.simulation.subscribe([tc.VAR_DEPARTED_VEHICLES_IDS])
        self._sub_vars = [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_ACCELERATION, tc.VAR_LANE_ID]

    def close(self) -> None:
        """Stop SUMO and remove temporary files. Safe to call more than once."""
        if self._api is not None:
            try:
                self._api.close()
            except Exception:  # noqa: BLE001 - SUMO may already be gone (GUI closed by the user)
                pass
        self._cleanup()

    def _cleanup(self) -> None:
        global _running_libsumo
        if _running_libsumo is self:
            _running_libsumo = None
        self._api = None
        self._getters = None
        self._info = {}
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None

    def __enter__(self) -> "Simulation":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self) -> None:  # a forgotten simulation must not block the next libsumo start
        with contextlib.suppress(Exception):
            self.close()

    @property
    def running(self) -> bool:
        """True between :meth:`start` and :meth:`close`."""
        return self._api is not None

    @property
    def traci(self):
        """The raw API: the ``libsumo`` module or the TraCI connection (for users who want more)."""
        return self._require()

    @property
    def time(self) -> float:
        """Current simulation time [s]."""
        return float(self._require().simulation.getTime())

    def _require(self):
        if self._api is None:
            raise SimulationError(f"simulation {self.label!r} is not running: call start() or use 'with'")
        return self._api

    # ------------------------------------------------------------------ stepping
    def step(self) -> Frame:
        """Advance one step and return every vehicle's state after it."""
        api = self._require()
        api.simulationStep()
        return self.frame()

    def frames(self, duration: float) -> Iterator[Frame]:
        """Yield one frame per step for ``duration`` [s] of simulated time."""
        for _ in range(self.steps_in(duration)):
            yield self.step()

    def steps_in(self, duration: float) -> int:
        """Number of steps covering ``duration`` [s] (SUMO's step is a whole number of ms)."""
        return int(round(duration / self.delta_t))

    @property
    def delta_t(self) -> float:
        """SUMO's actual step length [s] once started (``step_length`` rounded to whole ms)."""
        return self._dt

    def frame(self) -> Frame:
        """The current state as a Frame (without stepping)."""
        api = self._require()
        cols = self._cols_getters(api) if self.stream == "getters" else self._cols_subscriptions(api)
        return self._to_frame(float(api.simulation.getTime()), *cols)

    def _vehicle_info(self, api, vid: str, type_id: str | None = None) -> tuple[float, float, str]:
        """(length [m], width [m], class) of a vehicle, read once from its type and cached."""
        info = self._info.get(vid)
        if info is None:
            tid = api.vehicle.getTypeID(vid) if type_id is None else type_id
            info = self._types.get(tid)
            if info is None:
                vt = api.vehicletype
                info = (vt.getLength(tid), vt.getWidth(tid), vclass_to_cls(vt.getVehicleClass(tid)))
                self._types[tid] = info
            self._info[vid] = info
        return info

    def _fast_getters(self, api) -> tuple:
        """The per-vehicle getters; libsumo's SWIG functions directly when available (~25 % faster)."""
        raw = None
        if self.backend == "libsumo":
            with contextlib.suppress(ImportError):
                import libsumo._libsumo as raw  # noqa: F811
        if raw is not None and hasattr(raw, "vehicle_getPosition"):
            return (raw.vehicle_getIDList, raw.vehicle_getPosition, raw.vehicle_getAngle, raw.vehicle_getSpeed,
                    raw.vehicle_getAcceleration, raw.vehicle_getLaneID)
        v = api.vehicle
        return v.getIDList, v.getPosition, v.getAngle, v.getSpeed, v.getAcceleration, v.getLaneID

    def _cols_getters(self, api) -> tuple[list, list, list, list]:
        if self._getters is None:
            self._getters = self._fast_getters(api)
        id_list, pos, angle, speed, acc, lane_of = self._getters
        ids = id_list()
        if len(self._info) > 4 * len(ids) + 1000:  # forget vehicles that left
            self._info = {v: self._info[v] for v in ids if v in self._info}
        info = self._info
        nums, cls, lanes = [], [], []
        for vid in ids:
            ln, wd, c = info.get(vid) or self._vehicle_info(api, vid)
            x, y = pos(vid)
            nums.append((x, y, angle(vid), speed(vid), acc(vid), ln, wd))
            cls.append(c)
            lanes.append(lane_of(vid))
        ids = list(ids)
        p = api.person
        for pid in p.getIDList():
            x, y = p.getPosition(pid)
            nums.append((x, y, p.getAngle(pid), p.getSpeed(pid), 0.0, p.getLength(pid), p.getWidth(pid)))
            ids.append(pid)
            cls.append("pedestrian")
            lanes.append(p.getLaneID(pid))
        return ids, nums, cls, lanes

    def _cols_subscriptions(self, api) -> tuple[list, list, list, list]:
        tc = self._tc
        for vid in api.simulation.getSubscriptionResults().get(tc.VAR_DEPARTED_VEHICLES_IDS, ()):
            api.vehicle.subscribe(vid, self._sub_vars)
            self._vehicle_info(api, vid)
        ids, nums, cls, lanes = [], [], [], []
        P, A, S, C, L = tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_ACCELERATION, tc.VAR_LANE_ID
        info = self._info
        for vid, r in api.vehicle.getAllSubscriptionResults().items():
            ln, wd, c = info.get(vid) or self._vehicle_info(api, vid)
            x, y = r[P]
            ids.append(vid)
            nums.append((x, y, r[A], r[S], r[C], ln, wd))
            cls.append(c)
            lanes.append(r[L])
        if len(info) > 4 * len(ids) + 1000:
            self._info = {v: info[v] for v in ids}
        return ids, nums, cls, lanes

    def _to_frame(self, t: float, ids: list, nums: list, cls: list, lanes: list) -> Frame:
        n = len(nums)
        if n:  # columns: x, y, angle, speed, acc, length, width
            num = np.fromiter(itertools.chain.from_iterable(nums), float, 7 * n).reshape(n, 7).T
            if not np.isfinite(num).all():
                bad = ids[int(np.flatnonzero(~np.isfinite(num).all(axis=0))[0])]
                raise SimulationError(f"t={t}: SUMO returned a non-finite state for vehicle {bad!r}")
            rad = np.radians(num[2])
            half = 0.5 * num[5]
            x = num[0] - half * np.sin(rad) - self._offset[0]  # cos(heading) = sin(angle)
            y = num[1] - half * np.cos(rad) - self._offset[1]  # sin(heading) = cos(angle)
            h = wrap_to_pi(np.pi / 2 - rad)
            parts = [np.array(ids, dtype=object), x, y, h, num[3], num[4], num[5], num[6],
                     np.array(cls, dtype=object), np.array(lanes, dtype=object)]
        else:
            z, s = np.zeros(0), np.zeros(0, dtype=object)
            parts = [s, z, z, z, z, z, z, z, s, s]
            h = z
        lat = self._lat_acceleration(t, ids, h, parts[4])
        if self._static is not None:
            lat = np.concatenate([lat, np.zeros(len(self._static[0]))])
            parts = [np.concatenate([a, b]) for a, b in zip(parts, self._static)]
        return Frame(t, *parts, frame=int(round(t / self._dt)), lat_acceleration=lat)

    def _lat_acceleration(self, t: float, ids: list, heading: np.ndarray, speed: np.ndarray) -> np.ndarray:
        """Lateral acceleration [m/s^2] = speed * yaw rate, the yaw rate from this frame's heading and
        that of the last earlier frame (backward difference, wrapped); 0 for a vehicle new in this frame.
        Asking for the frame twice at one time gives the same values."""
        now = (t, dict(zip(ids, heading.tolist())))
        if self._heading_now is None or t > self._heading_now[0]:
            self._heading_before = self._heading_now
        self._heading_now = now
        prev = self._heading_before
        if prev is None or not len(ids) or not t > prev[0]:
            return np.zeros(len(ids))
        h0 = np.fromiter((prev[1].get(v, np.nan) for v in ids), float, len(ids))
        rate = wrap_to_pi(heading - h0) / (t - prev[0])
        return np.where(np.isnan(h0), 0.0, speed * np.nan_to_num(rate))

    # ------------------------------------------------------------------ ego helpers
    def add_vehicle(self, vid: str, edges: Sequence[str], *, type_id: str = "DEFAULT_VEHTYPE",
                    depart: str = "now", depart_speed: str | float = "0", depart_lane: str = "best",
                    depart_pos: str | float = "base") -> None:
        """Insert vehicle ``vid`` on the route ``edges`` (e.g. an ego vehicle controlled by the caller)."""
        api = self._require()
        if not edges:
            raise SimulationError(f"vehicle {vid!r}: empty route")
        try:
            api.route.add(f"route_{vid}", list(edges))
            api.vehicle.add(vid, f"route_{vid}", typeID=type_id, depart=depart, departLane=depart_lane,
                            departPos=str(depart_pos), departSpeed=str(depart_speed))
        except Exception as e:  # TraCIException in both backends
            raise SimulationError(f"vehicle {vid!r}: cannot add on route {list(edges)}: {e}") from e

    def set_speed(self, vid: str, speed: float) -> None:
        """Command vehicle ``vid`` to drive at ``speed`` [m/s] (-1 gives control back to SUMO)."""
        api = self._require()
        try:
            api.vehicle.setSpeed(vid, float(speed))
        except Exception as e:
            raise SimulationError(f"vehicle {vid!r}: cannot set speed {speed}: {e}") from e


def _resolve_net(obj: Scenario | str | Path) -> tuple[Scenario | None, Path]:
    if isinstance(obj, Scenario):
        return obj, obj.network_path
    p = Path(obj)
    if p.name.endswith(".net.xml") or p.name.endswith(".net.xml.gz"):
        if not p.exists():
            raise FileNotFoundError(f"{p}: SUMO network does not exist")
        return None, p
    sc = load_scenario(obj)
    return sc, sc.network_path


def _parked_arrays(scenario: Scenario) -> list[np.ndarray] | None:
    pv = scenario.demand.parked_vehicles
    if not pv:
        return None
    n = len(pv)
    f = lambda attr: np.array([float(getattr(p, attr)) for p in pv])  # noqa: E731
    obj = lambda vals: np.array(vals, dtype=object)  # noqa: E731
    return [obj([f"parked_{i}" for i in range(n)]), f("x"), f("y"), wrap_to_pi(f("heading")),
            np.zeros(n), np.zeros(n), f("length"), f("width"), obj(["parked"] * n), obj([""] * n)]
