"""The moments fit: a sequential linear metamodel of the moments (:mod:`~experiments.calibration.moments`)
over the driver parameters, solved by bounded linear least squares.

Each *round* runs a Latin-hypercube design of ``ROUND_TRIALS`` trials around the current centre (the scenario's own
drivers first), ``DESIGN_RADIUS`` of each parameter's interval to either side, halved each round;
regresses every moment on the parameters over the round's trials (ordinary least squares, a moment a
trial lacks left out of its own regression); and moves the centre to the parameters whose predicted
moments come closest to the recorded ones, in units of each moment's standard error (``scipy.optimize
.lsq_linear`` within the intervals, with a ridge of ``RIDGE`` toward the scenario's own drivers: a prior
of a quarter interval's deviation, so that a parameter no moment moves stays where it is instead of
wandering with the noise of the slopes). Each new centre is run first: when its squared residuals exceed
the previous centre's by more than their noise (``REJECT_SD`` = 2 standard deviations of the
difference of two chi-square sums over the matched moments: 11.3 for eight), the regression was misled
(e.g. a queue statistic whose slope came out with the wrong sign) and the round is designed around the
previous centre instead. The last trial of the budget is run at the final centre, and that centre is the
answer (the overlay's parameters) unless it is so much worse. Picking the lowest sum among the centres
would pick the luckiest draw: one trial's sum carries noise of that size (tried: at Neuweiler it picked a
centre with 11.2 over the final one with 19.4, whose parameters were closer to the truth in 5 of 8).

Why a regression over many trials and not a finite-difference Jacobian (``least_squares``) or a
black-box sampler: a trial's moments carry the sampling noise of one short run, and any change of a
parameter redraws which vehicles queue or stop from speed, so two trials 10 % apart differ by noise as
much as by slope; a solver that accepts the luckiest point then takes its next Jacobian there (tried:
on Heckstrasse with 600 s trials it crept 0.035 of the speed factor's 0.1 in 40 trials). A regression
over a round's trials averages that noise out, and its slopes tell which parameters the recordings
inform (:func:`~experiments.calibration.moments.identifiability`). No library does this sequential
design for a simulator (SciPy gives the LHS and the bounded solve), hence the forty lines below.

Every trial's parameters lie on a grid of :data:`DECIMALS` decimals, the precision at which the overlay writes
``[drivers]``, so the overlay's parameters are the answer trial's exactly (:func:`on_grid`: the design's points
and each new centre are rounded). Without it the fit took another path on another machine: its last bits
depend on the CPU (numpy's ``exp`` and ``log`` without AVX-512 move every trial's value in the 13th digit; the
BLAS kernel OpenBLAS selects moves the least squares: ``OPENBLAS_CORETYPE=SkylakeX`` or ``Sandybridge``
instead of this machine's Haswell kernel moved Neuweiler's first new centre by 1.4e-15 of an interval), and
SUMO's run depends on a parameter's last bit (that centre, run, gave squared residuals of 22.0 instead of
27.1). Rounded, two machines part only when a centre falls within rounding error of a grid line's midpoint
(with numpy's AVX-512 paths off, Neuweiler's recovery ran the same 58 trials).

Resuming: the designs are seeded and the trials share one seed, so a resumed calibration replays the
fit from the start, and each trial it asks for that is already in ``STATE/trials`` (the same
parameters to the last bit) is read instead of run. ``STATE/metamodel.json`` holds the newest round's
slopes (rewritten atomically).
"""

from __future__ import annotations

import json
import math
import warnings
from typing import Any, Callable, Mapping

import numpy as np

from experiments.calibration.search import Trial, load_trials, save_trial
from recognizer.atomic import write_json

ROUND_TRIALS = 19  # trials a round: the regression's 9 coefficients and as many again to average the noise
DESIGN_RADIUS = 0.25  # of each parameter's interval, to either side of the centre, in the first round
REJECT_SD = 2.0  # a new centre is undone when it is this many noise sds worse than the previous one
RIDGE = 4.0  # [se] the cost of a parameter a whole interval from the scenario's own value (a prior of sd interval / 4)
DECIMALS = 4  # every trial's parameters are rounded to this many decimals (the overlay's precision)


class _BudgetSpent(Exception):
    pass


