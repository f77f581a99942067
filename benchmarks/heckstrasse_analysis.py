"""Why GRIT beats OGRIT at Heckstrasse, and whether OGRIT-Oracle < OGRIT is seed variance (issue 9).

Reads run folders of ``ogrit-sim experiment within`` (one per seed) and prints markdown tables:

1. per scenario, each model's true-goal probability: mean and standard deviation over the runs,
   how often OGRIT > GRIT and OGRIT-Oracle >= OGRIT, the chosen lambdas and validation sizes;
2. for Heckstrasse in the first run: per query true-goal probability by the target's approach
   (the scenario goal nearest to the target's first position, from re-simulating the test
   recording with the seed in its cache manifest) and the true goal (index:type), the cells with
   the largest GRIT - OGRIT difference, a target-level bootstrap of the differences, where the
   trees of each model come from, and the trees themselves (``--trees``).

Usage::

    python benchmarks/heckstrasse_analysis.py runs/heck/s0 runs/heck/s1 ... [--trees]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

MODELS = ("ogrit", "ogrit_oracle", "grit")
SCENARIOS = ("heckstrasse", "bendplatz", "frankenburg", "neuweiler")
FOCUS = "heckstrasse"
BOOTSTRAP = 2000


def fail(msg: str) -> None:
    sys.exit(f"heckstrasse_analysis: {msg}")


def read_json(path: Path) -> dict:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as e:
        fail(f"cannot read {path}: {e}")


# ------------------------------------------------------------------ over seeds
def run_scores(run: Path) -> dict[str, dict[str, float]]:
    """scenario -> model -> mean true-goal probability of one run."""
    out = {}
    for sc in SCENARIOS:
        doc = read_json(run / sc / "metrics.json")
        out[sc] = {m: float(doc["models"][m]["true_goal_prob"]) for m in MODELS if m in doc["models"]}
    return out


def manifests(run: Path, scenario: str, part: str) -> list[dict]:
    """Cache manifests of the recordings of one split part that the run used."""
    from recognizer.scenario import load_scenario

    folder = run / "cache" / scenario
    ids = getattr(load_scenario(scenario).split, part)  # in the split's order, as the experiment concatenates
    return [read_json(folder / f"{i}.json") for i in ids if (folder / f"{i}.json").exists()]


def seed_table(runs: list[Path]) -> None:
    scores = [run_scores(r) for r in runs]
    print(f"## True-goal probability over {len(runs)} seeds (mean ± std over seeds)\n")
    print("| scenario | OGRIT | OGRIT-Oracle | GRIT | OGRIT>GRIT | Oracle>=OGRIT | Oracle-OGRIT per seed |")
    print("|---|---|---|---|---|---|---|")
    for sc in SCENARIOS:
        v = {m: np.array([s[sc][m] for s in scores]) for m in MODELS}
        cells = [f"{v[m].mean():.3f} ± {v[m].std(ddof=1) if len(runs) > 1 else 0:.3f}" for m in MODELS]
        og_gt = int((v["ogrit"] > v["grit"]).sum())
        or_ge = int((v["ogrit_oracle"] >= v["ogrit"]).sum())
        d = " ".join(f"{x:+.3f}" for x in v["ogrit_oracle"] - v["ogrit"])
        print(f"| {sc} | {' | '.join(cells)} | {og_gt}/{len(runs)} | {or_ge}/{len(runs)} | {d} |")
    print("\n## Per seed: GRIT - OGRIT at Heckstrasse, lambda chosen, validation size\n")
    print("| run | GRIT-OGRIT heck (visible / occluded 1 s ago) | OGRIT lambda | val. scores 1e-3/3e-4/1e-4 | GRIT heck alpha "
          "| valid queries (targets) heck/bend/frank/neuw |")
    print("|---|---|---|---|---|---|")
    for run, s in zip(runs, scores):
        sel = read_json(run / "selection.json")
        og = sel["ogrit"]
        sc_vals = "/".join(f"{og['scores'][k]:.4f}" for k in sorted(og["scores"], key=float, reverse=True))
        val = "/".join(f"{sum(m['stats']['queries'] for m in manifests(run, sc, 'valid'))}"
                       f"({sum(m['stats']['targets'] for m in manifests(run, sc, 'valid'))})" for sc in SCENARIOS)
        _, _, tgp, occ = query_tgp(run)
        d = tgp["grit"] - tgp["ogrit"]
        gap = f"{d.mean():+.3f} ({d[~occ].mean():+.3f} / {d[occ].mean():+.3f}, n={(~occ).sum()}/{occ.sum()})"
        print(f"| {run.name} | {gap} | {og['params']['ccp_alpha']:g} "
              f"| {sc_vals} | {sel['grit']['params']['ccp_alpha'][FOCUS]:g} | {val} |")


# ------------------------------------------------------------ heckstrasse cells
def test_samples(run: Path):
    from recognizer.samples import Samples

    parts = [Samples.read_parquet(run / "cache" / FOCUS / f"{m['recording']}.parquet")
             for m in manifests(run, FOCUS, "test")]
    if len(parts) != 1:
        fail(f"{run}: expected one {FOCUS} test recording in the cache, found {len(parts)}")
    return parts[0], manifests(run, FOCUS, "test")[0]


def approaches(manifest: dict) -> dict[str, int]:
    """target id -> index of the scenario goal nearest the vehicle's first position (its approach),
    from re-running the recording's SUMO episode with the manifest's source parameters."""
    from experiments.data.labels import collect_tracks
    from experiments.data.sources import SimulatedSource
    from recognizer.scenario import load_scenario

    src = dict(manifest["inputs"]["source"])
    if src.pop("kind") != "simulated":
        fail("only simulated recordings can be re-run for the approach")
    tracks = collect_tracks(SimulatedSource(**src).frames())
    goals = load_scenario(FOCUS).goal_points
    return {vid: int(np.argmin(np.hypot(*(goals - t.xy[0]).T))) for vid, t in tracks.items()}


def query_tgp(run: Path):
    """Heckstrasse test samples, per-query true-goal probability of each model, and per query
    whether the target was occluded 1 s ago (``target_1s_occluded``, the same on every row)."""
    from experiments.evaluation.metrics import query_metrics
    from recognizer.models import load_model

    test, manifest = test_samples(run)
    tgp = {m: query_metrics(test, load_model(run / "models" / f"{m}.json").predict_proba(test)).true_goal_prob
           for m in MODELS}
    _, first = np.unique(test["sample_id"], return_index=True)
    return test, manifest, tgp, test["target_1s_occluded"][first] > 0.5


def query_table(run: Path):
    """Per query: target, approach, true goal 'index:type', occlusion and each model's true-goal probability."""
    test, manifest, tgp, occluded = query_tgp(run)
    ids, first = np.unique(test["sample_id"], return_index=True)
    lab = test["label"]
    true_key = {sid: f"{gi}:{gt}" for sid, gi, gt in zip(test["sample_id"][lab], test["goal_index"][lab],
                                                         test["goal_type"][lab])}
    app = approaches(manifest)
    target = test["target_id"][first].astype(str)
    return {"target": target, "occluded": occluded, "approach": np.array([app.get(t, -1) for t in target]),
            "true": np.array([true_key.get(s, "none") for s in ids]), "tgp": tgp}


