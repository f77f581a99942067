"""Ego policies for :class:`ogrit_sim.env.environment.GoalRecognitionEnv`: when to go through the junction.

Every policy drives the same way and differs only in **which vehicles it yields to**
(:meth:`Policy.conflicting`). Before its junction the ego yields when a vehicle it
counts as conflicting is inside the junction or will reach it within ``GAP`` seconds
(distance to its stop line over its speed); yielding means following the braking
curve ``v = sqrt(2 * COMFORT_DECEL * (d - STOP_MARGIN))`` to the stop line ``d`` [m]
ahead (on or above the curve: the constant deceleration that stops at the line, at
most ``HARD_DECEL``);
going means speeding up to the speed limit, slowing in time to the junction path's
limit, and following the vehicle ahead with the Intelligent Driver Model's interaction
term (:func:`follow_leader`). Once the ego cannot stop before the junction even at ``HARD_DECEL``, or is
inside it, it goes. A vehicle
"conflicts" when its path through the junction crosses or merges with the ego's
(:class:`ogrit_sim.env.scene.JunctionGeometry`).

=====================  ==================================================================
``cautious``           every visible vehicle with *some* goal (of those generated for it)
                       whose path conflicts
``naive``              visible vehicles only, each assumed to go straight (its goal with
                       the smallest heading change)
``recognizer:MODEL``   visible vehicles whose recognizer posterior of conflicting goals
                       (the summed probability of the goals whose paths conflict) exceeds
                       a threshold: ``recognizer:MODEL@0.4`` (default ``DEFAULT_THRESHOLD``)
``oracle``             every vehicle, hidden ones included, by its true next junction
                       connection (its SUMO route)
=====================  ==================================================================

>>> [parse_policy(p).name for p in ("cautious", "recognizer:ogrit@0.2", "recognizer:ogrit")]
['cautious', 'recognizer:ogrit@0.2', 'recognizer:ogrit@0.4']
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod

import numpy as np

from ogrit_sim.env.environment import EGO_COMFORT_DECEL
from ogrit_sim.env.scene import Scene, Target

GAP = 5.0  # [s] a conflicting vehicle closer in time to the junction than this is yielded to
COMFORT_DECEL = EGO_COMFORT_DECEL  # [m/s^2] of the braking curve to the stop line
STOP_MARGIN = 1.0  # [m] stop this far before the end of the approach lane
HARD_DECEL = 8.0  # [m/s^2] the hardest the ego can brake (the action space's bound)
TAU = 0.5  # [s] speed-tracking time constant
JUNCTION_DECEL = 2.0  # [m/s^2] of the curve slowing down to the junction path's speed limit
JUNCTION_SPEED_SHARE = 0.9  # [-] share of that limit the ego drives at through the junction
MAX_ACCEL = 2.0  # [m/s^2]
DEFAULT_THRESHOLD = 0.4  # [-] summed probability of conflicting goals above which the recognizer policy yields
POLICY_KINDS = ("cautious", "naive", "recognizer", "oracle")


IDM_GAP, IDM_HEADWAY = 2.0, 1.2  # [m] standstill gap, [s] time headway of the leader following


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


class PolicyError(ValueError):
    """An unknown policy name or a bad threshold."""


class Policy(ABC):
    """Junction gap acceptance; subclasses say which targets count as conflicting."""

    name = "policy"
    privileged = False  # needs the scene with hidden vehicles and true routes
    model: str | None = None  # the recognizer model it needs, if any

    @abstractmethod
    def conflicting(self, scene: Scene) -> list[Target]:
        """The targets the ego treats as conflicting with its path."""

    def yields_to(self, scene: Scene) -> list[Target]:
        """Conflicting targets inside the junction or reaching it within ``GAP``."""
        return [t for t in self.conflicting(scene) if t.time_to_junction < GAP]

    def act(self, scene: Scene) -> np.ndarray:
        """Acceleration (1,) [m/s^2] for the ego at ``scene``."""
        v, d = scene.ego_speed, scene.stop_distance
        v_go = scene.speed_limit
        if scene.ego_via and math.isfinite(d):  # slow down to the junction's speed limit in time
            v_j = JUNCTION_SPEED_SHARE * scene.junction_speed
            v_go = min(v_go, math.sqrt(v_j ** 2 + 2 * JUNCTION_DECEL * max(d, 0.0)))
        go = float(np.clip(min((v_go - v) / TAU, follow_leader(v, scene.leader_gap, scene.leader_speed)),
                           -HARD_DECEL, MAX_ACCEL))
        committed = d <= 0.0 or v * v / (2 * HARD_DECEL) > d
        if scene.cleared or not scene.ego_via or not math.isfinite(d) or committed or not self.yields_to(scene):
            return np.array([go], np.float32)
        room = max(d - STOP_MARGIN, 0.0)
        v_curve = math.sqrt(2 * COMFORT_DECEL * room)
        if room < STOP_MARGIN / 2:  # at the line: stand still
            a = -min(v / TAU, COMFORT_DECEL)
        elif v >= v_curve:  # on or above the braking curve: the constant deceleration that stops at the line
            a = -v * v / (2 * room)
        else:  # below it: creep up to it
            a = min(go, (v_curve - v) / TAU)
        return np.array([float(np.clip(a, -HARD_DECEL, MAX_ACCEL))], np.float32)


def _goal_paths(scene: Scene, t: Target) -> list[tuple[str, ...]]:
    """Junction paths of the goals generated for ``t`` (all of them, not only scenario goals)."""
    from recognizer.goals import generate_goals
    from recognizer.map import MapError

    try:
        goals = generate_goals(scene.road_map, t.x, t.y, t.heading, scenario=scene.scenario)
    except MapError:
        return []
    return [g.junction_lanes for g in goals]


class Cautious(Policy):
    name = "cautious"

    def conflicting(self, scene: Scene) -> list[Target]:
        geo = scene.geometry
        return [t for t in scene.targets if t.visible and math.isfinite(t.time_to_junction)
                and any(geo.conflicts(scene.ego_via, p) for p in _goal_paths(scene, t))]


class Naive(Policy):
    name = "naive"

    def conflicting(self, scene: Scene) -> list[Target]:
        from recognizer.goals import generate_goals
        from recognizer.map import MapError

        out = []
        for t in scene.targets:
            if not (t.visible and math.isfinite(t.time_to_junction)):
                continue
            try:
                goals = generate_goals(scene.road_map, t.x, t.y, t.heading, scenario=scene.scenario)
            except MapError:
                continue
            if goals:
                straight = min(goals, key=lambda g: abs(g.heading_change))
                if scene.geometry.conflicts(scene.ego_via, straight.junction_lanes):
                    out.append(t)
        return out


class RecognizerPolicy(Policy):
    """Yields to a visible target when P(its goal's path conflicts) > ``threshold``.

    A visible target without a posterior (the recognizer skipped it: no goal ahead, off
    the map) is treated as the cautious policy would treat it.
    """

    def __init__(self, model: str, threshold: float = DEFAULT_THRESHOLD) -> None:
        if not 0.0 <= threshold < 1.0:
            raise PolicyError(f"recognizer threshold must be in [0, 1), got {threshold!r}")
        self.model, self.threshold = model, float(threshold)
        self.name = f"recognizer:{model}@{threshold:g}"

    def conflict_probability(self, scene: Scene, t: Target) -> float:
        if t.goals is None:
            paths = _goal_paths(scene, t)
            return 1.0 if any(scene.geometry.conflicts(scene.ego_via, p) for p in paths) else 0.0
        return float(sum(p for g, p in t.goals if scene.geometry.conflicts(scene.ego_via, g.junction_lanes)))

    def conflicting(self, scene: Scene) -> list[Target]:
        return [t for t in scene.targets if t.visible and math.isfinite(t.time_to_junction)
                and self.conflict_probability(scene, t) > self.threshold]


class Oracle(Policy):
    name = "oracle"
    privileged = True

    def conflicting(self, scene: Scene) -> list[Target]:
        return [t for t in scene.targets if t.true_via and math.isfinite(t.time_to_junction)
                and scene.geometry.conflicts(scene.ego_via, t.true_via)]


def parse_policy(spec: str) -> Policy:
    """A policy from its name: ``cautious``, ``naive``, ``oracle``, ``recognizer:MODEL[@THRESHOLD]``."""
    simple = {"cautious": Cautious, "naive": Naive, "oracle": Oracle}
    if spec in simple:
        return simple[spec]()
    if spec.startswith("recognizer:"):
        model, _, thr = spec[len("recognizer:"):].partition("@")
        if not model:
            raise PolicyError(f"policy {spec!r}: name the model, e.g. recognizer:ogrit@0.4")
        try:
            threshold = float(thr) if thr else DEFAULT_THRESHOLD
        except ValueError:
            raise PolicyError(f"policy {spec!r}: threshold {thr!r} is not a number") from None
        return RecognizerPolicy(model, threshold)
    raise PolicyError(f"unknown policy {spec!r} (cautious, naive, oracle, recognizer:MODEL[@THRESHOLD])")


__all__ = ["Policy", "Cautious", "Naive", "RecognizerPolicy", "Oracle", "parse_policy", "PolicyError",
           "DEFAULT_THRESHOLD", "GAP"]
