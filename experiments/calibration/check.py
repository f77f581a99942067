"""The calibration's check: its answer against the scenario's own drivers on a longer, independent run.

A fit chooses its parameters on the trials' own draw (one seed, ``--duration`` s), so the drop it
reports is measured on the data it was fitted to. Two failures hide there: a parameter set that
fits the noise of that draw, and one that is fine for 30 minutes but jams the network over two
hours (queues that grow without end; SUMO teleports a vehicle stuck for ``time-to-teleport``).
The check runs both parameter sets, the scenario's own drivers and the calibrated ones, once more
on one run of ``--check-duration`` s (default :data:`CHECK_FACTOR` x ``--duration``) with seed
``--check-seed`` (default ``--seed`` + :data:`CHECK_SEED_OFFSET`: a seed no trial uses), with the
trials' counted demand and recorded statistics, through the same :func:`run_trial`.

The calibration **holds** when, on that run, the calibrated drivers' objective (the moments' squared
residuals, or the realism distance with ``--objective distributions``) is lower than the scenario's own
drivers', and they do not teleport significantly more vehicles than those do: teleports are rare events,
so the two counts are compared as Poisson counts by the exact conditional test (given ``n`` teleports in
all, the calibrated run's share is Binomial(n, 1/2) when both jam alike; one-sided, ``p <``
:data:`JAM_ALPHA`): 32 against 8 fails, 3 against 2 does not. Otherwise the overlay is still written,
with ``FAILED`` and the reason in its header and in the command's checks: a user should not take it
for longer runs.

``STATE/check.json`` holds each finished run with its spec; a resumed calibration reuses a run whose
parameters, seed and length are the same (written atomically).
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any, Callable, Mapping

from recognizer.atomic import write_json

CHECK_FACTOR = 4.0
"""The check's default length, in trial lengths (1800 s trials: 7200 s)."""
CHECK_SEED_OFFSET = 1000
"""The check's default seed is the trials' seed plus this."""
JAM_ALPHA = 0.01
"""The one-sided level at which more teleports in the calibrated run than in the default's count as a jam."""
RUN_KEYS = ("value", "distance", "teleports", "vehicles", "seconds", "error")
"""What a check run keeps of its trial's result."""
TRIAL_KEYS = ("scenario", "tables", "recorded", "recorded_moments", "objective")
"""What a check run shares with the trials (the rest of a trial's spec is its own)."""


def check_specs(setup: Mapping[str, Any], param_sets: Mapping[str, Mapping[str, float]], duration: float,
                seed: int) -> dict[str, dict[str, Any]]:
    """label -> the :func:`~experiments.calibration.objective.run_trial` spec of that parameter set's check run:
    the trials' scenario, counted tables, recorded statistics and objective (:data:`TRIAL_KEYS` of ``setup``'s
    ``"trial"`` spec, or of ``setup`` itself when it is a ``setup.json``, which has no ``"trial"``) with
    ``duration`` [s] and ``seed``."""
    trial = setup.get("trial") or setup
    missing = [k for k in TRIAL_KEYS if k not in trial]
    if missing:
        raise ValueError(f"the calibration's setup has no {missing[0]!r}: not a setup of calibrate")
    base = {k: trial[k] for k in TRIAL_KEYS}
    return {label: {**base, "number": -1 - i, "params": {k: float(v) for k, v in params.items()},
                    "duration": float(duration), "seed": int(seed)}
            for i, (label, params) in enumerate(param_sets.items())}


def _same(run: Mapping[str, Any], spec: Mapping[str, Any]) -> bool:
    return (run.get("params") == spec["params"] and run.get("duration") == spec["duration"]
            and run.get("seed") == spec["seed"] and run.get("error") is None)