def cell_table(q: dict) -> list[tuple]:
    print(f"\n## {FOCUS} test queries by approach and true goal ({len(q['target'])} queries, "
          f"{len(set(q['target']))} targets)\n")
    print("| approach (nearest goal of first position) | true goal | queries | targets | OGRIT | Oracle | GRIT "
          "| GRIT-OGRIT | share of total gap |")
    print("|---|---|---|---|---|---|---|---|---|")
    n = len(q["target"])
    total = (q["tgp"]["grit"] - q["tgp"]["ogrit"]).sum()
    rows = []
    for a in sorted(set(q["approach"].tolist())):
        for t in sorted(set(q["true"][q["approach"] == a].tolist())):
            m = (q["approach"] == a) & (q["true"] == t)
            v = {k: q["tgp"][k][m].mean() for k in MODELS}
            d = (q["tgp"]["grit"] - q["tgp"]["ogrit"])[m]
            rows.append((d.sum(), a, t, int(m.sum())))
            print(f"| from goal {a} | {t} | {m.sum()} | {len(set(q['target'][m]))} | {v['ogrit']:.3f} "
                  f"| {v['ogrit_oracle']:.3f} | {v['grit']:.3f} | {d.mean():+.3f} | {d.sum() / total:+.0%} |")
    print(f"\nOverall GRIT - OGRIT = {total / n:+.4f} (sum over queries {total:+.1f})\n")
    print("| target seen 1 s ago | queries | OGRIT | Oracle | GRIT | GRIT-OGRIT |\n|---|---|---|---|---|---|")
    for occ in (False, True):
        m = q["occluded"] == occ
        v = {k: q["tgp"][k][m].mean() for k in MODELS}
        print(f"| {'no (occluded)' if occ else 'yes'} | {m.sum()} | {v['ogrit']:.3f} | {v['ogrit_oracle']:.3f} "
              f"| {v['grit']:.3f} | {v['grit'] - v['ogrit']:+.3f} |")
    return sorted(rows, reverse=True)


