"""Which driver parameters the calibration's objective can tell apart (issue 23's recovery, explained).

``calibration_recovery.py`` asks ``ogrit-sim calibrate`` to recover each parameter within 10 %. That
is only possible where a 10 % error moves the objective by more than the trial-to-trial noise. This
script measures it at the known parameters of a recovery run: for every fitted parameter it runs the
objective's trial (:func:`experiments.calibration.objective.run_trial`, the recovery run's trial length,
recorded profile and counted demand) with that parameter ``--step`` (10 %) above and below its known value,
each with ``--seeds`` trial seeds, and the known parameters themselves with the same seeds (common random
numbers: the pairs share their traffic draw). Per parameter and direction it prints the rise of the
distance over the known parameters' (mean over seeds and its standard error) and whether it stands out of
the noise (mean > 2 standard errors), and per statistic of the objective which parameters move it. A
parameter whose 10 % steps do not stand out cannot be recovered within 10 % by any search on this objective
at this trial length: the limit lies in the measurements, not in the optimiser.

    python benchmarks/calibration_sensitivity.py --work DIR [--scenarios heckstrasse,neuweiler] [--step 0.1]
        [--seeds 3] [--jobs 2] [--duration S] [--json-out FILE]

``DIR`` is a ``calibration_recovery.py --work`` folder (its ``truth_SCENARIO.toml`` and
``calibrated_SCENARIO.calibration/setup.json``); trials run on local processes. The objective is the
recovery run's (its ``setup.json``): the distributions' distance (sixteen scaled W1), or for a run of
``--objective moments`` (the default of ``calibrate``) the sum of squared residuals of the moments
(:mod:`experiments.calibration.moments`, in units of their sampling error [se]). For the moments it also
gives each moment's paired *shift* [se] per step: how many of its standard errors a 10 % step moves it.
A parameter whose own moment a step shifts by less than about 2 se is lost in the recording's noise.
"""

from __future__ import annotations

import argparse
import functools
import json
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


@functools.lru_cache(maxsize=4)
def _recorded(name: str, work: Path):
    """(scenario, the realism samples of the recovery run's recording ``WORK/recordings/NAME``), measured once
    for both :func:`recorded_profile` and :func:`recorded_moments`."""
    from experiments.calibration.runner import measure_recordings
    from recognizer.scenario import load_scenario

    sc = load_scenario(name)
    return sc, measure_recordings(sc, work / "recordings")[1].values


def recorded_profile(name: str, work: Path) -> dict:
    """The objective's profile of the recovery run's recording (``WORK/recordings/NAME``), measured with
    the current statistics: the run's ``setup.json`` holds the profile of the objective it ran with."""
    from experiments.calibration.objective import profile

    return profile(_recorded(name, work)[1])


def recorded_moments(name: str, work: Path) -> dict:
    """The moments of the recovery run's recording (``WORK/recordings/NAME``), measured with the current
    statistics, as ``calibrate --objective moments`` measures them."""
    from experiments.calibration.moments import measure_moments

    sc, values = _recorded(name, work)
    return measure_moments(values, sc.demand.speed_limit)


def trial_specs(name: str, work: Path, step: float, seeds: int,
                duration: float | None = None) -> tuple[list[dict], dict]:
    """The trials of one scenario: (specs, the known parameters); each spec's ``number`` encodes
    (parameter or ``None``, direction, seed) in ``key``. ``duration`` [s]: the trials' length (None:
    the recovery run's)."""
    from experiments.calibration.objective import PARAMETERS
    from recognizer.scenario import apply_overlay, load_scenario, read_overlay

    setup_path = work / f"calibrated_{name}.calibration" / "setup.json"
    truth_path = work / f"truth_{name}.toml"
    if not setup_path.is_file() or not truth_path.is_file():
        raise SystemExit(f"{work}: no recovery run of {name} (run calibration_recovery.py --work {work} first)")
    setup = json.loads(setup_path.read_text(encoding="utf-8"))
    recorded = recorded_profile(name, work)
    objective = setup.get("objective", "distributions")  # files of before --objective: distributions
    extra = {"objective": "moments", "recorded_moments": recorded_moments(name, work)} if objective == "moments" \
        else {}
    truth_sc = apply_overlay(load_scenario(name), read_overlay(truth_path))
    truth = {p.name: float(getattr(truth_sc.drivers, p.name)) for p in PARAMETERS}
    bounds = {p.name: (p.low, p.high) for p in PARAMETERS}
    specs = []
    for k in range(seeds):
        cases = [(None, 0)] + [(p.name, d) for p in PARAMETERS for d in (-1, 1)]
        for param, d in cases:
            params = dict(truth)
            if param is not None:
                lo, hi = bounds[param]
                params[param] = min(max(truth[param] * (1.0 + d * step), lo), hi)
            specs.append({"scenario": name, "seed": int(setup["seed"]) + k,
                          "duration": float(duration or setup["duration"]),
                          "tables": setup["tables"], "recorded": recorded, "number": len(specs),
                          "params": params, "key": (param, d, k), **extra})
    return specs, truth


