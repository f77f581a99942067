"""A gymnasium environment: drive an ego vehicle through a SUMO junction under occlusion.

``GoalRecognitionEnv`` runs one of the scenarios headless in SUMO (libsumo) with the
scenario's traffic demand. The agent controls the longitudinal acceleration of an ego
vehicle on a route from an entry to a goal of the scenario; it sees only the vehicles
that the paper's occlusion model leaves visible from the ego (buildings, parked and
moving vehicles cast shadows, nothing beyond 100 m). With ``model=`` (a trained
OGRIT / GRIT / Oracle model) every step also returns the goal posteriors of the
visible vehicles in ``info["goals"]``.

**Action space** ``Box(-8, 2, (1,), float32)``: the ego's acceleration [m/s^2], held for
``decision_period`` seconds. SUMO keeps the ego at a safe distance behind its leader but
the ego **ignores right of way** at junctions, also towards vehicles already inside
(speed mode 35): whether it yields is the agent's decision, and it can collide with
crossing traffic (the other drivers still react to it as SUMO drivers do). A NaN, infinite or
wrongly shaped action raises :class:`ActionError` (a ``ValueError``); finite values
outside the box are clipped.

**Observation space** ``Box(low, high, (max_vehicles + 1, 6), float32)`` with the bounds
``[0, -100, -100, -1, -1, 0]`` to ``[1, 100, 100, 1, 1, 70]`` per row:

======  ====================================================================
row 0   the ego: ``[1, 0, 0, cos h, sin h, speed]`` (h = heading [rad], speed [m/s])
row i   the i-th nearest *visible* vehicle: ``[1, dx, dy, cos dh, sin dh, speed]``
        with ``dx, dy`` [m] in the ego's frame (x ahead, y to the left) and ``dh``
        its heading relative to the ego's; unused rows are all zero
======  ====================================================================

**Reward** = sum of the named terms in ``info["rewards"]``: ``progress`` = distance driven
[m] / 100, ``arrived`` = 1 when the ego reaches the end of its route, ``time`` = -0.01 per
step, ``collision`` = -1 when the ego's box overlaps another vehicle's.

**Info**: ``rewards``, ``time`` [s], ``route_goal``, ``hidden_ids``, ``crashed``, ``ttc``
(time to collision [s], :mod:`ogrit_sim.env.safety`), ``ego_acceleration`` (its mean over
the decision period [m/s^2]), ``cleared`` (the ego is past its first junction),
``goals`` (with a model: per visible target a list of ``{x, y, type, p}``).
:meth:`GoalRecognitionEnv.scene` gives policies a structured view (:mod:`ogrit_sim.env.scene`).

**Start state**: ``warmup`` seconds of traffic are simulated, then the ego is inserted
on a route drawn from the scenario's demand routes by their shares (``ego_route="minor"``:
only routes whose junction connection must yield), all seeded by ``reset(seed=...)``, at
the speed from which it can stop at the end of its entry lane and behind the last vehicle
on it braking at ``EGO_COMFORT_DECEL`` (capped at the speed limit).

**Episode end**: terminated when the ego leaves the network at the end of its route or
collides; truncated after ``max_episode_seconds`` of ego driving (and, made through
``gymnasium.make``, by the registered ``max_episode_steps`` = 300: 60 s at the default
decision period).

**Arguments**: ``scenario`` (name or :class:`~recognizer.scenario.Scenario`),
``max_vehicles`` (rows of the observation), ``decision_period`` [s], ``warmup`` [s],
``max_episode_seconds`` [s], ``rate`` [veh/h] (default: the scenario's), ``model``
(optional recognizer model), ``render_mode`` (``None`` or ``"rgb_array"``),
``step_length`` [s] of SUMO, ``occlusion`` (``"full"``: buildings and vehicles occlude,
``"buildings"``: buildings only, ``"none"``: only the 100 m range limits the view),
``ego_route`` (``"any"`` or ``"minor"``), ``recognize`` (``"visible"``: posteriors of every
visible target; ``"junction"``: only of those approaching or inside the ego's junction
until the ego has cleared it, faster). ``metadata["render_fps"]`` = 1 / ``decision_period``.

libsumo runs one simulation per process: one environment per process (use
gymnasium's ``AsyncVectorEnv`` for several).

Registered as ``ogrit_sim/GoalRecognition-v0`` by :func:`register` (safe to call twice), which
the ``gymnasium.envs`` entry point of ``pyproject.toml`` names: gymnasium 0.29 calls it at start,
so ``gymnasium.make("ogrit_sim/GoalRecognition-v0", scenario="bendplatz")`` needs no import;
gymnasium 1.x reads no entry points, there ``gymnasium.make("ogrit_sim.env:ogrit_sim/GoalRecognition-v0")``
imports the module (or import ``ogrit_sim.env.environment`` first).

**Version history**: v0: acceleration in [-8, 2] m/s^2, right of way left to the agent,
collision reward and termination, occlusion levels, strict action checks.

>>> env = GoalRecognitionEnv("heckstrasse", warmup=5.0, max_episode_seconds=4.0)
>>> obs, info = env.reset(seed=3)
>>> obs.shape, sorted(info["rewards"])
((11, 6), ['arrived', 'collision', 'progress', 'time'])
>>> obs, reward, terminated, truncated, info = env.step(np.array([1.0], dtype=np.float32))
>>> env.step(np.array([np.nan], dtype=np.float32))
Traceback (most recent call last):
...
ogrit_sim.env.environment.ActionError: action must be finite, got [nan]
>>> env.close()
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from recognizer.frame import TARGET_CLASSES
from recognizer.map import MINOR_STATES, RoadMap
from recognizer.scenario import Scenario, load_scenario

from ogrit_sim.env.safety import collides, frame_rows, time_to_collision
from ogrit_sim.env.scene import JunctionGeometry, LevelDetector, Scene, build_scene, entry_speed

ENV_ID = "ogrit_sim/GoalRecognition-v0"
EGO_ID = "ego"
EGO_TYPE = "ogrit_ego"
N_FEATURES = 6
OBS_RANGE = 100.0  # [m] the sensor range of the occlusion model: nothing farther is visible
MAX_SPEED = 70.0  # [m/s]
ACTION_LOW, ACTION_HIGH = -8.0, 2.0  # [m/s^2]
# SUMO speed mode of the ego: bits 0 (safe speed behind the leader) + 1 (max acceleration) + 5 (disregard foes
# already in the junction); off: bit 2 (the agent may brake harder than the vType's decel), 3 (right of way), 4 (red)
EGO_SPEED_MODE = 35
EGO_DECEL = 4.5  # [m/s^2] the ego's vType decel: SUMO's car following behind a leader plans with it
EGO_TAU = 0.2  # [s] the ego's vType reaction time: SUMO's safe speeds only bound the policy's (which keeps 1.2 s)
OCCLUSION_LEVELS = ("none", "buildings", "full")
EGO_ROUTES = ("any", "minor")
RECOGNIZE = ("visible", "junction")
EGO_COMFORT_DECEL = 3.0  # [m/s^2] the ego enters at a speed from which it stops at its stop line braking this hard
ENTRY_WAIT = 30.0  # [s] the ego must get onto the network within this time
DEFAULT_DECISION_PERIOD = 0.2  # [s]
DEFAULT_EPISODE_SECONDS = 60.0  # [s]


class ActionError(ValueError):
    """An action that is not a finite array of the action space's shape."""


