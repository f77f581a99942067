"""A gymnasium environment: drive an ego vehicle through a SUMO junction under occlusion.

``GoalRecognitionEnv`` runs one of the scenarios headless in SUMO (libsumo). The agent controls
the longitudinal acceleration of an ego vehicle on a route through the scenario's junction; it
sees only the vehicles that the paper's occlusion model leaves visible from the ego (buildings,
parked and moving vehicles cast shadows, nothing beyond 100 m; fewer occluders at the
``occlusion`` levels ``buildings`` and ``none``). With ``model=`` (a trained OGRIT / GRIT / LSTM /
IGP2 / ... model) every step also returns the goal posteriors of the visible vehicles in
``info["goals"]``. With ``case=`` (a closed-loop case of the scenario file, see
:mod:`ogrit_sim.env.cases`) the ego drives the case's fixed route and a scripted vehicle is timed
to meet it at their conflict point; ``agents`` says who drives the others (:mod:`ogrit_sim.env.agents`).

**Action space** ``Box(-8, 2, (1,), float32)``: the ego's acceleration [m/s^2], held for
``decision_period`` seconds. SUMO does exactly what the agent says (speed mode 34): the ego
**ignores right of way** at junctions, also towards vehicles already inside, and SUMO does not
brake it behind a leader or a foe merging ahead: following and yielding are the agent's
decisions, and it can collide. A NaN, infinite or wrongly shaped action raises :class:`ActionError` (a
``ValueError``); finite values outside the box are clipped.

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
step, ``collision`` = -1 when the ego collides (SUMO's collision check, junctions included, or
the body-overlap cross-check).

**Info**: ``rewards``, ``time`` [s], ``route_goal``, ``hidden_ids``, ``crashed``,
``ego_acceleration`` (its mean over the decision period [m/s^2]), ``cleared`` (the ego is past
its junction), ``goals`` (with a model: per visible target a list of ``{x, y, type, p}``) and,
on the step that ends the episode, ``episode``: its record (:meth:`ogrit_sim.env.measures.EpisodeMeter.finish`:
collisions and fault, SUMO's SSM encounters, unsafe, the braking forced on priority vehicles,
the scripted vehicle's timing). :meth:`GoalRecognitionEnv.scene` gives policies a structured
view (:mod:`ogrit_sim.env.scene`).

**Start state**: ``warmup`` seconds of traffic are simulated, then the ego is inserted: on a case's
route ``EGO_LEAD`` before its stop line at the speed limit (its approach cleared of vehicles ahead
of it; the scripted vehicles were inserted during the warm-up, timed to meet it), or at the start
of a route drawn from the scenario's demand routes by their shares
(``ego_route="minor"``: only routes whose junction connection must yield), all seeded by
``reset(seed=...)``, at the speed from which it can stop at the end of its entry lane and
behind the last vehicle on it braking at ``EGO_COMFORT_DECEL`` (capped at the speed limit).
``reset(options={"conflict": True | False})`` fixes the scripted vehicle's draw.

**Episode end**: terminated when the ego leaves the network at the end of its route, collides,
or (``end_after_clearing`` [s]) that long after it has cleared its junction; truncated after
``max_episode_seconds`` of ego driving or when a replayed recording ends (and, made through
``gymnasium.make``, by the registered ``max_episode_steps`` = 300: 60 s at the default decision
period). SUMO is closed when the episode ends; ``step()`` after that raises
``gymnasium.error.ResetNeeded``.

**Arguments** (checked here: a bad one raises :class:`EnvError`, a ``ValueError``):
``scenario`` (name or :class:`~recognizer.scenario.Scenario`), ``max_vehicles`` (rows of the
observation, 1..1000), ``decision_period`` [s] (>= ``step_length``, <= 10), ``warmup`` [s]
(0..3600), ``max_episode_seconds`` [s] (0..3600], ``rate`` [veh/h] (default: the scenario's),
``model`` (optional recognizer model), ``render_mode`` (``None`` or ``"rgb_array"``),
``step_length`` [s] of SUMO (0..1], ``occlusion`` (``"full"``: buildings and vehicles occlude,
``"buildings"``: buildings only, ``"none"``: only the 100 m range limits the view), ``ego_route``
(``"any"`` or ``"minor"``), ``recognize`` (``"visible"``: posteriors of every visible target;
``"junction"``: only of those within ``RECOGNITION_RADIUS`` of the ego's junction that may cross its
path, i.e. not leaving the junction and not on the ego's own approach, until the ego has cleared
it, faster), ``case`` (a case name of the scenario), ``agents`` (``"yielding"``,
``"reactive"`` or ``"replay"``), ``recording`` (replay: a :class:`ogrit_sim.recordings.Recording`
and the ego's slot, :class:`ogrit_sim.env.replay_slots.Slot`), ``end_after_clearing`` [s].
``metadata["render_fps"]`` = 1 / ``decision_period``.

libsumo runs one simulation per process: one environment per process (use
gymnasium's ``AsyncVectorEnv`` for several).

Registered as ``ogrit_sim/GoalRecognition-v0`` by :func:`register` (safe to call twice), which
the ``gymnasium.envs`` entry point of ``pyproject.toml`` names: gymnasium 0.29 calls it at start,
so ``gymnasium.make("ogrit_sim/GoalRecognition-v0", scenario="bendplatz")`` needs no import;
gymnasium 1.x reads no entry points, there ``gymnasium.make("ogrit_sim.env:ogrit_sim/GoalRecognition-v0")``
imports the module (or import ``ogrit_sim.env.environment`` first).

**Version history**: v0: acceleration in [-8, 2] m/s^2, right of way left to the agent,
collision reward and termination, occlusion levels, strict action checks; closed-loop cases,
agents, SUMO's SSM and collision checks, checked arguments, ResetNeeded after the end.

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
import tempfile
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from recognizer.errors import OgritSimError
from recognizer.map import MINOR_STATES, RoadMap
from recognizer.scenario import Scenario, load_scenario

from ogrit_sim.env.agents import AGENTS
from ogrit_sim.env.episode import (ACTION_HIGH, ACTION_LOW, EGO_COMFORT_DECEL, EGO_ID, ENTRY_WAIT,  # noqa: F401
                                   RECOGNITION_RADIUS, EpisodeSetup)
from ogrit_sim.env.measures import EpisodeMeter
from ogrit_sim.env.safety import ssm_arguments
from ogrit_sim.env.scene import LEVELS, JunctionGeometry, Scene, build_scene, level_detector

ENV_ID = "ogrit_sim/GoalRecognition-v0"
N_FEATURES = 6
OBS_RANGE = 100.0  # [m] the sensor range of the occlusion model: nothing farther is visible
MAX_SPEED = 70.0  # [m/s]
# SUMO speed mode of the ego: bits 1 (max acceleration) + 5 (disregard foes already in the junction); off: bit 0
# (SUMO's safe speed: it would brake the ego for foes merging ahead of it, so a policy's mistakes would vanish;
# the policies follow their leader themselves), 2 (the agent may brake harder than the vType's decel),
# 3 (right of way), 4 (red)
EGO_SPEED_MODE = 34
OCCLUSION_LEVELS = LEVELS
EGO_ROUTES = ("any", "minor")
RECOGNIZE = ("visible", "junction")
DEFAULT_DECISION_PERIOD = 0.2  # [s]
DEFAULT_EPISODE_SECONDS = 60.0  # [s]
RESET_OPTIONS = ("conflict",)


class ActionError(ValueError):
    """An action that is not a finite array of the action space's shape."""


