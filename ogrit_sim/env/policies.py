"""Ego policies for :class:`ogrit_sim.env.environment.GoalRecognitionEnv`: when to go through the junction.

Every policy drives the same way and uses the same **yield rule**; policies differ only in
**which vehicles, on which paths, they account for** (:meth:`Policy.claims`). A claim is a
vehicle (or a phantom) with a path through the ego's junction that conflicts with the ego's
(SUMO's foe matrix) and its distance to the conflict point along that path
(:meth:`ogrit_sim.env.scene.JunctionGeometry.to_conflict`).

**The yield rule.** For each claim, the ego's own times to enter and to clear the two paths'
conflict area (:func:`ogrit_sim.env.scene.conflict_area`: its front at the area, its rear
``CLEAR_MARGIN`` beyond its end) come from its go profile
(:func:`go_profile`: what the policy would do if it went, from its current speed); the claimed
vehicle's from its distance at its current speed (a standing vehicle that has right of way over
the ego is assumed to start at ``START_ACCEL``; one that must yield to the ego is assumed to wait).
The ego yields when the two occupations of the conflict point come closer than ``GAP_BEFORE``
(the vehicle clears it before the ego arrives) or ``GAP_AFTER`` (it arrives after the ego has
cleared). Yielding means following the braking curve ``v = sqrt(2 * COMFORT_DECEL * (d -
STOP_MARGIN))`` to the stop line ``d`` [m] ahead (on or above the curve: the constant deceleration
that stops at the line, at most ``HARD_DECEL``; when it can no longer stop there, it stops before
the conflict point if it still can, :meth:`Policy.stop_point`; an ego that waits only for
phantom vehicles creeps ``CREEP_PAST`` past its line (never closer than ``CONFLICT_STOP_MARGIN`` to
their conflict point), to see, as drivers do); going means speeding up to the speed limit,
slowing in time to the junction path's limit, and following the vehicle ahead with the
Intelligent Driver Model's interaction term (:func:`follow_leader`).

=====================  ==================================================================
``blind``              nothing: never yields
``naive``              visible vehicles, each assumed to go straight (its generated goal with
                       the smallest heading change)
``cautious``           visible vehicles on every path of their generated goals, and a
                       *phantom* vehicle at the speed limit at the nearest point of every lane
                       leading into a conflicting path where an unseen vehicle may be
                       (:class:`PhantomTracker`): the slow, safe bound
``recognizer:MODEL@T`` visible vehicles whose recognizer posterior of conflicting goals (the
                       summed probability of the goals whose paths conflict) exceeds ``T``
                       (default ``DEFAULT_THRESHOLD``), on those goals' paths; a visible vehicle
                       without a posterior as ``cautious`` counts it (phantoms aside)
``oracle_visible``     visible vehicles on their true paths (their SUMO routes): the fair upper
                       bound of a recognizer, which sees what the ego sees
``oracle``             every vehicle, hidden ones included, on its true path
=====================  ==================================================================

>>> [parse_policy(p).name for p in ("cautious", "recognizer:ogrit@0.2", "recognizer:ogrit", "oracle_visible")]
['cautious', 'recognizer:ogrit@0.2', 'recognizer:ogrit@0.4', 'oracle_visible']
"""

from __future__ import annotations

import math
import re
from abc import ABC, abstractmethod

import numpy as np

from recognizer.errors import OgritSimError

from ogrit_sim.env.phantoms import PHANTOM_LENGTH, PHANTOM_MIN_SPEED, PhantomTracker  # noqa: F401
from ogrit_sim.env.scene import Claim, Scene, Target

