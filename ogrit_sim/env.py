"""A gymnasium environment: drive an ego vehicle through a SUMO scenario under occlusion.

``GoalRecognitionEnv`` runs one of the scenarios headless in SUMO (libsumo) with the
scenario's traffic demand. The agent controls the longitudinal acceleration of an ego
vehicle on a route from an entry to a goal of the scenario; it sees only the vehicles
that the paper's occlusion model leaves visible from the ego (buildings, parked and
moving vehicles cast shadows, nothing beyond 100 m). With ``model=`` (a trained
OGRIT / GRIT / Oracle model) every step also returns the goal posteriors of the
visible vehicles in ``info["goals"]``.

**Action space** ``Box(-4, 2, (1,), float32)``: the ego's acceleration [m/s^2],
held for ``decision_period`` seconds (SUMO's safe-speed and right-of-way checks stay
on, so the ego cannot drive into another vehicle).

**Observation space** ``Box(low, high, (max_vehicles + 1, 6), float32)`` with the bounds
``[0, -100, -100, -1, -1, 0]`` to ``[1, 100, 100, 1, 1, 70]`` per row:

======  ====================================================================
row 0   the ego: ``[1, 0, 0, cos h, sin h, speed]`` (h = heading [rad], speed [m/s])
row i   the i-th nearest *visible* vehicle: ``[1, dx, dy, cos dh, sin dh, speed]``
        with ``dx, dy`` [m] in the ego's frame (x ahead, y to the left) and ``dh``
        its heading relative to the ego's; unused rows are all zero
======  ====================================================================

**Reward** (named terms in ``info["rewards"]``): ``progress`` = distance driven [m] /
100, ``arrived`` = 1 when the ego reaches the end of its route, ``time`` = -0.01 per
step.

**Start state**: ``warmup`` seconds of traffic are simulated, then the ego is inserted
on a route drawn from the scenario's demand routes (seeded by ``reset(seed=...)``).

**Episode end**: terminated when the ego leaves the network at the end of its route;
truncated after ``max_episode_seconds`` of ego driving.

**Arguments**: ``scenario`` (name or :class:`~recognizer.scenario.Scenario`),
``max_vehicles`` (rows of the observation), ``decision_period`` [s], ``warmup`` [s],
``max_episode_seconds`` [s], ``rate`` [veh/h] (default: the scenario's), ``model``
(optional recognizer model), ``render_mode`` (``None`` or ``"rgb_array"``).

libsumo runs one simulation per process: one environment per process (use
gymnasium's ``AsyncVectorEnv`` for several).

Registered as ``ogrit_sim/GoalRecognition-v0`` on import: ``import ogrit_sim.env`` then
``gymnasium.make("ogrit_sim/GoalRecognition-v0", scenario="bendplatz")``.

**Version history**: v0, first release.

>>> env = GoalRecognitionEnv("heckstrasse", warmup=5.0, max_episode_seconds=4.0)
>>> obs, info = env.reset(seed=3)
>>> obs.shape, sorted(info["rewards"])
((11, 6), ['arrived', 'progress', 'time'])
>>> obs, reward, terminated, truncated, info = env.step(np.array([1.0], dtype=np.float32))
>>> env.close()
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from recognizer.scenario import Scenario, load_scenario

EGO_ID = "ego"
N_FEATURES = 6
OBS_RANGE = 100.0  # [m] the sensor range of the occlusion model: nothing farther is visible
MAX_SPEED = 70.0  # [m/s]


class GoalRecognitionEnv(gym.Env):
    """Closed-loop SUMO scenario with an occlusion-limited ego (see the module docstring)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 5}

    def __init__(self, scenario: str | Scenario = "heckstrasse", *, max_vehicles: int = 10,
                 decision_period: float = 0.2, warmup: float = 20.0, max_episode_seconds: float = 60.0,
                 rate: float | None = None, model=None, render_mode: str | None = None,
                 step_length: float = 0.04) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"unknown render_mode {render_mode!r} (None or 'rgb_array')")
        if decision_period < step_length or max_vehicles < 1 or warmup < 0 or max_episode_seconds <= 0:
            raise ValueError("need decision_period >= step_length, max_vehicles >= 1, warmup >= 0, "
                             "max_episode_seconds > 0")
        self.scenario = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
        self.max_vehicles = int(max_vehicles)
        self.step_length = float(step_length)
        self.repeat = max(1, int(round(decision_period / step_length)))
        self.decision_period = self.repeat * self.step_length
        self.warmup, self.max_episode_seconds, self.rate = float(warmup), float(max_episode_seconds), rate
        self.model = model
        self.render_mode = render_mode
        self.action_space = spaces.Box(-4.0, 2.0, (1,), dtype=np.float32)
        lo = np.tile(np.array([0.0, -OBS_RANGE, -OBS_RANGE, -1.0, -1.0, 0.0], np.float32), (self.max_vehicles + 1, 1))
        hi = np.tile(np.array([1.0, OBS_RANGE, OBS_RANGE, 1.0, 1.0, MAX_SPEED], np.float32), (self.max_vehicles + 1, 1))
        self.observation_space = spaces.Box(lo, hi, dtype=np.float32)
        self._sim = None
        self._frame = None
        self._occlusion = None
        self._recognizer = None
        self._ego_start = 0.0
        from recognizer.occlusion import OcclusionDetector

        self._detector = OcclusionDetector(self.scenario.buildings)

    # ------------------------------------------------------------------ gymnasium API
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        from ogrit_sim.demand import scenario_routes
        from ogrit_sim.sim import Simulation

        self._close_sim()
        sumo_seed = int(self.np_random.integers(0, 2**31 - 1))
        horizon = self.warmup + self.max_episode_seconds + 60.0
        self._sim = Simulation(self.scenario, seed=sumo_seed, step_length=self.step_length,
                               demand=horizon, rate=self.rate).start()
        routes = [r for rs in scenario_routes(self.scenario).values() for r in rs]
        shares = np.array([r.share for r in routes], dtype=float)
        route = routes[int(self.np_random.choice(len(routes), p=shares / shares.sum()))]
        self.route = route
        frame = self._sim.frame()
        for _ in range(int(round(self.warmup / self.step_length))):
            frame = self._sim.step()
        self._sim.add_vehicle(EGO_ID, route.edges, depart_speed="max")
        for _ in range(int(round(30.0 / self.step_length))):  # wait until the entry lets the ego in
            frame = self._sim.step()
            if EGO_ID in set(frame.ids):
                break
        else:
            raise RuntimeError(f"{self.scenario.name}: the ego could not enter on {route.entry} within 30 s")
        self._sim.traci.vehicle.setSpeedMode(EGO_ID, 31)
        self._ego_start = frame.time
        self._observe(frame)
        return self._obs(), self._info({"progress": 0.0, "arrived": 0.0, "time": 0.0})

    def step(self, action):
        if self._sim is None:
            raise RuntimeError("call reset() before step()")
        a = float(np.clip(np.asarray(action, dtype=float).reshape(-1)[0], self.action_space.low[0],
                          self.action_space.high[0]))
        i = self._frame.index(EGO_ID)
        v0, x0, y0 = float(self._frame.speed[i]), float(self._frame.x[i]), float(self._frame.y[i])
        target = max(0.0, v0 + a * self.decision_period)
        self._sim.set_speed(EGO_ID, target)
        arrived = False
        frame = self._frame
        for _ in range(self.repeat):
            frame = self._sim.step()
            if EGO_ID not in set(frame.ids):
                arrived = True
                break
        if arrived:
            dist = 0.0
            self._frame = frame
        else:
            self._observe(frame)
            j = frame.index(EGO_ID)
            dist = float(np.hypot(frame.x[j] - x0, frame.y[j] - y0))
        rewards = {"progress": dist / 100.0, "arrived": 1.0 if arrived else 0.0, "time": -0.01}
        truncated = (not arrived) and frame.time - self._ego_start >= self.max_episode_seconds
        obs = np.zeros(self.observation_space.shape, np.float32) if arrived else self._obs()
        return obs, float(sum(rewards.values())), arrived, bool(truncated), self._info(rewards)

    def render(self):
        if self.render_mode != "rgb_array" or self._frame is None:
            return None
        return _render(self)

    def close(self) -> None:
        self._close_sim()

    # ------------------------------------------------------------------ internals
    def _close_sim(self) -> None:
        if self._sim is not None:
            self._sim.close()
            self._sim = None

    def _observe(self, frame) -> None:
        self._frame = frame
        i = frame.index(EGO_ID)
        others = np.flatnonzero(np.arange(len(frame)) != i)
        corners = frame.corners()[others]
        casts = frame.cls[others] != "pedestrian"
        self._occlusion = self._detector.occluded((float(frame.x[i]), float(frame.y[i])), corners, casts_shadow=casts)
        self._others = others
        if self.model is not None:
            if self._recognizer is None:
                from recognizer.map import RoadMap
                from recognizer.pipeline import Recognizer

                self._recognizer = Recognizer(self.model, RoadMap.from_scenario(self.scenario), self.scenario)
            self._recognizer.observe(frame)

    def _obs(self) -> np.ndarray:
        f = self._frame
        i = f.index(EGO_ID)
        h = float(f.heading[i])
        obs = np.zeros(self.observation_space.shape, np.float32)
        obs[0] = (1.0, 0.0, 0.0, np.cos(h), np.sin(h), f.speed[i])
        vis = self._others[~self._occlusion.hidden & (f.cls[self._others] != "parked")]
        dx, dy = f.x[vis] - f.x[i], f.y[vis] - f.y[i]
        order = np.argsort(np.hypot(dx, dy))[: self.max_vehicles]
        c, s = np.cos(h), np.sin(h)
        rows = vis[order]
        dx, dy = dx[order], dy[order]
        dh = f.heading[rows] - h
        obs[1:1 + len(rows)] = np.column_stack([np.ones(len(rows)), c * dx + s * dy, -s * dx + c * dy,
                                                np.cos(dh), np.sin(dh), f.speed[rows]])
        return np.clip(obs, self.observation_space.low, self.observation_space.high)

    def _info(self, rewards: dict[str, float]) -> dict[str, Any]:
        f = self._frame
        info: dict[str, Any] = {"rewards": rewards, "time": float(f.time), "route_goal": self.route.goal}
        if self._occlusion is not None and EGO_ID in set(f.ids):
            hidden = self._others[self._occlusion.hidden]
            info["hidden_ids"] = [str(v) for v in f.ids[hidden]]
            if self._recognizer is not None:
                res = self._recognizer.infer(EGO_ID)
                info["goals"] = {str(t): [{"x": g.x, "y": g.y, "type": g.type, "p": float(p)} for g, p in gp]
                                 for t, gp in res.items()}
        return info


