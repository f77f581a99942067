"""``ogrit-sim train``, ``explain``, ``draw-tree`` and ``verify``: the models on the command line.

    ogrit-sim train --samples train.parquet --model ogrit --out ogrit.json
    ogrit-sim explain ogrit.json --samples test.parquet --row 12
    ogrit-sim draw-tree ogrit.json --goal-type exit-roundabout --out tree.png   (.png/.pdf/.svg/.dot/.txt)
    ogrit-sim verify ogrit.json [--proposition NAME|FILE ...] [--json | --json-out verify.json]

Model, tree and proposition errors derive from :class:`recognizer.errors.OgritSimError`:
:func:`ogrit_sim.cli.main` prints them in one line (exit code 2).
"""

from __future__ import annotations

import time
from pathlib import Path

from ogrit_sim.commands.args import (add_json_options, emit_json, finite_nonnegative_float, finite_positive_float,
                                     nonnegative_int, out_file, positive_int)
from recognizer.atomic import atomic_path, write_text
from recognizer.scenario import load_scenario


def register(sub) -> None:
    from recognizer.models import built_in_models

    # the built-in models only: plugins are loaded when a model is looked up, never while the parser is
    # built, so that a broken plugin never breaks --help or a command that needs no model
    built_in = ", ".join(built_in_models())
    p = sub.add_parser("train", help="train a model on a samples file and save it as JSON")
    p.add_argument("--samples", required=True, nargs="+", metavar="FILE.parquet", help="samples file(s)")
    p.add_argument("--model", default="ogrit", metavar="NAME",
                   help=f"model: {built_in} or a plugin's (OGRIT_SIM_PLUGINS; default: ogrit)")
    p.add_argument("--ccp-alpha", type=finite_nonnegative_float, metavar="LAMBDA",
                   help="pruning penalty lambda (default: the model's; GRIT's per scenario)")
    p.add_argument("--max-depth", type=positive_int, metavar="N", help="deepest node depth (default 7)")
    p.add_argument("--min-samples-leaf", type=positive_int, metavar="N",
                   help="fewest training rows in a leaf (default 10)")
    p.add_argument("--alpha", type=finite_nonnegative_float, metavar="A", help="Laplace pseudo-count (default 1)")
    p.add_argument("--features", help="comma-separated feature names (default: the model's)")
    p.add_argument("--no-balance", action="store_true", help="do not balance the scenarios' weights")
    p.add_argument("--scenario-priors", action="store_true",
                   help="use the goal priors of the scenario files (default: uniform)")
    p.add_argument("--out", required=True, type=out_file, metavar="MODEL.json", help="the model file to write")
    p.set_defaults(handler=_train)

    p = sub.add_parser("explain", help="explain a model's likelihoods for rows of a samples file")
    p.add_argument("model", metavar="MODEL.json", help="a trained model file (ogrit-sim train)")
    p.add_argument("--samples", required=True, metavar="FILE.parquet", help="the samples whose rows to explain")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--row", type=nonnegative_int, help="row number")
    g.add_argument("--sample-id", type=int, help="explain every goal of this query")
    p.set_defaults(handler=_explain)

    p = sub.add_parser("draw-tree", help="draw one tree of a model (format by suffix: png/pdf/svg/dot/txt)")
    p.add_argument("model", metavar="MODEL.json", help="a trained tree model file (ogrit, grit, ogrit_oracle)")
    p.add_argument("--goal-type", "--tree", dest="tree", required=True,
                   help="goal type (OGRIT), or scenario:goal_index (GRIT)")
    p.add_argument("--out", required=True, type=out_file, metavar="FILE",
                   help="the drawing: .png, .pdf, .svg (matplotlib), .dot (Graphviz) or .txt")
    p.set_defaults(handler=_draw)

    p = sub.add_parser("verify", help="prove propositions about a model with z3")
    p.add_argument("model", metavar="MODEL.json", help="a trained model that supports verification (ogrit, ...)")
    p.add_argument("--proposition", action="append", metavar="NAME|FILE",
                   help="a paper proposition's name or a .json/.toml file (repeatable; default: the paper's three)")
    p.add_argument("--timeout", type=finite_positive_float, default=60.0, metavar="S", help="seconds per proposition (default 60)")
    add_json_options(p, "the results ({model, propositions: [...]})")
    p.set_defaults(handler=_verify)


def _read_samples(paths):
    from recognizer.samples import Samples

    parts = [Samples.read_parquet(p) for p in paths]
    return parts[0] if len(parts) == 1 else Samples.concat(parts)