def moment_parts(result: dict) -> dict:
    """A moments trial's result with ``parts`` its squared residual per moment (what its ``value`` sums)
    and ``shifts`` the signed residuals [se]; a distributions trial's unchanged."""
    from experiments.calibration.moments import NAMES

    if result.get("residuals") is None:
        return result
    r = [float(x) for x in result["residuals"]]
    return {**result, "parts": {n: x * x for n, x in zip(NAMES, r)}, "shifts": dict(zip(NAMES, r))}


def noise_weights(recorded: dict) -> dict[str, float]:
    """Per statistic, the factor that turns its part of the objective (W1 / recorded std) into W1 / its
    split-half sampling noise (:func:`experiments.calibration.objective.split_half_noise`): the
    inverse-noise weighting of the method of simulated moments. A statistic without a noise estimate
    keeps weight 1."""
    out = {}
    for st, p in recorded.items():
        noise = p.get("noise")
        out[st] = p["std"] / noise if noise and p.get("std") else 1.0
    return out


def _mean_sem(xs: list[float]) -> tuple[float, float]:
    return statistics.fmean(xs), (statistics.stdev(xs) / len(xs) ** 0.5 if len(xs) > 1 else float("nan"))


def summarise(specs: list[dict], results: dict[int, dict], seeds: int) -> dict:
    """Per parameter and direction: the paired rise of the distance over the known parameters' (mean,
    standard error over seeds, per statistic), and the noise of the known parameters' distance. A
    statistic *sees* a parameter when both steps raise its part by more than 2 standard errors; the
    verdict is also given for the objective weighted by :func:`noise_weights` (the same trials)."""
    moments = bool(specs) and specs[0].get("objective") == "moments"
    weights = noise_weights(specs[0]["recorded"]) if specs and specs[0].get("recorded") and not moments else {}
    base = {s["key"][2]: results[s["number"]] for s in specs if s["key"][0] is None}
    floor = [base[k]["value"] for k in range(seeds)]
    rows = {}
    for s in specs:
        param, d, k = s["key"]
        if param is None:
            continue
        r, b = results[s["number"]], base[k]
        row = rows.setdefault(param, {}).setdefault("up" if d > 0 else "down",
                                                    {"value": s["params"][param], "rise": [], "parts": []})
        row["rise"].append(r["value"] - b["value"])
        row["parts"].append({st: r["parts"][st] - b["parts"][st] for st in b["parts"]})
        if moments:
            row.setdefault("shifts", []).append({m: r["shifts"][m] - b["shifts"][m] for m in b["shifts"]})
    for param, dirs in rows.items():
        for row in dirs.values():
            rise = row.pop("rise")
            parts = row.pop("parts")
            row["rise_mean"], row["rise_sem"] = _mean_sem(rise)
            row["stands_out"] = bool(row["rise_mean"] > 2 * row["rise_sem"]) if len(rise) > 1 else None
            row["parts_mean"] = {st: statistics.fmean(p[st] for p in parts) for st in parts[0]}
            row["parts_sem"] = {st: _mean_sem([p[st] for p in parts])[1] for st in parts[0]}
            if moments:
                shifts = row.pop("shifts")
                row["shift_mean"] = {m: statistics.fmean(x[m] for x in shifts) for m in shifts[0]}
                row["shift_sem"] = {m: _mean_sem([x[m] for x in shifts])[1] for m in shifts[0]}
                continue
            weighted = [sum(weights.get(st, 1.0) * v for st, v in p.items()) for p in parts]
            m, se = _mean_sem(weighted)
            row["weighted"] = {"rise_mean": m, "rise_sem": se, "stands_out": bool(m > 2 * se) if len(rise) > 1 else None}
        dirs["identifiable"] = all(dirs[x]["stands_out"] for x in ("up", "down"))
        if moments:
            from experiments.calibration.moments import MOMENTS

            dirs["own_moment"] = next((m.name for m in MOMENTS if m.parameter == param), None)
        else:
            dirs["identifiable_weighted"] = all(dirs[x]["weighted"]["stands_out"] for x in ("up", "down"))
        dirs["seen_by"] = [st for st in dirs["up"]["parts_mean"]
                           if all(dirs[x]["parts_mean"][st] > 2 * dirs[x]["parts_sem"][st] for x in ("up", "down"))]
    return {"floor": {"values": floor, "mean": statistics.fmean(floor),
                      "sd": statistics.stdev(floor) if len(floor) > 1 else float("nan")}, "parameters": rows,
            "weights": weights, "objective": "moments" if moments else "distributions"}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--work", type=Path, required=True, help="a calibration_recovery.py --work folder")
    ap.add_argument("--scenarios", default="heckstrasse,neuweiler")
    ap.add_argument("--step", type=float, default=0.10, help="relative step of each parameter (the 10 %% tolerance)")
    ap.add_argument("--seeds", type=int, default=3, help="trial seeds (the recovery run's seed and the next ones)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--duration", type=float, default=None,
                    help="[s] simulated per trial (default: the recovery run's trial length)")
    ap.add_argument("--json-out", type=Path, default=None)
    args = ap.parse_args(argv)
    if not 0 < args.step < 1 or args.seeds < 2 or args.jobs < 1:
        ap.error("--step must lie in (0, 1), --seeds be >= 2 (a standard error needs two) and --jobs >= 1")
    if args.duration is not None and not 60.0 <= args.duration <= 86400.0:
        ap.error("--duration must lie in [60, 86400] s")
    from experiments.calibration.objective import OBJECTIVE_STATS, run_trial
    from experiments.executors import LocalExecutor

    out = {}
    for name in args.scenarios.split(","):
        specs, truth = trial_specs(name, args.work, args.step, args.seeds, args.duration)
        t0 = time.perf_counter()
        results = {}
        for i, r in LocalExecutor(args.jobs).map_unordered(run_trial, [{k: v for k, v in s.items() if k != "key"}
                                                                       for s in specs]):
            if r.get("value") is None:
                raise SystemExit(f"{name}: trial {i} failed: {r.get('error')}")
            results[specs[i]["number"]] = moment_parts(r)
        summary = summarise(specs, results, args.seeds)
        summary.update(truth=truth, wall_s=round(time.perf_counter() - t0, 1), trials=len(specs),
                       duration=specs[0]["duration"])
        out[name] = summary
        fl = summary["floor"]
        moments = summary["objective"] == "moments"
        what = "the moments' objective [se^2]" if moments else "distance"
        print(f"\n{name}: {len(specs)} trials of {summary['duration']:g} s in {summary['wall_s']:.0f} s; {what} at the "
              f"known parameters {fl['mean']:.3f} (sd {fl['sd']:.3f} over {args.seeds} trial seeds)")
        print(f"  {'parameter':18s} {'known':>7s}  rise of the {what} for -{100 * args.step:.0f} % / "
              f"+{100 * args.step:.0f} % (mean ± se over seeds)   identifiable at {100 * args.step:.0f} %")
        for param, dirs in summary["parameters"].items():
            cells = "   ".join(f"{dirs[x]['rise_mean']:+.3f} ± {dirs[x]['rise_sem']:.3f}" for x in ("down", "up"))
            own = dirs.get("own_moment")
            shift = f"   its moment {own} shifts {dirs['down']['shift_mean'][own]:+.2f} / " \
                f"{dirs['up']['shift_mean'][own]:+.2f} se" if own else ""
            print(f"  {param:18s} {truth[param]:7.3g}  {cells}   {'yes' if dirs['identifiable'] else 'no'}{shift}")
        if moments:
            print("  the moments each parameter shifts most (paired shift of the residual [se], -step / +step):")
            for param, dirs in summary["parameters"].items():
                top = sorted(dirs["up"]["shift_mean"], key=lambda m: -abs(dirs["up"]["shift_mean"][m]
                                                                          - dirs["down"]["shift_mean"][m]))[:3]
                print(f"    {param:18s} " + ", ".join(f"{m} {dirs['down']['shift_mean'][m]:+.2f} / "
                                                       f"{dirs['up']['shift_mean'][m]:+.2f}" for m in top))
            continue
        print("  weighted by the inverse split-half noise of each statistic (the same trials):")
        for param, dirs in summary["parameters"].items():
            cells = "   ".join(f"{dirs[x]['weighted']['rise_mean']:+.2f} ± {dirs[x]['weighted']['rise_sem']:.2f}"
                               for x in ("down", "up"))
            print(f"  {param:18s} {cells}   {'yes' if dirs['identifiable_weighted'] else 'no'};"
                  f" seen by: {', '.join(dirs['seen_by']) or 'no statistic'}")
        print("  the statistics each parameter moves most (mean rise of its scaled W1 over both steps):")
        for param, dirs in summary["parameters"].items():
            both = {st: (dirs["down"]["parts_mean"][st] + dirs["up"]["parts_mean"][st]) / 2 for st in OBJECTIVE_STATS}
            top = sorted(both, key=both.get, reverse=True)[:3]
            print(f"    {param:18s} " + ", ".join(f"{st} {both[st]:+.3f}" for st in top))
    if args.json_out:
        from experiments.provenance import provenance
        from recognizer.atomic import write_json

        write_json(args.json_out, {"benchmark": "calibration_sensitivity", "scenarios": out,
                                   "settings": {k: v for k, v in vars(args).items() if not isinstance(v, Path)},
                                   "provenance": provenance(seed=0)})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