COMFORT_DECEL = 3.0  # [m/s^2] of the braking curve to the stop line
STOP_MARGIN = 1.0  # [m] stop this far before the end of the approach lane
HARD_DECEL = 8.0  # [m/s^2] the hardest the ego can brake (the action space's bound)
TAU = 0.5  # [s] speed-tracking time constant
JUNCTION_DECEL = 2.0  # [m/s^2] of the curve slowing down to the junction path's speed limit
JUNCTION_SPEED_SHARE = 0.9  # [-] share of that limit the ego drives at through the junction
MAX_ACCEL = 2.0  # [m/s^2]
IDM_GAP, IDM_HEADWAY = 2.0, 1.2  # [m] standstill gap, [s] time headway of the leader following
GAP_BEFORE = 1.0  # [s] a vehicle must have cleared the conflict point this long before the ego reaches it
GAP_AFTER = 1.5  # [s] ... or reach it no sooner than this after the ego has cleared it
CLEAR_MARGIN = 1.0  # [m] the ego has cleared a conflict point when its rear is this far beyond it
CONFLICT_STOP_MARGIN = 1.0  # [m] past its stop line the ego stops this far before a conflict area
CREEP_FROM = 5.0  # [m] this close to its stop line, an ego that waits only for phantoms creeps on to see
CREEP_PAST = 0.0  # [m] ... its front at most this far past the line: up to it (inside, followers on other
# junction lanes do not see it in SUMO and run into it)
START_ACCEL = 2.0  # [m/s^2] a claimed vehicle is assumed to be able to speed up at this
SLOW_DECEL = 2.0  # [m/s^2] ... and to slow down at this to its junction path's speed limit
STANDING = 0.5  # [m/s] slower than this, a vehicle is standing
PROFILE_STEP = 0.1  # [s] of the go profile's integration
PROFILE_HORIZON = 30.0  # [s] the go profile's length
DEFAULT_THRESHOLD = 0.4  # [-] summed probability of conflicting goals above which the recognizer policy yields
POLICY_NAMES = ("blind", "naive", "cautious", "recognizer:MODEL@T", "oracle_visible", "oracle")
MAX_POLICY_CHARS = 120  # a policy string names an episode folder
_MODEL_NAME = re.compile(r"[A-Za-z0-9_.\-/]+")


class PolicyError(OgritSimError, ValueError):
    """An unknown policy name or a bad threshold."""


def follow_leader(v: float, gap: float, v_lead: float) -> float:
    """The Intelligent Driver Model's interaction term [m/s^2] behind a leader ``gap`` [m] ahead
    (no free-road term: the speed tracking does that), braking comfortably (``COMFORT_DECEL``).

    >>> follow_leader(10.0, float("inf"), 0.0), round(follow_leader(10.0, 20.0, 0.0), 2)
    (2.0, -3.92)
    """
    if not math.isfinite(gap):
        return MAX_ACCEL
    s_star = IDM_GAP + max(0.0, v * IDM_HEADWAY + v * (v - v_lead) / (2 * math.sqrt(MAX_ACCEL * COMFORT_DECEL)))
    return MAX_ACCEL * (1.0 - (s_star / max(gap, 0.1)) ** 2)


def go_speed(d: float, speed_limit: float, junction_speed: float, has_junction: bool) -> float:
    """[m/s] the going ego aims at ``d`` [m] before its stop line (``d <= 0``: inside the junction)."""
    if not has_junction or not math.isfinite(d):
        return speed_limit
    v_j = JUNCTION_SPEED_SHARE * junction_speed
    return min(speed_limit, math.sqrt(v_j * v_j + 2 * JUNCTION_DECEL * max(d, 0.0)))


def go_profile(v0: float, stop_distance: float, speed_limit: float, junction_speed: float,
               reach: float) -> tuple[np.ndarray, np.ndarray]:
    """(times [s], distances [m]) of the ego going from speed ``v0`` [m/s] ``stop_distance`` [m]
    before its stop line (0: inside), as :meth:`Policy.act` drives when it goes (no leader),
    until it has covered ``reach`` [m] or ``PROFILE_HORIZON`` [s]."""
    ts, ss = [0.0], [0.0]
    v, s, t = max(v0, 0.0), 0.0, 0.0
    while s < reach and t < PROFILE_HORIZON:
        target = go_speed(stop_distance - s, speed_limit, junction_speed, True)
        a = min(max((target - v) / TAU, -HARD_DECEL), MAX_ACCEL)
        v_new = max(v + a * PROFILE_STEP, 0.0)
        s += 0.5 * (v + v_new) * PROFILE_STEP
        v, t = v_new, t + PROFILE_STEP
        ts.append(t)
        ss.append(s)
    return np.asarray(ts), np.asarray(ss)