def _render(env: GoalRecognitionEnv) -> np.ndarray:
    """Top-down picture: lanes, buildings, occluded region (grey), visible (blue) and hidden (red) vehicles."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import shapely

    from recognizer.map import RoadMap
    from recognizer.plotting import draw_map

    f = env._frame
    fig, ax = plt.subplots(figsize=(6, 6), dpi=80)
    draw_map(RoadMap.from_scenario(env.scenario), ax, scenario=env.scenario, centre_lines=False)
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    occ = env._occlusion.as_geometry((x0, y0, x1, y1))
    for poly in getattr(occ, "geoms", [occ]):
        if isinstance(poly, shapely.Polygon) and not poly.is_empty:
            ax.fill(*poly.exterior.xy, color="0.3", alpha=0.35, lw=0)
    hidden = np.zeros(len(f), bool)
    hidden[env._others[env._occlusion.hidden]] = True
    for k, box in enumerate(f.corners()):
        colour = "orange" if f.ids[k] == EGO_ID else ("red" if hidden[k] else "tab:blue")
        ax.fill(box[:, 0], box[:, 1], color=colour, lw=0)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
    plt.close(fig)
    return img


def register() -> None:
    """Register ``ogrit_sim/GoalRecognition-v0`` with gymnasium (idempotent; done on import)."""
    if "ogrit_sim/GoalRecognition-v0" not in gym.registry:
        gym.register(id="ogrit_sim/GoalRecognition-v0", entry_point="ogrit_sim.env:GoalRecognitionEnv")


register()