def on_grid(x) -> np.ndarray:
    """``x`` rounded to :data:`DECIMALS` decimals, each value by Python's correctly rounded :func:`round` (the
    same bits on every machine, and the same values the overlay writes)."""
    a = np.asarray(x, float)
    return np.array([round(float(v), DECIMALS) for v in a.ravel()], float).reshape(a.shape)


def _key(params: Mapping[str, float], names) -> tuple[float, ...]:
    return tuple(float(params[n]) for n in names)


def design(centre: np.ndarray, radius: np.ndarray, lo: np.ndarray, hi: np.ndarray, n: int, seed: int) -> np.ndarray:
    """(n, p) points: the centre, then a seeded Latin hypercube of ``n - 1`` points within ``centre +- radius``,
    clipped to [lo, hi]."""
    from scipy.stats import qmc

    pts = [centre]
    if n > 1:
        u = qmc.LatinHypercube(d=len(centre), seed=seed).random(n - 1)
        pts += list(np.clip(centre + (2 * u - 1) * radius, lo, hi))
    return np.array(pts, float)


def regress(x: np.ndarray, y: np.ndarray, origin: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per moment k: (intercept (m,) at ``origin``, slopes (m, p)) of the ordinary least-squares fit
    ``y[:, k] ~ a_k + b_k (x - origin)`` over the rows where ``y[:, k]`` is finite (NaN where there are
    fewer rows than coefficients plus one); ``x`` (t, p), ``y`` (t, m)."""
    t, p = x.shape
    a, b = np.full(y.shape[1], np.nan), np.full((y.shape[1], p), np.nan)
    for k in range(y.shape[1]):
        ok = np.isfinite(y[:, k])
        if np.count_nonzero(ok) < p + 2:
            continue
        A = np.column_stack([np.ones(np.count_nonzero(ok)), x[ok] - origin])
        coef, *_ = np.linalg.lstsq(A, y[ok, k], rcond=None)
        a[k], b[k] = coef[0], coef[1:]
    return a, b


def solve(a: np.ndarray, b: np.ndarray, target: np.ndarray, se: np.ndarray, centre: np.ndarray, lo: np.ndarray,
          hi: np.ndarray, prior: np.ndarray) -> np.ndarray:
    """The parameters in [lo, hi] whose predicted moments ``a + b (x - centre)`` come closest to ``target`` in
    units of ``se`` (moments with no target or no model left out), plus a ridge of :data:`RIDGE` per interval
    toward ``prior`` (the scenario's own drivers)."""
    from scipy.optimize import lsq_linear

    use = np.isfinite(target) & np.isfinite(a) & np.all(np.isfinite(b), axis=1) & (se > 0)
    width = hi - lo
    A = np.vstack([b[use] / se[use, None], RIDGE * np.diag(1.0 / width)])
    rhs = np.concatenate([(target[use] - a[use]) / se[use], RIDGE * (prior - centre) / width])
    res = lsq_linear(A, rhs, bounds=(lo - centre, hi - centre))
    return np.clip(centre + res.x, lo, hi)


def fit(setup: Mapping[str, Any], state, *, budget: int, executor, trial_fn: Callable,
        on_trial: Callable[[Trial, list[Trial]], None], parameters, moment_names) -> tuple[list[Trial], Trial | None]:
    """Run as many rounds of :data:`ROUND_TRIALS` as ``budget - 1`` holds (at least one) and the final trial;
    returns every trial and the answer: the final centre's trial, or the best centre's when the final one is
    worse beyond the noise than the last accepted one (None when the budget ran out first). The rounds do not depend on
    the budget, so a calibration resumed with a larger one continues with more rounds.
    ``setup["recorded_moments"]`` are the targets, ``setup["defaults"]`` the first centre."""
    names = [p.name for p in parameters]
    lo = np.array([p.low for p in parameters], float)
    hi = np.array([p.high for p in parameters], float)
    width = hi - lo
    rec = setup["recorded_moments"]
    target = np.array([np.nan if rec[m]["value"] is None else rec[m]["value"] for m in moment_names])
    rec_se = np.array([np.nan if rec[m]["se"] is None else rec[m]["se"] for m in moment_names])
    prior = np.clip(np.array([float(setup["defaults"][n]) for n in names]), lo, hi)
    centre = on_grid(prior)
    trials = load_trials(state, parameters)
    known: dict[tuple[float, ...], Trial] = {_key(t.params, names): t for t in trials}
    (state / "trials").mkdir(parents=True, exist_ok=True)

    def run(points: np.ndarray) -> list[Trial]:
        want = [_key(dict(zip(names, map(float, p))), names) for p in on_grid(points)]
        need = list(dict.fromkeys(k for k in want if k not in known))
        room = budget - len(trials)
        specs = [{**setup["trial"], "number": len(trials) + i, "params": dict(zip(names, k))}
                 for i, k in enumerate(need[:max(room, 0)])]
        for i, result in executor.map_unordered(trial_fn, specs) if specs else ():
            trial = save_trial(state, specs[i], result, trials)
            known[_key(trial.params, names)] = trial
            on_trial(trial, trials)
        if len(need) > room:
            raise _BudgetSpent
        return [known[k] for k in want]

    def moments_of(t: Trial) -> tuple[np.ndarray, np.ndarray]:
        m = t.record.get("moments") or {}
        val = np.array([np.nan if (m.get(k) or {}).get("value") is None else m[k]["value"] for k in moment_names])
        se = np.array([np.nan if (m.get(k) or {}).get("se") is None else m[k]["se"] for k in moment_names])
        return val, se

    matched = int(np.count_nonzero(np.isfinite(target)))
    margin = REJECT_SD * math.sqrt(2.0 * 2.0 * matched)  # sd of the difference of two chi-square(matched) sums

    def worse(t: Trial, than: Trial) -> bool:
        """``t``'s squared residuals exceed ``than``'s by more than their noise (:data:`REJECT_SD` standard
        deviations of the difference of two independent chi-square sums of the matched moments)."""
        if t.value is None:
            return than.value is not None
        return than.value is not None and t.value > than.value + margin

    best: tuple[Trial, np.ndarray] | None = None  # the last accepted centre's trial and parameters
    final = None
    try:
        for r in range(max(1, (budget - 1) // ROUND_TRIALS)):
            step = run(centre[None])[0]  # the new centre first: a step that made the moments worse is undone
            if best is not None and worse(step, best[0]):
                centre = best[1]
            else:
                best = (step, centre)
            pts = design(centre, DESIGN_RADIUS * width * 0.5 ** r, lo, hi, ROUND_TRIALS, seed=r)
            done = [t for t in run(pts) if t.value is not None]
            x = np.array([_key(t.params, names) for t in done]).reshape(-1, len(names))
            vals = [moments_of(t) for t in done]
            y = np.array([v for v, _ in vals]).reshape(-1, len(target))
            sim_se = np.array([s for _, s in vals]).reshape(-1, len(target))
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)  # a moment no trial has: an all-NaN column
                typical = np.nanmedian(sim_se, axis=0) if len(sim_se) else np.full(len(target), np.nan)
            se = np.hypot(rec_se, np.where(np.isfinite(typical), typical, 0.0))
            a, b = regress(x, y, centre)
            write_json(state / "metamodel.json", {"round": r, "parameters": names, "moments": list(moment_names),
                                                  "centre": centre.tolist(), "intercept": _json(a),
                                                  "slopes": _json(b), "se": _json(se)})
            centre = on_grid(solve(a, b, target, se, centre, lo, hi, prior))
        step = run(centre[None])[0]
        final = best[0] if best is not None and worse(step, best[0]) else step
    except _BudgetSpent:
        pass
    return sorted(trials, key=lambda t: t.number), final


def _json(a: np.ndarray) -> list:
    """An array as nested lists, NaN as None (JSON has no NaN)."""
    return [_json(v) if np.ndim(v) else (float(v) if math.isfinite(v) else None) for v in a]


def read_metamodel(state) -> dict[str, Any] | None:
    """``STATE/metamodel.json`` (None when no round has finished, or the file is not one)."""
    try:
        doc = json.loads((state / "metamodel.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    keys = ("parameters", "moments", "centre", "slopes", "se")
    return doc if isinstance(doc, dict) and all(k in doc for k in keys) else None


__all__ = ["DECIMALS", "DESIGN_RADIUS", "REJECT_SD", "RIDGE", "ROUND_TRIALS", "design", "fit", "on_grid", "read_metamodel",
           "regress", "solve"]
