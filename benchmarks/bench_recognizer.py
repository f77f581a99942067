"""Speed of the online recognizer: ms per target vehicle, with the breakdown.

For each scenario (heckstrasse, bendplatz, neuweiler by default) 30 vehicles drive along
random lane routes (seeded) at 25 Hz; once per second several egos call
``Recognizer.infer`` (the ego's occlusion computation included). The time of one call
divided by its number of targets is one measurement; the static caches of the map (goal
search, lane paths, crossings) are warmed first. The first ego at a time also pays
for the goals and base features of every target (they are shared by the later egos), so
both the "first ego" and the "all egos" figures are printed. The occlusion detector is
also timed alone (ms per ego). Target: <= 1.0 ms median, <= 2.5 ms p95 per target (the
paper's Python: 26 ms); occlusion <= 1 ms per ego.

    python benchmarks/bench_recognizer.py [--model MODEL.json] [--seconds 6] [--egos 3] [--cpu] [--all-features]
        [--json-out FILE]

Without ``--model`` an OGRIT model trained on synthetic samples (seeded) is used.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from recognizer.scenario import load_scenario

from recognizer.synthetic.traffic import RouteTraffic
from recognizer.map.road_map import RoadMap
from recognizer.pipeline import STAGES, Recognizer
from recognizer.synthetic.samples import synthetic_model as _synthetic_model


def synthetic_model(seed: int = 0):
    """OGRIT fitted on random samples whose true goal has a small angle_to_goal (seeded)."""
    return _synthetic_model(n_queries=600, seed=seed)


Traffic = RouteTraffic  # the benchmark's traffic (recognizer.synthetic.traffic)


def bench_scenario(name: str, model, *, seconds: float, egos: int, seed: int, clock=time.perf_counter,
                   all_features: bool = False) -> dict:
    sc = load_scenario(name)
    m = RoadMap.from_scenario(sc)
    traffic = Traffic(m, 30, seed)
    rec = Recognizer(model, m, sc, clock=clock, all_features=all_features)
    rng = np.random.default_rng(seed)
    first, every, occ_ms, stages = [], [], [], {k: [] for k in STAGES}
    # warm the static caches (goal search, lane paths, crossings: the map is static) as after the
    # first seconds of a run; the per-time work (occlusion, features, trees) is what gets timed
    warm = Recognizer(model, m, sc, clock=clock)
    for i in range(0, int(seconds * 25) + 1, 25):
        warm.observe(traffic.frame(i / 25.0))
        for e in range(0, 30, 10):
            warm.infer(f"v{e}")
    for i in range(int(seconds * 25) + 1):
        t = i / 25.0
        frame = traffic.frame(t)
        rec.observe(frame)
        if i % 25 or t < 1.0:
            continue
        for j, ego in enumerate(rng.choice(len(frame), size=egos, replace=False)):
            ego = f"v{ego}"
            t0 = clock()
            rec.detector.for_frame(frame, ego).region  # occlusion alone, region included
            occ_ms.append((clock() - t0) * 1e3)
            t0 = clock()
            res = rec.infer(ego)
            dt = (clock() - t0) * 1e3
            if not res:
                continue
            per = dt / len(res)
            (first if j == 0 else every).append(per)
            for k in STAGES:
                stages[k].append(rec.last_timing_ms[k] / len(res))
    every = first + every
    return {"scenario": name, "first": np.array(first), "all": np.array(every), "occ": np.array(occ_ms),
            "stages": {k: np.array(v) for k, v in stages.items()}, "targets": len(res) if res else 0}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", nargs="+", default=["heckstrasse", "bendplatz", "neuweiler"])
    ap.add_argument("--model", help="a model file (default: OGRIT trained on synthetic samples)")
    ap.add_argument("--seconds", type=float, default=6.0)
    ap.add_argument("--egos", type=int, default=3)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--all-features", action="store_true",
                    help="compute every feature of every query (not only the indicators the model reads)")
    ap.add_argument("--cpu", action="store_true", help="CPU time of this process instead of wall time "
                    "(steadier on a busy machine)")
    from benchjson import Figures, add_json_out

    add_json_out(ap)
    args = ap.parse_args(argv)
    figs = Figures("bench_recognizer", "the whole OGRIT pipeline per target (goals, the ego's occlusions, features, "
                   f"trees), 30 vehicles on random lane routes, {args.model or 'OGRIT trained on synthetic samples'}"
                   + (", every feature computed" if args.all_features else ""),
                   clock="cpu" if args.cpu else "wall", seed=args.seed)
    clock = time.process_time if args.cpu else time.perf_counter
    if args.model:
        from recognizer.models import load_model

        model = load_model(args.model)
    else:
        model = synthetic_model(args.seed)
    print(f"model: {args.model or 'ogrit on synthetic samples'}; 30 vehicles, {args.egos} egos per second; "
          f"{'CPU' if args.cpu else 'wall'} time")
    print(f"{'scenario':12s} {'first ego ms/target':>22s} {'all egos ms/target':>22s} {'occlusion ms/ego':>20s}"
          f"   breakdown per target, median ms ({', '.join(STAGES)})")
    everything = []
    for name in args.scenarios:
        r = bench_scenario(name, model, seconds=args.seconds, egos=args.egos, seed=args.seed, clock=clock,
                           all_features=args.all_features)
        everything.append(r["all"])
        fmt = lambda a: f"{np.median(a):6.2f} (p95 {np.percentile(a, 95):5.2f})" if len(a) else "     -"  # noqa: E731
        br = ", ".join(f"{np.median(r['stages'][k]):.3f}" for k in STAGES)
        print(f"{name:12s} {fmt(r['first']):>22s} {fmt(r['all']):>22s} {fmt(r['occ']):>20s}   {br}")
    a = np.concatenate(everything)
    print(f"overall: median {np.median(a):.2f} ms per target, p95 {np.percentile(a, 95):.2f} ms "
          f"({len(a)} inferences; target: median <= 1.0 ms, p95 <= 2.5 ms)")
    figs.add(f"median per target ({', '.join(args.scenarios)}; {len(a)} inferences)", round(float(np.median(a)), 3),
             "ms", "<= 1.0 ms")
    figs.add("95th percentile per target", round(float(np.percentile(a, 95)), 3), "ms", "<= 2.5 ms")
    figs.write(args.json_out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