def go_times(profile: tuple[np.ndarray, np.ndarray], distances) -> np.ndarray:
    """Times [s] at which the go ``profile`` reaches each distance [m] (``inf`` beyond it)."""
    t, s = profile
    d = np.asarray(distances, float)
    return np.where(d <= s[-1], np.interp(d, s, t), np.inf)


def claim_on(scene: Scene, t: Target, lane_path: tuple[str, ...]) -> Claim | None:
    """The claim of target ``t`` driving along ``lane_path`` (None: the path does not conflict)."""
    if not lane_path or not scene.ego_via:
        return None
    geo = scene.geometry
    s = t.s if lane_path[0] == t.lane else scene.road_map.project(lane_path[0], (t.x, t.y))[0] + t.length / 2
    hit = geo.to_conflict(lane_path, s, scene.ego_via, scene.junction)
    if hit is None:
        return None
    d, via = hit
    m = scene.road_map
    return Claim(t.id, via, d, t.speed, t.length, m.must_yield(scene.ego_via[0], via[0]),
                 v_max=max(t.speed, m.lane(t.lane).speed), v_path=min(m.lane(v).speed for v in via))


def late_arrival(d_line: float, beyond: float, v0: float, v_path: float) -> float:
    """[s] to cover ``d_line`` [m] to the stop line and ``beyond`` [m] past it keeping speed ``v0``
    [m/s] but slowing at ``SLOW_DECEL`` to ``v_path`` [m/s] by the line (the junction path's limit).

    >>> late_arrival(20.0, 10.0, 10.0, 10.0), round(late_arrival(30.0, 10.0, 12.0, 6.0), 2)
    (3.0, 4.92)
    """
    if v0 <= 0.0:
        return math.inf
    if v0 <= v_path or d_line <= 0.0:
        return (max(d_line, 0.0) + beyond) / v0 if v0 <= v_path else (d_line + beyond) / max(min(v0, v_path), 0.5)
    x_dec = (v0 * v0 - v_path * v_path) / (2 * SLOW_DECEL)
    if x_dec >= d_line:  # too close to slow down comfortably: the mean of the two speeds to the line
        return d_line / (0.5 * (v0 + v_path)) + beyond / v_path
    return (d_line - x_dec) / v0 + (v0 - v_path) / SLOW_DECEL + beyond / v_path


def arrival(d: float, v0: float, a: float, v_max: float) -> float:
    """[s] to cover ``d`` [m] from speed ``v0`` [m/s] speeding up at ``a`` [m/s^2] to ``v_max`` [m/s].

    >>> arrival(10.0, 10.0, 2.0, 10.0), round(arrival(9.0, 0.0, 2.0, 10.0), 3)
    (1.0, 3.0)
    """
    if d <= 0.0:
        return 0.0
    if v0 >= v_max or a <= 0.0:
        return d / v0 if v0 > 0 else math.inf
    t1 = (v_max - v0) / a
    d1 = 0.5 * (v0 + v_max) * t1
    if d1 >= d:
        return (-v0 + math.sqrt(v0 * v0 + 2 * a * d)) / a
    return t1 + (d - d1) / v_max


def goal_paths(scene: Scene, t: Target) -> list[tuple[float, tuple[str, ...]]]:
    """(heading change [rad], lane path) of every goal generated for ``t`` (cached on the scene)."""
    from recognizer.goals import generate_goals
    from recognizer.map import MapError

    cache = scene.__dict__.setdefault("_goal_paths", {})
    hit = cache.get(t.id)
    if hit is None:
        try:
            goals = generate_goals(scene.road_map, t.x, t.y, t.heading, scenario=scene.scenario)
        except MapError:
            goals = []
        hit = cache[t.id] = [(abs(g.heading_change), g.lane_path) for g in goals]
    return hit


