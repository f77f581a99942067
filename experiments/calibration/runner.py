"""``ogrit-sim calibrate SCENARIO --recordings DIR --out calibrated.toml [--budget N] [--seed N] [--jobs N]``.

Fits one scenario's simulated drivers to the user's own recordings of the place and writes a scenario
overlay (``--overlay calibrated.toml`` on ``simulate``, ``demo``, ``experiment ...`` and ``realism``):

1. reads the recordings (:mod:`experiments.realism.recorded`: a recording of another place is an error)
   and measures every realism statistic on them;
2. *counts* the demand from the tracks (:mod:`experiments.calibration.counts`): arrival rate per entry,
   turning shares, class mix, car sizes; these are not searched;
3. *fits* the driver parameters (:data:`~experiments.calibration.objective.PARAMETERS`), ``--budget``
   trials, each a ``--duration`` s SUMO run with the counted demand, ``--jobs`` at a time on the
   executor: with ``--objective moments`` (the default) one statistic per parameter in units of its
   sampling error (:mod:`~experiments.calibration.moments`), by a sequential linear metamodel
   (:mod:`~experiments.calibration.metamodel`); with ``--objective distributions`` the scaled
   Wasserstein distance of sixteen distributions (:mod:`~experiments.calibration.objective`), by an
   Optuna sampler (:mod:`~experiments.calibration.search`, ``--sampler``);
4. after every trial prints a progress line, rewrites ``STATE/history.json`` and, when the trial is the
   best so far, the overlay ``--out`` (atomically); at the end writes the answer's overlay. A killed run
   resumes from its finished trials;
5. *checks* the answer (:mod:`~experiments.calibration.check`): the scenario's own and the calibrated drivers
   once more on one longer run with another seed (``--check-duration``, ``--check-seed``); the overlay's
   header and the command's checks say whether the calibration holds there (``FAILED`` and why, when
   the calibrated drivers do worse or jam).

The overlay carries the counted ``[demand]``, ``[entry_rates]`` and ``[turning."ENTRY"]`` tables and the
fitted ``[drivers]``, with the provenance, the objective and its values before and after in its header
comments.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Any

from experiments.registry import register_experiment
from ogrit_sim.commands import out_file, positive_int, seed_int, warmup_s


def add_arguments(parser) -> None:
    parser.add_argument("scenario", metavar="SCENARIO", help="scenario name (heckstrasse, rdb1, ...) or .toml file")
    parser.add_argument("--out", type=out_file, required=True, metavar="FILE",
                        help="the overlay to write (TOML); the trials go to FILE's stem + .calibration/")
    parser.add_argument("--budget", type=positive_int, default=60, metavar="N",
                        help="trials in all, resumed ones included (default: 60)")
    parser.add_argument("--objective", choices=("moments", "distributions"), default="moments",
                        help="moments: least squares on one statistic per parameter, in units of the recordings' "
                             "own sampling error; distributions: the sixteen statistics' scaled W1 distances, "
                             "searched by an Optuna sampler (default: moments)")
    parser.add_argument("--sampler", choices=("cmaes", "tpe"), default=None,
                        help="with --objective distributions: Optuna's CMA-ES, started at the scenario's own "
                             "drivers, or TPE (default: cmaes)")
    parser.add_argument("--check-duration", type=warmup_s, default=None, metavar="S",
                        help="[s] the check: the scenario's own and the calibrated drivers once more on one run this "
                             "long with another seed; the calibration holds if the calibrated ones do better there "
                             "and jam no more (default: 4 x --duration; 0: no check)")
    parser.add_argument("--check-seed", type=seed_int, default=None, metavar="N",
                        help="seed of the check's runs (default: --seed + 1000; not the trials' seed)")


def overlay_text(name: str, tables: dict[str, Any], header: list[str]) -> str:
    """The overlay's TOML: ``scenario``, then ``[demand]``, ``[drivers]``, ``[entry_rates]``, ``[turning."E"]``."""
    def value(v) -> str:
        return repr(round(float(v), 6))

    lines = [f"# {h}" for h in header] + [f'scenario = "{name}"', ""]
    for table in ("demand", "drivers", "entry_rates"):
        if tables.get(table):
            lines.append(f"[{table}]")
            lines += [f'"{k}" = {value(v)}' if table == "entry_rates" else f"{k} = {value(v)}"
                      for k, v in tables[table].items()]
            lines.append("")
    for entry, shares in tables.get("turning", {}).items():
        lines.append(f'[turning."{entry}"]')
        lines += [f"{g} = {value(s)}" for g, s in shares.items()]
        lines.append("")
    return "\n".join(lines)


