"""IGP2's demo numbers with each posterior smoothing (issue 27): the demo's test queries, IGP2 alone.

Reads a finished ``ogrit-sim demo --out RUN`` folder: its cached test samples and, recomputed
(the same deterministic extraction), their query contexts; then evaluates IGP2 exactly as the
demo does (:func:`experiments.evaluation.evaluate_models` on the seeded subset of at most
``DEMO_IGP2_QUERIES`` test queries per scenario) once per variant:

- ``off``: ``smoothing=None`` (the demo's own IGP2 numbers, on the demo's query subset);
- ``off/pairs``: the same model on the subset ``previous`` is scored on (whole (ego, target)
  sequences: the previous posterior needs every earlier query of the vehicle), to compare the two
  on the same queries;
- ``previous``, ``prior``: ``smoothing="previous"`` (whole sequences), ``smoothing="prior"``
  (the demo's query subset).

Prints a markdown table (true-goal probability, accuracy, queries, true-goal probability at 0.9
of the trajectory) and writes it as JSON with its provenance (``--json``, default
``RUN/igp2_variants.json``).

    python benchmarks/igp2_variants.py RUN [--variants off,off/pairs,previous,prior] [--jobs 2]
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import replace
from pathlib import Path

VARIANTS = {"off": (None, False), "off/pairs": (None, True), "previous": ("previous", True), "prior": ("prior", False)}


class OnWholePairs:
    """A model evaluated as if it were sequential: on whole (ego, target) sequences."""

    needs_context = True
    sequential = True

    def __init__(self, model):
        self.model = model

    def predict_proba(self, samples, context=None):
        return self.model.predict_proba(samples, context=context)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path, help="a finished ogrit-sim demo output folder")
    ap.add_argument("--variants", default=",".join(VARIANTS))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0, help="the demo's --seed")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    names = [v.strip() for v in args.variants.split(",") if v.strip()]
    bad = [v for v in names if v not in VARIANTS]
    if bad or not names:
        sys.exit(f"igp2_variants: unknown variant(s) {bad}; known: {', '.join(VARIANTS)}")
    if not (args.run / "cache").is_dir():
        sys.exit(f"igp2_variants: {args.run} has no cache/ folder: not a finished demo run")

    from experiments.data import part_samples
    from experiments.evaluation import evaluate_models
    from experiments.provenance import provenance
    from experiments.runners.common import contexts_for_test, load_data
    from experiments.runners.demo import DEMO_IGP2_QUERIES, demo_config
    from recognizer.atomic import write_json
    from recognizer.models import make_model

    cfg = replace(demo_config(args.run, n_jobs=args.jobs, seed=args.seed, progress=False), models=("igp2",))
    data = load_data(cfg, cfg.scenarios, ("test",))
    test = part_samples(data, "test")
    ctx = contexts_for_test(cfg, cfg.scenarios, {"igp2": make_model("igp2")})
    rows = []
    for name in names:
        smoothing, pairs = VARIANTS[name]
        model = make_model("igp2", smoothing=smoothing).fit(test)
        if pairs and not model.sequential:  # the plain model on the subset the sequential one gets
            model = OnWholePairs(model)
        t0 = time.perf_counter()
        docs = evaluate_models({"igp2": model}, test, cfg.scenarios, context=ctx,
                               max_context_queries=DEMO_IGP2_QUERIES, seed=cfg.traffic.seed)
        seconds = time.perf_counter() - t0
        for d in docs:
            m = d["models"].get("igp2")
            if m is None:
                continue
            at = {round(b["fraction"], 1): b["true_goal_prob"] for b in m["by_fraction"]}
            rows.append({"variant": name, "smoothing": smoothing, "whole_pairs": pairs, "scenario": d["scenario"],
                         "true_goal_prob": m["true_goal_prob"], "true_goal_prob_sem": m["true_goal_prob_sem"],
                         "accuracy": m["accuracy"], "queries": m["n_samples"], "true_goal_prob_at_0.9": at.get(0.9),
                         "seconds": seconds})
    lines = ["| scenario | variant | P(true goal) | accuracy | queries | P(true goal) at 0.9 |", "|---|---|---|---|---|---|"]
    for sc in cfg.scenarios:
        for r in (r for r in rows if r["scenario"] == sc):
            at = "-" if r["true_goal_prob_at_0.9"] is None else f"{r['true_goal_prob_at_0.9']:.3f}"
            lines.append(f"| {sc} | {r['variant']} | {r['true_goal_prob']:.3f} ± {r['true_goal_prob_sem']:.3f} | "
                         f"{r['accuracy']:.3f} | {r['queries']} | {at} |")
    print("\n".join(lines))
    out = args.json or args.run / "igp2_variants.json"
    write_json(out, {"provenance": provenance(args.seed), "run": str(args.run), "rows": rows, "table": lines})
    print(f"written: {out}")


if __name__ == "__main__":
    main()
