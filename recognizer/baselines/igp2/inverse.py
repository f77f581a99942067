"""IGP2 goal recognition by inverse planning: likelihoods and the posterior over goals.

For each goal g (a :class:`recognizer.goals.generation.Goal`) and the target's observed trajectory
o (first visible state s_1 ... current state s_t, gaps filled, see
:mod:`~recognizer.baselines.igp2.observed`)::

    L(o | g) = exp(beta * (R(o + optimal plan from s_t to g) - R(optimal plan from s_1 to g)))
    P(g | o) = L(o | g) P(g) / sum_g' L(o | g') P(g')          R = -cost, beta = 1

Choices (the OGRIT paper's description of its IGP2 baseline wins over the reference code):

- ``reward``: 'resampled' (default) is the reference's dataset experiments, the code the
  OGRIT paper ran for its IGP2 baseline: Delta = -sum_w w * resampled term difference
  (:func:`~recognizer.baselines.igp2.cost.resampled_difference`), <= 0, penalising any
  deviation from the optimal plan. 'difference' is the IGP2 paper's plain
  Delta = R(current) - R(optimal) (the formula above), which is positive when the
  observed driving is faster than the plan's target velocities (e.g. not slowing for a
  turn still ahead) and then favours goals the vehicle is not driving like;
- one optimal trajectory per start state (the reference's dataset experiments use
  ``n_trajectories`` = 1);
- a goal is reached within ``goal_radius`` = 2 m (the reference's experiments); a goal
  already reached at the first observed position gets likelihood 0, as in the
  reference; a goal without a plan from either state gets likelihood 0 and a reason;
- a plan ends on the goal's exit lane (its last lane at a dead end), through any
  connection: goals at one exit road are merged by the goal generator, which keeps
  the lane path of the nearest of overlapping junction lanes;
- the start lane of a plan: A* starts from every car lane the state's pose fits and that
  can reach the goal's lane, at once, and keeps the fastest plan (a pose fits a lane within
  3 m and pi/4 of its heading when the point lies inside the lane's extent, not before its
  start or past its end, within half its width:
  :func:`~recognizer.baselines.igp2.observed.pose_lanes`). Where lanes overlap (at a
  roundabout exit split the ring's connector and the exit's; the connectors fanning out of
  a junction) the nearest lane is often the wrong one: from the ring connector the plan to
  the exit being taken loops the whole ring. A goal no fitted lane leads to (one reachable
  only through a neighbouring connector, or through a junction the vehicle has not reached
  on a lane it is not on) has no plan. The reference picks one lane by heading and
  distance. A plan depends only on that state and the goal's point and end lane (not on
  its lane path from the current lane), so it is cached under those;
- the posterior is computed in log space (softmax of beta * Delta + log prior), so it
  is exact where the reference's clip of L to [1e-305, 1e305] would tie goals; the
  reported ``likelihood`` is that clipped exp(beta * Delta) (0 without a plan);
- if every L * P is 0 the posterior is uniform over the goals and ``uniform_fallback``
  is set (the project's models' rule; the reference leaves all zeros); never NaN;
- timing of planned parts is recomputed after smoothing (the reference keeps the
  unsmoothed time steps, see the notes' timing caveat);
- not modelled: other vehicles (open-loop plans on an empty road, so GiveWay never
  waits, and the reference's rejection of a goal whose route a stopped vehicle blocks
  does not apply), stopping goals and the Stop macro action (dropped by the paper);
- optimal plans from the first state are cached per (``cache_key``, goal, first
  state), gap fills per (``cache_key``, gap), so repeated inferences on one target
  only plan from the current state.
"""

from __future__ import annotations

import math
import time
import weakref
from collections import OrderedDict
from collections.abc import Hashable, Sequence
from dataclasses import dataclass, field

import numpy as np

from recognizer.baselines.igp2.cost import cost_terms, dataset_weights, goal_index, resampled_difference, total_cost
from recognizer.baselines.igp2.observed import observed_trajectory, start_lanes
from recognizer.baselines.igp2.planner import NoPlan, Plan, Planner, Target, reaching_lanes
from recognizer.baselines.igp2.smoothing import A_MAX, smooth_velocity
from recognizer.baselines.igp2.trajectory import IGP2Error, ObservedTrajectory, Trajectory
from recognizer.goals import Goal
from recognizer.map import RoadMap

STAGES = ("goals", "planning", "smoothing", "likelihood")
REWARDS = ("resampled", "difference")
SWITCH_LENGTH = {"ind": 20.0, "round": 10.0, "opendd": 10.0, "default": 20.0}  # [m] target lane-change length
L_MIN, L_MAX = 1e-305, 1e305
CACHE_SIZE = 4096


