"""Speed of the IGP2 baseline: ms per target (all its goals), with the stage breakdown.

For each scenario a seeded SUMO simulation of its traffic (``Simulation(name, seed=1,
demand=...)``, 25 Hz) is recorded; then, once per second of simulated time, every car
or truck on the network with at least 1 s of history is a target: its track since it
appeared (every frame, all visible, or with a hidden stretch with ``--occlude``) goes to
``InversePlanner.infer`` with the goals generated at its current pose and
``cache_key`` = its id (so its first-state plans are reused, as online). One call is
one measurement. The map's static caches (goal search, lane samples, reachability) are
warmed on the first second. As a sanity check of the inference, the mean probability
of the true goal (the generated goal the vehicle reaches first, within 2 m, later in
the simulation) is printed next to the uniform guess. Wall-clock times (median, p95, stage medians) and the
thread's CPU time (less sensitive to a shared machine) are printed. Target: median
<= 25 ms per target.

    python benchmarks/bench_igp2.py [--scenarios heckstrasse bendplatz neuweiler] [--seconds 60] [--occlude] [--reasons]
"""

from __future__ import annotations

import argparse
import time
from collections import defaultdict

import numpy as np

from recognizer.baselines.igp2 import STAGES, InversePlanner, ObservedTrajectory
from recognizer.goals.generation import generate_goals
from recognizer.map.road_map import MapError, RoadMap


def record(name: str, seconds: float, seed: int):
    """Per vehicle: lists of (t, x, y, heading, speed); and the sampling times."""
    from ogrit_sim.bridge.simulation import Simulation

    tracks: dict[str, list] = defaultdict(list)
    with Simulation(name, seed=seed, demand=seconds + 30.0) as sim:
        for frame in sim.frames(seconds):
            keep = np.isin(frame.cls.astype(str), ("car", "truck_bus"))
            for i in np.flatnonzero(keep):
                tracks[str(frame.ids[i])].append((frame.time, frame.x[i], frame.y[i], frame.heading[i], frame.speed[i]))
    return {k: np.array(v) for k, v in tracks.items()}


def _true_goal(future: np.ndarray, goals) -> int | None:
    """Index of the goal the vehicle reaches first (within 2 m of its point) after now, or None."""
    best, when = None, np.inf
    for i, g in enumerate(goals):
        hit = np.flatnonzero(np.hypot(future[:, 1] - g.x, future[:, 2] - g.y) <= 2.0)
        if len(hit) and future[hit[0], 0] < when:
            best, when = i, future[hit[0], 0]
    return best


def run(name: str, seconds: float, seed: int, occlude: bool) -> tuple[list[float], dict[str, list[float]], dict]:
    from recognizer.scenario import load_scenario

    sc = load_scenario(name)
    m = RoadMap.from_scenario(sc)
    ip = InversePlanner(m, dataset=sc.dataset)
    tracks = record(name, seconds, seed)
    rng = np.random.default_rng(seed)
    totals: list[float] = []
    cpus: list[float] = []
    stages: dict[str, list[float]] = {s: [] for s in STAGES}
    info = {"targets": 0, "goals": 0, "no_plan": 0, "uniform": 0, "off_map": 0, "reasons": {}, "p_true": [],
            "p_uniform": []}
    for t_now in np.arange(2.0, seconds, 1.0):
        for vid, arr in sorted(tracks.items()):
            sel = arr[arr[:, 0] <= t_now + 1e-9]
            if len(sel) < 26 or sel[-1, 0] < t_now - 1e-6:
                continue
            vis = np.ones(len(sel), dtype=bool)
            if occlude and len(sel) > 60:
                a = int(rng.integers(5, len(sel) - 30))
                vis[a:a + 25] = False
            tr = ObservedTrajectory(sel[:, 0], sel[:, 1], sel[:, 2], sel[:, 3], sel[:, 4], vis)
            t0 = time.perf_counter()
            try:
                goals = generate_goals(m, *tr.state(len(tr) - 1)[:3], scenario=sc)
            except MapError:
                info["off_map"] += 1
                continue
            t_goals = time.perf_counter() - t0
            if not goals:
                continue
            c0 = time.thread_time()
            res = ip.infer(tr, goals, cache_key=vid)
            cpu = 1e3 * (time.thread_time() - c0)
            if t_now < 3.0:
                continue  # warm-up second
            totals.append(res.timing_ms["total"] + 1e3 * t_goals)
            cpus.append(cpu + 1e3 * t_goals)
            for s in STAGES:
                stages[s].append(res.timing_ms[s] + (1e3 * t_goals if s == "goals" else 0.0))
            true = _true_goal(arr[arr[:, 0] > t_now], goals)
            if true is not None:
                info["p_true"].append(float(res.probability[true]))
                info["p_uniform"].append(1.0 / len(goals))
            info["targets"] += 1
            info["goals"] += len(goals)
            info["no_plan"] += len(res.reasons)
            info["uniform"] += int(res.uniform_fallback)
            for r in res.reasons.values():
                why = r.split(" within ")[0].split(" to (")[0].split(": lane ")[0]
                info["reasons"][why] = info["reasons"].get(why, 0) + 1
    info["cpu"] = cpus
    return totals, stages, info