def _cluster_ci(targets: np.ndarray, diff: np.ndarray, rng: np.random.Generator) -> tuple[float, float, float]:
    """(mean, 2.5 %, 97.5 %) of the mean of ``diff`` over queries, resampling whole targets."""
    _, inv = np.unique(targets, return_inverse=True)
    cnt, s = np.bincount(inv), np.bincount(inv, weights=diff)
    draws = rng.integers(0, len(cnt), size=(BOOTSTRAP, len(cnt)))
    est = s[draws].sum(1) / cnt[draws].sum(1)
    lo, hi = np.percentile(est, [2.5, 97.5])
    return float(s.sum() / cnt.sum()), float(lo), float(hi)


def bootstrap(runs: list[Path], seed: int = 0) -> None:
    """Target-level (cluster) bootstrap of the Heckstrasse differences per run: the queries of one
    vehicle (one per second) are strongly correlated, so the query-level SEM understates the noise."""
    rng = np.random.default_rng(seed)
    print(f"\n## {FOCUS}: 95% target-level bootstrap intervals ({BOOTSTRAP} resamples of the test targets)\n")
    print("| run | test queries (targets) | GRIT - OGRIT | OGRIT-Oracle - OGRIT |\n|---|---|---|---|")
    for run in runs:
        test, _, tgp, _ = query_tgp(run)
        _, first = np.unique(test["sample_id"], return_index=True)
        targets = test["target_id"][first].astype(str)
        cells = [_cluster_ci(targets, tgp[a] - tgp["ogrit"], rng) for a in ("grit", "ogrit_oracle")]
        print(f"| {run.name} | {len(targets)} ({len(set(targets))}) | "
              + " | ".join(f"{m:+.3f} [{lo:+.3f}, {hi:+.3f}]" for m, lo, hi in cells) + " |")


def cells_over_seeds(runs: list[Path], first: dict, min_queries: int = 20) -> None:
    """GRIT - OGRIT per (approach, true goal) cell in every run: "difference (targets)"."""
    qs = [first] + [query_table(r) for r in runs[1:]]
    print(f"\n## {FOCUS}: GRIT - OGRIT per cell and run, mean over the cell's queries (targets in the cell)\n")
    print("| approach -> true goal | " + " | ".join(r.name for r in runs) + " |\n|---|" + "---|" * len(runs))
    keys = sorted({(a, t) for q in qs for a, t in zip(q["approach"].tolist(), q["true"].tolist())})
    for a, t in keys:
        cells = []
        for q in qs:
            m = (q["approach"] == a) & (q["true"] == t)
            d = (q["tgp"]["grit"] - q["tgp"]["ogrit"])[m]
            cells.append(f"{d.mean():+.3f} ({len(set(q['target'][m]))})" if m.sum() >= min_queries else "-")
        if any(c != "-" for c in cells):
            print(f"| from {a} -> {t} | " + " | ".join(cells) + " |")


