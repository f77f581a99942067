"""The method of simulated moments: one statistic of the tracks per fitted driver parameter, matched
between the simulation and the recordings in units of the recordings' own sampling error.

The distributions objective (:mod:`~experiments.calibration.objective`) sums sixteen scaled W1
distances, most of which no driver parameter moves, so their noise buries the few that one does
(``benchmarks/calibration_sensitivity.py``). A *moment* here is the one number that a parameter moves
most directly (``benchmarks/calibration_recovery.py`` and the sensitivity runs measured which):

==================  ===================================================  ==========================
moment              of the samples of :func:`ogrit_sim.traffic.measure`  the parameter it reads
==================  ===================================================  ==========================
``free_speed``      mean of ``free_speed`` / the speed limit             ``speed_factor_mean``
``free_speed_sd``   standard deviation of the same ratio                 ``speed_factor_dev``
``launch``          median ``launch_accel`` [m/s^2]                      ``accel``
``approach``        median of ``-stop_approach_decel`` [m/s^2]           ``decel``
``headway``         median ``following_headway_s`` [s]                   ``tau``
``standstill``      median ``standstill_gap_m`` [m]                      ``min_gap``
``turn``            median ``turn_max_lat_acc`` [m/s^2]                  ``turn_lat_acc``
``wait``            median ``stop_duration`` [s]                         ``gap_acceptance``
==================  ===================================================  ==========================

A moment's standard error is a block bootstrap (:func:`block_bootstrap_se`: ``BOOTSTRAP`` resamples,
with replacement, of ``CHUNKS`` runs of consecutive samples; the per-track samples come track by track,
the following samples frame by frame, so a block keeps the correlation of a track or a queue; a
jackknife would not do: it is inconsistent for a median, and a queue's standstill gaps repeat one
value). Measured on both sides, the residual of a moment is ``(simulated - recorded) / sqrt(se_sim^2 +
se_rec^2)``, the difference in units of its own sampling error; the objective is the sum of their
squares (:func:`objective`), which the metamodel fit lowers (:mod:`~experiments.calibration.metamodel`).
Parameters and moments are not one-to-one (the speed factor moves the turns' lateral acceleration,
``tau`` the approach braking): the metamodel regresses every moment on every parameter, and its slopes
are also how each parameter's identifiability is read (:func:`identifiability`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Mapping

import numpy as np

CHUNKS = 20
BOOTSTRAP = 200
MIN_SAMPLES = 10  # a moment of fewer samples has no standard error: it is left out (its parameter unread)
MISSING = 10.0  # [se] the residual of a moment the simulation has too few samples of
SE_FLOOR = 1e-3  # a moment's standard error is at least this share of its value's magnitude (a constant sample)


@dataclass(frozen=True)
class Moment:
    """One moment: its name, the samples it reads, the function of them and the parameter it is for."""

    name: str
    samples: str
    of: Callable[[np.ndarray], float]
    parameter: str
    unit: str


def _median(v: np.ndarray) -> float:
    return float(np.median(v))


def _neg_median(v: np.ndarray) -> float:
    return float(-np.median(v))


def _mean(v: np.ndarray) -> float:
    return float(np.mean(v))


def _sd(v: np.ndarray) -> float:
    return float(np.std(v))


MOMENTS: tuple[Moment, ...] = (
    Moment("free_speed", "free_speed", _mean, "speed_factor_mean", "-"),
    Moment("free_speed_sd", "free_speed", _sd, "speed_factor_dev", "-"),
    Moment("launch", "launch_accel", _median, "accel", "m/s^2"),
    Moment("approach", "stop_approach_decel", _neg_median, "decel", "m/s^2"),
    Moment("headway", "following_headway_s", _median, "tau", "s"),
    Moment("standstill", "standstill_gap_m", _median, "min_gap", "m"),
    Moment("turn", "turn_max_lat_acc", _median, "turn_lat_acc", "m/s^2"),
    Moment("wait", "stop_duration", _median, "gap_acceptance", "s"),
)
"""Every moment, in the order of the residual vector."""

NAMES: tuple[str, ...] = tuple(m.name for m in MOMENTS)


def _samples(values: Mapping[str, np.ndarray], m: Moment, speed_limit: float) -> np.ndarray:
    v = np.asarray(values.get(m.samples, ()), float)
    v = v[np.isfinite(v)]
    return v / speed_limit if m.samples == "free_speed" else v


def block_bootstrap_se(v: np.ndarray, of: Callable[[np.ndarray], float], chunks: int = CHUNKS,
                       resamples: int = BOOTSTRAP, seed: int = 0) -> float:
    """The standard deviation of ``of`` over ``resamples`` block-bootstrap samples of ``v``: ``chunks`` runs
    of consecutive samples (each sample its own run when there are fewer) drawn with replacement (seeded:
    the same samples give the same error); NaN with fewer than two samples."""
    v = np.asarray(v, float)
    if len(v) < 2:
        return math.nan
    parts = np.array_split(v, min(chunks, len(v)))
    rng = np.random.default_rng(seed)
    picks = rng.integers(0, len(parts), size=(resamples, len(parts)))
    return float(np.std([of(np.concatenate([parts[i] for i in row])) for row in picks], ddof=1))


def measure_moments(values: Mapping[str, np.ndarray], speed_limit: float) -> dict[str, dict[str, Any]]:
    """Per moment: ``{"value", "se", "n"}`` of the samples ``values`` (``Measured.values``); ``value`` and
    ``se`` None when it has fewer than :data:`MIN_SAMPLES` samples. ``speed_limit`` [m/s] scales the free
    speeds into the speed factor's units."""
    if not (speed_limit > 0 and math.isfinite(speed_limit)):
        raise ValueError(f"speed limit {speed_limit!r} [m/s] is not a positive number")
    out = {}
    for m in MOMENTS:
        v = _samples(values, m, speed_limit)
        if len(v) < MIN_SAMPLES:
            out[m.name] = {"value": None, "se": None, "n": int(len(v))}
            continue
        value = m.of(v)
        se = max(block_bootstrap_se(v, m.of), SE_FLOOR * max(abs(value), 1e-6))
        out[m.name] = {"value": value, "se": se, "n": int(len(v))}
    return out


