"""Parameter recovery of ``ogrit-sim calibrate`` (issue 23's acceptance).

For each scenario: simulate ``--truth-duration`` s (default 30 min) of its traffic with known,
non-default drivers and turning split (:data:`TRUTH`, seed ``--truth-seed``) and write it as a
recording; calibrate the scenario's own parameters against that recording (``--objective``, default
``moments``; ``--budget`` trials of ``--duration`` s, ``--jobs`` at a time); then report, per parameter, the truth, the scenario's
default, the recovered value and its relative error (turning shares: the absolute error), the
realism distance of the default and of the calibrated parameters (trial 1 and the best trial), the
objective's value at both and at the known parameters, and
the wall time of the calibration (of this invocation: a resumed calibration counts only the trials it ran;
``trial_seconds`` sums every trial's own time).

The trials' distances come from the trials' own seed and length: the search chose the calibrated
parameters on them, so their drop is measured on the draw it was fitted to. ``--eval-duration`` (default
7200 s) and ``--eval-seed`` (default 1000, a seed no trial uses) are ``calibrate``'s ``--check-duration``
and ``--check-seed``: its check (:mod:`experiments.calibration.check`) runs the scenario's drivers and the
calibrated ones once more on one independent run of that length against the same recording, and the
benchmark runs the known parameters on the same run: the ``eval`` block, whose drop is the out-of-sample
one (whose run at the known parameters is the floor the recording's own sampling noise sets, with the
simulation's noise made small), with each run's teleports and the check's verdict. ``wall_s`` is the
whole command, ``fit_wall_s`` the same without the check (the acceptance's 60 trials). ``--eval-duration 0``
leaves it out (no check). Draws the recorded, default and calibrated distributions side by side
(``--figure-dir``, ``calibration_recovery_SCENARIO.png``, the figure of ``docs/guide/calibration.md``).

    python benchmarks/calibration_recovery.py [--scenarios heckstrasse,neuweiler] [--budget 60] [--jobs 2]
        [--objective moments|distributions] [--sampler cmaes|tpe] [--duration 1800] [--truth-duration 1800]
        [--truth-drivers KEY=V,...] [--eval-duration 7200] [--eval-seed 1000] [--work DIR] [--figure-dir DIR]
        [--json-out PATH]

Acceptance (issue 23): every parameter within 10 %, turning shares within 0.03, the distance 80 % lower,
60 trials within 15 minutes on 2 cores.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

TRUTH_DRIVERS = {"speed_factor_mean": 0.9, "speed_factor_dev": 0.05, "decel": 2.0, "tau": 1.4}
"""The known drivers of the recording (the other fitted parameters keep the scenario's values)."""
TRUTH_TURNING = {"heckstrasse": {"e0": {0: 0.6, 1: 0.4}}, "neuweiler": {"e3": {0: 0.3, 1: 0.3, 2: 0.4}}}
"""The changed turning split of one entry per scenario (the scenario's priors give 0.39/0.61 and 0.12/0.22/0.66)."""
SHARE_TOL, PARAM_TOL, DROP_MIN, WALL_MAX = 0.03, 0.10, 0.80, 900.0


def truth_overlay(name: str, path: Path, drivers: dict | None = None) -> Path:
    """The known parameters' overlay: :data:`TRUTH_DRIVERS` with ``drivers`` over them, and the turning split."""
    from experiments.calibration.runner import overlay_text

    tables = {"drivers": {**TRUTH_DRIVERS, **(drivers or {})},
              "turning": {e: {str(g): s for g, s in sh.items()} for e, sh in TRUTH_TURNING.get(name, {}).items()}}
    path.write_text(overlay_text(name, tables, ["the known parameters of the recovery benchmark"]), encoding="utf-8")
    return path


def run_one(name: str, args, work: Path) -> dict:
    from ogrit_sim.cli import main as cli
    from recognizer.scenario import load_scenario

    truth = truth_overlay(name, work / f"truth_{name}.toml", args.truth_drivers)
    rec_dir = work / "recordings" / name
    if not any(rec_dir.glob("*_tracks.csv")) and not any(rec_dir.glob("*.sqlite")):
        rc = cli(["simulate", name, "--duration", str(args.truth_duration), "--seed", str(args.truth_seed),
                  "--out", str(rec_dir), "--overlay", str(truth), "--no-parked", "--quiet"])
        if rc:
            raise SystemExit(f"simulate {name} failed ({rc})")
    out = work / f"calibrated_{name}.toml"
    t0 = time.perf_counter()
    rc = cli(["calibrate", name, "--recordings", str(work / "recordings"), "--out", str(out), "--budget",
              str(args.budget), "--duration", str(args.duration), "--jobs", str(args.jobs), "--seed", str(args.seed),
              "--objective", args.objective, "--check-duration", str(args.eval_duration),
              "--check-seed", str(args.eval_seed)]
             + (["--sampler", args.sampler] if args.objective == "distributions" else [])
             + (["--quiet"] if args.quiet else []))
    wall = time.perf_counter() - t0
    if rc:
        raise SystemExit(f"calibrate {name} failed ({rc})")
    base = load_scenario(name)
    true_sc = load_scenario(name)
    from recognizer.scenario import apply_overlay, read_overlay

    true_sc = apply_overlay(base, read_overlay(truth))
    cal = apply_overlay(base, read_overlay(out))
    hdoc = json.loads((out.with_name(out.stem + ".calibration") / "history.json").read_text())
    history = hdoc["trials"]
    from experiments.calibration.objective import PARAMETERS

    params = []
    for p in PARAMETERS:
        t, d, c = (getattr(s.drivers, p.name) for s in (true_sc, base, cal))
        err = abs(c - t) / abs(t) if t else abs(c - t)
        params.append({"name": p.name, "truth": t, "default": d, "calibrated": c, "rel_error": round(err, 4),
                       "ok": err <= PARAM_TOL})
    shares = []
    truth_turn, cal_turn = dict(true_sc.turning), dict(cal.turning)
    realised = _realised_shares(true_sc, args)
    for entry, sh in truth_turn.items():
        for g, s in enumerate(sh):
            if s > 0:
                c = cal_turn.get(entry, (0.0,) * len(sh))[g]
                r = realised[entry].get(g, 0.0)
                shares.append({"entry": entry, "goal": g, "truth": s, "calibrated": c, "abs_error": round(abs(c - s), 4),
                               "ok": abs(c - s) <= SHARE_TOL, "realised": round(r, 4),
                               "abs_error_realised": round(abs(c - r), 4),
                               "vehicles": realised[entry]["n"]})
    done = [h for h in history if h["value"] is not None]
    best_trial = next((h for h in history if h["number"] == hdoc.get("answer")), None) \
        or min(done, key=lambda h: (h["value"], h["number"]))  # the overlay's trial
    before, after = history[0]["distance"], best_trial["distance"]
    drop = 1.0 - after / before if before else 0.0
    at_truth = _at_truth(out, true_sc)
    floor = at_truth.get("distance")
    evaluation = _evaluate(out, true_sc, args) if args.eval_duration > 0 else None
    fig = _figure(name, base, cal, work, args) if args.figure_dir else None
    trial_s = sum(h["seconds"] or 0.0 for h in history)
    fit_wall = wall - (evaluation["check_wall_s"] if evaluation else 0.0)  # the trials' part of the command's time
    return {"scenario": name, "trials": len(history), "wall_s": round(wall, 1), "fit_wall_s": round(fit_wall, 1),
            "trial_seconds": round(trial_s, 1), "distance_default": before,
            "distance_calibrated": after, "distance_truth": floor, "drop": round(drop, 4), "drop_ok": drop >= DROP_MIN,
            "drop_at_truth": round(1.0 - floor / before, 4) if before and floor is not None else None,
            "wall_ok": fit_wall <= WALL_MAX, "parameters": params, "turning": shares,
            "rate_veh_h": {"truth": true_sc.demand.rate_veh_h, "counted": cal.demand.rate_veh_h},
            "figure": fig.name if fig else None, "objective": args.objective,
            "objective_default": history[0]["value"], "objective_calibrated": best_trial["value"],
            "objective_truth": at_truth.get("value"), "eval": evaluation}


def _realised_shares(true_sc, args) -> dict[str, dict]:
    """Per entry: the split the known recording really drew (its demand, seed ``--truth-seed``): the truth
    counting can recover; the nominal split differs from it by the recording's sampling noise."""
    from ogrit_sim.demand import sample_vehicles

    flat, vehicles = sample_vehicles(true_sc, duration=args.truth_duration, seed=args.truth_seed)
    out: dict[str, dict] = {}
    for v in vehicles:
        r = flat[v.route]
        d = out.setdefault(r.entry, {"n": 0})
        d["n"] += 1
        if r.goal is not None:
            d[r.goal] = d.get(r.goal, 0) + 1
    for d in out.values():
        labelled = sum(k for g, k in d.items() if g != "n")
        for g in [g for g in d if g != "n"]:
            d[g] = d[g] / labelled
    return out


def _at_truth(out: Path, true_sc) -> dict:
    """The trial at the known parameters (the same trial seed and duration): its realism distance is the floor
    that the recording's own sampling noise sets, below which no calibration can go; its value the objective's."""
    from experiments.calibration.objective import PARAMETERS, run_trial

    setup = json.loads((out.with_name(out.stem + ".calibration") / "setup.json").read_text())
    spec = {k: setup.get(k) for k in ("seed", "duration", "tables", "recorded", "recorded_moments", "objective")}
    spec.update(scenario=true_sc.name, number=-1, params={p.name: getattr(true_sc.drivers, p.name) for p in PARAMETERS})
    return run_trial(spec)


def _evaluate(out: Path, true_sc, args) -> dict:
    """The out-of-sample block: ``calibrate``'s own check (:mod:`experiments.calibration.check`: the scenario's
    drivers and the calibrated ones on one independent run of ``--eval-duration`` s, seed ``--eval-seed``, read
    from ``STATE/check.json``) and the known parameters on the same run. Returns ``{"duration", "seed",
    "distance": {label: d}, "teleports": {label: n}, "drop", "drop_ok", "drop_at_truth", "holds", "verdict",
    "check_wall_s"}`` (the drops from ``default``; ``holds``/``verdict``: the check's)."""
    from experiments.calibration.check import run_check, verdict
    from experiments.calibration.objective import PARAMETERS, run_trial
    from experiments.executors import make_executor

    from recognizer.scenario import apply_overlay, load_scenario, read_overlay

    state = out.with_name(out.stem + ".calibration")
    setup = json.loads((state / "setup.json").read_text())
    sets = {"truth": {p.name: getattr(true_sc.drivers, p.name) for p in PARAMETERS}}
    cal = apply_overlay(load_scenario(true_sc.name), read_overlay(out))
    answer = {p.name: float(getattr(cal.drivers, p.name)) for p in PARAMETERS}
    check = json.loads((state / "check.json").read_text()) if (state / "check.json").exists() else None
    if check is not None and check["runs"].get("calibrated", {}).get("params") == answer:
        if (check["duration"], check["seed"]) != (args.eval_duration, args.eval_seed):
            raise SystemExit(f"{state / 'check.json'} holds a check of {check['duration']:g} s, seed {check['seed']}")
        holds, lines = verdict(check, setup["objective"])
    else:  # calibrate checks nothing when its answer is the scenario's own drivers: run them here
        first = json.loads((state / "history.json").read_text())["trials"][0]["params"]  # trial 1: the scenario's
        if {k: round(float(v), 4) for k, v in first.items()} != answer:
            raise SystemExit(f"{state / 'check.json'} is missing or holds the check of another answer than {out}'s")
        sets = {"default": first, "calibrated": answer, **sets}
        check, holds, lines = {"runs": {}, "wall_s": 0.0}, True, ["none: the answer is the scenario's own drivers"]
    more = run_check(setup, sets, args.eval_duration, args.eval_seed,
                     make_executor("local", workers=min(args.jobs, len(sets))), run_trial)
    runs = {**check["runs"], **more["runs"]}
    for label, r in runs.items():
        if r.get("error"):
            raise SystemExit(f"evaluation run {label} failed: {r['error']}")
    dist = {k: runs[k]["distance"] for k in ("default", "calibrated", "truth")}
    before = dist["default"]

    def drop(label: str) -> float | None:
        return round(1.0 - dist[label] / before, 4) if before and dist.get(label) is not None else None

    return {"duration": args.eval_duration, "seed": args.eval_seed, "distance": dist,
            "teleports": {k: runs[k].get("teleports") for k in dist},
            "drop": drop("calibrated"), "drop_ok": (drop("calibrated") or 0.0) >= DROP_MIN,
            "drop_at_truth": drop("truth"), "holds": holds, "verdict": lines[-1], "check_wall_s": check["wall_s"]}


def _figure(name: str, base, cal, work: Path, args) -> Path:
    """The recorded, default and calibrated distributions (one ``--duration`` run each, seed ``--seed``)."""
    from experiments.realism.figure import write
    from experiments.realism.recorded import recordings
    from ogrit_sim.traffic import NetworkZones, combine, measure, simulate_recording

    zones = NetworkZones.from_net(base.network_path)

    def sample(recs):
        m = combine([measure(r.tracks, r.frame_rate, zones.in_junction, zones.lane_offset) for r in recs])
        return m.values, m.stats()

    samples, stats = {}, {}
    samples["recorded"], stats["recorded"] = sample(list(recordings(work / "recordings", base)))
    for label, sc in (("default", base), ("calibrated", cal)):
        run = simulate_recording(sc, duration=args.duration, seed=args.seed)
        samples[label], stats[label] = sample([run.recording])
    Path(args.figure_dir).mkdir(parents=True, exist_ok=True)
    path = write(Path(args.figure_dir), name, samples, stats)
    target = Path(args.figure_dir) / f"calibration_recovery_{name}.png"
    path.replace(target)
    return target


def _drivers(text: str) -> dict[str, float]:
    from experiments.calibration.objective import PARAMETERS

    out = {}
    for item in filter(None, text.split(",")):
        key, _, value = item.partition("=")
        if key not in {p.name for p in PARAMETERS}:
            raise argparse.ArgumentTypeError(f"{key!r} is not a fitted parameter ({', '.join(p.name for p in PARAMETERS)})")
        out[key] = float(value)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenarios", default="heckstrasse,neuweiler")
    ap.add_argument("--budget", type=int, default=60)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--duration", type=float, default=1800.0, help="[s] simulated per trial")
    ap.add_argument("--truth-duration", type=float, default=1800.0, help="[s] of the known recording")
    ap.add_argument("--truth-seed", type=int, default=101)
    ap.add_argument("--truth-drivers", type=_drivers, default={}, metavar="KEY=V,...",
                    help="known parameters over TRUTH_DRIVERS, e.g. accel=2.4,min_gap=2.5 (every fitted parameter "
                         "off the scenario's own value: the calibration's prior then helps none)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--eval-duration", type=float, default=7200.0,
                    help="[s] of the independent run of each parameter set that measures the drop (0: none)")
    ap.add_argument("--eval-seed", type=int, default=1000, help="seed of those runs (no trial uses it)")
    ap.add_argument("--objective", choices=("moments", "distributions"), default="moments")
    ap.add_argument("--sampler", choices=("cmaes", "tpe"), default="cmaes", help="with --objective distributions")
    ap.add_argument("--work", type=Path, default=None, help="folder of the recordings and trials (resumable)")
    ap.add_argument("--figure-dir", type=Path, default=None)
    ap.add_argument("--json-out", type=Path, default=None)
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)
    if args.eval_duration < 0 or args.eval_seed == args.seed:
        ap.error("--eval-duration must be >= 0 and --eval-seed differ from --seed (the trials' seed)")
    work = args.work or Path(tempfile.mkdtemp(prefix="ogrit-calibration-"))
    work.mkdir(parents=True, exist_ok=True)
    rows = [run_one(name, args, work) for name in args.scenarios.split(",")]
    for r in rows:
        print(f"\n{r['scenario']}: {r['trials']} trials in {r['fit_wall_s']:.0f} s; realism distance "
              f"{r['distance_default']:.3f} -> {r['distance_calibrated']:.3f} ({100 * r['drop']:.0f} % lower); at the "
              f"known parameters {r['distance_truth']:.3f} ({100 * (r['drop_at_truth'] or 0):.0f} % lower)")
        for p in r["parameters"]:
            print(f"  {p['name']:18s} truth {p['truth']:.3g}  default {p['default']:.3g}  calibrated "
                  f"{p['calibrated']:.3g}  error {100 * p['rel_error']:.1f} %  {'ok' if p['ok'] else 'MISS'}")
        for s in r["turning"]:
            print(f"  turning {s['entry']} -> goal {s['goal']}: truth {s['truth']:.3f}  counted {s['calibrated']:.3f}"
                  f"  error {s['abs_error']:.3f}  {'ok' if s['ok'] else 'MISS'}; drawn in the recording "
                  f"{s['realised']:.3f} ({s['vehicles']} vehicles), error {s['abs_error_realised']:.3f}")
        ev = r.get("eval")
        if ev:
            d = ev["distance"]
            print(f"  independent run of {ev['duration']:g} s (seed {ev['seed']}): distance {d['default']:.3f} -> "
                  f"{d['calibrated']:.3f} ({100 * (ev['drop'] or 0):.0f} % lower); at the known parameters "
                  f"{d['truth']:.3f} ({100 * (ev['drop_at_truth'] or 0):.0f} % lower); teleports "
                  + ", ".join(f"{k} {n}" for k, n in ev["teleports"].items()) + f"; {ev['verdict']} "
                  f"({ev['check_wall_s']:.0f} s of the command's {r['wall_s']:.0f} s)")
        print(f"  trial time summed {r['trial_seconds']:.0f} s ({r['trial_seconds'] / max(r['trials'], 1):.1f} s a trial)")
        print(f"  rate: truth {r['rate_veh_h']['truth']:.0f} veh/h, counted {r['rate_veh_h']['counted']:.0f} veh/h")
    if args.json_out:
        from experiments.provenance import provenance
        from recognizer.atomic import write_json

        write_json(args.json_out, {"benchmark": "calibration_recovery", "rows": rows,
                                   "settings": {k: v for k, v in vars(args).items() if not isinstance(v, Path)},
                                   "provenance": provenance(seed=args.seed)})
    return 0


if __name__ == "__main__":
    sys.exit(main())
