"""Dataset extraction speed on one simulated recording per scenario.

Usage: python benchmarks/bench_extract.py [--scenarios heckstrasse neuweiler] [--duration 60]
                                          [--max-egos N] [--seed 0] [--repeat N] [--cpu]

Simulates ``--duration`` seconds (after 20 s warm-up) of each scenario's demand,
then extracts samples (the paper's protocol, or at most ``--max-egos`` egos per
second). Prints per scenario: simulation time, extraction time, queries, rows,
queries per second and the time per stage (goals, base features, occlusion,
indicators). The compiled occlusion kernels are loaded before the timing (once per process).
"""

from __future__ import annotations

import argparse
import time

from experiments.data.extract import DatasetExtractor, ExtractionConfig
from experiments.data.sources import SimulatedSource, simulation_seed
from recognizer.occlusion import warm_kernels
from recognizer.scenario import load_scenario


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", nargs="+", default=["heckstrasse", "bendplatz", "frankenburg", "neuweiler"])
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--max-egos", type=int, default=None)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=1, help="extractions of each recording (the fastest is shown; "
                    "later ones find the static caches of the map warm, as in a long run)")
    ap.add_argument("--cpu", action="store_true", help="CPU time of this process instead of wall time")
    from benchjson import Figures, add_json_out

    add_json_out(ap)
    a = ap.parse_args()
    figs = Figures("bench_extract", f"dataset extraction (every feature computed) of one simulated {a.duration:g} s "
                   "recording per scenario, best of --repeat", clock="cpu" if a.cpu else "wall", seed=a.seed)
    if a.repeat < 1:
        ap.error("--repeat must be >= 1")
    clock = time.process_time if a.cpu else time.perf_counter
    warm_kernels()  # once per process (a long extraction pays it once): not part of the figures
    print(f"{'scenario':<12} {'sim s':>6} {'extract s':>9} {'queries':>7} {'rows':>6} {'q/s':>7}  stages [s]")
    for name in a.scenarios:
        sc = load_scenario(name)
        t0 = time.perf_counter()
        frames = list(SimulatedSource(name, "bench", simulation_seed(name, "bench", a.seed), a.duration, 20.0).frames())
        t_sim = time.perf_counter() - t0
        t_ex = float("inf")
        for _ in range(a.repeat):
            ex = DatasetExtractor(sc, config=ExtractionConfig(max_egos_per_step=a.max_egos, seed=a.seed))
            t0 = clock()
            s = ex.extract(frames, "bench")
            t_ex = min(t_ex, clock() - t0)
        st = ex.stats
        stages = ", ".join(f"{k} {v:.2f}" for k, v in st.seconds.items())
        rate = st.queries / max(t_ex, 1e-9)
        print(f"{name:<12} {t_sim:>6.2f} {t_ex:>9.2f} {st.queries:>7} {len(s):>6} {rate:>7.0f}  {stages}")
        figs.add(f"{name}: queries per second ({st.queries} queries)", round(rate), "1/s", ">= 1000 per core")
    figs.write(a.json_out)


if __name__ == "__main__":
    main()
