"""A closed-loop episode into a :class:`~ogrit_sim.viewer.trace.Trace`: the environment's own view.

:func:`record_episode` runs one episode of a :class:`ogrit_sim.env.GoalRecognitionEnv` with a policy
from ``reset(seed=seed)`` and keeps, at every decision: the frame, the ego's occluded region and
hidden vehicles *as the environment computed them* (its occlusion level), the posteriors of the
environment's recognizer (the policy's, for ``recognizer:`` policies), and the decision: the
acceleration the policy chose, whether it yields and why (:func:`decision_reason`). At the end it
keeps the episode's record (``info["episode"]`` where the environment gives one) and its SSM
encounters (SUMO's device on the ego: TTC, PET, DRAC per foe) for the page's charts.

This module is a thin adapter over the environment's public state (``env.scene()``, the frame, the
view and the posteriors of the last step); the episode files of ``experiment closed-loop`` name
what to run again (:mod:`ogrit_sim.commands.episode`).
"""

from __future__ import annotations

import math
from typing import Any, Callable

import numpy as np

from ogrit_sim.viewer.trace import Trace

EGO = "ego"
SSM_THRESHOLDS = {"ttc": 1.5, "pet": 1.0}  # [s] below which an encounter is unsafe (ogrit_sim.env.safety)


_UNSET = object()


def decision_reason(policy, scene, stop=_UNSET) -> tuple[str, str]:
    """(``"yield"`` | ``"go"``, why) of ``policy`` at ``scene``: the vehicles it yields to, or why it goes;
    ``stop`` is the policy's ``stop_point(scene)`` when the caller has it already."""
    if getattr(scene, "cleared", False):
        return "go", "past its junction"
    if not getattr(scene, "ego_via", ()):
        return "go", "no junction ahead on its route"
    d, v = float(scene.stop_distance), float(scene.ego_speed)
    if not math.isfinite(d):
        return "go", "no stop line ahead"
    if hasattr(policy, "stop_point"):  # the yield rule over claims (issue-21 policies)
        stop = policy.stop_point(scene) if stop is _UNSET else stop
        claims = [c for c in policy.claims(scene)] if stop is not None else []
        if stop is None:
            return "go", "no claimed vehicle conflicts in time"
        who = ", ".join(sorted({("phantom" if getattr(c, "phantom", False) else str(getattr(c, "vid", "?")))
                                for c in claims})) or "a claim"
        return "yield", f"stops {stop:.1f} m ahead for {who}"
    hard = getattr(policy, "HARD_DECEL", 8.0)
    if d <= 0.0 or v * v / (2 * hard) > d:
        return "go", "committed: cannot stop before the junction"
    targets = policy.yields_to(scene)
    if not targets:
        return "go", "no vehicle it counts as conflicting is within reach of the junction"
    names = ", ".join(f"{t.id} ({t.time_to_junction:.1f} s)" if math.isfinite(t.time_to_junction) else str(t.id)
                      for t in targets[:6])
    return "yield", f"yields to {names}: conflicting and near the junction"


def _snapshot(env, trace: Trace, model_name: str | None) -> None:
    frame, occ = env._frame, env._occlusion
    views = {EGO: occ} if occ is not None and EGO in set(frame.ids.tolist()) else None
    post = {model_name: {EGO: dict(env._posteriors)}} if model_name and views and env._posteriors else None
    if trace.frames and frame.time <= trace.frames[-1].time + 1e-9:
        return  # the environment did not move (the episode ended on this step)
    trace.add_frame(frame, views, post)


def record_episode(env, policy, seed: int, *, model_name: str | None = None,
                   done: Callable[[bool, bool, dict], bool] | None = None) -> Trace:
    """Run one episode (see the module docstring); ``done(terminated, truncated, info)`` ends it
    (default: terminated or truncated); ``model_name`` names the environment's recognizer model."""
    from ogrit_sim.viewer.geometry import map_origin

    trace = Trace(env.scenario, map_origin(env.road_map), models=[model_name] if model_name else [])
    trace.info["ssm_thresholds"] = SSM_THRESHOLDS
    if hasattr(policy, "reset"):
        policy.reset()
    _, info = env.reset(seed=seed)
    _snapshot(env, trace, model_name)
    finished = False
    while not finished:
        if hasattr(policy, "stop_point"):  # as the closed-loop experiment drives it (experiments.closed_loop.jobs)
            scene = env.scene(privileged=True)
            stop = policy.stop_point(scene)
            action = np.array([policy.acceleration(scene, stop)], np.float32)
            kind, why = decision_reason(policy, scene, stop)
        else:
            scene = env.scene(privileged=policy.privileged)
            action = np.asarray(policy.act(scene), np.float32)
            kind, why = decision_reason(policy, scene)
        t = float(env._frame.time)
        _, _, term, trunc, info = env.step(action)
        dec = {"t": round(t, 3), "acceleration": round(float(action[0]), 3), "action": kind, "reason": why,
               "speed": round(float(scene.ego_speed), 3)}
        ttc = info.get("ttc")
        if isinstance(ttc, (int, float)) and math.isfinite(ttc):
            dec["ttc"] = round(float(ttc), 3)  # the environment's own time to collision [s], where it gives one
        trace.decisions.append(dec)
        _snapshot(env, trace, model_name)
        finished = done(term, trunc, info) if done is not None else (term or trunc)
    record = info.get("episode") or getattr(env, "episode", None) or {}
    trace.encounters = [dict(e) for e in record.get("encounters", [])]
    trace.summary = {k: v for k, v in record.items() if not isinstance(v, (list, dict))}
    trace.summary.update({"seed": int(seed), "policy": getattr(policy, "name", str(policy)),
                          "occlusion": getattr(env, "occlusion", None)})
    if "time_to_clear_s" not in trace.summary and hasattr(env, "cleared_after"):
        cleared = env.cleared_after is not None  # as the closed-loop experiment counts it: censored if never
        trace.summary["cleared"] = cleared
        trace.summary["time_to_clear_s"] = float(env.cleared_after if cleared else env.time_since_start)
    trace.summary.setdefault("collision", bool(info.get("crashed", False)))
    return trace


def episode_title(scenario: str, policy: str, seed: int, level: str | None) -> str:
    return f"{scenario}: closed-loop episode, policy {policy}, seed {seed}" + (f", occlusion {level}" if level else "")


def episode_source(env, policy, seed: int, extra: dict[str, Any] | None = None) -> dict[str, Any]:
    """What the page's info panel says about the episode."""
    return {"source": "closed-loop episode (SUMO)", "policy": getattr(policy, "name", str(policy)), "seed": seed,
            "occlusion": getattr(env, "occlusion", ""), **(extra or {})}


__all__ = ["record_episode", "decision_reason", "episode_title", "episode_source", "EGO", "SSM_THRESHOLDS"]
