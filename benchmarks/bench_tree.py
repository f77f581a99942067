"""Fit and predict speed of the occlusion-aware tree on synthetic data.

Usage: python benchmarks/bench_tree.py [--rows 10000 100000] [--seed 0] [--repeat 1] [--json-out FILE]

Synthetic rows have all 19 schema features; indicators are true with probability
0.1-0.4 and their possibly-missing features are NaN there; the label depends on a few
never-missing and possibly-missing features plus noise. Prints one line per size.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from benchjson import Figures, add_json_out

from recognizer.schema import ALL_FEATURES, FEATURE_KIND, POSSIBLY_MISSING
from recognizer.trees.learner import OcclusionAwareTree


def synthetic(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """(X (n, 19), y (n,)) with realistic missingness."""
    rng = np.random.default_rng(seed)
    names = list(ALL_FEATURES)
    X = rng.normal(size=(n, len(names)))
    for j, f in enumerate(names):
        if FEATURE_KIND[f] == "binary":
            X[:, j] = rng.random(n) < 0.5
        elif FEATURE_KIND[f] == "integer":
            X[:, j] = rng.integers(0, 5, n)
    col = {f: j for j, f in enumerate(names)}
    score = (X[:, col["angle_to_goal"]] - 0.5 * X[:, col["path_to_goal_length"]]
             + 0.7 * X[:, col["speed"]] + 0.4 * X[:, col["exit_number"]] + rng.normal(size=n))
    y = score > 0.8
    for ind in sorted(set(POSSIBLY_MISSING.values())):
        X[:, col[ind]] = rng.random(n) < rng.uniform(0.1, 0.4)
    for f, ind in POSSIBLY_MISSING.items():
        X[X[:, col[ind]] == 1, col[f]] = np.nan
    return X, y


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rows", type=int, nargs="+", default=[10_000, 100_000])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=1)
    add_json_out(ap)
    args = ap.parse_args()
    figs = Figures("bench_tree", "fit and predict time of one occlusion-aware tree on synthetic rows (19 features)",
                   clock="wall", seed=args.seed)
    print(f"{'rows':>8} {'fit [s]':>8} {'nodes':>6} {'depth':>5} {'predict [us/row]':>17}")
    for n in args.rows:
        X, y = synthetic(n, args.seed)
        fits, preds = [], []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            tree = OcclusionAwareTree().fit(X, y, feature_names=ALL_FEATURES)
            t1 = time.perf_counter()
            tree.predict(X)
            t2 = time.perf_counter()
            fits.append(t1 - t0)
            preds.append((t2 - t1) / n * 1e6)
        t = tree.tree_
        print(f"{n:>8} {min(fits):>8.2f} {t.node_count:>6} {t.max_depth:>5} {min(preds):>17.3f}")
        figs.add(f"fit one tree, {n:,} rows", round(min(fits), 3), "s", "<= 30 s at 100,000 rows" if n == 100_000 else None)
        figs.add(f"predict, {n:,} rows", round(min(preds), 3), "µs/row")
    one = X[:1]
    t0 = time.perf_counter()
    for _ in range(1000):
        tree.predict(one)
    single = (time.perf_counter() - t0) * 1e3
    print(f"single-row predict: {single:.1f} us/call")
    figs.add("predict one row", round(single, 1), "µs")
    figs.write(args.json_out)


if __name__ == "__main__":
    main()