class Policy(ABC):
    """Junction gap acceptance with the one yield rule; subclasses say which claims count."""

    name = "policy"
    privileged = False  # needs the scene with hidden vehicles and true paths
    model: str | None = None  # the recognizer model it needs, if any

    def reset(self) -> None:
        """Forget the last episode (a policy with memory overrides it)."""

    @abstractmethod
    def claims(self, scene: Scene) -> list[Claim]:
        """The vehicles (and phantoms) the ego accounts for, on the paths it assumes for them."""

    def deciding(self, scene: Scene) -> bool:
        """The ego still has to decide: before its junction, able to stop before the line."""
        d, v = scene.stop_distance, scene.ego_speed
        return bool(scene.ego_via) and not scene.cleared and math.isfinite(d) and d > 0.0 \
            and v * v / (2 * HARD_DECEL) <= d

    def stop_point(self, scene: Scene) -> float | None:
        """Where the ego stops [m ahead], or None when it goes: the yield rule (module docstring)
        over :meth:`claims`. It stops at its stop line when it can; past the point where it can, it
        stops as soon as it comfortably can, ``CONFLICT_STOP_MARGIN`` before the nearest conflict area
        it has not entered of a vehicle it accounts for (not a phantom), or nearer when it is closer than
        that (a standing ego stays), if it can still stop before the area (braking at most
        ``HARD_DECEL``), else it goes on."""
        if not scene.ego_via or scene.cleared or not math.isfinite(scene.stop_distance):
            return None
        claims = [c for c in self.claims(scene) if conflicting_in_time(scene, c)]
        if not claims:
            return None
        brake = scene.ego_speed ** 2 / (2 * HARD_DECEL)
        geo = scene.geometry
        d_c = min(scene.ego_to(geo.conflict_point(scene.ego_via, c.via)[0]) for c in claims) - CONFLICT_STOP_MARGIN
        if all(c.phantom for c in claims) and scene.stop_distance < CREEP_FROM:  # only assumed vehicles: edge
            d_c = min(d_c, scene.stop_distance + CREEP_PAST + STOP_MARGIN)  # forward to see, as drivers do
            return d_c if brake <= d_c else None
        if scene.stop_distance > 0.0 and brake <= scene.stop_distance:
            return scene.stop_distance
        # past the line it stops only for vehicles it sees, before the conflict areas it has not entered
        # (one its front is in already it clears: stopping there would block the other's path)
        ahead = [d for c in claims if not c.phantom
                 and (d := scene.ego_to(geo.conflict_point(scene.ego_via, c.via)[0])) > 0.0]
        nearest = min(ahead, default=None)
        if nearest is None or brake > nearest:
            return None  # nothing ahead to stop for, or it can no longer stop before the area: it goes on
        soon = scene.ego_speed ** 2 / (2 * COMFORT_DECEL) + STOP_MARGIN  # no farther into the junction than need be
        return max(min(nearest - CONFLICT_STOP_MARGIN, max(soon, STOP_MARGIN)), 0.0)

    def yields(self, scene: Scene) -> bool:
        """Whether the ego stops for something at ``scene`` (:meth:`stop_point`)."""
        return self.stop_point(scene) is not None

    def act(self, scene: Scene) -> np.ndarray:
        """Acceleration (1,) [m/s^2] for the ego at ``scene``."""
        return np.array([self.acceleration(scene, self.stop_point(scene))], np.float32)

    @staticmethod
    def acceleration(scene: Scene, stop_at: float | None) -> float:
        """[m/s^2] of the go behaviour (``stop_at`` None) or of stopping ``stop_at`` [m] ahead."""
        v, d = scene.ego_speed, scene.stop_distance
        v_go = go_speed(d, scene.speed_limit, scene.junction_speed, bool(scene.ego_via))
        go = float(np.clip(min((v_go - v) / TAU, follow_leader(v, scene.leader_gap, scene.leader_speed)),
                           -HARD_DECEL, MAX_ACCEL))
        if stop_at is None:
            return go
        room = max(stop_at - STOP_MARGIN, 0.0)
        v_curve = math.sqrt(2 * COMFORT_DECEL * room)
        if room < STOP_MARGIN / 2:  # at the point: stand still
            a = -min(v / TAU, COMFORT_DECEL) if v < 1.0 else -HARD_DECEL
        elif v >= v_curve:  # on or above the braking curve: the constant deceleration that stops there
            a = -v * v / (2 * room)
        else:  # below it: creep up to it
            a = min(go, (v_curve - v) / TAU)
        return float(np.clip(a, -HARD_DECEL, MAX_ACCEL))


