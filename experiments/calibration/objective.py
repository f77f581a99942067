"""The calibration's objective: how far a simulated run's distributions lie from the recorded ones.

``distance = sum over OBJECTIVE_STATS of W1(simulated, recorded) / scale``: the Wasserstein-1 (earth
mover's) distance of each statistic of :mod:`ogrit_sim.traffic.realism`, computed from the two
quantile functions on a grid of ``QUANTILES`` levels (``W1 = integral |F_a^-1(u) - F_b^-1(u)| du``),
scaled by the recorded sample's standard deviation so that every statistic weighs alike. A statistic
one side has no sample of adds ``MISSING_PENALTY``; both empty add 0.

The statistics are those the fitted driver parameters shape (speeds, accelerations, braking,
headways and gaps, turn speeds and lateral accelerations, stops), and four that isolate single
car-following parameters (``benchmarks/calibration_sensitivity.py`` found the pooled ones blind to them):
steady-following headways (the desired headway ``tau``), standstill gaps in queues (``min_gap``), the
strongest braking before a stop (``decel``) and the strongest acceleration after one (``accel``); jerk (in real recordings mostly
the tracker's noise), lane offsets, yaw rates and heading changes (the map's geometry) are left out.

:data:`PARAMETERS` is the search space: ``[drivers]`` keys of the scenario file with their bounds.
:func:`run_trial` is one trial (a module-level function: the executors pickle it by reference).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

QUANTILES = 200
NOISE_CHUNKS = 20
MISSING_PENALTY = 1.0
OBJECTIVE_STATS = ("speed", "speed_junction", "lon_acc", "accel", "braking", "headway_s", "gap_m",
                   "turn_peak_speed", "turn_max_lat_acc", "lat_acc_junction", "stop_duration", "stop_share",
                   "following_headway_s", "standstill_gap_m", "stop_approach_decel", "launch_accel")


@dataclass(frozen=True)
class Parameter:
    """A fitted ``[drivers]`` key and its search interval."""

    name: str
    low: float
    high: float
    unit: str


PARAMETERS: tuple[Parameter, ...] = (
    Parameter("speed_factor_mean", 0.7, 1.3, "-"),
    Parameter("speed_factor_dev", 0.0, 0.25, "-"),
    Parameter("accel", 1.0, 3.5, "m/s^2"),
    Parameter("decel", 1.5, 4.0, "m/s^2"),
    Parameter("tau", 0.6, 2.2, "s"),
    Parameter("min_gap", 1.0, 4.0, "m"),
    Parameter("turn_lat_acc", 1.5, 4.5, "m/s^2"),
    Parameter("gap_acceptance", 0.3, 3.0, "s"),
)
"""The fitted driver parameters (``[drivers]`` keys; the intervals hold every human value the sources
of ``docs/guide/traffic.md`` give)."""


def _levels() -> np.ndarray:
    return (np.arange(QUANTILES) + 0.5) / QUANTILES


def split_half_noise(values: np.ndarray, chunks: int = NOISE_CHUNKS) -> float:
    """The sampling noise of a statistic's W1 [its unit]: the W1 distance between two halves of its
    samples, taken as alternate ones of ``chunks`` runs of consecutive samples (the samples come track
    by track, so each half holds whole stretches of tracks and keeps their correlation); NaN with fewer
    than two samples a chunk."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    if len(v) < 2 * chunks:
        return math.nan
    parts = np.array_split(v, chunks)
    a, b = np.concatenate(parts[0::2]), np.concatenate(parts[1::2])
    return float(np.mean(np.abs(np.quantile(a, _levels()) - np.quantile(b, _levels()))))


def profile(values: Mapping[str, np.ndarray]) -> dict[str, dict[str, Any]]:
    """Per objective statistic: its quantile function on the grid (None when empty), its std, its
    sample count and its :func:`split_half_noise` (None when too few samples: JSON has no NaN)."""
    out = {}
    for name in OBJECTIVE_STATS:
        v = np.asarray(values.get(name, ()), float)
        v = v[np.isfinite(v)]
        noise = split_half_noise(v)
        out[name] = ({"q": np.quantile(v, _levels()).tolist(), "std": float(v.std()), "n": int(len(v)),
                      "noise": noise if math.isfinite(noise) else None}
                     if len(v) else {"q": None, "std": 0.0, "n": 0, "noise": None})
    return out