def measure_recordings(scenario, folder: Path, limit: int | None = None, quiet: bool = True):
    """(recordings, their realism measurement) of ``scenario`` in ``folder``."""
    from experiments.realism import recordings
    from ogrit_sim.traffic import NetworkZones, combine, measure

    zones = NetworkZones.from_net(scenario.network_path)
    recs = list(recordings(folder, scenario, limit))
    if not quiet:
        print(f"  {len(recs)} recording(s) of {scenario.name}, {sum(r.duration for r in recs):.0f} s",
              file=sys.stderr, flush=True)
    return recs, combine([measure(r.tracks, r.frame_rate, zones.in_junction, zones.lane_offset) for r in recs])


def setup_of(scenario, args, counted, recorded_profile, recorded_moments=None) -> dict[str, Any]:
    """What every trial compares against (``setup.json``; see :mod:`experiments.calibration.search`)."""
    from experiments.calibration.objective import PARAMETERS

    defaults = {p.name: getattr(scenario.drivers, p.name) for p in PARAMETERS}
    tables = counted.overlay_tables()
    objective = getattr(args, "objective", "distributions")
    sampler = "metamodel" if objective == "moments" else (args.sampler or "cmaes")
    return {"scenario": scenario.name, "seed": args.seed, "duration": args.duration, "sampler": sampler,
            "objective": objective, "tables": tables,
            "recorded": recorded_profile, "recorded_moments": recorded_moments,
            "parameters": [[p.name, p.low, p.high] for p in PARAMETERS], "defaults": defaults,
            "param_decimals": _decimals(objective),
            "trial": {"scenario": str(args.scenario), "seed": args.seed, "duration": args.duration,
                      "tables": tables, "recorded": recorded_profile, "recorded_moments": recorded_moments,
                      "objective": objective}}


def _decimals(objective: str) -> int | None:
    """The decimals a moments fit rounds its trials' parameters to (None: the Optuna search does not round)."""
    from experiments.calibration.metamodel import DECIMALS

    return DECIMALS if objective == "moments" else None


@register_experiment("calibrate", help="fit the simulated drivers of a scenario to your own recordings",
                     description="Count the demand (arrival rate per entry, turning shares, class mix, car sizes) "
                                 "from your inD/rounD/openDD recordings of a scenario and fit the driver "
                                 "parameters (--budget short SUMO runs) to them: by least squares on one statistic "
                                 "per parameter (--objective moments, the default), or by an Optuna sampler on the "
                                 "distributions of 'ogrit-sim realism' (--objective distributions). Writes a "
                                 "scenario overlay for --overlay, then checks it against the scenario's own drivers "
                                 "on a longer run with another seed (--check-duration); resumable.",
                     flags=("jobs", "seed", "executor", "ray_address", "quiet", "recordings", "duration",
                            "max_recordings"),
                     defaults={"duration": 1800.0}, command=True)