def ego_profile(scene: Scene) -> tuple[np.ndarray, np.ndarray]:
    """The ego's go profile at ``scene`` (cached on it), long enough to clear its junction path."""
    hit = scene.__dict__.get("_profile")
    if hit is None:
        via_len = sum(scene.road_map.lane(v).length for v in scene.ego_via)
        reach = scene.ego_to(via_len) + scene.ego_length + CLEAR_MARGIN + 5.0
        hit = scene.__dict__["_profile"] = go_profile(scene.ego_speed, scene.stop_distance, scene.speed_limit,
                                                      scene.junction_speed, reach)
    return hit


def conflicting_in_time(scene: Scene, c: Claim) -> bool:
    """The yield rule for one claim (module docstring)."""
    s_e, s_e_out, s_t, s_t_out = scene.geometry.conflict_area(scene.ego_via, c.via)
    d_e = scene.ego_to(s_e)
    d_e_out = scene.ego_to(s_e_out) + scene.ego_length + CLEAR_MARGIN
    if d_e_out <= 0.0:
        return False  # the ego is past this conflict area
    t_e_in, t_e_out = go_times(ego_profile(scene), [max(d_e, 0.0), d_e_out])
    rear = c.distance + (s_t_out - s_t) + c.length + CLEAR_MARGIN
    if rear <= 0.0:
        return False  # it has passed the area
    if c.speed < STANDING and not c.priority:
        return False  # it waits for the ego
    t_in = arrival(c.distance, c.speed, START_ACCEL, c.v_max)
    if c.speed < STANDING:
        t_out = arrival(rear, c.speed, START_ACCEL, min(c.v_max, c.v_path))
    else:
        t_out = late_arrival(c.distance - s_t, rear - (c.distance - s_t), c.speed, c.v_path)
    return bool(t_in < t_e_out + GAP_AFTER and t_out + GAP_BEFORE > t_e_in)


def _visible(scene: Scene) -> list[Target]:
    return [t for t in scene.targets if t.visible]


class Blind(Policy):
    name = "blind"

    def claims(self, scene: Scene) -> list[Claim]:
        return []


class Naive(Policy):
    name = "naive"

    def claims(self, scene: Scene) -> list[Claim]:
        out = []
        for t in _visible(scene):
            paths = goal_paths(scene, t)
            if paths:
                c = claim_on(scene, t, min(paths, key=lambda hp: hp[0])[1])
                if c is not None:
                    out.append(c)
        return out


def all_goal_claims(scene: Scene, t: Target) -> list[Claim]:
    """Claims of ``t`` on the path of every goal generated for it."""
    return [c for _, p in goal_paths(scene, t) if (c := claim_on(scene, t, p)) is not None]


class Cautious(Policy):
    name = "cautious"

    def __init__(self) -> None:
        self.phantoms = PhantomTracker()

    def reset(self) -> None:
        self.phantoms.reset()

    def claims(self, scene: Scene) -> list[Claim]:
        cache = scene.__dict__.setdefault("_phantoms", {})
        if id(self) not in cache:  # the tracker advances once per scene
            cache[id(self)] = self.phantoms.update(scene)
        return [c for t in _visible(scene) for c in all_goal_claims(scene, t)] + cache[id(self)]