def cell_likelihoods(run: Path, q: dict, cells: list[tuple]) -> None:
    """Mean tree likelihood of each goal the queries of the two best and two worst cells are scored on."""
    from recognizer.models import load_model

    test, _ = test_samples(run)
    lik = {m: load_model(run / "models" / f"{m}.json").posterior(test).likelihood for m in MODELS}
    ids = np.unique(test["sample_id"])
    print("\n## Mean likelihood L of each scored goal in the cells with the largest |GRIT - OGRIT| sums\n")
    print("| cell (approach -> true goal) | scored goal | true? | L OGRIT | L Oracle | L GRIT |\n|---|---|---|---|---|---|")
    for _, a, t, n in cells[:2] + cells[-2:]:
        rows = np.isin(test["sample_id"], ids[(q["approach"] == a) & (q["true"] == t)])
        for gi, gt in sorted(set(zip(test["goal_index"][rows].tolist(), test["goal_type"][rows].astype(str).tolist()))):
            r = rows & (test["goal_index"] == gi) & (test["goal_type"] == gt)
            print(f"| from {a} -> {t} ({n} q.) | {gi}:{gt} | {'yes' if test['label'][r].all() else 'no'} | "
                  + " | ".join(f"{lik[m][r].mean():.3f}" for m in MODELS) + " |")


# ----------------------------------------------------------------------- trees
def train_shares(run: Path) -> None:
    """Where each OGRIT goal-type tree's training rows come from (scenario shares)."""
    from recognizer.samples import Samples

    rows = []
    for sc in SCENARIOS:
        for m in manifests(run, sc, "train"):
            s = Samples.read_parquet(run / "cache" / sc / f"{m['recording']}.parquet")
            rows.append((s["goal_type"].astype(str), np.full(len(s), sc)))
    gt = np.concatenate([r[0] for r in rows])
    sc_col = np.concatenate([r[1] for r in rows])
    print("\n## Training rows of each OGRIT goal-type tree, by scenario\n")
    from recognizer.models import load_model
    from recognizer.trees.arrays import fitted_arrays

    ogrit, grit = (load_model(run / "models" / f"{m}.json") for m in ("ogrit", "grit"))
    leaves = {k: int(fitted_arrays(t).is_leaf.sum()) for k, t in {**ogrit.trees_, **grit.trees_}.items()}
    print("| goal type | rows | " + " | ".join(SCENARIOS) + " | OGRIT leaves | GRIT leaves at " + FOCUS + " |")
    print("|---|---|" + "---|" * (len(SCENARIOS) + 2))
    for t in sorted(set(gt.tolist())):
        m = gt == t
        heck = ", ".join(f"goal {k.split(':')[1]}: {n}" for k, n in sorted(leaves.items())
                         if k.startswith(FOCUS + ":") and k.endswith(":" + t))
        print(f"| {t} | {m.sum()} | " + " | ".join(f"{(sc_col[m] == sc).mean():.0%}" for sc in SCENARIOS)
              + f" | {leaves.get(t, 0)} | {heck or '-'} |")


def dump_trees(run: Path, cells: list[tuple], q: dict, n_cells: int = 2) -> None:
    """Text of the trees behind the cells with the largest GRIT - OGRIT sum: every goal the
    queries of that cell are scored on, OGRIT's goal-type tree and GRIT's per-goal tree."""
    from recognizer.models import load_model
    from recognizer.trees.export import export_text

    test, _ = test_samples(run)
    ogrit, grit = (load_model(run / "models" / f"{m}.json") for m in ("ogrit", "grit"))
    ids = np.unique(test["sample_id"])
    for _, a, t, n in cells[:n_cells]:
        sids = ids[(q["approach"] == a) & (q["true"] == t)]
        rows = np.isin(test["sample_id"], sids)
        goals = sorted(set(zip(test["goal_index"][rows].tolist(), test["goal_type"][rows].astype(str).tolist())))
        print(f"\n### approach from goal {a}, true goal {t} ({n} queries): goals scored {goals}")
        for gi, gt in goals:
            for name, model in (("OGRIT", ogrit), ("GRIT", grit)):
                key = model.key_for(gt, FOCUS, gi)
                tree = model.tree_for(key)
                print(f"\n{name} tree {key!r}:\n```\n{export_text(tree) if tree else 'none'}```")


# -------------------------------------------------------------------- ablation
def _per_goal_ogrit(**params):
    """OGRIT (all features, occlusion-aware) with GRIT's keys: one tree per scenario goal and type."""
    from recognizer.models.grit import GRIT
    from recognizer.models.ogrit import OGRIT

    cls = type("PerGoalOGRIT", (OGRIT,), {"row_keys": GRIT.row_keys, "key_for": GRIT.key_for,
                                          "key_description": GRIT.key_description})
    return cls(**params)


