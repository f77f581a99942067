"""Closed-loop throughput: decisions per CPU second with the recognizer in the loop.

Bendplatz case ``a`` (the ego crossing the major road, reactive agents), full occlusion, policy
``recognizer:MODEL@0.4``, as ``experiment closed-loop`` runs it: every decision runs 0.2 s of SUMO
(5 steps, SUMO's collision list read each step), builds the Frame, the ego's occlusions, the
recognizer's posteriors for the visible targets near the junction, the privileged scene, the
policy's claims and yield rule and ``oracle_visible``'s decision in the same scene (false go /
false yield). Resets (SUMO start, warm-up, scripted vehicles) are not counted. CPU time
(``process_time``: SUMO runs in-process, so it counts; robust on a shared machine) and wall time
are both printed, with the share of each stage. Target: >= 500 decisions per CPU second.

    python benchmarks/bench_closed_loop.py [--model MODEL.json] [--episodes 10] [--seed 0] [--json-out FILE]

Without ``--model`` an OGRIT model trained on synthetic samples (seeded) is used.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from benchjson import Figures, add_json_out

from experiments.closed_loop.jobs import END_AFTER_CLEARING
from experiments.closed_loop.runner import MAX_EPISODE_SECONDS, WARMUP
from ogrit_sim.env.environment import GoalRecognitionEnv
from ogrit_sim.env.policies import parse_policy
from recognizer.models import load_model
from recognizer.synthetic.samples import synthetic_model

TARGET = 500.0  # decisions per CPU second


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default=None, help="model JSON (default: synthetic OGRIT)")
    ap.add_argument("--episodes", type=int, default=10)
    ap.add_argument("--seed", type=int, default=0)
    add_json_out(ap)
    args = ap.parse_args()
    model = load_model(args.model) if args.model else synthetic_model(n_queries=600, seed=0)
    env = GoalRecognitionEnv("bendplatz", case="a", agents="reactive", warmup=WARMUP,
                             max_episode_seconds=MAX_EPISODE_SECONDS, model=model, recognize="junction",
                             end_after_clearing=END_AFTER_CLEARING)
    policy, reference = parse_policy("recognizer:model@0.4"), parse_policy("oracle_visible")
    decisions, wall, cpu, targets = 0, 0.0, 0.0, 0
    stages = {"step": 0.0, "scene": 0.0, "policy": 0.0}
    try:
        for k in range(args.episodes):
            env.reset(seed=args.seed + k)
            policy.reset()
            done = False
            t0, c0 = time.perf_counter(), time.process_time()
            while not done:
                a = time.process_time()
                scene = env.scene(privileged=True)
                b = time.process_time()
                stop = policy.stop_point(scene)
                if policy.deciding(scene):
                    reference.yields(scene)
                c = time.process_time()
                _, _, term, trunc, info = env.step(np.array([policy.acceleration(scene, stop)], np.float32))
                d = time.process_time()
                stages["scene"] += b - a
                stages["policy"] += c - b
                stages["step"] += d - c
                decisions += 1
                targets += len(info.get("goals", {}))
                done = term or trunc
            wall += time.perf_counter() - t0
            cpu += time.process_time() - c0
    finally:
        env.close()
    rate, cpu_rate = decisions / wall, decisions / cpu
    share = {k: round(v / cpu, 3) for k, v in stages.items()}
    print(f"bendplatz case a closed loop: {decisions} decisions in {wall:.2f} s wall = {rate:.0f} decisions/s; "
          f"{cpu:.2f} s CPU = {cpu_rate:.0f} decisions per CPU second ({1e3 / cpu_rate:.2f} ms each: step "
          f"{share['step']:.0%}, scene {share['scene']:.0%}, policy {share['policy']:.0%}); "
          f"{targets / decisions:.1f} recognized targets per decision; target >= {TARGET:g} per CPU second: "
          f"{'met' if cpu_rate >= TARGET else 'NOT met'}")
    figs = Figures("bench_closed_loop", "closed-loop decisions per CPU second with the recognizer in the loop "
                   "(Bendplatz case a, reactive agents, full occlusion, recognizer:MODEL@0.4, oracle_visible's "
                   "decision alongside)", clock="cpu", seed=args.seed)
    figs.add("decisions per CPU second", round(cpu_rate), "1/s", f">= {TARGET:g}")
    figs.add("decisions per wall second", round(rate), "1/s")
    figs.add("recognized targets per decision", round(targets / decisions, 1), "")
    for k, v in share.items():
        figs.add(f"share of the CPU time: {k}", round(100 * v), "%")
    figs.write(args.json_out)


if __name__ == "__main__":
    main()
