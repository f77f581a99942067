"""The search: an Optuna sampler (CMA-ES from the scenario's own drivers, or TPE) over
:data:`~experiments.calibration.objective.PARAMETERS`, trials in batches of ``--jobs`` on the executor,
every finished trial in a file of its own.

State folder ``STATE`` (``OUT`` without its suffix, plus ``.calibration/``)::

    setup.json            what the trials compare against (scenario, seed, duration, counted tables,
                          the recorded profile, the decimals of a moments fit's parameters); a resumed
                          run must have the same
    trials/NNNNN.json     one finished trial: params, value, per-statistic parts, seconds
    history.json          every trial's value and the best so far, rewritten after each trial

A killed calibration continues from its finished trials: they are told to a new study
(``study.add_trial``, with the sampler's state of each) before it asks for more; the sampler is
seeded and asks a whole batch at once, so the same seed and ``--jobs`` give the same trials. Trial 0 is the scenario's own parameters (the
"before" distance). Every file is written atomically.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Mapping

from recognizer.atomic import write_json
from recognizer.errors import UserError

SETUP_KEYS = ("scenario", "seed", "duration", "sampler", "objective", "tables", "recorded", "recorded_moments",
              "parameters", "param_decimals")


class CalibrationStateError(UserError):
    """The state folder holds another calibration."""


def import_optuna():
    """Optuna, or a one-line error naming the extra that installs it."""
    try:
        import optuna
    except ImportError:
        raise UserError("calibrate needs Optuna: pip install 'ogrit-sim[calibrate]'") from None
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    return optuna


def state_dir(out: Path) -> Path:
    """``calibrated.toml`` -> ``calibrated.calibration/`` beside it."""
    return out.with_name(out.stem + ".calibration")


@dataclass
class Trial:
    number: int
    params: dict[str, float]
    value: float | None
    record: dict[str, Any]


def load_trials(state: Path, parameters=()) -> list[Trial]:
    """The finished trials in ``state/trials`` (a half-written file cannot exist: writes are atomic). A file
    that is not a trial of this search (corrupt, edited, a folder; params outside ``parameters``' intervals)
    is a :class:`CalibrationStateError` naming it."""
    bounds = {p.name: (p.low, p.high) for p in parameters}
    out: dict[int, tuple[Trial, Path]] = {}
    for p in sorted((state / "trials").glob("*.json")):
        t = _trial(p, bounds)
        if t.number in out:
            raise _not_a_trial(p, f"trial {t.number} is also in {out[t.number][1].name}")
        out[t.number] = (t, p)
    return [out[n][0] for n in sorted(out)]


def _not_a_trial(path: Path, why: str) -> CalibrationStateError:
    return CalibrationStateError(f"{path}: not a trial file of calibrate ({why}); delete it to run that trial again")


def _finite(v) -> bool:
    return not isinstance(v, bool) and isinstance(v, (int, float)) and math.isfinite(v)


def _trial(path: Path, bounds: Mapping[str, tuple[float, float]]) -> Trial:
    try:
        r = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:  # a folder, unreadable, not UTF-8, not JSON
        raise _not_a_trial(path, f"{type(e).__name__}: {e}") from None
    if not isinstance(r, dict):
        raise _not_a_trial(path, f"a JSON {type(r).__name__}, not an object")
    n = r.get("number")
    if not (_finite(n) and isinstance(n, int) and path.stem.isascii() and path.stem.isdigit() and n == int(path.stem)):
        raise _not_a_trial(path, f"number {n!r} is not the file's {path.stem}")
    params = r.get("params")
    if not isinstance(params, dict) or (bounds and set(params) != set(bounds)):
        raise _not_a_trial(path, f"params are not the searched {', '.join(bounds) or 'parameters'}")
    for k, v in params.items():
        lo, hi = bounds.get(k, (-math.inf, math.inf))
        if not (_finite(v) and lo <= v <= hi):
            raise _not_a_trial(path, f"params.{k} = {v!r} is not a number in [{lo:g}, {hi:g}]")
    value = r.get("value")
    if value is not None and not _finite(value):
        raise _not_a_trial(path, f"value {value!r} is neither a finite number nor null")
    if not isinstance(r.get("optuna_system_attrs", {}), dict):
        raise _not_a_trial(path, "optuna_system_attrs is not an object")
    return Trial(n, {k: float(v) for k, v in params.items()}, None if value is None else float(value), r)


def save_trial(state: Path, spec: Mapping[str, Any], result: Mapping[str, Any], trials: list[Trial]) -> Trial:
    """Write a finished trial's ``result`` to ``state/trials/NNNNN.json`` (atomically) and append it to
    ``trials``; the number and parameters are the ``spec``'s."""
    n = spec["number"]
    write_json(state / "trials" / f"{n:05d}.json", result)
    trial = Trial(n, dict(spec["params"]), result["value"], dict(result))
    trials.append(trial)
    return trial


def check_setup(state: Path, setup: Mapping[str, Any]) -> None:
    """Write ``setup.json`` on the first run; on a resumed run it must equal ``setup``."""
    path = state / "setup.json"
    blob = json.loads(json.dumps(setup))  # the JSON form, to compare like with like
    if path.exists():
        try:
            old = json.loads(path.read_text(encoding="utf-8"))
            why = None if isinstance(old, dict) else f"a JSON {type(old).__name__}, not an object"
        except (OSError, ValueError) as e:  # a folder, unreadable, not UTF-8, not JSON
            why = f"{type(e).__name__}: {e}"
        if why is not None:
            raise CalibrationStateError(f"{path}: not a setup file of calibrate ({why}); delete {state} or choose "
                                        f"another --out")
        diff = [k for k in SETUP_KEYS if old.get(k) != blob.get(k)]
        if diff:
            raise CalibrationStateError(f"{state} holds a calibration with another {diff[0]} (delete it or choose "
                                        f"another --out)")
        return
    write_json(path, blob)


SAMPLERS = ("cmaes", "tpe")
CMA_SIGMA0 = 0.2  # CMA-ES's initial step, in units of each parameter's interval


def make_sampler(name: str, seed: int, x0: Mapping[str, float], budget: int):
    """Optuna's sampler ``name``: ``cmaes`` (CMA-ES from ``x0``, the scenario's own drivers, step
    :data:`CMA_SIGMA0` of each interval; needs the ``cmaes`` package) or ``tpe`` (multivariate TPE)."""
    optuna = import_optuna()
    if name == "cmaes":
        try:
            import cmaes  # noqa: F401
        except ImportError:
            raise UserError("calibrate --sampler cmaes needs cmaes: pip install 'ogrit-sim[calibrate]'") from None
        import warnings

        with warnings.catch_warnings():  # x0/sigma0 are deprecated since Optuna 4.9 (removal in 6: pinned below it)
            warnings.simplefilter("ignore", FutureWarning)
            return optuna.samplers.CmaEsSampler(x0=dict(x0), sigma0=CMA_SIGMA0, seed=seed, n_startup_trials=0,
                                                warn_independent_sampling=False)
    if name == "tpe":
        return optuna.samplers.TPESampler(seed=seed, multivariate=True, n_startup_trials=min(10, max(1, budget // 4)))
    raise UserError(f"unknown sampler {name!r} ({', '.join(SAMPLERS)})")


def search(setup: Mapping[str, Any], state: Path, *, budget: int, seed: int, executor, trial_fn: Callable,
           on_trial: Callable[[Trial, list[Trial]], None], parameters, sampler: str = "cmaes") -> list[Trial]:
    """Run trials until ``budget`` are finished (the finished ones of ``state`` count); returns all of them.

    Each trial file keeps the sampler's state of that trial (Optuna's ``system_attrs``: CMA-ES's
    generation and pickled optimizer), so that a resumed search continues where it stopped."""
    optuna = import_optuna()
    dist = {p.name: optuna.distributions.FloatDistribution(p.low, p.high) for p in parameters}
    x0 = {p.name: min(max(float(setup["defaults"][p.name]), p.low), p.high) for p in parameters}
    study = optuna.create_study(direction="minimize", sampler=make_sampler(sampler, seed, x0, budget))
    trials = load_trials(state, parameters)
    for t in trials:
        state_ = optuna.trial.TrialState.COMPLETE if t.value is not None else optuna.trial.TrialState.FAIL
        study.add_trial(optuna.trial.create_trial(params=t.params, distributions=dist, value=t.value, state=state_,
                                                  system_attrs=t.record.get("optuna_system_attrs", {})))
    if not trials:
        study.enqueue_trial(x0)  # trial 1: the scenario's own drivers (the distance "before")
    (state / "trials").mkdir(parents=True, exist_ok=True)
    while len(trials) < budget:
        batch = [study.ask(dist) for _ in range(min(executor.workers, budget - len(trials)))]
        specs = [{**setup["trial"], "number": len(trials) + i, "params": dict(t.params)} for i, t in enumerate(batch)]
        for i, result in executor.map_unordered(trial_fn, specs):
            frozen = study.tell(batch[i], result["value"], state=None if result["value"] is not None
                                else optuna.trial.TrialState.FAIL)
            result = {**result, "optuna_system_attrs": dict(frozen.system_attrs)}
            on_trial(save_trial(state, specs[i], result, trials), trials)
    return sorted(trials, key=lambda t: t.number)


def best(trials: list[Trial]) -> Trial | None:
    """The finished trial of the smallest value (the earliest on a tie)."""
    done = [t for t in trials if t.value is not None]
    return min(done, key=lambda t: (t.value, t.number)) if done else None


def write_history(state: Path, trials: list[Trial], answer: int | None = None) -> None:
    """``history.json``: every trial in number order, with the best value so far and its realism distance
    (the value itself with ``--objective distributions``); ``answer``: the number of the trial whose
    parameters the overlay holds, once the calibration has ended."""
    rows, best_v = [], None
    for t in sorted(trials, key=lambda t: t.number):
        if t.value is not None and (best_v is None or t.value < best_v):
            best_v = t.value
        rows.append({"number": t.number, "value": t.value, "best": best_v, "distance": t.record.get("distance", t.value),
                     "params": t.params,
                     "seconds": t.record.get("seconds"), "error": t.record.get("error")})
    write_json(state / "history.json", {"trials": rows, **({"answer": answer} if answer is not None else {})})


__all__ = ["CMA_SIGMA0", "CalibrationStateError", "SAMPLERS", "Trial", "make_sampler", "best", "check_setup", "import_optuna", "load_trials", "search",
           "state_dir", "write_history"]