def distance(sim: Mapping[str, dict], rec: Mapping[str, dict]) -> tuple[float, dict[str, float]]:
    """(total, per statistic) scaled W1 distance between two :func:`profile` s (see the module docstring)."""
    parts = {}
    for name in OBJECTIVE_STATS:
        a, b = sim[name]["q"], rec[name]["q"]
        if a is None or b is None:
            parts[name] = 0.0 if a is None and b is None else MISSING_PENALTY
            continue
        scale = max(rec[name]["std"], 1e-6)
        parts[name] = float(np.mean(np.abs(np.asarray(a) - np.asarray(b)))) / scale
    return float(sum(parts.values())), parts


def trial_scenario(scenario, params: Mapping[str, float], tables: Mapping[str, Any]):
    """``scenario`` with the counted ``tables`` (an overlay's ``[demand]``, ``[entry_rates]``,
    ``[turning]``) and the trial's ``[drivers]`` ``params``."""
    from recognizer.scenario import Overlay, apply_overlay

    body = {k: v for k, v in tables.items() if k != "drivers"}
    body["drivers"] = {**tables.get("drivers", {}), **{k: float(v) for k, v in params.items()}}
    return apply_overlay(scenario, Overlay("<calibration trial>", scenario.name, body))


def run_trial(spec: Mapping[str, Any]) -> dict[str, Any]:
    """One trial: simulate ``spec["duration"]`` s of the scenario with the trial's parameters (seed
    ``spec["seed"]``, the same every trial: common random numbers), measure it and return
    ``{"number", "params", "value", "distance", "parts", "moments", "residuals", "teleports", "vehicles",
    "seconds"}`` (``value`` None and ``error`` set when the run failed).

    ``distance`` is the distributions' distance (:func:`distance`, ``parts`` per statistic) to
    ``spec["recorded"]``; ``moments`` the trial's :func:`~experiments.calibration.moments.measure_moments`
    values and, with ``spec["recorded_moments"]``, ``residuals`` against them. ``value``, what the search
    minimises, is the distance, or with ``spec["objective"] == "moments"`` the sum of squared residuals."""
    from experiments.calibration.moments import measure_moments, objective, residuals
    from ogrit_sim.traffic import NetworkZones, measure, simulate_recording
    from recognizer.scenario import load_scenario

    t0 = time.perf_counter()
    out: dict[str, Any] = {"number": spec["number"], "params": dict(spec["params"])}
    try:
        sc = trial_scenario(load_scenario(spec["scenario"]), spec["params"], spec["tables"])
        run = simulate_recording(sc, duration=float(spec["duration"]), seed=int(spec["seed"]))
        zones = NetworkZones.from_net(sc.network_path)
        rec = run.recording
        m = measure(rec.tracks, rec.frame_rate, zones.in_junction, zones.lane_offset)
        dist, parts = distance(profile(m.values), spec["recorded"])
        moments = measure_moments(m.values, sc.demand.speed_limit)
        out.update(value=dist, distance=dist, parts={k: round(v, 6) for k, v in parts.items()},
                   moments=moments, teleports=run.teleports, vehicles=m.vehicles)
        if spec.get("recorded_moments") is not None:
            r = residuals(moments, spec["recorded_moments"])
            out["residuals"] = [round(float(x), 6) for x in r]
            if spec.get("objective") == "moments":
                out["value"] = objective(r)
    except Exception as e:  # a failed run is a failed trial, not a failed calibration
        out.update(value=None, error=f"{type(e).__name__}: {e}")
    out["seconds"] = round(time.perf_counter() - t0, 2)
    if out.get("value") is not None and not math.isfinite(out["value"]):
        out["value"] = None
    return out


__all__ = ["MISSING_PENALTY", "NOISE_CHUNKS", "OBJECTIVE_STATS", "PARAMETERS", "Parameter", "QUANTILES", "distance",
           "profile", "run_trial", "split_half_noise", "trial_scenario"]
