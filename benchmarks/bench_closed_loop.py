"""Closed-loop throughput: decisions per second with the recognizer in the loop.

Bendplatz at its default traffic, full occlusion, the ego on a road that must yield,
policy ``recognizer:MODEL@0.4``: every decision runs 0.2 s of SUMO (5 steps), the
ego's occlusions, the recognizer's posteriors for every visible target, the safety
measures and the policy. Episodes end when the ego has cleared the junction; resets
(SUMO start and warm-up) are not counted. Wall time and CPU time (``process_time``,
SUMO runs in-process, so it counts; robust when the machine is shared) are both
printed. Target: at least 100 decisions per second on one core.

    python benchmarks/bench_closed_loop.py [--model MODEL.json] [--episodes 10] [--seed 0] [--json-out FILE]

Without ``--model`` an OGRIT model trained on synthetic samples (seeded) is used.
"""

from __future__ import annotations

import argparse
import time

from benchjson import Figures, add_json_out

from experiments.closed_loop.runner import WARMUP
from ogrit_sim.env.environment import GoalRecognitionEnv
from ogrit_sim.env.policies import RecognizerPolicy
from recognizer.models import load_model
from recognizer.synthetic.samples import synthetic_model


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default=None, help="model JSON (default: synthetic OGRIT)")
    ap.add_argument("--episodes", type=int, default=10)
    ap.add_argument("--seed", type=int, default=0)
    add_json_out(ap)
    args = ap.parse_args()
    model = load_model(args.model) if args.model else synthetic_model(n_queries=600, seed=0)
    env = GoalRecognitionEnv("bendplatz", ego_route="minor", warmup=WARMUP, max_episode_seconds=40.0, model=model,
                             recognize="junction")
    policy = RecognizerPolicy("model", 0.4)
    decisions, seconds, cpu, targets = 0, 0.0, 0.0, 0
    try:
        for k in range(args.episodes):
            obs, info = env.reset(seed=args.seed + k)
            done = False
            t0, c0 = time.perf_counter(), time.process_time()
            while not done:
                obs, _, term, trunc, info = env.step(policy.act(env.scene()))
                decisions += 1
                targets += len(info.get("goals", {}))
                done = term or trunc or info["cleared"]
            seconds += time.perf_counter() - t0
            cpu += time.process_time() - c0
    finally:
        env.close()
    rate, cpu_rate = decisions / seconds, decisions / cpu
    print(f"bendplatz closed loop: {decisions} decisions in {seconds:.2f} s wall = {rate:.0f} decisions/s "
          f"({1e3 / rate:.2f} ms each); {cpu:.2f} s CPU = {cpu_rate:.0f} decisions/s per core; "
          f"{targets / decisions:.1f} recognized targets per decision; target >= 100/s per core: "
          f"{'met' if cpu_rate >= 100 else 'NOT met'}")
    figs = Figures("bench_closed_loop", "closed-loop decisions per second with the recognizer in the loop (Bendplatz, "
                   "full occlusion, recognizer:MODEL@0.4)", clock="cpu", seed=args.seed)
    figs.add("decisions per CPU second", round(cpu_rate), "1/s", ">= 100")
    figs.add("decisions per wall second", round(rate), "1/s")
    figs.add("recognized targets per decision", round(targets / decisions, 1), "")
    figs.write(args.json_out)


if __name__ == "__main__":
    main()
