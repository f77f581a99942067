"""Seconds per paper proposition, verified with z3 on an OGRIT model trained on synthetic
samples with realistic structure (about 100k rows by default).

    python benchmarks/bench_verify.py [--rows 100000] [--seed 0] [--timeout 60] [--ccp-alpha 1e-4] [--json-out FILE]

The samples imitate the real tables: queries of 2-4 goals in four scenarios (three
junctions, one roundabout), features shared by a query's goals, true goals that are
closer, better aligned and in the correct lane more often, with fewer oncoming vehicles
(a target stopped to turn right has one close), exit numbers for the roundabout (the
u-turn, exit 4, rarely taken), and occlusion indicators that are true about 30 % of the
time (with the ground-truth base values kept, as the extractor does). The features the
indicators guard are informative, so the trees split the indicators and the
propositions are not vacuous (the script reports it if they are).
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from benchjson import Figures, add_json_out

from recognizer.models.ogrit import OGRIT
from recognizer.samples import COLUMNS, Samples
from recognizer.schema import ALL_FEATURES, NO_VEHICLE_DIST, NO_VEHICLE_SPEED
from recognizer.verification.verifier import PAPER_PROPOSITIONS, verify

SCENARIOS = {  # goal types a query of the scenario draws from
    "junction_a": ("straight-on", "exit-left", "enter-right", "enter-left"),
    "junction_b": ("enter-left", "enter-right", "straight-on", "cross-road"),
    "junction_c": ("exit-right", "exit-left", "cross-road", "straight-on"),
    "roundabout": ("exit-roundabout",) * 4,
}


def synthetic_samples(n_rows: int, seed: int) -> Samples:
    """About ``n_rows`` rows of synthetic queries (see the module docstring)."""
    rng = np.random.default_rng(seed)
    n_q = max(1, n_rows // 3)
    n_goals = rng.integers(2, 5, n_q)
    q = np.repeat(np.arange(n_q), n_goals)
    n = len(q)
    first = np.r_[0, np.cumsum(n_goals)[:-1]]
    k = np.arange(n) - first[q]  # goal index within the query
    scen_names = np.array(list(SCENARIOS))
    scen_q = rng.integers(0, len(scen_names), n_q)
    scen = scen_names[scen_q][q]
    types = np.array([SCENARIOS[s][i] for s, i in zip(scen, k)], dtype=object)
    true_k = (rng.random(n_q) * n_goals).astype(int)
    stopped = rng.random(n_q) < 0.15
    right_k = np.array([SCENARIOS[s].index("enter-right") if "enter-right" in SCENARIOS[s] else -1
                        for s in scen_names])[scen_q]
    waits = stopped & (right_k >= 0) & (right_k < n_goals) & (rng.random(n_q) < 0.6)
    true_k = np.where(waits, right_k, true_k)  # stopped at the junction: often waiting to turn right
    uturn = (scen_names[scen_q] == "roundabout") & (true_k == 3) & (rng.random(n_q) < 0.85)
    true_k = np.where(uturn, rng.integers(0, 3, n_q), true_k)  # back the way it came: rare
    label = k == true_k[q]

    def shared(values):
        return values[q]

    f = {name: np.zeros(n) for name in ALL_FEATURES}
    f["speed"] = shared(np.where(stopped, 0.0, rng.uniform(1, 15, n_q)))
    f["acceleration"] = shared(rng.normal(0, 1.0, n_q))
    f["angle_in_lane"] = shared(rng.normal(0, 0.15, n_q))
    f["heading_change_1s"] = shared(rng.normal(0, 0.2, n_q))
    front = rng.random(n_q) < 0.4
    f["vehicle_in_front_dist"] = shared(np.where(front, rng.uniform(3, 60, n_q), NO_VEHICLE_DIST))
    f["vehicle_in_front_speed"] = shared(np.where(front, rng.uniform(0, 12, n_q), NO_VEHICLE_SPEED))
    f["target_1s_occluded"] = shared((rng.random(n_q) < 0.2).astype(float))
    f["path_to_goal_length"] = rng.uniform(10, 90, n) * np.where(label, 0.7, 1.0)
    f["in_correct_lane"] = (rng.random(n) < np.where(label, 0.9, 0.45)).astype(float)
    f["angle_to_goal"] = rng.normal(0, np.where(label, 0.3, 0.9))
    f["junction_heading_change"] = rng.normal(0, 0.5, n) + np.where(np.char.find(types.astype(str), "left") >= 0,
                                                                    1.2, 0.0)
    # the way is free more often on the path the target takes; one waiting to turn right
    # has a close oncoming vehicle on that path
    waiting = waits[q] & label
    oncoming = (rng.random(n) < np.where(label, 0.15, 0.45)) | waiting
    f["oncoming_vehicle_dist"] = np.where(oncoming, np.where(waiting, rng.uniform(5, 25, n), rng.uniform(5, 99, n)),
                                          NO_VEHICLE_DIST)
    f["oncoming_vehicle_speed"] = np.where(oncoming, rng.uniform(2, 14, n), NO_VEHICLE_SPEED)
    roundabout = types == "exit-roundabout"
    f["exit_number"] = np.where(roundabout, k + 1, 0).astype(float)
    f["roundabout_uturn"] = (roundabout & (k == 3)).astype(float)
    f["exit_number_missing"] = (roundabout & (rng.random(n) < 0.3)).astype(float)
    f["vehicle_in_front_missing"] = (rng.random(n) < 0.3).astype(float)
    f["oncoming_vehicle_missing"] = (rng.random(n) < 0.3).astype(float)
    cols = {"sample_id": q, "scenario": scen, "recording": np.full(n, "00"), "ego_id": np.full(n, "ego"),
            "target_id": q.astype(str), "time": np.zeros(n), "fraction": rng.random(n), "goal_index": k,
            "goal_type": types, "goal_x": np.zeros(n), "goal_y": np.zeros(n), "label": label, **f}
    return Samples({c: cols[c] for c in COLUMNS}, source="<synthetic>")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rows", type=int, default=100_000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--ccp-alpha", type=float, default=1e-4, help="pruning (0: unpruned, the largest trees)")
    add_json_out(ap)
    args = ap.parse_args()
    figs = Figures("bench_verify", "z3 verification of the paper's three propositions on an OGRIT model trained on "
                   "synthetic samples", clock="wall", seed=args.seed)
    samples = synthetic_samples(args.rows, args.seed)
    t0 = time.perf_counter()
    model = OGRIT(ccp_alpha=args.ccp_alpha).fit(samples)
    train_s = time.perf_counter() - t0
    nodes = {k: len(t.tree_.feature) for k, t in model.trees_.items()}
    print(f"trained OGRIT on {len(samples)} rows in {train_s:.1f} s; nodes per tree: {nodes}")
    figs.add(f"train OGRIT ({len(model.trees_)} goal-type trees), {len(samples):,} rows", round(train_s, 2), "s",
             "<= 30 s")
    for prop in PAPER_PROPOSITIONS:
        r = verify(model, prop, timeout_s=args.timeout)
        print(f"{prop.name:<32} {r.status:<15} {r.seconds:6.2f} s  tests {', '.join(r.features_used) or '-'}")
        if r.status == "vacuous":
            print(f"  {r.reason}")
        figs.add(f"verify {prop.name} ({r.status})", round(r.seconds, 3), "s")
    figs.write(args.json_out)


if __name__ == "__main__":
    main()