def variants(lam: float) -> dict[str, tuple]:
    """name -> (constructor, training data 'all' or 'heck'); every one with ccp_alpha = lam."""
    from recognizer.models import make_model
    from recognizer.schema import NEVER_MISSING

    return {
        "OGRIT refit (type trees, all features, leaf>=10)": (lambda: make_model("ogrit", ccp_alpha=lam), "all"),
        "OGRIT trained on Heckstrasse only": (lambda: make_model("ogrit", ccp_alpha=lam), "heck"),
        "OGRIT, leaf>=1": (lambda: make_model("ogrit", ccp_alpha=lam, min_samples_leaf=1), "all"),
        "OGRIT, GRIT's features": (lambda: make_model("ogrit", ccp_alpha=lam, features=NEVER_MISSING), "all"),
        "OGRIT, per-goal trees": (lambda: _per_goal_ogrit(ccp_alpha=lam), "heck"),
        "OGRIT, per-goal trees, leaf>=1": (lambda: _per_goal_ogrit(ccp_alpha=lam, min_samples_leaf=1), "heck"),
        "GRIT with OGRIT's lambda, leaf>=10": (lambda: make_model("grit", ccp_alpha=lam, min_samples_leaf=10), "heck"),
        "GRIT with OGRIT's lambda": (lambda: make_model("grit", ccp_alpha=lam), "heck"),
    }


def train_samples(run: Path, scenarios):
    from recognizer.samples import Samples

    parts = [Samples.read_parquet(run / "cache" / sc / f"{m['recording']}.parquet")
             for sc in sorted(scenarios) for m in manifests(run, sc, "train")]  # the experiment's order
    return Samples.concat(parts)


def ablation(runs: list[Path]) -> None:
    """Heckstrasse test true-goal probability of OGRIT with one of GRIT's differences at a time."""
    from experiments.evaluation.metrics import query_metrics
    from recognizer.models import make_model
    from recognizer.models.trees import LAMBDA_GRID

    table: dict[str, list[float]] = {}
    for run in runs:
        lam = float(read_json(run / "selection.json")["ogrit"]["params"]["ccp_alpha"])
        data = {"all": train_samples(run, SCENARIOS), "heck": train_samples(run, [FOCUS])}
        test, _ = test_samples(run)
        saved = run_scores(run)[FOCUS]
        table.setdefault("OGRIT (saved)", []).append(saved["ogrit"])
        for name, (make, part) in variants(lam).items():
            model = make().fit(data[part])
            table.setdefault(name, []).append(float(query_metrics(test, model.predict_proba(test)).true_goal_prob.mean()))
        table.setdefault("GRIT (saved, per-scenario alpha)", []).append(saved["grit"])
        for grid_lam in LAMBDA_GRID:  # is OGRIT-Oracle < OGRIT a matter of the shared lambda?
            for name in ("ogrit", "ogrit_oracle"):
                model = make_model(name, ccp_alpha=grid_lam).fit(data["all"])
                table.setdefault(f"{name} at lambda={grid_lam:g}", []).append(
                    float(query_metrics(test, model.predict_proba(test)).true_goal_prob.mean()))
    print(f"\n## Ablation: {FOCUS} test true-goal probability, ccp_alpha = the run's OGRIT lambda\n")
    print("| variant | " + " | ".join(r.name for r in runs) + " | mean |")
    print("|---|" + "---|" * (len(runs) + 1))
    for name, vals in table.items():
        print(f"| {name} | " + " | ".join(f"{v:.3f}" for v in vals) + f" | {np.mean(vals):.3f} |")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", type=Path, help="run folders of `experiment within` (first: the breakdown)")
    ap.add_argument("--trees", action="store_true", help="print the trees of the two cells with the largest gap")
    args = ap.parse_args(argv)
    for r in args.runs:
        if not (r / "selection.json").exists():
            fail(f"{r} is not a finished run folder (no selection.json)")
    seed_table(args.runs)
    q = query_table(args.runs[0])
    cells = cell_table(q)
    cell_likelihoods(args.runs[0], q, cells)
    cells_over_seeds(args.runs, q)
    bootstrap(args.runs)
    train_shares(args.runs[0])
    ablation(args.runs)
    if args.trees:
        dump_trees(args.runs[0], cells, q)


if __name__ == "__main__":
    main()