@dataclass(frozen=True, eq=False)
class IGP2Result:
    """Result of :meth:`InversePlanner.infer` for one target; arrays are per goal, in input order.

    ``probability`` P(g|o); ``likelihood`` clip(exp(beta Delta)) (0 without a plan);
    ``log_likelihood`` beta Delta (-inf without a plan); ``prior`` the normalised priors;
    ``optimal_cost`` cost of the optimal plan from the first state and ``observed_cost``
    of the observed part + optimal plan from the current state (inf without a plan);
    ``optimal_terms`` / ``observed_terms`` the unweighted cost terms (None without a
    plan); ``difference_terms`` the unweighted resampled differences (reward
    'resampled'; else None); ``weights`` the cost weights; ``reward`` the scheme;
    ``actions`` the macro actions of the plan from the current state; ``reasons`` goal
    index -> why it has no plan; ``gap_fallbacks`` gaps bridged by interpolation; ``timing_ms`` per stage and ``total``.
    """

    goals: tuple[Goal, ...]
    probability: np.ndarray
    likelihood: np.ndarray
    log_likelihood: np.ndarray
    prior: np.ndarray
    optimal_cost: np.ndarray
    observed_cost: np.ndarray
    optimal_terms: tuple
    observed_terms: tuple
    difference_terms: tuple
    weights: dict
    reward: str
    actions: tuple
    reasons: dict
    uniform_fallback: bool
    gap_fallbacks: int
    timing_ms: dict
    optimal_trajectories: tuple = field(repr=False, default=())
    current_trajectories: tuple = field(repr=False, default=())

    def pairs(self) -> list[tuple[Goal, float]]:
        """(goal, probability) in input order."""
        return [(g, float(p)) for g, p in zip(self.goals, self.probability)]


def _check_priors(priors, n: int) -> np.ndarray:
    if priors is None:
        return np.full(n, 1.0 / max(n, 1))
    try:
        p = np.asarray(priors, dtype=float)
    except (TypeError, ValueError):
        raise IGP2Error(f"priors must be numbers, got {priors!r:.80}") from None
    if p.shape != (n,) or not np.all(np.isfinite(p)) or np.any(p < 0) or (n and p.sum() <= 0):
        raise IGP2Error(f"priors must be {n} finite numbers >= 0 with a positive sum, got {priors!r:.80}")
    return p / p.sum() if n else p


def _posterior(loglik: np.ndarray, prior: np.ndarray) -> tuple[np.ndarray, bool]:
    with np.errstate(divide="ignore"):
        w = loglik + np.log(prior)
    ok = np.isfinite(w)
    if not ok.any():
        return np.full(len(w), 1.0 / max(len(w), 1)), len(w) > 0
    e = np.where(ok, np.exp(np.where(ok, w, 0.0) - w[ok].max()), 0.0)
    return e / e.sum(), False