def run(args) -> dict[str, Any]:
    from experiments.calibration.counts import count
    from experiments.calibration.metamodel import fit
    from experiments.calibration.moments import MIN_SAMPLES, MOMENTS, measure_moments
    from experiments.calibration.objective import PARAMETERS, profile, run_trial
    from experiments.calibration.search import (SETUP_KEYS, best, check_setup, import_optuna, search, state_dir,
                                                write_history)
    from experiments.executors import make_executor
    from experiments.provenance import provenance
    from recognizer.atomic import write_text
    from recognizer.scenario import load_scenario

    if args.objective == "distributions":
        import_optuna()  # the missing extra is named before anything runs
        if (args.sampler or "cmaes") == "cmaes":
            _check_cmaes()
    elif args.sampler is not None:
        raise _user_error(f"--sampler {args.sampler} chooses the search of --objective distributions; "
                          "--objective moments fits by least squares")
    check_duration, check_seed = _check_args(args)
    if args.recordings is None:
        raise _user_error("calibrate needs --recordings DIR (your recordings of the scenario's place)")
    if not Path(args.recordings).is_dir():
        raise _user_error(f"--recordings {args.recordings}: no such folder")
    sc = load_scenario(args.scenario)
    recs, real = measure_recordings(sc, Path(args.recordings), args.max_recordings, args.quiet)
    counted = count(sc, recs)
    moments = measure_moments(real.values, sc.demand.speed_limit)
    if args.objective == "moments" and all(m["value"] is None for m in moments.values()):
        raise _user_error(f"{sc.name}: the recordings hold too few samples for any moment (at least "
                          f"{MIN_SAMPLES} samples of a statistic); give more recordings")
    setup = setup_of(sc, args, counted, profile(real.values), moments)
    state = state_dir(Path(args.out))
    state.mkdir(parents=True, exist_ok=True)
    check_setup(state, {k: setup[k] for k in SETUP_KEYS})
    executor = make_executor(args.executor, workers=args.jobs, ray_address=args.ray_address)
    prov = provenance(seed=args.seed)
    t0 = time.perf_counter()
    shown = {"best": None}

    def on_trial(trial, trials) -> None:
        b = best(trials)
        write_history(state, trials)
        if b is not None and b is trial:
            write_text(args.out, overlay_text(sc.name, {**setup["tables"], "drivers": _rounded(b.params)},
                                              _header(prov, trials, b, setup["objective"])))
        if not args.quiet:
            v = "failed" if trial.value is None else f"{trial.value:.4f}"
            print(f"  trial {trial.number + 1}/{args.budget}: {v}  (best {b.value:.4f} at trial {b.number + 1}" if b
                  else f"  trial {trial.number + 1}/{args.budget}: {v}  (no finished trial yet",
                  f"; {trial.record.get('seconds', 0):.0f} s, {time.perf_counter() - t0:.0f} s in all)",
                  sep="", file=sys.stderr, flush=True)

    if args.objective == "moments":
        trials, b = fit(setup, state, budget=args.budget, executor=executor, trial_fn=run_trial, on_trial=on_trial,
                        parameters=PARAMETERS, moment_names=[m.name for m in MOMENTS])
        if b is None or b.value is None:  # the budget ran out before the final trial, or it failed
            b = best(trials)
    else:
        trials = search(setup, state, budget=args.budget, seed=args.seed, executor=executor, trial_fn=run_trial,
                        on_trial=on_trial, parameters=PARAMETERS, sampler=args.sampler or "cmaes")
        b = best(trials)
    if b is None:
        raise _user_error(f"calibrate: every trial failed ({trials[-1].record.get('error')}); see {state}")
    # the overlay of the best, written again now that every trial is in: while the search runs it is
    # rewritten at each new best, when how many trials had finished depends on the order they finished in
    write_text(args.out, overlay_text(sc.name, {**setup["tables"], "drivers": _rounded(b.params)},
                                      _header(prov, trials, b, setup["objective"])))
    write_history(state, trials, answer=b.number)
    footer = f"overlay in {args.out}; trials in {state}"
    checked: list[str] = []
    if check_duration > 0:
        checked, ran = _check(setup, trials, b, check_duration, check_seed, executor, state, args.quiet)
        write_text(args.out, overlay_text(sc.name, {**setup["tables"], "drivers": _rounded(b.params)},
                                          _header(prov, trials, b, setup["objective"]) + checked))
        footer += f"; check in {state / 'check.json'}" if ran else ""
    return {"table": _table(sc, setup, trials, b, counted, state),
            "checks": _checks(trials, b, setup["objective"]) + checked, "footer": footer}


def _check_args(args) -> tuple[float, int]:
    """(the check's length [s], 0: none; its seed), from ``--check-duration`` / ``--check-seed`` and their defaults."""
    from experiments.calibration.check import CHECK_FACTOR, CHECK_SEED_OFFSET

    duration = getattr(args, "check_duration", None)
    if duration is None:
        from ogrit_sim.commands import MAX_DURATION

        duration = min(CHECK_FACTOR * args.duration, MAX_DURATION)
    seed = getattr(args, "check_seed", None)
    seed = (args.seed + CHECK_SEED_OFFSET) % 2 ** 31 if seed is None else seed
    if duration > 0 and seed == args.seed:
        raise _user_error(f"--check-seed {seed} is the trials' seed: the check needs a run the fit has not seen")
    return float(duration), int(seed)


def _check(setup, trials, b, duration: float, seed: int, executor, state: Path,
           quiet: bool) -> tuple[list[str], bool]:
    """Run :mod:`~experiments.calibration.check` on the answer ``b`` against the scenario's own drivers (trial 1's
    parameters); returns (its lines, the verdict's last; whether it ran: not when ``b`` is those drivers)."""
    from experiments.calibration.check import run_check, verdict
    from experiments.calibration.objective import run_trial

    first = next((t for t in trials if t.number == 0), None)
    own = _rounded(first.params) if first is not None else _rounded(setup["defaults"])
    if own == _rounded(b.params):
        return [f"check over {duration:g} s: none, the answer is the scenario's own drivers (trial 1)"], False
    if not quiet:
        print(f"  check: the scenario's own and the calibrated drivers on {duration:g} s, seed {seed}",
              file=sys.stderr, flush=True)

    def on_run(label, r) -> None:
        if not quiet:
            v = "failed" if r.get("value") is None else f"{r['value']:.4f}"
            print(f"  check run {label}: {v} ({r.get('teleports')} teleports; {r.get('seconds', 0):.0f} s)",
                  file=sys.stderr, flush=True)

    res = run_check(setup, {"default": own, "calibrated": _rounded(b.params)}, duration, seed, executor, run_trial,
                    state, on_run)
    return verdict(res, setup["objective"])[1], True