def smoother_us(n: int = 400, calls: int = 2000) -> float:
    """Microseconds per call of the velocity smoother on a path of ``n`` points (0.25 m apart)."""
    from recognizer.baselines.igp2.smoothing import smooth_velocity

    rng = np.random.default_rng(0)
    ds = np.full(n - 1, 0.25)
    v_ref = np.clip(10 - 7 * np.abs(np.sin(np.arange(n) / 60)), 3, 10) + rng.uniform(0, 0.1, n)
    t0 = time.perf_counter()
    for _ in range(calls):
        smooth_velocity(ds, v_ref, 8.0)
    return 1e6 * (time.perf_counter() - t0) / calls


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", nargs="+", default=["heckstrasse", "bendplatz", "neuweiler"])
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--occlude", action="store_true", help="hide 1 s of each longer track (filled by the planner)")
    ap.add_argument("--reasons", action="store_true", help="count the reasons of goals without a plan")
    args = ap.parse_args()
    print(f"velocity smoother: {smoother_us():.1f} us per call (400 points, 100 m)")
    print("ms per target (goal generation + IGP2 inference of all its goals)")
    print(f"{'scenario':12s} {'targets':>7s} {'goals':>6s} {'median':>7s} {'p95':>7s} {'cpu med':>7s} {'cpu p95':>7s}  "
          + "  ".join(f"{s:>10s}" for s in STAGES) + "   no-plan goals, uniform")
    for name in args.scenarios:
        totals, stages, info = run(name, args.seconds, args.seed, args.occlude)
        if not totals:
            print(f"{name:12s} no targets")
            continue
        med = "  ".join(f"{np.median(stages[s]):10.2f}" for s in STAGES)
        print(f"{name:12s} {info['targets']:7d} {info['goals']:6d} {np.median(totals):7.2f} "
              f"{np.percentile(totals, 95):7.2f} {np.median(info['cpu']):7.2f} {np.percentile(info['cpu'], 95):7.2f}  "
              f"{med}   {info['no_plan']}, {info['uniform']}"
              + (f" (off map: {info['off_map']})" if info["off_map"] else ""))
        if info["p_true"]:
            print(f"    true-goal probability: mean {np.mean(info['p_true']):.3f} over {len(info['p_true'])} "
                  f"targets whose goal is known (uniform: {np.mean(info['p_uniform']):.3f})")
        if args.reasons:
            for why, n in sorted(info["reasons"].items(), key=lambda kv: -kv[1]):
                print(f"    {n:5d}  {why}")


if __name__ == "__main__":
    main()