def residuals(sim: Mapping[str, Mapping[str, Any]], rec: Mapping[str, Mapping[str, Any]]) -> np.ndarray:
    """``(simulated - recorded) / sqrt(se_sim^2 + se_rec^2)`` per moment in :data:`NAMES` order (the
    :func:`measure_moments` of each side); 0 for a moment the recordings do not have (nothing to match) and
    ``MISSING`` for one the recordings have and the simulation does not."""
    r = np.zeros(len(MOMENTS))
    for k, m in enumerate(MOMENTS):
        a, b = sim.get(m.name, {}), rec[m.name]
        if b["value"] is None:
            continue
        if a.get("value") is None:
            r[k] = MISSING
            continue
        r[k] = (a["value"] - b["value"]) / math.hypot(a["se"], b["se"])
    return r


def objective(r: np.ndarray) -> float:
    """The sum of squared residuals (what the metamodel fit lowers)."""
    return float(np.sum(np.square(r)))


def identifiability(jac: np.ndarray, steps: np.ndarray) -> np.ndarray:
    """Per parameter, how far a step of ``steps`` (n,) [its unit] moves the moments: the norm of its
    column of the slopes ``jac`` (m, n) [se per unit] times the step, in the moments' standard errors. Below 2 a step is
    lost in the recordings' own noise."""
    return np.linalg.norm(np.asarray(jac, float), axis=0) * np.abs(np.asarray(steps, float))


__all__ = ["BOOTSTRAP", "CHUNKS", "MIN_SAMPLES", "MISSING", "MOMENTS", "Moment", "NAMES", "block_bootstrap_se",
           "identifiability",
           "measure_moments", "objective", "residuals"]
