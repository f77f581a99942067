"""How the recognizer's cost grows with traffic: occlusion per ego from 10 to 100 vehicles, and
every ego of a frame at once (``Recognizer.infer_all``).

For each vehicle count, vehicles drive along random lane routes of Heckstrasse (seeded, as in
``bench_recognizer.py``); at each of several frames the occlusion of a few egos is timed
(``hidden`` flags only; with the visible ring the lane pieces are cut by; with the drawable
region, which only plots use), and ``infer_all`` is timed for every ego of the frame (all egos'
occlusions, every visible target's goals and features, one model call). Targets (issue 12):
occlusion <= 1 ms per ego at 30 vehicles and <= 2 ms at 100; all 30 egos of a 30-vehicle frame
<= 30 ms. Each ego's occlusion is timed ``--repeat`` times and the fastest kept (steadier on a
busy machine); the traffic is replayed ``--runs`` times, each with a new recognizer, and
``infer_all``'s figure is the fastest run's median over frames (a shared host's bursts of load
inflate single runs by tens of percent); ``--occlusion-only`` skips ``infer_all``. The model is OGRIT trained on synthetic samples (seeded, as in
``bench_recognizer.py``), or ``--model`` (e.g. the demo's ``ogrit-demo/models/ogrit.json``): the
recognizer computes only the indicators the model reads, so the model changes ``infer_all``'s cost.

    python benchmarks/bench_scaling.py [--scenario heckstrasse] [--counts 10 20 30 50 100] [--frames 5]
        [--repeat 5] [--runs 3] [--occlusion-only] [--cpu] [--model MODEL.json] [--json-out FILE]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from bench_recognizer import Traffic, synthetic_model
from benchjson import Figures, add_json_out

from recognizer.map.road_map import RoadMap
from recognizer.pipeline import Recognizer
from recognizer.scenario import load_scenario


def _median(x) -> float:
    return float(np.median(x)) if len(x) else float("nan")


def _time_occlusion(detector, frame, ego: str, repeat: int, clock=time.perf_counter) -> tuple[float, float, float]:
    """Fastest of ``repeat`` timings [ms] of one ego's occlusion (hidden flags), and of building
    its visible ring and its region afterwards."""
    best_occ = best_ring = best_region = float("inf")
    for _ in range(repeat):
        t0 = clock()
        res = detector.for_frame(frame, ego)
        t1 = clock()
        _ = res.visible_ring
        t2 = clock()
        _ = res.region
        t3 = clock()
        best_occ, best_ring = min(best_occ, (t1 - t0) * 1e3), min(best_ring, (t2 - t1) * 1e3)
        best_region = min(best_region, (t3 - t2) * 1e3)
    return best_occ, best_ring, best_region


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="heckstrasse")
    ap.add_argument("--counts", nargs="+", type=int, default=[10, 20, 30, 50, 100])
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=5, help="timings of each ego's occlusion (the fastest is kept)")
    ap.add_argument("--runs", type=int, default=3, help="replays of the traffic for infer_all (the fastest run's "
                    "median is kept)")
    ap.add_argument("--occlusion-only", action="store_true", help="time the occlusion only, not infer_all")
    ap.add_argument("--cpu", action="store_true", help="CPU time of this process instead of wall time "
                    "(steadier on a busy machine)")
    ap.add_argument("--model", help="a model file (default: OGRIT trained on synthetic samples)")
    add_json_out(ap)
    args = ap.parse_args(argv)
    figs = Figures("bench_scaling", f"occlusion per ego and infer_all per frame against the number of vehicles "
                   f"({args.scenario}, {args.model or 'OGRIT trained on synthetic samples'})",
                   clock="cpu" if args.cpu else "wall", seed=args.seed)
    if args.repeat < 1 or args.frames < 1 or args.runs < 1 or min(args.counts) < 1:
        ap.error("--repeat, --runs, --frames and --counts must be positive")
    sc = load_scenario(args.scenario)
    m = RoadMap.from_scenario(sc)
    if args.model:
        from recognizer.models import load_model

        model = load_model(args.model)
    else:
        model = synthetic_model(args.seed)
    clock = time.process_time if args.cpu else time.perf_counter
    print(f"model: {args.model or 'ogrit on synthetic samples'}")
    print(f"{args.scenario}: {args.frames} frames per count, 5 egos per frame, {'CPU' if args.cpu else 'wall'} time "
          f"(occlusion: fastest of {args.repeat} per ego, the median over egos and frames; infer_all: the "
          f"fastest of {args.runs} runs' medians over frames)")
    print(f"{'vehicles':>8s} {'occlusion ms/ego':>17s} {'+ ring ms/ego':>14s} {'+ region ms/ego':>16s} "
          f"{'infer_all ms/frame':>19s} {'ms/target':>10s} {'targets':>8s}")
    for n in args.counts:
        occ, ring, region, runs = [], [], [], []
        for run in range(1 if args.occlusion_only else args.runs):
            traffic = Traffic(m, n, args.seed)
            rec = Recognizer(model, m, sc)
            batch, targets = [], []
            for i in range(0, 25 * (args.frames + 2)):
                frame = traffic.frame(i / 25.0)
                rec.observe(frame)
                if i % 25 or i < 50:
                    continue
                if run == 0:
                    for ego in frame.ids[: min(5, n)]:
                        o, g, r = _time_occlusion(rec.detector, frame, ego, args.repeat, clock)
                        occ.append(o)
                        ring.append(o + g)
                        region.append(o + r)
                if args.occlusion_only:
                    continue
                t0 = clock()
                out = rec.infer_all()
                batch.append((clock() - t0) * 1e3)
                targets.append(sum(len(v) for v in out.values()))
            if batch:
                per_target = [dt / k for dt, k in zip(batch, targets) if k]
                runs.append((_median(batch), _median(per_target), int(_median(targets))))
        best = min(runs) if runs else (float("nan"), float("nan"), 0)
        print(f"{n:8d} {_median(occ):17.2f} {_median(ring):14.2f} {_median(region):16.2f} {best[0]:19.1f} "
              f"{best[1]:10.2f} {best[2]:8d}")
        target = {30: "<= 1 ms", 100: "<= 2 ms"}.get(n)
        figs.add(f"occlusion (hidden flags) per ego, {n} vehicles", round(_median(occ), 3), "ms", target)
        figs.add(f"occlusion + visible ring per ego, {n} vehicles", round(_median(ring), 3), "ms")
        if not args.occlusion_only:
            figs.add(f"infer_all: every ego of a {n}-vehicle frame ({best[2]} targets)", round(best[0], 1), "ms",
                     "<= 30 ms" if n == 30 else None)
    figs.write(args.json_out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
