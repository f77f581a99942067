"""How the recognizer's cost grows with traffic: occlusion per ego from 10 to 100 vehicles, and
every ego of a frame at once (``Recognizer.infer_all``).

For each vehicle count, vehicles drive along random lane routes of Heckstrasse (seeded, as in
``bench_recognizer.py``); at each of several frames the occlusion of a few egos is timed
(``hidden`` flags only, as the recognizer needs them, and with the drawable region), and
``infer_all`` is timed for every ego of the frame (all egos' occlusions, every visible target's
goals and features, one model call). Targets (issue 12): occlusion <= 1 ms per ego at 30
vehicles and <= 2 ms at 100; all 30 egos of a 30-vehicle frame <= 30 ms.

    python benchmarks/bench_scaling.py [--scenario heckstrasse] [--counts 10 20 30 50 100] [--frames 5]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from bench_recognizer import Traffic, synthetic_model

from recognizer.map import RoadMap
from recognizer.pipeline import Recognizer
from recognizer.scenario import load_scenario


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="heckstrasse")
    ap.add_argument("--counts", nargs="+", type=int, default=[10, 20, 30, 50, 100])
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    sc = load_scenario(args.scenario)
    m = RoadMap.from_scenario(sc)
    model = synthetic_model(args.seed)
    print(f"{args.scenario}: {args.frames} frames per count, wall time")
    print(f"{'vehicles':>8s} {'occlusion ms/ego':>17s} {'+ region ms/ego':>16s} {'infer_all ms/frame':>19s} "
          f"{'ms/target':>10s} {'targets':>8s}")
    for n in args.counts:
        traffic = Traffic(m, n, args.seed)
        rec = Recognizer(model, m, sc)
        occ, region, batch, per_target, targets = [], [], [], [], []
        for i in range(0, 25 * (args.frames + 2)):
            frame = traffic.frame(i / 25.0)
            rec.observe(frame)
            if i % 25 or i < 50:
                continue
            for ego in frame.ids[: min(5, n)]:
                t0 = time.perf_counter()
                res = rec.detector.for_frame(frame, ego)
                occ.append((time.perf_counter() - t0) * 1e3)
                t0 = time.perf_counter()
                _ = res.region
                region.append(occ[-1] + (time.perf_counter() - t0) * 1e3)
            t0 = time.perf_counter()
            out = rec.infer_all()
            dt = (time.perf_counter() - t0) * 1e3
            k = sum(len(v) for v in out.values())
            batch.append(dt)
            targets.append(k)
            if k:
                per_target.append(dt / k)
        print(f"{n:8d} {np.median(occ):17.2f} {np.median(region):16.2f} {np.median(batch):19.1f} "
              f"{np.median(per_target) if per_target else float('nan'):10.2f} {int(np.median(targets)):8d}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