def _train(args) -> int:
    from recognizer.models import make_model, model_class, scenario_priors

    model_class(args.model)  # an unknown model or a broken plugin: one line before the samples are read
    samples = _read_samples(args.samples)
    params = {k: v for k, v in (("ccp_alpha", args.ccp_alpha), ("max_depth", args.max_depth),
                                ("min_samples_leaf", args.min_samples_leaf), ("alpha", args.alpha)) if v is not None}
    if args.features:
        params["features"] = [f.strip() for f in args.features.split(",") if f.strip()]
    if args.no_balance:
        params["balance_scenarios"] = False
    if args.scenario_priors:
        params["priors"] = scenario_priors([load_scenario(n) for n in sorted(set(samples["scenario"].tolist()))])
    start = time.perf_counter()
    model = make_model(args.model, **params).fit(samples)
    seconds = time.perf_counter() - start
    model.save(args.out)
    n_queries = len(set(samples['sample_id'].tolist()))
    trees = getattr(model, "trees_", None)
    if trees is None:  # a neural baseline
        print(f"trained {args.model} on {len(samples)} rows ({n_queries} queries) in {seconds:.1f} s -> {args.out}")
        return 0
    print(f"trained {args.model} on {len(samples)} rows ({n_queries} queries) "
          f"in {seconds:.1f} s: {len(trees)} trees -> {args.out}")
    for key, tree in sorted(trees.items()):
        t = tree.tree_
        print(f"  {key:<24} {len(t.feature):>4} nodes, depth {int(t.depth.max())}")
    return 0


def _require(model, path, capability: str) -> None:
    """Ask the model whether it supports ``capability`` (``explain``, ``draw``, ``verify``)."""
    from recognizer.models import ModelError

    if capability not in getattr(model, "supports", ()):
        raise ModelError(f"{path}: model {model.name!r} does not support {capability} "
                         f"(it supports: {', '.join(sorted(getattr(model, 'supports', ()))) or 'nothing'})")


def _explain(args) -> int:
    import numpy as np

    from recognizer.models import load_model

    model = load_model(args.model)
    _require(model, args.model, "explain")
    samples = _read_samples([args.samples])
    if args.row is not None:
        rows = [args.row]
    else:
        rows = np.flatnonzero(samples["sample_id"] == args.sample_id).tolist()
        if not rows:
            from recognizer.models import ModelError

            raise ModelError(f"{args.samples}: no rows with sample_id {args.sample_id}")
    for r in rows:
        print(f"row {r}: {model.explain(samples, r)}")
    return 0


def _draw(args) -> int:
    from recognizer.models import ModelError, load_model
    from recognizer.trees import export_dot, export_text, plot_tree

    model = load_model(args.model)
    out = Path(args.out)
    _require(model, args.model, "draw")
    tree = model.trees_.get(args.tree)
    if tree is None:
        raise ModelError(f"{args.model}: no tree {args.tree!r}; trees: {', '.join(sorted(model.trees_))}")
    suffix = out.suffix.lower()
    if suffix in (".txt", ".dot"):
        text = export_text(tree) if suffix == ".txt" else export_dot(tree)
        write_text(out, text)
    elif suffix in (".png", ".pdf", ".svg"):
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        ax = plot_tree(tree)
        ax.set_title(f"{model.name}: {args.tree}")
        fig = ax.figure
        with atomic_path(out, suffix=".tmp" + out.suffix) as tmp:
            fig.savefig(str(tmp), format=suffix[1:], bbox_inches="tight", dpi=150)
        plt.close(fig)
    else:
        raise ModelError(f"{out}: unknown output format {suffix!r} (use .png, .pdf, .svg, .dot or .txt)")
    print(f"wrote {out}")
    return 0


def _verify(args) -> int:
    from recognizer.models import load_model
    from recognizer.verification import PAPER_PROPOSITIONS, load_propositions, proposition_by_name, verify

    model = load_model(args.model)
    _require(model, args.model, "verify")
    props = []
    for item in args.proposition or []:
        props += load_propositions(item) if Path(item).suffix.lower() in (".json", ".toml") \
            else [proposition_by_name(item)]
    props = props or list(PAPER_PROPOSITIONS)
    results = [verify(model, p, timeout_s=args.timeout) for p in props]
    if not args.json:  # --json: stdout is the JSON document alone
        for r in results:
            print(r.summary())
        vacuous = [r.name for r in results if r.status == "vacuous"]
        if vacuous:
            print(f"vacuous (holds whatever the model learned, not a proof about it): {', '.join(vacuous)}")
    emit_json(args, {"model": str(args.model), "propositions": [r.to_dict() for r in results]})
    return 0