class GoalRecognitionEnv(gym.Env):
    """Closed-loop SUMO scenario with an occlusion-limited ego (see the module docstring)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": round(1.0 / DEFAULT_DECISION_PERIOD)}

    def __init__(self, scenario: str | Scenario = "heckstrasse", *, max_vehicles: int = 10,
                 decision_period: float = DEFAULT_DECISION_PERIOD, warmup: float = 20.0,
                 max_episode_seconds: float = DEFAULT_EPISODE_SECONDS, rate: float | None = None, model=None,
                 render_mode: str | None = None, step_length: float = 0.04, occlusion: str = "full",
                 ego_route: str = "any", recognize: str = "visible") -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"unknown render_mode {render_mode!r} (None or 'rgb_array')")
        if occlusion not in OCCLUSION_LEVELS:
            raise ValueError(f"unknown occlusion level {occlusion!r} ({', '.join(OCCLUSION_LEVELS)})")
        if ego_route not in EGO_ROUTES:
            raise ValueError(f"unknown ego_route {ego_route!r} ({', '.join(EGO_ROUTES)})")
        if recognize not in RECOGNIZE:
            raise ValueError(f"unknown recognize {recognize!r} ({', '.join(RECOGNIZE)})")
        if decision_period < step_length or max_vehicles < 1 or warmup < 0 or max_episode_seconds <= 0:
            raise ValueError("need decision_period >= step_length, max_vehicles >= 1, warmup >= 0, "
                             "max_episode_seconds > 0")
        self.scenario = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
        self.road_map = RoadMap.from_scenario(self.scenario)
        self.geometry = JunctionGeometry(self.road_map)
        self.max_vehicles = int(max_vehicles)
        self.step_length = float(step_length)
        self.repeat = max(1, int(round(decision_period / step_length)))
        self.decision_period = self.repeat * self.step_length
        self.metadata = {**type(self).metadata, "render_fps": 1.0 / self.decision_period}
        self.warmup, self.max_episode_seconds, self.rate = float(warmup), float(max_episode_seconds), rate
        self.model, self.render_mode, self.occlusion, self.ego_route = model, render_mode, occlusion, ego_route
        self.recognize = recognize
        self.action_space = spaces.Box(ACTION_LOW, ACTION_HIGH, (1,), dtype=np.float32)
        lo = np.tile(np.array([0.0, -OBS_RANGE, -OBS_RANGE, -1.0, -1.0, 0.0], np.float32), (self.max_vehicles + 1, 1))
        hi = np.tile(np.array([1.0, OBS_RANGE, OBS_RANGE, 1.0, 1.0, MAX_SPEED], np.float32), (self.max_vehicles + 1, 1))
        self.observation_space = spaces.Box(lo, hi, dtype=np.float32)
        self._detector = LevelDetector(self.scenario.buildings if occlusion != "none" else (), occlusion == "full")
        self._routes = self._ego_routes()
        self._sim = self._frame = self._occlusion = self._recognizer = None
        self._posteriors: dict[str, list] = {}
        self._ego_start = 0.0
        self._safety: dict[str, Any] = {}

    def _ego_routes(self) -> list:
        from ogrit_sim.demand import scenario_routes

        routes = [r for rs in scenario_routes(self.scenario).values() for r in rs if len(r.edges) >= 2]
        if self.ego_route == "minor":
            def minor(r) -> bool:
                c = self.geometry.connection_to(self.road_map.edge_lanes(r.edges[0])[0], r.edges[1])
                return c is not None and c.state in MINOR_STATES
            routes = [r for r in routes if minor(r)]
        if not routes:
            raise ValueError(f"{self.scenario.name}: no {self.ego_route} route for the ego")
        return routes

    # ------------------------------------------------------------------ gymnasium API
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        from ogrit_sim.bridge import Simulation

        self._close_sim()
        sumo_seed = int(self.np_random.integers(0, 2**31 - 1))
        horizon = self.warmup + self.max_episode_seconds + ENTRY_WAIT + 30.0
        self._sim = Simulation(self.scenario, seed=sumo_seed, step_length=self.step_length,
                               demand=horizon, rate=self.rate).start()
        shares = np.array([r.share for r in self._routes], dtype=float)
        self.route = self._routes[int(self.np_random.choice(len(self._routes), p=shares / shares.sum()))]
        self.junction = self.road_map.lane(self.road_map.edge_lanes(self.route.edges[0])[0]).to_junction
        self._recognizer, self._posteriors, self._cleared_at = None, {}, None
        api = self._sim.traci
        for _ in range(int(round(self.warmup / self.step_length))):  # no frames needed while warming up
            api.simulationStep()
        self._add_ego()
        for _ in range(int(round(ENTRY_WAIT / self.step_length))):  # wait until the entry lets the ego in
            frame = self._sim.step()
            if EGO_ID in set(frame.ids):
                break
        else:
            raise RuntimeError(f"{self.scenario.name}: the ego could not enter on {self.route.entry} "
                               f"within {ENTRY_WAIT:g} s")
        self._sim.traci.vehicle.setSpeedMode(EGO_ID, EGO_SPEED_MODE)
        self._ego_start = frame.time
        self._observe(frame)
        self._safety = self._check_safety(frame, float(frame.acceleration[frame.index(EGO_ID)]), False)
        return self._obs(), self._info({"progress": 0.0, "arrived": 0.0, "time": 0.0, "collision": 0.0})

    def _add_ego(self) -> None:
        vt = self._sim.traci.vehicletype
        vt.copy("DEFAULT_VEHTYPE", EGO_TYPE)
        vt.setDecel(EGO_TYPE, EGO_DECEL)
        vt.setEmergencyDecel(EGO_TYPE, 9.0)
        vt.setAccel(EGO_TYPE, ACTION_HIGH)
        vt.setColor(EGO_TYPE, (255, 140, 0, 255))
        vt.setSpeedFactor(EGO_TYPE, 1.0)  # the ego drives at the speed limits the policies read from the map
        vt.setSpeedDeviation(EGO_TYPE, 0.0)
        vt.setTau(EGO_TYPE, EGO_TAU)
        v0 = entry_speed(self._sim.traci, self.road_map.lane(self.road_map.edge_lanes(self.route.edges[0])[0]),
                         EGO_COMFORT_DECEL)
        self._sim.add_vehicle(EGO_ID, self.route.edges, type_id=EGO_TYPE, depart_speed=f"{v0:.2f}")

    def step(self, action):
        if self._sim is None:
            raise RuntimeError("call reset() before step()")
        a = self._check_action(action)
        frame, arrived, dist = self._simulate(a)
        if not arrived:
            self._observe(frame)
        rewards = self._rewards(dist, arrived)
        terminated, truncated = self._is_terminated(arrived), self._is_truncated(arrived)
        obs = np.zeros(self.observation_space.shape, np.float32) if arrived else self._obs()
        return obs, float(sum(rewards.values())), terminated, truncated, self._info(rewards)

    def render(self):
        if self.render_mode != "rgb_array" or self._frame is None:
            return None
        from ogrit_sim.env.render import render_rgb

        return render_rgb(self)

    def close(self) -> None:
        self._close_sim()

    # ------------------------------------------------------------------ the parts of step()
    def _check_action(self, action) -> float:
        arr = np.asarray(action, dtype=float)
        if arr.shape != self.action_space.shape:
            raise ActionError(f"action must have shape {self.action_space.shape}, got {arr.shape}: {action!r}")
        if not np.all(np.isfinite(arr)):
            raise ActionError(f"action must be finite, got {arr.tolist()}")
        return float(np.clip(arr[0], ACTION_LOW, ACTION_HIGH))

    def _simulate(self, a: float):
        """Drive ``repeat`` SUMO steps at acceleration ``a``; returns (frame, arrived, distance [m])."""
        i = self._frame.index(EGO_ID)
        v0, x0, y0 = float(self._frame.speed[i]), float(self._frame.x[i]), float(self._frame.y[i])
        frame, arrived, lowest, crashed = self._frame, False, 0.0, False
        for k in range(1, self.repeat + 1):
            self._sim.set_speed(EGO_ID, max(0.0, v0 + a * k * self.step_length))
            frame = self._sim.step()
            if EGO_ID not in set(frame.ids):
                arrived = True
                break
            j = frame.index(EGO_ID)
            crashed |= bool(collides(frame_rows(frame, j), frame_rows(frame, self._others_of(frame, j))).any())
        if arrived:
            self._frame = frame
            self._safety = {"crashed": False, "ttc": math.inf, "ego_acceleration": lowest}
            return frame, True, 0.0
        j = frame.index(EGO_ID)
        lowest = (float(frame.speed[j]) - v0) / self.decision_period
        self._safety = self._check_safety(frame, lowest, crashed)
        return frame, False, float(np.hypot(frame.x[j] - x0, frame.y[j] - y0))

    def _rewards(self, dist: float, arrived: bool) -> dict[str, float]:
        return {"progress": dist / 100.0, "arrived": 1.0 if arrived else 0.0, "time": -0.01,
                "collision": -1.0 if self._safety["crashed"] else 0.0}

    def _is_terminated(self, arrived: bool) -> bool:
        return bool(arrived or self._safety["crashed"])

    def _is_truncated(self, arrived: bool) -> bool:
        return bool(not arrived and self._frame.time - self._ego_start >= self.max_episode_seconds - 1e-9)

    def _info(self, rewards: dict[str, float]) -> dict[str, Any]:
        f = self._frame
        info: dict[str, Any] = {"rewards": rewards, "time": float(f.time), "route_goal": self.route.goal,
                                **self._safety, "cleared": self._cleared_at is not None}
        if EGO_ID in set(f.ids):
            info["hidden_ids"] = [str(v) for v in f.ids[self._occlusion.hidden]]
            if self._recognizer is not None:
                info["goals"] = {t: [{"x": g.x, "y": g.y, "type": g.type, "p": p} for g, p in gp]
                                 for t, gp in self._posteriors.items()}
        return info

    # ------------------------------------------------------------------ internals
    def _close_sim(self) -> None:
        if self._sim is not None:
            self._sim.close()
            self._sim = None

    @staticmethod
    def _others_of(frame, i: int) -> np.ndarray:
        return np.flatnonzero(np.arange(len(frame)) != i)

    def _check_safety(self, frame, lowest: float, crashed: bool) -> dict[str, Any]:
        j = frame.index(EGO_ID)
        ttc = time_to_collision(frame_rows(frame, j), frame_rows(frame, self._others_of(frame, j)))
        return {"crashed": crashed, "ttc": float(ttc.min()) if len(ttc) else math.inf, "ego_acceleration": lowest}

    def _observe(self, frame) -> None:
        self._frame = frame
        if self.model is not None:
            if self._recognizer is None:
                from recognizer.pipeline import Recognizer

                self._recognizer = Recognizer(self.model, self.road_map, self.scenario, detector=self._detector)
            self._recognizer.observe(frame)
            self._occlusion = self._recognizer.occlusion(EGO_ID)
            self._posteriors = self._recognizer.infer(EGO_ID, self._recognition_targets(frame))
        else:
            self._occlusion = self._detector.for_frame(frame, EGO_ID)
        i = frame.index(EGO_ID)
        lane = frame.lane[i]
        if self._cleared_at is None and lane in self.road_map and not self.road_map.lane(lane).is_internal \
                and self.road_map.lane(lane).from_junction == self.junction:
            self._cleared_at = float(frame.time)

    def _recognition_targets(self, frame) -> list[str] | None:
        """None (every visible target) or, with ``recognize="junction"``, the visible targets
        approaching or inside the ego's junction while the ego has not cleared it."""
        if self.recognize == "visible":
            return None
        if self._cleared_at is not None:
            return []
        hidden, m = self._occlusion.hidden, self.road_map
        out = []
        for k in np.flatnonzero(~hidden & (frame.ids != EGO_ID)):
            lane = frame.lane[k]
            if frame.cls[k] in TARGET_CLASSES and lane in m:
                ln = m.lane(lane)
                if (ln.junction if ln.is_internal else ln.to_junction) == self.junction:
                    out.append(str(frame.ids[k]))
        return out

    def visible_rows(self) -> np.ndarray:
        """Frame rows of the moving vehicles the ego sees now (parked vehicles and the ego excluded)."""
        f = self._frame
        return np.flatnonzero(~self._occlusion.hidden & (f.ids != EGO_ID) & (f.cls != "parked"))

    def _obs(self) -> np.ndarray:
        f = self._frame
        i = f.index(EGO_ID)
        h = float(f.heading[i])
        obs = np.zeros(self.observation_space.shape, np.float32)
        obs[0] = (1.0, 0.0, 0.0, np.cos(h), np.sin(h), f.speed[i])
        vis = self.visible_rows()
        dx, dy = f.x[vis] - f.x[i], f.y[vis] - f.y[i]
        order = np.argsort(np.hypot(dx, dy), kind="stable")[: self.max_vehicles]
        c, s = np.cos(h), np.sin(h)
        rows, dx, dy = vis[order], dx[order], dy[order]
        dh = f.heading[rows] - h
        obs[1:1 + len(rows)] = np.column_stack([np.ones(len(rows)), c * dx + s * dy, -s * dx + c * dy,
                                                np.cos(dh), np.sin(dh), f.speed[rows]])
        return np.clip(obs, self.observation_space.low, self.observation_space.high)

    # ------------------------------------------------------------------ the policies' view
    @property
    def time_since_start(self) -> float:
        """[s] since the ego entered the network."""
        return float(self._frame.time - self._ego_start)

    @property
    def cleared_after(self) -> float | None:
        """[s] from the ego's entry until it left its junction (None while not yet)."""
        return None if self._cleared_at is None else self._cleared_at - self._ego_start

    def scene(self, *, privileged: bool = False) -> Scene:
        """The ego's view for a policy: visible targets with posteriors, or with ``privileged``
        every moving vehicle, hidden ones included, with its true next connection (its SUMO route)."""
        return build_scene(self, privileged)


def register() -> None:
    """Register ``ogrit_sim/GoalRecognition-v0`` with gymnasium; safe to call twice.

    The ``gymnasium.envs`` entry point of ``pyproject.toml`` calls it when gymnasium starts.
    """
    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point="ogrit_sim.env:GoalRecognitionEnv",
                     max_episode_steps=int(math.ceil(DEFAULT_EPISODE_SECONDS / DEFAULT_DECISION_PERIOD)))


register()