def _check_cmaes() -> None:
    try:
        import cmaes  # noqa: F401
    except ImportError:
        raise _user_error("calibrate --sampler cmaes needs cmaes: pip install 'ogrit-sim[calibrate]'") from None


def _rounded(params: dict[str, float]) -> dict[str, float]:
    """The overlay's ``[drivers]``: each parameter to :data:`~experiments.calibration.metamodel.DECIMALS`
    decimals (a moments fit's trials lie on that grid already, so its answer is written as it was run)."""
    from experiments.calibration.metamodel import DECIMALS

    return {k: round(float(v), DECIMALS) for k, v in params.items()}


def _user_error(msg: str):
    from recognizer.errors import UserError

    return UserError(msg)


def _distance(t) -> float | None:
    """A trial's realism distance (the distributions' objective; trials of before it was recorded apart: its value)."""
    return t.record.get("distance", t.value)


def _header(prov: dict, trials, b, objective: str) -> list[str]:
    return ["ogrit-sim scenario overlay written by 'ogrit-sim calibrate'",
            f"command: {prov['command']}", f"version {prov['version']}, commit {prov['commit']}, seed {prov['seed']}",
            f"objective: {objective}"] + _checks(trials, b, objective)


def _table(sc, setup, trials, b, counted, state=None) -> str:
    """The parameters before and after; with the moments' metamodel, how far a 10 % step of each moves the
    moments (the last round's slopes), in the moments' standard errors (below 2: the recordings do not inform it)."""
    model = None
    if state is not None and setup.get("objective") == "moments":
        from experiments.calibration.metamodel import read_metamodel

        model = read_metamodel(state)
    head = ("parameter", "scenario", "calibrated") + (("10 % step moves the moments by [se]",) if model else ())
    rows = [head]
    moved = {}
    if model:
        import numpy as np

        from experiments.calibration.moments import identifiability

        slopes = np.array([[np.nan if v is None else v for v in row] for row in model["slopes"]], float)
        se = np.array([np.nan if v is None else v for v in model["se"]], float)
        use = np.all(np.isfinite(slopes), axis=1) & np.isfinite(se) & (se > 0)
        steps = 0.1 * np.abs(np.asarray(model["centre"], float))
        moved = dict(zip(model["parameters"], identifiability(slopes[use] / se[use, None], steps)))
    for k, v in b.params.items():
        row = (k, f"{setup['defaults'][k]:.4g}", f"{v:.4g}")
        rows.append(row + ((f"{moved[k]:.1f}" + ("" if moved[k] >= 2 else " (not informed)"),) if k in moved else
                           (("-",) if model else ())))
    pad = ("",) if model else ()
    rows.append(("rate_veh_h (counted)", f"{sc.demand.rate_veh_h:.4g}", f"{sum(counted.entry_rates.values()):.4g}") + pad)
    rows.append(("truck_share (counted)", f"{sc.demand.truck_share:.3g}", f"{counted.truck_share:.3g}") + pad)
    w = [max(len(r[i]) for r in rows) for i in range(len(head))]
    return "\n".join("  ".join(c.ljust(w[i]) for i, c in enumerate(r)).rstrip() for r in rows)


def _checks(trials, b, objective: str = "distributions", first=None) -> list[str]:
    """The objective and the realism distance, with the scenario's own drivers (trial 1) and calibrated."""
    first = first if first is not None else next((t for t in trials if t.number == 0), None)
    out = []

    def line(what: str, before, after) -> str:
        if before is None:
            return f"{what} {after:.4f} (best of {len(trials)} trials)"
        drop = 100.0 * (1.0 - after / before) if before > 0 else 0.0
        return f"{what}: {before:.4f} with the scenario's own drivers (trial 1) -> {after:.4f} calibrated " \
               f"(trial {b.number + 1} of {len(trials)}, {drop:.0f} % lower)"

    f_ok = first is not None and first.value is not None
    if objective == "moments":
        out.append(line("moments' squared residuals [se^2]", first.value if f_ok else None, b.value))
    d_b = _distance(b)
    if d_b is not None:
        out.append(line("realism distance", _distance(first) if f_ok else None, d_b))
    return out


__all__ = ["add_arguments", "measure_recordings", "overlay_text", "run", "setup_of"]