class RecognizerPolicy(Policy):
    """Counts a visible target when P(its goal's path conflicts) > ``threshold`` (module docstring)."""

    def __init__(self, model: str, threshold: float = DEFAULT_THRESHOLD) -> None:
        if not (isinstance(threshold, (int, float)) and math.isfinite(threshold) and 0.0 <= threshold < 1.0):
            raise PolicyError(f"recognizer threshold must be a number in [0, 1), got {threshold!r}")
        self.model, self.threshold = model, float(threshold)
        self.name = f"recognizer:{model}@{threshold:g}"

    def target_claims(self, scene: Scene, t: Target) -> list[Claim]:
        if t.goals is None:
            return all_goal_claims(scene, t)
        claims, p = [], 0.0
        for g, pg in t.goals:
            c = claim_on(scene, t, g.lane_path)
            if c is not None:
                claims.append(c)
                p += pg
        return claims if p > self.threshold else []

    def claims(self, scene: Scene) -> list[Claim]:
        return [c for t in _visible(scene) for c in self.target_claims(scene, t)]


class OracleVisible(Policy):
    name = "oracle_visible"
    privileged = True

    def claims(self, scene: Scene) -> list[Claim]:
        return [c for t in _visible(scene) if t.true_path and (c := claim_on(scene, t, t.true_path)) is not None]


class Oracle(Policy):
    name = "oracle"
    privileged = True

    def claims(self, scene: Scene) -> list[Claim]:
        return [c for t in scene.targets if t.true_path and (c := claim_on(scene, t, t.true_path)) is not None]


SIMPLE = {"blind": Blind, "naive": Naive, "cautious": Cautious, "oracle_visible": OracleVisible, "oracle": Oracle}


def parse_policy(spec: str) -> Policy:
    """A policy from its name: ``blind``, ``naive``, ``cautious``, ``oracle_visible``, ``oracle`` or
    ``recognizer:MODEL[@THRESHOLD]`` (MODEL: a registered model or a model JSON file, at most
    ``MAX_POLICY_CHARS`` characters in all; THRESHOLD in [0, 1))."""
    if not isinstance(spec, str) or not spec.strip():
        raise PolicyError(f"empty policy name (known: {', '.join(POLICY_NAMES)})")
    spec = spec.strip()
    if len(spec) > MAX_POLICY_CHARS:
        raise PolicyError(f"policy {spec[:40]!r}...: longer than {MAX_POLICY_CHARS} characters")
    if spec in SIMPLE:
        return SIMPLE[spec]()
    if spec.startswith("recognizer:"):
        model, at, thr = spec[len("recognizer:"):].partition("@")
        if not model:
            raise PolicyError(f"policy {spec!r}: name the model, e.g. recognizer:ogrit@0.4")
        if not _MODEL_NAME.fullmatch(model):
            raise PolicyError(f"policy {spec!r}: model {model!r} may hold only letters, digits and _ . - /")
        if at and not thr:
            raise PolicyError(f"policy {spec!r}: give the threshold after '@', e.g. recognizer:{model}@0.4")
        try:
            threshold = float(thr) if thr else DEFAULT_THRESHOLD
        except ValueError:
            raise PolicyError(f"policy {spec!r}: threshold {thr!r} is not a number") from None
        return RecognizerPolicy(model, threshold)
    raise PolicyError(f"unknown policy {spec!r} (known: {', '.join(POLICY_NAMES)})")


__all__ = ["Policy", "Blind", "Naive", "Cautious", "RecognizerPolicy", "OracleVisible", "Oracle", "Claim",
           "parse_policy", "PolicyError", "DEFAULT_THRESHOLD", "POLICY_NAMES", "go_profile", "go_times",
           "claim_on", "conflicting_in_time", "PhantomTracker", "follow_leader"]
