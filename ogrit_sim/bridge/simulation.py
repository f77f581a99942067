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
import tempfile
from pathlib import Path
from typing import Any, Iterator, Sequence

import numpy as np

from ogrit_sim.bridge.frames import FrameReader
from ogrit_sim.bridge.command import (DEFAULT_LATERAL_RESOLUTION, DEFAULT_STEP_LENGTH,  # re-exported, see __all__
                                DEFAULT_TIME_TO_TELEPORT, IGNORE_JUNCTION_BLOCKER, SimulationError,
                                import_libsumo, from_sumo_pose, net_offset, sumo_command, to_sumo_pose,
                                vclass_to_cls)
from recognizer.angles import wrap_to_pi
from recognizer.frame import Frame
from recognizer.scenario import Scenario, load_scenario

_running_libsumo: "Simulation | None" = None  # libsumo: one simulation per process


# --------------------------------------------------------------------------- simulation

class Simulation(FrameReader):
    """One SUMO run streaming :class:`recognizer.frame.Frame` s.

    Args:
        net_or_scenario: a :class:`Scenario`, a scenario name, or a ``.net.xml`` path.
        seed: SUMO's random seed (always passed).
        step_length: [s], 0.04 = one inD/rounD frame.
        gui: run ``sumo-gui`` (implies the TraCI backend).
        backend: ``"libsumo"`` (in-process, one per process) or ``"traci"``.
        route_files: ``.rou.xml`` files (e.g. from :func:`ogrit_sim.demand.generation.write_routes`).
        demand: when given with a scenario, seconds [s] of the scenario's traffic demand to
            generate (seeded by ``seed``) into a private temporary folder removed by :meth:`close`.
        rate: insertion rate [veh/h] of that demand (default: the scenario's).
        parked: add the scenario's parked vehicles to every frame with class ``parked``.
        lateral_resolution: sublane width [m]; ``"auto"`` = 0.8 m with a scenario whose demand
            has lateral variation, else off.
        time_to_teleport: [s] a vehicle stuck this long is teleported (default SUMO's 300 s, see
            ``DEFAULT_TIME_TO_TELEPORT``); -1 = never teleport.
        num_clients: TraCI only: total clients; this one gets order 1, others connect to :attr:`port`.
        label: TraCI connection label (default: unique per instance).

    A scenario's drivers take the junctions at its ``drivers.turn_lat_acc``: when that differs from
    the lateral acceleration the network's turn speeds were built for, the internal lanes' speeds are
    set to match when SUMO starts (:func:`recognizer.map.turn_speeds`).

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
            lat = self.scenario is not None and self.scenario.drivers.lat_variation > 0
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
                libsumo = import_libsumo()
                libsumo.start(cmd)
                self._api = libsumo
                _running_libsumo = self
            else:
                self._api = self._start_traci(cmd)
            self._drive_turns_at(self.scenario.drivers.turn_lat_acc if self.scenario is not None else None)
            if self.stream == "subscriptions":
                self._subscribe_departures()
            self._dt = float(self._api.simulation.getDeltaT())  # SUMO counts time in whole ms
        except Exception as e:  # SUMO refuses the input (bad route file, ...)
            self._cleanup()
            raise SimulationError(f"SUMO failed to start on {self.net_file}: {e}") from e
        return self

    def _drive_turns_at(self, lat_acc: float | None) -> None:
        """A scenario whose drivers take turns at another lateral acceleration [m/s^2] than the one
        the network's junction speeds were built for: every internal lane's speed set to what its
        turn allows at ``lat_acc`` (:func:`recognizer.map.turn_speeds`)."""
        from recognizer.map import TURN_LAT_ACC, turn_speeds

        if lat_acc is None or abs(lat_acc - TURN_LAT_ACC) < 1e-9:
            return
        for lane, speed in turn_speeds(self.net_file, lat_acc).items():
            self._api.lane.setMaxSpeed(lane, speed)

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


__all__ = ["Simulation", "SimulationError", "from_sumo_pose", "to_sumo_pose", "vclass_to_cls", "net_offset",
           "sumo_command", "DEFAULT_STEP_LENGTH", "DEFAULT_LATERAL_RESOLUTION", "DEFAULT_TIME_TO_TELEPORT",
           "IGNORE_JUNCTION_BLOCKER"]
