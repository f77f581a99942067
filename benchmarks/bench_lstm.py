"""Training and inference speed of the LSTM baseline on a synthetic samples table.

Usage: python benchmarks/bench_lstm.py [--rows 20000] [--epochs 3] [--seed 0]
                                        [--hidden 64] [--fc 725] [--threads 1] [--jobs 1]
                                        [--samples FILE.parquet ...]

The table imitates the extractor's output: targets observed for 4-30 s at 1 s steps by
one or two egos, 3 goals per query over 3 goal types, all 19 schema features with
indicators true 10-40 % of the time; the true goal's angle_to_goal is smaller.
``--samples`` trains on extracted samples instead (an experiment's
``OUT/cache/SCENARIO/RECORDING.parquet`` files), whose sequences are far more skewed in
length (the learning curve's: 9 steps on average, up to ~200); the padding that random and
length-bucketed batches of 10 would carry is printed for the table. Training
runs ``--epochs`` epochs (early stopping disabled) with the paper's network (LSTM 64,
FC 725, batch 10) and prints seconds per epoch and the extrapolation to 100 epochs
(the paper's maximum; early stopping usually ends sooner). ``--jobs N`` trains the goal types'
networks in N processes (``LSTMModel.fit(jobs=N)``): the wall time and the CPU time of this
process and its training processes are both printed. Inference is timed for the
whole table (per row) and for one query with a 10-step history (the online case).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from experiments.evaluation import cpu_with_children
from recognizer.models.lstm import LSTMModel, bucketed_batches, sequence_index
from recognizer.samples import COLUMNS, Samples
from recognizer.schema import ALL_FEATURES, FEATURE_KIND, POSSIBLY_MISSING

GOAL_TYPES = ("straight-on", "exit-left", "exit-right")


def synthetic(n_rows: int, seed: int) -> Samples:
    """About ``n_rows`` rows (whole queries of 3 goals)."""
    rng = np.random.default_rng(seed)
    cols: dict[str, list] = {c: [] for c in COLUMNS}
    n_queries, target = 0, 0
    while 3 * n_queries < n_rows:
        true = int(rng.integers(3))
        duration = int(rng.integers(4, 31))
        for ego in range(int(rng.integers(1, 3))):
            for t in range(duration):
                for g in range(3):
                    meta = {"sample_id": n_queries, "scenario": "bench", "recording": "00", "ego_id": f"e{ego}",
                            "target_id": f"v{target}", "time": float(t), "fraction": t / duration, "goal_index": g,
                            "goal_type": GOAL_TYPES[g], "goal_x": 0.0, "goal_y": 0.0, "label": g == true}
                    for c, v in meta.items():
                        cols[c].append(v)
                n_queries += 1
        target += 1
    n = len(cols["sample_id"])
    for f in ALL_FEATURES:
        kind = FEATURE_KIND[f]
        cols[f] = (rng.random(n) < 0.5).astype(float) if kind == "binary" else \
            rng.integers(0, 5, n).astype(float) if kind == "integer" else rng.normal(size=n)
    label = np.asarray(cols["label"])
    cols["angle_to_goal"] = np.where(label, 0.0, 0.8) + 0.4 * rng.normal(size=n)
    for ind in sorted(set(POSSIBLY_MISSING.values())):
        cols[ind] = (rng.random(n) < rng.uniform(0.1, 0.4)).astype(float)
    return Samples(cols, source="<bench>")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rows", type=int, default=20_000)
    ap.add_argument("--epochs", type=int, default=3)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--hidden", type=int, default=64)
    ap.add_argument("--fc", type=int, default=725)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=1, help="processes training the goal types side by side")
    ap.add_argument("--samples", nargs="+", metavar="FILE", help="extracted samples (Parquet) instead of synthetic")
    args = ap.parse_args()
    samples = Samples.concat(Samples.read_parquet(f) for f in args.samples) if args.samples else \
        synthetic(args.rows, args.seed)
    idx = sequence_index(samples)
    print(f"table: {len(samples)} rows, {len(np.unique(samples['sample_id']))} queries, {len(idx.lengths)} sequences "
          f"(mean length {idx.lengths.mean():.1f}, max {idx.lengths.max()})")
    rng = np.random.default_rng(args.seed)
    shuffled = rng.permutation(len(idx.lengths))
    pad = {"random": [shuffled[b:b + 10] for b in range(0, len(shuffled), 10)],
           "bucketed": bucketed_batches(idx.lengths, 10, rng)}
    print("padded steps / real steps in batches of 10: " + ", ".join(
        f"{k} {sum(len(b) * int(idx.lengths[b].max()) for b in v) / idx.lengths.sum():.2f}" for k, v in pad.items()))
    model = LSTMModel(hidden_size=args.hidden, fc_size=args.fc, epochs=args.epochs, patience=args.epochs + 1,
                      seed=args.seed, num_threads=args.threads)
    import torch  # noqa: F401  (import cost is not training time)

    t0, w0 = cpu_with_children(), time.perf_counter()
    model.fit(samples, jobs=args.jobs)
    fit_s, wall_s = cpu_with_children() - t0, time.perf_counter() - w0
    per_epoch = fit_s / args.epochs
    print(f"fit: {fit_s:.2f} s CPU for {args.epochs} epoch(s) x {len(model.networks_)} goal types = "
          f"{per_epoch:.2f} s/epoch -> {100 * per_epoch / 60:.1f} min for 100 epochs "
          f"(hidden {args.hidden}, fc {args.fc}, batch {model.batch_size}, {args.threads} thread(s)); "
          f"{wall_s:.2f} s wall with {args.jobs} training process(es)")
    model.likelihood(samples.select(np.arange(30)))  # warm-up
    t0 = time.perf_counter()
    p = model.predict_proba(samples)
    pred_s = time.perf_counter() - t0
    print(f"predict_proba, whole table: {pred_s:.3f} s = {pred_s / len(samples) * 1e6:.1f} us/row; "
          f"mean true-goal probability {p[samples['label']].mean():.3f}")
    # online: one query (3 goals) with a 10-step history of its target
    seq = idx.order[idx.starts[np.flatnonzero(idx.lengths >= 10)[0]]:][:10]
    key = samples["target_id"][seq[0]], samples["ego_id"][seq[0]]
    rows = np.flatnonzero((samples["target_id"] == key[0]) & (samples["ego_id"] == key[1])
                          & (samples["time"] <= samples["time"][seq[-1]]))
    online = samples.select(rows)
    reps = 50
    t0 = time.perf_counter()
    for _ in range(reps):
        model.predict_proba(online)
    one = (time.perf_counter() - t0) / reps
    print(f"predict_proba, one query + 10-step history ({len(online)} rows): {one * 1e3:.2f} ms")


if __name__ == "__main__":
    main()