class InversePlanner:
    """IGP2's goal recognizer on one :class:`RoadMap`.

    Args:
        road_map: the map.  dataset: 'ind', 'round', 'opendd' (or 'default', every
            weight 1): selects the cost weights and the lane-change length.
        beta: likelihood temperature (1).  weights: per-term overrides of the weights.
        goal_radius: [m] (2).  max_expansions: A* pops per search (100).
        a_max: smoother acceleration limit [m/s^2] (5).  reward: 'resampled' or
            'difference' (see the module docstring).
    """

    def __init__(self, road_map: RoadMap, *, dataset: str = "ind", beta: float = 1.0, weights=None,
                 goal_radius: float = 2.0, max_expansions: int = 100, a_max: float = A_MAX,
                 reward: str = "resampled"):
        if not isinstance(road_map, RoadMap):
            raise IGP2Error(f"road_map must be a RoadMap, got {type(road_map).__name__}")
        self.weights = dataset_weights(dataset, weights)
        for name, v in (("beta", beta), ("goal_radius", goal_radius), ("a_max", a_max)):
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise IGP2Error(f"{name} must be a finite number > 0, got {v!r}")
        if reward not in REWARDS:
            raise IGP2Error(f"reward must be one of {REWARDS}, got {reward!r}")
        self.reward = reward
        if int(max_expansions) < 1:
            raise IGP2Error(f"max_expansions must be >= 1, got {max_expansions!r}")
        self.road_map, self.dataset, self.beta = road_map, dataset, float(beta)
        self.goal_radius, self.a_max = float(goal_radius), float(a_max)
        self.speed_limit = max((road_map.lane(i).speed for i in road_map.lane_ids if road_map.lane(i).allows_cars),
                               default=13.89)
        self.planner = Planner(road_map, switch_length=SWITCH_LENGTH[dataset], max_expansions=int(max_expansions))
        self._first_cache: OrderedDict = OrderedDict()
        self._gap_cache: OrderedDict = OrderedDict()
        self._lanes_memo: OrderedDict = OrderedDict()
        self._terms_memo: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

    # ------------------------------------------------------------------ planning
    def plan(self, state: tuple[float, float, float, float], goal: Goal,
             timing: dict | None = None) -> tuple[Trajectory | None, Plan | None, str]:
        """Smoothed optimal trajectory from ``state`` (x [m], y [m], heading [rad], speed [m/s])
        to ``goal``: (trajectory, plan, '') or (None, None, reason)."""
        timing = timing if timing is not None else {s: 0.0 for s in STAGES}
        rm = self.road_map
        t0 = time.perf_counter()
        target = Target((goal.x, goal.y), goal.exit_lane or goal.lane_path[-1], self.goal_radius)
        reach = reaching_lanes(rm, target.lane)
        lanes = [ln for ln in self._start_lanes(state) if ln in reach]
        timing["goals"] += time.perf_counter() - t0
        if not lanes:
            return None, None, "no lane at the state leads to the goal"
        t1 = time.perf_counter()
        try:
            plan = self.planner.plan(lanes, state[:2], state[3], target)
        except NoPlan as e:
            timing["planning"] += time.perf_counter() - t1
            return None, None, str(e)
        t2 = time.perf_counter()
        timing["planning"] += t2 - t1
        v = smooth_velocity(np.hypot(*np.diff(plan.xy, axis=0).T), plan.v_ref, state[3], a_max=self.a_max)
        traj = Trajectory.from_path(plan.xy, v)
        timing["smoothing"] += time.perf_counter() - t2
        return traj, plan, ""

    def _start_lanes(self, state) -> list[str]:
        key = tuple(state[:3])
        hit = self._lanes_memo.get(key)
        if hit is None:
            hit = self._lanes_memo[key] = start_lanes(self.road_map, *key)
            if len(self._lanes_memo) > 256:
                self._lanes_memo.popitem(last=False)
        return hit

    def _opt_terms(self, opt: Trajectory, goal: Goal, v_lim: float) -> tuple[int, dict]:
        """Goal index and cost terms of an optimal trajectory (memoised while it is cached)."""
        hit = self._terms_memo.get(opt)
        if hit is None or hit[0] != (goal.x, goal.y, v_lim):
            i = goal_index(opt.xy, goal.point, self.goal_radius)
            end = len(opt) - 1 if i is None else i
            hit = ((goal.x, goal.y, v_lim), end, cost_terms(opt, end, v_lim))
            self._terms_memo[opt] = hit
        return hit[1], hit[2]

    def _first_plan(self, key, state, first_time: float, goal: Goal, timing: dict):
        ck = None if key is None else (key, goal.x, goal.y, goal.exit_lane or goal.lane_path[-1], first_time, state)
        if ck is not None and ck in self._first_cache:
            self._first_cache.move_to_end(ck)
            return self._first_cache[ck]
        out = self.plan(state, goal, timing)
        if ck is not None:
            self._first_cache[ck] = out
            if len(self._first_cache) > CACHE_SIZE:
                self._first_cache.popitem(last=False)
        return out

    def clear_cache(self, cache_key: Hashable | None = None) -> None:
        """Forget cached plans (of one ``cache_key``, or all)."""
        for cache in (self._first_cache, self._gap_cache):
            for k in [k for k in cache if cache_key is None or k[0] == cache_key]:
                del cache[k]

    # ------------------------------------------------------------------ inference
    def infer(self, track: ObservedTrajectory, goals: Sequence[Goal], priors=None,
              cache_key: Hashable | None = None) -> IGP2Result:
        """Posterior over ``goals`` for the target seen as ``track``; ``priors`` per goal
        (uniform when None); ``cache_key`` (e.g. the target id) enables plan caching."""
        start = time.perf_counter()
        if not isinstance(track, ObservedTrajectory):
            raise IGP2Error(f"track must be an ObservedTrajectory, got {type(track).__name__}")
        goals = tuple(goals)
        for i, g in enumerate(goals):
            if not isinstance(g, Goal) or not g.lane_path:
                raise IGP2Error(f"goals[{i}] is not a Goal with a lane path: {g!r:.80}")
        prior = _check_priors(priors, len(goals))
        timing = {s: 0.0 for s in STAGES}
        gap_cache = _KeyedView(self._gap_cache, cache_key) if cache_key is not None else None
        observed, fallbacks = observed_trajectory(self.planner, track, self.goal_radius, self.a_max, timing, gap_cache)
        first, cur = track.state(track.first_visible), track.state(track.last_visible)
        first_key = (float(track.times[track.first_visible]),) + first
        rows = [self._one_goal(g, observed, first, first_key, cur, cache_key, timing) for g in goals]
        t0 = time.perf_counter()
        loglik = np.array([r["loglik"] for r in rows], dtype=float)
        prob, fallback = _posterior(loglik, prior)
        lik = np.where(np.isfinite(loglik), np.exp(np.clip(np.nan_to_num(loglik, neginf=-800.0), -700.0, 700.0)), 0.0)
        lik = np.where(lik > 0, np.clip(lik, L_MIN, L_MAX), 0.0)
        timing["likelihood"] += time.perf_counter() - t0
        timing_ms = {k: 1e3 * v for k, v in timing.items()}
        timing_ms["total"] = 1e3 * (time.perf_counter() - start)
        return IGP2Result(goals, prob, lik, loglik, prior, np.array([r["c_opt"] for r in rows], dtype=float),
                          np.array([r["c_obs"] for r in rows], dtype=float),
                          tuple(r["t_opt"] for r in rows), tuple(r["t_obs"] for r in rows),
                          tuple(r["t_diff"] for r in rows), dict(self.weights), self.reward,
                          tuple(r["actions"] for r in rows),
                          {i: r["reason"] for i, r in enumerate(rows) if r["reason"]}, bool(fallback), fallbacks,
                          timing_ms, tuple(r["opt"] for r in rows), tuple(r["cur"] for r in rows))

    def _one_goal(self, goal: Goal, observed: Trajectory, first, first_key, cur, cache_key, timing: dict) -> dict:
        observed_is_first = len(observed) == 1
        row = {"loglik": -math.inf, "c_opt": math.inf, "c_obs": math.inf, "t_opt": None, "t_obs": None, "t_diff": None,
               "actions": None, "reason": "", "opt": None, "cur": None}
        if math.hypot(first[0] - goal.x, first[1] - goal.y) <= self.goal_radius:
            row["reason"] = "goal already reached at the first observed position"
            return row
        opt, opt_plan, why = self._first_plan(cache_key, first, first_key[0], goal, timing)
        if opt is None:
            row["reason"] = f"no plan from the first observed state: {why}"
            return row
        t0 = time.perf_counter()
        hit = goal_index(observed.xy, goal.point, self.goal_radius)
        timing["likelihood"] += time.perf_counter() - t0
        if hit is None and observed_is_first:
            current, row["actions"] = opt, opt_plan.actions  # one sample seen: the current state is the first
        elif hit is None:
            traj, plan, why = self.plan(cur, goal, timing)
            if traj is None:
                row["reason"] = f"no plan from the current state: {why}"
                return row
            current = observed.then(traj)
            row["actions"] = plan.actions
        else:
            current = observed
            row["actions"] = ()
        t0 = time.perf_counter()
        v_lim = self.speed_limit
        e_opt, t_opt = self._opt_terms(opt, goal, v_lim)
        i_cur = goal_index(current.xy, goal.point, self.goal_radius)
        e_cur = len(current) - 1 if i_cur is None else i_cur
        t_cur = cost_terms(current, e_cur, v_lim)
        c_opt, c_cur = total_cost(t_opt, self.weights), total_cost(t_cur, self.weights)
        if self.reward == "resampled":
            d = resampled_difference(opt, e_opt, current, e_cur, v_lim)
            row["t_diff"] = d
            delta = -total_cost(d, self.weights)
        else:
            delta = c_opt - c_cur
        row.update(loglik=self.beta * delta, c_opt=c_opt, c_obs=c_cur, t_opt=t_opt, t_obs=t_cur,
                   opt=opt, cur=current)
        timing["likelihood"] += time.perf_counter() - t0
        return row


class _KeyedView:
    """A dict view of ``cache`` whose keys are prefixed with ``prefix`` (bounded LRU)."""

    def __init__(self, cache: OrderedDict, prefix):
        self.cache, self.prefix = cache, prefix

    def get(self, key):
        k = (self.prefix,) + key
        if k in self.cache:
            self.cache.move_to_end(k)
            return self.cache[k]
        return None

    def __setitem__(self, key, value):
        self.cache[(self.prefix,) + key] = value
        if len(self.cache) > CACHE_SIZE:
            self.cache.popitem(last=False)


__all__ = ["InversePlanner", "IGP2Result", "STAGES"]