def run_check(setup: Mapping[str, Any], param_sets: Mapping[str, Mapping[str, float]], duration: float, seed: int,
              executor, trial_fn: Callable[[Mapping[str, Any]], Mapping[str, Any]], state: Path | None = None,
              on_run: Callable[[str, Mapping[str, Any]], None] | None = None) -> dict[str, Any]:
    """Run each of ``param_sets`` (label -> ``[drivers]`` params) for ``duration`` [s] with ``seed`` on ``executor``
    (the runs side by side) and return ``{"duration", "seed", "runs": {label: {"params", "duration", "seed",
    "value", "distance", "teleports", "vehicles", "seconds"[, "error"]}}, "wall_s"}`` (``wall_s``: the wall time
    [s] of the runs this call made). With ``state``, the runs already in ``state/check.json`` with the same spec
    are reused and each new one is added to it as it finishes."""
    specs = check_specs(setup, param_sets, duration, seed)
    path = None if state is None else Path(state) / "check.json"
    done: dict[str, Any] = {}
    if path is not None and path.exists():
        try:
            old = json.loads(path.read_text(encoding="utf-8")).get("runs", {})
        except (OSError, ValueError, AttributeError):
            old = {}  # not a check file of ours: run again and overwrite it
        done = {k: v for k, v in old.items() if isinstance(v, dict) and k in specs and _same(v, specs[k])}
    todo = [k for k in specs if k not in done]
    t0 = time.perf_counter()

    def record() -> dict[str, Any]:
        return {"duration": float(duration), "seed": int(seed), "runs": {k: done[k] for k in specs if k in done},
                "wall_s": round(time.perf_counter() - t0, 1) if todo else 0.0}

    for i, result in executor.map_unordered(trial_fn, [specs[k] for k in todo]) if todo else ():
        label = todo[i]
        done[label] = {"params": specs[label]["params"], "duration": specs[label]["duration"],
                       "seed": specs[label]["seed"], **{k: result.get(k) for k in RUN_KEYS if k in result}}
        if path is not None:
            write_json(path, record())
        if on_run is not None:
            on_run(label, done[label])
    return record()


def verdict(check: Mapping[str, Any], objective: str) -> tuple[bool, list[str]]:
    """(the calibration holds, the lines that say it): see the module docstring. A failed run fails the check."""
    runs = check["runs"]
    base, cal = runs.get("default", {}), runs.get("calibrated", {})
    head = f"check over {check['duration']:g} s (seed {check['seed']})"
    for label, r in (("the scenario's own drivers", base), ("the calibrated drivers", cal)):
        if r.get("value") is None:
            return False, [f"{head}: FAILED: the run of {label} failed ({r.get('error', 'no value')})"]
    name = "moments' squared residuals" if objective == "moments" else "realism distance"
    what = f"{name} [se^2]" if objective == "moments" else name
    lines = [f"{head}: {what} {base['value']:.4f} with the scenario's own drivers -> {cal['value']:.4f} calibrated "
             f"({_drop(base['value'], cal['value'])})"]
    if objective == "moments" and base.get("distance") is not None and cal.get("distance") is not None:
        lines.append(f"{head}: realism distance {base['distance']:.4f} -> {cal['distance']:.4f} "
                     f"({_drop(base['distance'], cal['distance'])})")
    tb, tc = int(base.get("teleports") or 0), int(cal.get("teleports") or 0)
    why = []
    if not cal["value"] < base["value"]:
        why.append(f"the {name} is not lower with the calibrated drivers than with the scenario's own")
    p = jam_p(tb, tc)
    if p < JAM_ALPHA:
        why.append(f"the calibrated drivers jam: {tc} vehicles teleported (stuck in a queue) against {tb} "
                   f"(p = {p:.2g})")
    ok = not why
    lines.append(f"{head}: teleports {tb} -> {tc}; " + ("holds" if ok else "FAILED: " + "; ".join(why)
                 + " (do not take the overlay for runs this long)"))
    return ok, lines


def jam_p(default: int, calibrated: int) -> float:
    """One-sided p-value of ``calibrated`` teleports against ``default`` ones under equal rates (the exact
    conditional test of two Poisson counts of runs of the same length: Binomial(sum, 1/2)); 1 for no teleports."""
    n = default + calibrated
    if n == 0:
        return 1.0
    from scipy.stats import binomtest

    return float(binomtest(calibrated, n, 0.5, alternative="greater").pvalue)


def _drop(before: float, after: float) -> str:
    if before <= 0:
        return "no drop to measure"
    d = 100.0 * (1.0 - after / before)
    return f"{d:.0f} % lower" if d >= 0 else f"{-d:.0f} % higher"


__all__ = ["CHECK_FACTOR", "CHECK_SEED_OFFSET", "JAM_ALPHA", "TRIAL_KEYS", "check_specs", "jam_p", "run_check", "verdict"]