class EnvError(OgritSimError, ValueError):
    """A bad argument of the environment (constructor or ``reset`` options)."""


def _number(name: str, value, lo: float, hi: float, *, lo_open: bool = False, allow_none: bool = False):
    if value is None and allow_none:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise EnvError(f"{name} must be a number, got {value!r}")
    v = float(value)
    if not math.isfinite(v) or (v <= lo if lo_open else v < lo) or v > hi:
        raise EnvError(f"{name} must be a finite number in {'(' if lo_open else '['}{lo:g}, {hi:g}], got {value!r}")
    return v


def _choice(name: str, value, options) -> str:
    if value not in options:
        raise EnvError(f"unknown {name} {value!r} ({', '.join(map(str, options))})")
    return value


class GoalRecognitionEnv(EpisodeSetup, gym.Env):
    """Closed-loop SUMO scenario with an occlusion-limited ego (see the module docstring)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": round(1.0 / DEFAULT_DECISION_PERIOD)}

    def __init__(self, scenario: str | Scenario = "heckstrasse", *, max_vehicles: int = 10,
                 decision_period: float = DEFAULT_DECISION_PERIOD, warmup: float = 20.0,
                 max_episode_seconds: float = DEFAULT_EPISODE_SECONDS, rate: float | None = None, model=None,
                 render_mode: str | None = None, step_length: float = 0.04, occlusion: str = "full",
                 ego_route: str = "any", recognize: str = "visible", case: str | None = None,
                 agents: str = "yielding", recording=None, end_after_clearing: float | None = None) -> None:
        if render_mode is not None:
            _choice("render_mode", render_mode, self.metadata["render_modes"] + [None])
        self.occlusion = _choice("occlusion level", occlusion, OCCLUSION_LEVELS)
        self.ego_route = _choice("ego_route", ego_route, EGO_ROUTES)
        self.recognize = _choice("recognize", recognize, RECOGNIZE)
        self.agents = _choice("agents", agents, AGENTS)
        if isinstance(max_vehicles, bool) or not isinstance(max_vehicles, (int, np.integer)) \
                or not 1 <= max_vehicles <= 1000:
            raise EnvError(f"max_vehicles must be an integer in [1, 1000], got {max_vehicles!r}")
        self.step_length = _number("step_length", step_length, 0.0, 1.0, lo_open=True)
        decision_period = _number("decision_period", decision_period, 0.0, 10.0, lo_open=True)
        if decision_period < self.step_length:
            raise EnvError(f"decision_period must be >= step_length ({self.step_length:g} s), got {decision_period!r}")
        self.warmup = _number("warmup", warmup, 0.0, 3600.0)
        self.max_episode_seconds = _number("max_episode_seconds", max_episode_seconds, 0.0, 3600.0, lo_open=True)
        self.rate = _number("rate", rate, 0.0, 1e5, allow_none=True)
        self.end_after_clearing = _number("end_after_clearing", end_after_clearing, 0.0, 3600.0, allow_none=True)
        if (agents == "replay") != (recording is not None):
            raise EnvError("agents='replay' needs recording=(Recording, Slot), and only it takes one")
        if agents == "replay" and case is None:
            raise EnvError("agents='replay' needs a case (the ego's route)")
        self.scenario = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
        self.road_map = RoadMap.from_scenario(self.scenario)
        self.geometry = JunctionGeometry(self.road_map)
        self.max_vehicles = int(max_vehicles)
        self.repeat = max(1, int(round(decision_period / self.step_length)))
        self.decision_period = self.repeat * self.step_length
        self.metadata = {**type(self).metadata, "render_fps": 1.0 / self.decision_period}
        if model is not None:
            from recognizer.models import GoalRecognitionModel

            if not isinstance(model, GoalRecognitionModel):
                raise EnvError(f"model must be a fitted recognizer model (recognizer.models.load_model(PATH)), "
                               f"got {type(model).__name__}")
        self.model, self.render_mode, self.recording = model, render_mode, recording
        self.action_space = spaces.Box(ACTION_LOW, ACTION_HIGH, (1,), dtype=np.float32)
        lo = np.tile(np.array([0.0, -OBS_RANGE, -OBS_RANGE, -1.0, -1.0, 0.0], np.float32), (self.max_vehicles + 1, 1))
        hi = np.tile(np.array([1.0, OBS_RANGE, OBS_RANGE, 1.0, 1.0, MAX_SPEED], np.float32), (self.max_vehicles + 1, 1))
        self.observation_space = spaces.Box(lo, hi, dtype=np.float32)
        self._detector = level_detector(self.scenario, occlusion)
        self.case_plan = None
        if case is not None:
            from ogrit_sim.env.cases import CasePlan

            self.case_plan = CasePlan(self.scenario, case, self.road_map)
        self._routes = self._ego_routes() if self.case_plan is None else []
        self._traffic = self._frame = self._occlusion = self._recognizer = self.schedule = None
        self._posteriors: dict[str, list] = {}
        self._ego_start = 0.0
        self._safety: dict[str, Any] = {}
        self._done = False
        self._tmp: tempfile.TemporaryDirectory | None = None
        self._route_cache: dict[str, tuple[str, ...]] = {}
        self.meter: EpisodeMeter | None = None
        self.episode: dict[str, Any] | None = None
        self.ego_via: tuple[str, ...] = ()

    def _ego_routes(self) -> list:
        from ogrit_sim.demand import scenario_routes

        routes = [r for rs in scenario_routes(self.scenario).values() for r in rs if len(r.edges) >= 2]
        if self.ego_route == "minor":
            def minor(r) -> bool:
                c = self.geometry.connection_to(self.road_map.edge_lanes(r.edges[0])[0], r.edges[1])
                return c is not None and c.state in MINOR_STATES
            routes = [r for r in routes if minor(r)]
        if not routes:
            raise EnvError(f"{self.scenario.name}: no {self.ego_route} route for the ego")
        return routes

    @property
    def _sim(self):
        return None if self._traffic is None else self._traffic.simulation

    # ------------------------------------------------------------------ gymnasium API
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        if options is not None and not isinstance(options, dict):
            raise EnvError(f"reset(options=...) takes a dict or None, got {type(options).__name__}")
        bad = sorted(set(options or {}) - set(RESET_OPTIONS))
        if bad:
            raise EnvError(f"unknown reset option(s) {bad} (known: {', '.join(RESET_OPTIONS)})")
        force = (options or {}).get("conflict")
        if force is not None and not isinstance(force, bool):
            raise EnvError(f"reset option 'conflict' must be True or False, got {force!r}")
        super().reset(seed=seed)
        self._close_sim()
        self._done, self.episode, self._route_cache = False, None, {}
        sumo_seed = int(self.np_random.integers(0, 2**31 - 1))
        self._tmp = tempfile.TemporaryDirectory(prefix="ogrit_sim_ep_")
        self._ssm = Path(self._tmp.name) / "ssm.xml"
        extra = ssm_arguments(EGO_ID, self._ssm)
        self._pick_route()
        self._traffic = self._make_traffic()
        self._keep_lanes: set[str] = set()
        self._traffic.start(sumo_seed, extra)
        if self._recognizer is not None:
            self._recognizer.reset()
        self._posteriors, self._cleared_at, self.schedule = {}, None, None
        self.meter = EpisodeMeter(self)
        warm = int(round((self.recording[1].lead if self.agents == "replay" else self.warmup) / self.step_length))
        self._plan_scripted(warm * self.step_length, force)
        for _ in range(warm):  # no frames needed while warming up
            self._traffic.step(False)
        self._add_ego()
        api = self._sim.traci
        for _ in range(int(round(ENTRY_WAIT / self.step_length))):  # wait until the entry lets the ego in
            self._traffic.step(False)
            if EGO_ID in api.simulation.getDepartedIDList() or EGO_ID in api.vehicle.getIDList():
                break
        else:
            raise EnvError(f"{self.scenario.name}: the ego could not enter on {self.route.edges[0]} "
                           f"within {ENTRY_WAIT:g} s")
        api.vehicle.setSpeedMode(EGO_ID, EGO_SPEED_MODE)
        frame = self._sim.frame()
        self._ego_start = frame.time
        self._observe(frame)
        self._safety = {"crashed": False, "ego_acceleration": float(frame.acceleration[frame.index(EGO_ID)])}
        return self._obs(), self._info({"progress": 0.0, "arrived": 0.0, "time": 0.0, "collision": 0.0})

    def step(self, action):
        if self._traffic is None and not self._done:
            raise gym.error.ResetNeeded("call reset() before step()")
        if self._done:
            raise gym.error.ResetNeeded("the episode has ended (terminated or truncated): call reset() first")
        a = self._check_action(action)
        frame, arrived, dist = self._simulate(a)
        if not arrived:
            self._observe(frame)
        rewards = self._rewards(dist, arrived)
        terminated, truncated = self._is_terminated(arrived), self._is_truncated(arrived)
        obs = np.zeros(self.observation_space.shape, np.float32) if arrived else self._obs()
        info = self._info(rewards)
        if terminated or truncated:
            info["episode"] = self._finish()
        return obs, float(sum(rewards.values())), terminated, truncated, info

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
        """Drive ``repeat`` SUMO steps at acceleration ``a``; returns (frame, arrived, distance [m]).
        SUMO's collision list (and the paths of the vehicles near the ego) is read every step, the
        frame (and the body cross-check) at the end."""
        i = self._frame.index(EGO_ID)
        v0, x0, y0 = float(self._frame.speed[i]), float(self._frame.x[i]), float(self._frame.y[i])
        api = self._sim.traci
        crashed, arrived, frame = False, False, None
        for k in range(1, self.repeat + 1):
            api.vehicle.setSpeed(EGO_ID, max(0.0, v0 + a * k * self.step_length))
            frame = self._traffic.step(k == self.repeat)
            if self._traffic.ended:
                break
            crashed |= self.meter.on_step(api, k == self.repeat)
            if EGO_ID in api.simulation.getArrivedIDList():
                arrived = True
                break
        if self._traffic.ended or arrived:
            self._safety = {"crashed": crashed, "ego_acceleration": 0.0}
            return self._frame, arrived, 0.0
        j = frame.index(EGO_ID)
        lowest = (float(frame.speed[j]) - v0) / self.decision_period
        self._safety = {"crashed": crashed, "ego_acceleration": lowest}
        return frame, False, float(np.hypot(frame.x[j] - x0, frame.y[j] - y0))

    def _rewards(self, dist: float, arrived: bool) -> dict[str, float]:
        return {"progress": dist / 100.0, "arrived": 1.0 if arrived else 0.0, "time": -0.01,
                "collision": -1.0 if self._safety["crashed"] else 0.0}

    def _is_terminated(self, arrived: bool) -> bool:
        done_after = (self.end_after_clearing is not None and self._cleared_at is not None
                      and self._frame.time - self._cleared_at >= self.end_after_clearing - 1e-9)
        return bool(arrived or self._safety["crashed"] or done_after)

    def _is_truncated(self, arrived: bool) -> bool:
        return bool(not arrived and (self._traffic.ended or
                                     self._frame.time - self._ego_start >= self.max_episode_seconds - 1e-9))

    def _info(self, rewards: dict[str, float]) -> dict[str, Any]:
        f = self._frame
        info: dict[str, Any] = {"rewards": rewards, "time": float(f.time), "route_goal": self.route.goal,
                                **self._safety, "cleared": self._cleared_at is not None}
        if EGO_ID in set(f.ids) and self._occlusion is not None:
            info["hidden_ids"] = [str(v) for v in f.ids[self._occlusion.hidden]]
            if self._recognizer is not None:
                info["goals"] = {t: [{"x": g.x, "y": g.y, "type": g.type, "p": p} for g, p in gp]
                                 for t, gp in self._posteriors.items()}
        return info

    def _finish(self) -> dict[str, Any]:
        """End the episode: close SUMO (the SSM device writes its file), return its record."""
        self._done = True
        if self._traffic is not None:
            self._traffic.close()
            self._traffic = None
        rec = self.meter.finish(self._ssm)
        rec["cleared"] = self._cleared_at is not None
        rec["time_to_clear_s"] = float(self.cleared_after if self._cleared_at is not None else self.time_since_start)
        self.episode = rec
        self._drop_tmp()
        return rec

    # ------------------------------------------------------------------ internals
    def _close_sim(self) -> None:
        if self._traffic is not None:
            self._traffic.close()
            self._traffic = None
        self._drop_tmp()

    def _drop_tmp(self) -> None:
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None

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
        if self.meter is not None and self.meter.on_decision(frame, self._occlusion):
            self._safety["crashed"] = True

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
        """The ego's view for a policy: every moving vehicle with its ``visible`` flag and posterior;
        with ``privileged`` also its true path (its SUMO route)."""
        return build_scene(self, privileged)

def register() -> None:
    """Register ``ogrit_sim/GoalRecognition-v0`` with gymnasium; safe to call twice.

    The ``gymnasium.envs`` entry point of ``pyproject.toml`` calls it when gymnasium starts.
    """
    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point="ogrit_sim.env:GoalRecognitionEnv",
                     max_episode_steps=int(math.ceil(DEFAULT_EPISODE_SECONDS / DEFAULT_DECISION_PERIOD)))


register()
