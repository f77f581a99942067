"""Render the docs' results and performance pages from the result files checked in under ``docs/data/``.

Numbers in the docs are generated, never typed: ``docs/results.md`` and ``docs/performance.md`` are
made by this script from result files that carry their provenance (command, seed, version, commit), and
``tests/test_docs.py`` fails when a checked-in page differs from what the script renders.

    python tools/render_docs.py                       # render both pages from docs/data/
    python tools/render_docs.py --check               # exit 1 if a page is stale
    python tools/render_docs.py --from-demo ogrit-demo [--from cross-dataset=runs/x] [--from bench=runs/bench]
                                                      # refresh docs/data/ from run folders, then render

One small renderer per result kind, in :data:`RENDERERS` (registered with :func:`renderer`): its files
(glob patterns under ``docs/data``), its page and its title. A kind whose files are absent is left out,
so a new result kind (``stress.json``, ``closed_loop.json``, ``realism.json``, ``learning_curve.json``,
formats in DESIGN.md) is a few lines here and its file in ``docs/data``.

``--from-demo DIR`` copies the demo's ``SCENARIO/metrics.json``, ``selection.json`` and figure, and the
``speed.json`` / ``verify.json`` that ``experiment speed`` / ``experiment verify`` wrote into the same
folder; ``--from KIND=DIR`` copies another run's files (``cross-dataset``, ``stress``, ``closed-loop``,
``closed-loop-models``, ``closed-loop-places``, ``realism``, ``learning-curve``, ``fidelity`` (``network_fidelity.py --json-out``),
``paper`` (``experiment paper``'s ``within/`` and ``cross-dataset/`` metrics), and ``bench``: a folder of the benchmarks' ``--json-out`` files;
``KIND/NAME=DIR`` keeps a second run of a kind beside the first, e.g. ``learning-curve/per-scenario``). Paths of
the machine that made them are rewritten to the run folder's name.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import shutil
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "docs" / "data"
PAGES = {"results": ROOT / "docs" / "results.md", "performance": ROOT / "docs" / "performance.md"}
MODEL_LABEL = {"ogrit": "OGRIT", "ogrit_oracle": "OGRIT-Oracle", "grit": "GRIT", "lstm": "LSTM", "igp2": "IGP2",
               "grit_unaware": "GRIT (occlusion-unaware)"}
SCENARIO_ORDER = ("heckstrasse", "bendplatz", "frankenburg", "neuweiler")

Docs = dict[str, Any]  # relative path under docs/data -> parsed JSON


@dataclass(frozen=True)
class Renderer:
    """One result kind: where its files are, which page it goes on, and how it is rendered."""

    kind: str
    page: str
    title: str
    patterns: tuple[str, ...]
    render: Callable[[Docs], str]

    def files(self, docs: Docs) -> Docs:
        return {k: v for k, v in docs.items() if any(Path(k).match(p) for p in self.patterns)}


RENDERERS: list[Renderer] = []


def renderer(kind: str, page: str, title: str, *patterns: str):
    """Register ``render(files) -> markdown`` for the result kind ``kind`` (see the module docstring)."""
    def deco(fn: Callable[[Docs], str]) -> Callable[[Docs], str]:
        RENDERERS.append(Renderer(kind, page, title, tuple(patterns), fn))
        return fn
    return deco


# --------------------------------------------------------------------------- helpers

def label(model: str) -> str:
    return MODEL_LABEL.get(model, model)


def fmt(v: Any, sem: Any = None, digits: int = 3) -> str:
    if v is None:
        return "-"
    if isinstance(v, str):
        return v
    s = f"{v:.{digits}f}"
    return s + (f" ± {sem:.{digits}f}" if sem is not None else "")


def table(header: list[str], rows: list[list[str]]) -> str:
    return "\n".join(["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
                     + ["| " + " | ".join(r) + " |" for r in rows])


def made_by(doc: dict) -> str:
    """The provenance line of a result file."""
    p = doc.get("provenance") or {}
    commit = (p.get("commit") or "unknown")[:12]
    return (f"*Made by `{p.get('command', '?')}` (seed {p.get('seed', '?')}, ogrit-sim {p.get('version', '?')}, "
            f"commit `{commit}`).*")


def made_by_all(docs: list[dict]) -> str:
    """The provenance lines of several result files, each distinct line once (files of one run share one)."""
    return "\n\n".join(dict.fromkeys(made_by(d) for d in docs))


def scenario_key(name: str) -> tuple:
    return (SCENARIO_ORDER.index(name) if name in SCENARIO_ORDER else len(SCENARIO_ORDER), name)


def metrics_docs(files: Docs) -> list[dict]:
    return sorted((d for d in files.values() if "models" in d), key=lambda d: scenario_key(d["scenario"]))


def true_goal_table(docs: list[dict]) -> str:
    """Scenario rows x model columns of the mean true-goal probability ± standard error, best in bold."""
    models = list(dict.fromkeys(m for d in docs for m in d["models"]))
    rows = []
    for d in docs:
        p = {m: d["models"][m].get("true_goal_prob") for m in models if m in d["models"]}
        best = max((v for v in p.values() if v is not None), default=None)
        cells = []
        for m in models:
            e = d["models"].get(m)
            cell = fmt(e.get("true_goal_prob"), e.get("true_goal_prob_sem")) if e else "-"
            cells.append(f"**{cell}**" if e and p.get(m) == best else cell)
        n = {d["models"][m].get("n_samples") for m in models if m in d["models"]}
        queries = ", ".join(str(x) for x in sorted(n, reverse=True) if x is not None)
        rows.append([d["scenario"].capitalize()] + cells + [queries])
    return table(["scenario"] + [label(m) for m in models] + ["queries"], rows)


def all_metrics_table(docs: list[dict]) -> str:
    rows = []
    for d in docs:
        for m, e in d["models"].items():
            rows.append([d["scenario"], label(m)] + [fmt(e.get(k), e.get(f"{k}_sem")) for k in
                                                     ("true_goal_prob", "accuracy", "entropy", "norm_entropy",
                                                      "cross_entropy")] + [str(e.get("n_samples", "-"))])
    return table(["scenario", "model", "P(true goal)", "accuracy", "entropy [nats]", "norm. entropy",
                  "cross-entropy [nats]", "queries"], rows)


# --------------------------------------------------------------------------- results


FINDING_ANALYSIS = {  # (finding, scope of a FAIL) -> the analysis shown under it
    ("ogrit_above_grit", "heckstrasse"):
        "Heckstrasse's FAIL is noise: over five seeds neither model is systematically ahead there (OGRIT ahead in 2 "
        "of 5), each test recording holding only 47-63 vehicles. Where GRIT wins, its one-split per-goal tree gives "
        "the wrong alternative a much lower likelihood; the analysis, with an ablation of GRIT's differences, is in "
        "[Heckstrasse: GRIT vs OGRIT](heckstrasse_analysis.md).",
    ("oracle_close", "bendplatz"):
        "Bendplatz's FAIL is variance: over five seeds of the demo's settings (code 122326b) OGRIT-Oracle - OGRIT "
        "there is +0.054, +0.002, +0.017, -0.029 and -0.045 (mean +0.000), every interval resampling whole test "
        "vehicles contains 0, and only seed 0, the demo's, is beyond the tolerance; its lambda was chosen on "
        "validation scores 0.002 apart, and at the grid's strongest pruning its gap is +0.030 "
        "([Heckstrasse analysis, section 4](heckstrasse_analysis.md#4-bendplatzs-ogrit-oracle-ogrit-in-the-demo-of-122326b-variance-too)).",
    ("ogrit_above_igp2", "heckstrasse"): "The paper found IGP2 ahead at Heckstrasse too.",
    ("lstm_highest", "overall"):
        "Not on the demo's data. The LSTM is trained with the paper's settings (64 hidden, 725 fully connected, "
        "batch 10, lr 1e-3) and early stopping on the validation recordings, but on two 300 s recordings per split "
        "part: far fewer trajectories than the datasets' hours, which is where a network of ~200k weights per goal "
        "type loses most to small trees. With more training traffic it overtakes them: the "
        "[learning curve](#learning-curve) says at which amount and by how much, paired over its draws.",
}
ORACLE_BELOW = ("OGRIT-Oracle below OGRIT ({where}) is variance: at Heckstrasse the gap changes sign over seeds and "
                "every per-seed bootstrap interval (whole vehicles resampled) contains 0 "
                "([Heckstrasse analysis](heckstrasse_analysis.md)).")
IGP2_NOTE = ("IGP2 is weakest at Neuweiler, near uniform over the roundabout's exits: its open-loop plans on our "
             "rebuilt rings favour the nearest exits, and the `round` cost weights give little speed signal under "
             "the resampled reward (see [IGP2](guide/igp2.md)).")


def _analysis(finding: str, checks: list, docs: list[dict]) -> list[str]:
    """What the page says under a finding's lines: each FAIL's analysis (or its one-sentence why)."""
    from experiments.evaluation.findings import evidence

    out = []
    for c in checks:
        if not c.ok:
            text = FINDING_ANALYSIS.get((finding, c.scope))
            out.append(text if text else f"{c.scope}: {c.markdown().split('Why: ', 1)[-1]}.")
            paired = evidence(c, docs).removeprefix("; ")  # this run's own interval, when it has one
            if paired:
                out[-1] += f" This run: {paired}."
    if finding == "oracle_close":
        below = [d["scenario"] for d in docs if {"ogrit", "ogrit_oracle"} <= set(d["models"])
                 and d["models"]["ogrit_oracle"]["true_goal_prob"] < d["models"]["ogrit"]["true_goal_prob"]]
        if below:
            out.append(ORACLE_BELOW.format(where=", ".join(b.capitalize() for b in below)))
    igp2 = {d["scenario"]: d["models"]["igp2"]["true_goal_prob"] for d in docs if "igp2" in d["models"]}
    if finding == "ogrit_above_igp2" and igp2 and min(igp2, key=igp2.get) == "neuweiler":
        out.append(IGP2_NOTE)
    return out


@renderer("paper", "results", "At the datasets' scale: the paper preset", "paper/within/*/metrics.json",
          "paper/cross-dataset/*/metrics.json", "paper/timing.json", "paper/*/selection.json", "learning_curve.json",
          "paper_alone/*/metrics.json")
def render_paper(files: Docs) -> str:
    """``ogrit-sim experiment paper`` (its ``within/`` and ``cross-dataset/`` metrics): the tables and the
    paper's findings checked on it, line by line; the demo below is the quick check."""
    from experiments.evaluation.findings import FINDINGS, check_findings, evidence, paired_table

    within = metrics_docs({k: v for k, v in files.items() if k.startswith("paper/within/")})
    cross = metrics_docs({k: v for k, v in files.items() if k.startswith("paper/cross-dataset/")})
    if not within and not cross:
        return ""
    curves = [v for k, v in files.items() if k.endswith("learning_curve.json") and v.get("training", "shared") == "shared"]
    curve = max(curves, key=lambda d: len(_amounts(d)), default=None)
    parts = ["`ogrit-sim experiment paper`: every recording of each scenario's split, 1200 s each, every vehicle the "
             "ego, the paper's five models (IGP2 on a seeded subset of 500 test queries per scenario; see "
             "[Experiments](guide/experiments.md#the-paper-preset)). The demo below is the quick check of the "
             "same protocol on a fraction of the traffic.", ""]
    if within:
        parts += ["Within each scenario, mean true-goal probability ± standard error over the test queries (the "
                  "best in bold):", "", true_goal_table(within), "", made_by_all(within), "",
                  "![the paper preset: true-goal probability against the fraction of the trajectory completed]"
                  "(paper_true_goal_prob.png)", "",
                  "*Mean true-goal probability against the fraction of trajectory completed, with standard-error "
                  "bands, one panel per scenario, one line per model.*", "",
                  "All metrics:", "", all_metrics_table(within), ""]
        sel = files.get("paper/within/selection.json")
        if sel:
            parts += ["Hyper-parameters chosen on the validation recordings: " + "; ".join(
                f"{label(k)} `{json.dumps(v['params'], sort_keys=True)}`" for k, v in sel.items()) + ".", ""]
        checks = check_findings(within)
        pairs = paired_table(within)
        if pairs:
            parts += ["The findings as paired differences: two models on the same test queries (IGP2: on its "
                      "subset), with a 95 % interval that counts each target vehicle once (its queries, seen by "
                      "many egos at many times, are not independent):", "", pairs, ""]
        parts += ["### The paper's findings on this run", ""]
        alone = metrics_docs({k: v for k, v in files.items() if k.startswith("paper_alone/")})
        for f in FINDINGS:
            mine = [c for c in checks if c.finding == f.key]
            if mine:
                parts += [f"**{f.title}.** *The paper:* {f.paper}", ""] + [f"- {c.line}{evidence(c, within)}"
                                                                          for c in mine] + [""]
                parts += [text + "\n" for text in paper_analysis(f.key, mine, within, curve, alone)]
    if cross:
        parts += paper_cross(files, cross, within)
    else:
        from experiments.config import CROSS_TRAIN
        from experiments.runners.paper import PAPER_DURATION
        from recognizer.scenario import load_scenario

        n = sum(len(load_scenario(sc).split.of(p)) for sc in CROSS_TRAIN for p in ("train", "valid"))
        parts += [f"The preset's cross-dataset part ({n} openDD recordings of {PAPER_DURATION:g} s for training and "
                  "validation) has not run to its end at this scale; the [cross-dataset block](#cross-dataset-trained-on-opendd-"
                  "tested-on-neuweiler) below is a run on one recording per split part (what the part costs, and "
                  "why: [Limitations](limitations.md#results)).", ""]
    timing = (files.get("paper/timing.json") or {}).get("parts") or {}
    for part in ("within", "cross-dataset"):
        if part in timing:
            parts += [paper_cost(part, timing[part]), ""]
    return "\n".join(parts)


def paper_cross(files: Docs, cross: list[dict], within: list[dict]) -> list[str]:
    """The preset's cross-dataset part: its table, figure, metrics and hyper-parameters, the paper's
    cross-dataset findings checked on it with their paired intervals, and what generalising costs against
    the within part on the same test recordings (IGP2, which learns nothing, as the control)."""
    from experiments.evaluation.findings import CROSS_FINDINGS, check_cross_findings, evidence, paired_table

    parts = ["### Across datasets: trained on openDD, tested on Neuweiler", "",
             "The preset's cross-dataset part: trained and validated on every training and validation recording of "
             "rdb1-7 (openDD), tested on Neuweiler's (rounD) test recordings; OGRIT on angle-to-goal only, as in the "
             "paper, OGRIT-Oracle on every feature; GRIT is left out (its trees are per scenario). Mean true-goal "
             "probability ± standard error over the test queries:", "", true_goal_table(cross), "", made_by_all(cross),
             "", "![the paper preset across datasets: true-goal probability against the fraction of the trajectory "
             "completed](paper_cross_true_goal_prob.png)", "",
             "*Trained on openDD, tested on Neuweiler: mean true-goal probability against the fraction of trajectory "
             "completed, with standard-error bands.*", "", "All metrics:", "", all_metrics_table(cross), ""]
    sel = files.get("paper/cross-dataset/selection.json")
    if sel:
        parts += ["Hyper-parameters chosen on the openDD validation recordings: " + "; ".join(
            f"{label(k)} `{json.dumps(v['params'], sort_keys=True)}`" for k, v in sel.items()) + ".", ""]
    pairs = paired_table(cross)
    if pairs:
        parts += ["Paired differences on the same test queries, with vehicle-clustered 95 % intervals:", "", pairs, ""]
    checks = check_cross_findings(cross)
    for f in CROSS_FINDINGS:
        mine = [c for c in checks if c.finding == f.key]
        if mine:
            parts += [f"**{f.title}.** *The paper:* {f.paper}", ""] + [f"- {c.line}{evidence(c, cross)}"
                                                                      for c in mine] + [""]
    parts += cross_cost(cross, within)
    return parts


def _igp2_control(cross: dict, within: dict, diff: float) -> str:
    """What IGP2's difference between the two parts says about their test queries."""
    a, b = within["models"]["igp2"], cross["models"]["igp2"]
    if abs(diff) < 1e-9:
        return "the same to the last digit, as in the paper, so the test queries are the same."
    n = {m: (within["models"][m].get("n_samples"), cross["models"][m].get("n_samples"))
         for m in set(within["models"]) & set(cross["models"]) if m != "igp2"}
    same_count = bool(n) and all(x == y and x is not None for x, y in n.values())
    se = math.hypot(a.get("true_goal_prob_sem") or 0.0, b.get("true_goal_prob_sem") or 0.0)
    if a.get("subset") and b.get("subset") and same_count and abs(diff) <= 2 * se:
        count = next(iter(n.values()))[0]
        return (f"it differs by {diff:+.3f}, within twice its standard error ({se:.3f}). It is scored on a seeded "
                "subset of the queries, and the within part draws its scenarios' subsets in turn from one generator, "
                f"so its {cross['scenario'].capitalize()} subset is another one of the same test queries. The other "
                f"models are scored on all {count} test queries in both parts, so their differences above are what "
                "crossing datasets costs.")
    return (f"it differs by {diff:+.3f}, so the test queries are not the same and the differences above mix data "
            "with generalisation.")


def cross_cost(cross: list[dict], within: list[dict]) -> list[str]:
    """One line: each model's true-goal probability on the test scenario trained across datasets minus
    trained within it (the within part's same recordings), and whether IGP2, which learns nothing, is equal."""
    rows = []
    for c in cross:
        w = next((d for d in within if d["scenario"] == c["scenario"]), None)
        if not w:
            continue
        same = sorted(set(c["models"]) & set(w["models"]))
        diffs = {m: c["models"][m]["true_goal_prob"] - w["models"][m]["true_goal_prob"] for m in same}
        learned = [m for m in same if m != "igp2"]
        if not learned:
            continue
        text = (f"**What crossing datasets costs at {c['scenario'].capitalize()}:** trained on openDD minus trained "
                f"on {c['scenario'].capitalize()} itself (the within part above, the same test recordings): "
                + ", ".join(f"{label(m)} {diffs[m]:+.3f}" for m in learned) + ".")
        if "igp2" in diffs:
            text += " IGP2, which learns nothing, is the control: " + _igp2_control(c, w, diffs["igp2"])
        if "ogrit" in diffs:
            text += (" OGRIT's is the cost of one feature (angle-to-goal) and an unseen junction together; the within "
                     "part's OGRIT reads every feature.")
        rows += [text, ""]
    return rows


def curve_gap(curve: dict | None, scenario: str, a: str, b: str) -> list[tuple[float, float]]:
    """(training minutes, mean over draws of A - B) at ``scenario`` in a learning-curve document."""
    if not curve or scenario not in curve.get("scenarios", {}):
        return []
    ms = curve["scenarios"][scenario]
    if a not in ms or b not in ms:
        return []
    pb = {p["train_minutes"]: p["true_goal_prob"] for p in ms[b]}
    return [(p["train_minutes"], p["true_goal_prob"] - pb[p["train_minutes"]]) for p in ms[a] if p["train_minutes"] in pb]


def paper_analysis(finding: str, checks: list, docs: list[dict], curve: dict | None,
                   alone: list[dict] = ()) -> list[str]:
    """Where the paper-scale run differs from the paper, what the project's other runs say about why
    (every number from the files: the run's paired differences, the learning curve's draws, and ``alone``:
    ``experiment within --scenarios S`` on the preset's own recordings, OGRIT trained on S alone)."""
    from experiments.evaluation.findings import paired

    out = []
    for c in checks:
        doc = next((d for d in docs if d["scenario"] == c.scope), None)
        if finding == "ogrit_above_grit" and not c.ok and doc:
            e = paired(doc, "ogrit", "grit")
            gaps = curve_gap(curve, c.scope, "ogrit", "grit")
            text = (f"**{c.scope.capitalize()}: GRIT ahead.** "
                    + (f"The paired interval ({e['ci95'][0]:+.3f} to {e['ci95'][1]:+.3f}) excludes 0. "
                       if e and e.get("ci95") and e["ci95"][1] < 0 else ""))
            if gaps:
                text += ("The learning curve shows OGRIT's lead over GRIT at this junction shrinking as the training "
                         "traffic grows (OGRIT - GRIT, mean over its draws: "
                         + ", ".join(f"{g:+.3f} at {m:g} min" for m, g in gaps) + ")")
                others = {sc: g[-1][1] for sc in curve["scenarios"] if sc != c.scope
                          and (g := curve_gap(curve, sc, "ogrit", "grit"))}
                if others:
                    text += (f"; at its largest amount it is " + ", ".join(f"{g:+.3f} at {sc.capitalize()}"
                                                                          for sc, g in others.items()))
                text += ". "
            text += ("GRIT fits a tree per goal type for this one junction, with its own pruning strength; OGRIT's "
                     "trees are shared by the four scenarios and pruned with one strength. ")
            solo = next((d for d in alone if d["scenario"] == c.scope and {"ogrit", "grit"} <= set(d["models"])), None)
            og = doc["models"]["ogrit"]["true_goal_prob"]
            if solo and abs(solo["models"]["grit"]["true_goal_prob"] - doc["models"]["grit"]["true_goal_prob"]) < 1e-9:
                e2 = paired(solo, "ogrit", "grit")
                o2 = solo["models"]["ogrit"]["true_goal_prob"]
                text += (f"Trained on {c.scope.capitalize()} alone, on the same recordings (GRIT's score is the same "
                         f"to the last digit, so the data are), OGRIT scores {o2:.3f}, {o2 - og:+.3f} against the "
                         "shared trees"
                         + (f", and OGRIT - GRIT becomes {e2['diff']:+.3f} [{e2['ci95'][0]:+.3f}, {e2['ci95'][1]:+.3f}]"
                            f" ({'no clear order' if e2['ci95'][0] < 0 < e2['ci95'][1] else 'still a clear order'})"
                            if e2 and e2.get("ci95") else "")
                         + ". So at this scale sharing costs OGRIT "
                         + (f"{(o2 - og) / (doc['models']['grit']['true_goal_prob'] - og):.0%} of its gap to GRIT "
                            if doc['models']['grit']['true_goal_prob'] > og else "")
                         + "at this junction, where the learning curve's per-scenario run (to 45 minutes, the "
                         "sharing table below) found no cost. The rest of the gap is within the noise. OGRIT's own "
                         "advantage, reading the indicators of occluded features, is small here: the stress tests "
                         "found little goal information in Bendplatz's occluded features (`hidden_information`, "
                         "[Stress tests](guide/stress.md)). " + made_by(solo).replace("*Made by", "*The alone run: made by"))
            else:
                text += ("Its own advantage, reading the indicators of occluded features, is small where the occluded "
                         "features carry little goal information, as the stress tests measured at Bendplatz "
                         "(`hidden_information`, [Stress tests](guide/stress.md)); that is a reading of these runs, "
                         "not a measured cause.")
            out.append(text)
        if finding == "ogrit_above_igp2" and c.scope == "heckstrasse" and c.ok and doc:
            e = paired(doc, "ogrit", "igp2")
            if e and e.get("ci95"):
                out.append(f"**Heckstrasse: OGRIT ahead of IGP2, where the paper found IGP2 ahead.** The paired "
                           f"interval is {e['ci95'][0]:+.3f} to {e['ci95'][1]:+.3f}. IGP2 plans with the authors' "
                           "cost weights on SUMO's drivers, which fit its model of driving less well than the "
                           "recorded humans the weights were set for: the [Traffic guide](guide/traffic.md) shows "
                           "IGP2 losing more than the trees when the simulated drivers became realistic.")
        if finding == "lstm_highest" and c.ok:
            out.append("At the datasets' scale the paper's ordering holds, unlike the demo's quick check below: the "
                       "LSTM needs the hours of traffic the datasets have (the [learning curve](#learning-curve) "
                       "shows where it overtakes the trees).")
    return out


def paper_cost(part: str, t: dict) -> str:
    """What a part of the paper preset cost (``timing.json``, written by the run: the extraction jobs' worker
    time from the cache, the models' training CPU time, the wall time of the invocation that finished it)."""
    ext = t.get("extraction") or {}
    work = sum(e["extraction_s"] for e in ext.values())
    mins = sum(e["simulated_min"] for e in ext.values())
    recs = sum(e.get("recordings", 0) for e in ext.values())
    rates = ", ".join(f"{sc.capitalize()} {e['extraction_s'] / e['simulated_min']:.1f} s"
                      for sc, e in ext.items() if e.get("simulated_min"))
    train = t.get("training_cpu_s") or {}
    phases = t.get("wall_s_by_phase") or {}
    jobs = t.get("jobs") or 1
    resumed = work > 0 and phases.get("extraction", 0.0) < 0.2 * work / jobs
    text = (f"*Cost of the {part} part, on {jobs} workers ({t.get('executor', 'local')}): extracting its "
            f"{recs} recordings ({mins:.0f} simulated minutes) took {work / 3600:.2f} hours of worker time "
            f"({rates} a simulated minute, every vehicle the ego), so about {work / jobs / 3600:.2f} hours of wall "
            f"time on {jobs} idle workers; training took {sum(train.values()) / 60:.0f} CPU minutes ("
            + ", ".join(f"{label(k)} {v / 60:.1f}" for k, v in sorted(train.items(), key=lambda kv: -kv[1]))
            + f"). The invocation that finished it ran {t.get('wall_s_this_invocation', 0) / 3600:.2f} hours ("
            + ", ".join(f"{k} {v / 60:.0f} min" for k, v in phases.items()) + ")"
            + ("; an earlier invocation had extracted the recordings, this one read them from the cache. "
               if resumed else ". ")
            + made_by(t).strip("*") + "*")
    return text


@renderer("demo", "results", "Within datasets: the demo", "demo/*/metrics.json", "demo/selection.json")
def render_demo(files: Docs) -> str:
    from experiments.evaluation.findings import FINDINGS, check_findings

    docs = metrics_docs(files)
    parts = ["The demo (`ogrit-sim demo --out ogrit-demo`): four scenarios simulated in SUMO (at most two 300 s "
             "recordings per split part, every vehicle as the ego), the paper's five models trained and evaluated "
             "on the test recordings; IGP2 on a seeded subset of 500 test queries per scenario. Mean true-goal "
             "probability ± standard error over the test queries (the best in bold):", "",
             true_goal_table(docs), "", made_by(docs[0]), "",
             "![average true-goal probability against the fraction of trajectory completed](true_goal_prob.png)", "",
             "*Mean true-goal probability against the fraction of trajectory completed, with standard-error "
             "bands, one panel per scenario, one line per model.*", "",
             "All metrics (entropies in nats; see [Experiments](guide/experiments.md#reading-reportmd)):", "",
             all_metrics_table(docs), ""]
    sel = files.get("demo/selection.json")
    if sel:
        parts += ["Hyper-parameters chosen on the validation recordings:", ""]
        parts += [f"- {label(k)}: `{json.dumps(v['params'], sort_keys=True)}` ({v['note']})" for k, v in sel.items()]
        parts += [""]
    checks = check_findings(docs)
    parts += ["## The paper's findings", "",
              "The report's checks on the demo's data, one by one (`report.md` prints the same lines). The demo "
              "is a quick check: at most two 300 s recordings per split part. The [learning curve](#learning-curve) "
              "checks the same findings with more training traffic and several draws of it, paired by draw.", ""]
    for f in FINDINGS:
        mine = [c for c in checks if c.finding == f.key]
        if not mine:
            continue
        parts += [f"### {f.title}", "", f"*The paper:* {f.paper}", ""] + [f"- {c.line}" for c in mine] + [""]
        for text in _analysis(f.key, mine, docs):
            parts += [text, ""]
    return "\n".join(parts)


@renderer("cross-dataset", "results", "Cross-dataset: trained on openDD, tested on Neuweiler",
          "cross_dataset/*/metrics.json", "paper/cross-dataset/*/metrics.json")
def render_cross(files: Docs) -> str:
    docs = metrics_docs({k: v for k, v in files.items() if k.startswith("cross_dataset/")})
    if not docs:
        return ""
    scale = any(k.startswith("paper/cross-dataset/") for k in files)
    return "\n".join([
        "`ogrit-sim experiment cross-dataset`: trained on rdb1-7 (openDD), tested on Neuweiler (rounD); OGRIT on "
        "angle-to-goal only, as in the paper, OGRIT-Oracle on every feature; GRIT is left out (its trees are per "
        "scenario). IGP2 learns nothing, so it scores as within Neuweiler."
        + (" The quick check: the run at the datasets' scale is the paper preset's [cross-dataset part]"
           "(#across-datasets-trained-on-opendd-tested-on-neuweiler) above." if scale else ""), "",
        true_goal_table(docs), "", made_by(docs[0]), "",
        "![cross-dataset: trained on openDD rdb1-7, tested on Neuweiler](cross_dataset.png)", ""])


@renderer("verify", "results", "Verification", "verify.json")
def render_verify(files: Docs) -> str:
    doc = files["verify.json"]
    rows = []
    for p in doc["propositions"]:
        if p["status"] in ("vacuous", "unknown"):
            rep = f"{p['status']}: not a reproduction"
        elif p.get("paper_status") is None:
            rep = "-"
        else:
            rep = "reproduces the paper" if p.get("reproduces") else f"differs from the paper ({p['paper_status']})"
        rows.append([f"`{p['name']}`", p["status"], p.get("paper_status") or "-", rep, _verify_detail(p)])
    return "\n".join([
        "`ogrit-sim experiment verify`: the paper's three propositions proved with z3 on the demo's OGRIT "
        "(see [Verification](guide/verification.md)). A `vacuous` result holds whatever the model learned (no "
        "reachable tree node tests the feature the premises vary), so it is never counted as a reproduction.", "",
        table(["proposition", "status", "the paper", "reproduction", "why"], rows), "", made_by(doc), ""])


def _verify_detail(p: dict) -> str:
    if p["status"] == "counterexample":
        probs = {t: next((v.get("probability") for k, v in s.items() if k.startswith("G1") and isinstance(v, dict)),
                         None) for t, s in p.get("counterexample", {}).items()}
        goal = next((k[3:] for s in p.get("counterexample", {}).values() for k in s if k.startswith("G1")), "G1")
        if all(v is not None for v in probs.values()) and probs:
            shown = " vs ".join(f"{v:.3f} ({t})" for t, v in probs.items())
            return f"P({goal}) {shown}, replayed through the model"
        return "a counterexample, replayed through the model"
    if p["status"] == "vacuous":
        return f"no reachable tree node tests {', '.join(p.get('varied_features', [])) or 'the varied features'}"
    return "proved" if p["status"] == "verified" else p["status"]


@renderer("stress", "results", "Stress tests", "stress/*/stress.json", "stress.json")
def render_stress(files: Docs) -> str:
    """Per scenario (``stress/SCENARIO/stress.json``) and kind: the true-goal probability on the fixed query set
    (a hidden target scores the uniform posterior), the remaining queries in parentheses."""
    parts = ["`ogrit-sim experiment stress`: true-goal probability on the fixed query set (the unperturbed run's "
             "queries; a hidden target gets the uniform posterior), the remaining queries in parentheses, per "
             "occluder kind and level (see [Stress tests](guide/stress.md)).", ""]
    for doc in sorted(files.values(), key=lambda d: scenario_key(d.get("scenario", ""))):
        parts += [f"### {doc.get('scenario', '?').capitalize()}", ""]
        for kind, levels in doc["kinds"].items():
            models = list(dict.fromkeys(m for lv in levels for m in lv["models"]))
            rows = [[fmt(lv["level"], digits=2), fmt(lv["occlusion"].get("target_hidden"), digits=2)]
                    + [f"{fmt(fx.get('true_goal_prob'), fx.get('sem'))} ({fmt(rm.get('true_goal_prob'))})"
                       for fx, rm in ((lv["models"].get(m, {}).get("fixed", {}),
                                       lv["models"].get(m, {}).get("remaining", {})) for m in models)]
                    for lv in levels]
            parts += [f"**{kind}**", "", table(["level", "hidden share"] + [label(m) for m in models], rows), ""]
        parts += [made_by(doc), ""]
    return "\n".join(parts)


@renderer("closed-loop", "results", "Closed loop", "closed_loop.json")
def render_closed_loop(files: Docs) -> str:
    from experiments.closed_loop.report import markdown

    doc = files["closed_loop.json"]
    parts = ["`ogrit-sim experiment closed-loop` (see [Closed loop](guide/closed-loop.md)): per case, level and "
             "policy over every episode, with Wilson 95 % intervals, the paired difference of the time to clear to "
             "`oracle_visible`, and the acceptance checks of issue 21.", "",
             markdown(doc, provenance_line=False), "", "![closed loop: safety against efficiency](closed_loop.png)",
             "", "*Unsafe rate against the time to clear the junction, one panel per case, 95 % intervals.*", ""]
    return "\n".join(parts + [made_by(doc), ""])


@renderer("closed-loop-models", "results", "Closed loop: the recognizers compared",
          "closed_loop_models/closed_loop.json")
def render_closed_loop_models(files: Docs) -> str:
    """The sweep of the registered recognizers (OGRIT at several thresholds) at full occlusion."""
    from experiments.closed_loop.report import markdown

    doc = files["closed_loop_models/closed_loop.json"]
    parts = ["The recognizers as `recognizer:MODEL@T` policies on the same paired episodes, beside `naive` and "
             "`oracle_visible` (see [Closed loop](guide/closed-loop.md#the-recognizers-compared)). The acceptance "
             "checks below are the default sweep's; most do not apply to these policies.", "",
             markdown(doc, provenance_line=False), "",
             "![closed loop: the recognizers compared](closed_loop_models.png)", "",
             "*Unsafe rate against the time to clear the junction, one panel per case, 95 % intervals.*", ""]
    return "\n".join(parts + [made_by(doc), ""])


@renderer("closed-loop-places", "results", "Closed loop: the other places",
          "closed_loop_places/closed_loop.json")
def render_closed_loop_places(files: Docs) -> str:
    """The catalogue's cases at the other places (a wider sweep than the default command's)."""
    from experiments.closed_loop.report import markdown

    doc = files["closed_loop_places/closed_loop.json"]
    parts = ["The cases of the other places' scenario files with the policies that need no model, a wider sweep "
             "than the default command's (see [Closed loop](guide/closed-loop.md#results)).", "",
             markdown(doc, provenance_line=False), "",
             "![closed loop: the other places](closed_loop_places.png)", "",
             "*Unsafe rate against the time to clear the junction, one panel per case, 95 % intervals.*", ""]
    return "\n".join(parts + [made_by(doc), ""])


@renderer("realism", "results", "Traffic realism", "realism.json")
def render_realism(files: Docs) -> str:
    """One row a statistic, one column a scenario: the quantile each band is held against
    (:data:`ogrit_sim.traffic.BANDS`), out-of-band values in bold; then teleports and track gaps."""
    from ogrit_sim.traffic import BANDS

    doc = files["realism.json"]
    entries = doc["scenarios"]
    held = {b.stat: b for b in BANDS}
    names = list(dict.fromkeys([*(b.stat for b in BANDS), *(n for e in entries.values() for n in e.get("bands", {})),
                                *(n for e in entries.values() for n in e.get("stats", {}))]))
    rows = []
    for name in names:
        b = held.get(name)
        quantity = b.quantity if b else "median"
        band = next((e["bands"][name] for e in entries.values() if name in e.get("bands", {})),
                    [b.low, b.high] if b else None)
        if not any(name in e.get("stats", {}) or name in e.get("shares", {}) for e in entries.values()):
            continue
        cells = []
        for e in entries.values():
            v = e.get("shares", {}).get(name) if quantity == "share" else e.get("stats", {}).get(name, {}).get(quantity)
            out = band is not None and v is not None and not band[0] <= v <= band[1]
            cells.append("-" if v is None else (f"**{v:.3g}**" if out else f"{v:.3g}"))
        unit = f" {b.unit}" if b and b.unit != "-" else ""
        rows.append([f"`{name}`", quantity, f"{band[0]:g} to {band[1]:g}{unit}" if band else "-"] + cells)
    counts = [f"{e.get('teleports', '-')} / {e.get('track_gaps', '-')}" for e in entries.values()]
    rows.append(["teleports / track gaps", "count", "0 / 0"] + [c if c == "0 / 0" else f"**{c}**" for c in counts])
    durations = sorted({e.get("duration_s") for e in entries.values()}, key=str)
    return "\n".join([
        "`ogrit-sim realism`: the kinematic statistics of each scenario's simulated traffic "
        f"({', '.join(f'{d:g} s' if isinstance(d, (int, float)) else str(d) for d in durations)} from an empty "
        "network), each held at one quantile against its human reference band (out of the band in bold). What each "
        "statistic is, the bands' sources and why a value is out of its band: [Traffic](guide/traffic.md).", "",
        table(["statistic", "held at", "human band"] + list(entries), rows), "", made_by(doc), ""])


@renderer("fidelity", "results", "Network fidelity", "network_fidelity.json")
def render_fidelity(files: Docs) -> str:
    """The networks against the reference maps (``benchmarks/network_fidelity.py``): each scenario's figures,
    then, when the file has a history (``--at``), the p95s of the networks of each commit measured alike."""
    doc = files["network_fidelity.json"]
    t = doc["targets"]
    rows = [[name, f"{f['ref_to_ours_median']:.2f} / {f['ref_to_ours_p95']:.2f}",
             f"{f['ours_to_ref_median']:.2f} / {f['ours_to_ref_p95']:.2f}",
             f"{f['normal_ref_to_ours_p95']:.2f} / {f['normal_ours_to_ref_p95']:.2f}", "yes" if f["ok"] else "**no**"]
            for name, f in doc["scenarios"].items()]
    parts = ["`benchmarks/network_fidelity.py`: the distance [m] between the lane centrelines of each network and of "
             "the reference OpenDRIVE map, within 60 m of the goals and inside the reference's mapped area, both ways; "
             "\"normal\" measures from the normal lanes alone (the junction-internal lanes follow the smoothed turns). "
             f"Targets: median <= {t['median_m']:g} m and p95 <= {t['p95_m']:g} m both ways, with the coverage, goal and "
             "route checks the script prints (\"all checks\"). What moved the figures and why: "
             "[Scenarios](guide/scenarios.md#fidelity-against-the-reference-maps).", "",
             table(["scenario", "ref -> ours median / p95", "ours -> ref median / p95", "normal p95 both ways",
                    "all checks"], rows), ""]
    hist = doc.get("history")
    if hist:
        cell = lambda r: (f"{r['ref_to_ours_p95']:.2f} / {r['ours_to_ref_p95']:.2f} "  # noqa: E731
                          f"({r['normal_ref_to_ours_p95']:.2f} / {r['normal_ours_to_ref_p95']:.2f})")
        commits = hist["commits"]
        parts += ["The p95s of the networks committed at earlier commits, measured by the same code: all lanes "
                  "ref -> ours / ours -> ref (normal lanes in brackets).", "",
                  table(["scenario"] + [f"`{c['commit']}`" for c in commits] + ["now"],
                        [[name] + [cell(r) for r in hist["scenarios"][name]] + [cell(doc["scenarios"][name])]
                         for name in doc["scenarios"]]), ""]
        parts += [f"- `{c['commit']}`: {c['subject']}" for c in commits] + [""]
    return "\n".join(parts + [made_by(doc), ""])


@renderer("learning-curve", "results", "Learning curve", "learning_curve.json")
def render_learning_curve(files: Docs) -> str:
    """One block a ``learning_curve.json`` (e.g. a shared and a ``--per-scenario`` run)."""
    order = lambda kv: (kv[1].get("training", "shared") != "shared", -len(_amounts(kv[1])), kv[0])  # noqa: E731
    blocks = [learning_curve_block(key, doc) for key, doc in sorted(files.items(), key=order)]  # shared, longest first
    shared = [d for d in files.values() if d.get("training", "shared") == "shared"]
    alone = [d for d in files.values() if d.get("training") == "per-scenario"]
    if shared and alone:  # the shared run on the same recordings with the most amounts in common
        same = [d for d in shared if _simulated(d) == _simulated(alone[0])] or shared
        blocks.append(sharing_block(max(same, key=lambda d: len(_amounts(d) & _amounts(alone[0]))), alone[0]))
    return "\n".join(blocks)


@renderer("bendplatz-data", "results", "Bendplatz: more training recordings, a lower OGRIT?",
          "demo/bendplatz/metrics.json", "learning_curve.json", "bendplatz_draws/*/*/bendplatz/metrics.json")
def render_bendplatz_data(files: Docs) -> str:
    """Why OGRIT scored lower at Bendplatz on its nine training recordings than the demo on two shared
    across four scenarios (issue 28's question), from the demo, the learning curve (the same test queries,
    three draws of the training traffic per amount) and the per-scenario run (sharing)."""
    import statistics

    demo = next((v for k, v in files.items() if k.endswith("demo/bendplatz/metrics.json")), None)
    curves = [d for d in files.values() if "scenarios" in d and "bendplatz" in d.get("scenarios", {})]
    shared = [d for d in curves if d.get("training", "shared") == "shared"]
    alone = [d for d in curves if d.get("training") == "per-scenario"]
    if not demo or "ogrit" not in demo.get("models", {}) or not shared:
        return ""
    curve = max(shared, key=lambda d: len(_amounts(d)))
    pts = curve["scenarios"]["bendplatz"]["ogrit"]
    d_og = demo["models"]["ogrit"]
    same_test = all(p.get("queries") == d_og.get("n_samples") for p in pts)
    draws = [x for p in pts for x in p.get("per_seed") or ()]
    above = sum(x < d_og["true_goal_prob"] for x in draws)
    lines = ["The demo's OGRIT at Bendplatz, trained on two 300 s recordings per split part and shared with the "
             f"other three scenarios, scores {d_og['true_goal_prob']:.3f} on its {d_og['n_samples']} test queries. "
             "Trained on more of Bendplatz's nine training recordings it scored lower in the runs that raised "
             "the question. The learning curve separates the three candidate causes, the amount of data, the "
             "sharing and the draw of the traffic"
             + (", on the same test queries" if same_test else "") + ":", ""]
    rows = [[f"{p['train_minutes']:g}", f"{p['true_goal_prob']:.3f}",
             (f"{min(p['per_seed']):.3f} to {max(p['per_seed']):.3f}" if p.get("per_seed") else "-"),
             (f"{p['seed_sd']:.3f}" if p.get("seed_sd") is not None else "-")] for p in pts]
    lines += [table(["training minutes", "OGRIT, mean over draws", "the draws", "sd over draws"], rows), ""]
    first, last = pts[0], pts[-1]
    trend = "rises" if last["true_goal_prob"] > first["true_goal_prob"] else "falls"
    lines.append(f"- **The amount:** the mean over draws {trend} from {first['true_goal_prob']:.3f} at "
                 f"{first['train_minutes']:g} minutes to {last['true_goal_prob']:.3f} at {last['train_minutes']:g}"
                 + (" minutes: more data does not lower it." if trend == "rises" else " minutes."))
    diffs: list[float] = []
    ref = next((d for d in shared if alone and _simulated(d) == _simulated(alone[0])), None)
    if alone and ref:
        for m in sorted(_amounts(alone[0]) & _amounts(ref)):
            p = next(x for x in ref["scenarios"]["bendplatz"]["ogrit"] if x["train_minutes"] == m)
            q = next(x for x in alone[0]["scenarios"]["bendplatz"]["ogrit"] if x["train_minutes"] == m)
            if p.get("per_seed") and len(p["per_seed"]) == len(q.get("per_seed") or ()):
                diffs += [b - a for a, b in zip(p["per_seed"], q["per_seed"])]
    sds = [p["seed_sd"] for p in pts if p.get("seed_sd") is not None]
    sem = statistics.fmean(p["sem"] for p in pts if p.get("sem")) if any(p.get("sem") for p in pts) else None
    if diffs:
        lines.append(f"- **The sharing:** Bendplatz alone minus shared, paired by draw: "
                     f"{statistics.fmean(diffs):+.3f} ({min(diffs):+.3f} to {max(diffs):+.3f}) over "
                     f"{len(diffs)} draws and amounts (the sharing table above).")
    if draws and sds:
        lines.append(f"- **The draw:** at one amount the draws' standard deviation reaches {max(sds):.3f}"
                     + (f", {max(sds) / sem:.1f} times the test queries' standard error ({sem:.3f})" if sem else "")
                     + f". The demo's one draw ({d_og['true_goal_prob']:.3f}) is above {above} of the curve's "
                     f"{len(draws)} draws.")
    pairs = draws_pairs(files)
    gaps = [whole - two for two, whole, _ in pairs.values()]
    if pairs:
        rows = [[str(k), f"{two:.3f}", f"{whole:.3f}", f"{whole - two:+.3f}", str(n)] for k, (two, whole, n) in pairs.items()]
        cmds = sorted({re.sub(r"--seed \d+", "--seed K", re.sub(r"seed\d+", "seedK", v["provenance"]["command"]))
                       for k, v in files.items() if "bendplatz_draws/" in k and v.get("provenance")})
        commits = sorted({v["provenance"]["commit"][:12] for k, v in files.items()
                          if "bendplatz_draws/" in k and v.get("provenance", {}).get("commit")})
        lines += ["", "The issue's own contrast, repeated over seeds: the demo's protocol (two 300 s recordings per "
                  "split part) against the whole split (Bendplatz's nine training recordings), 300 s each, OGRIT "
                  "shared across the four scenarios in both, on the same test recording within a seed (a seed draws "
                  "every recording, the test one included):", "",
                  table(["seed", "two recordings", "whole split", "whole - two", "test queries"], rows), "",
                  f"- Whole split minus two recordings: {statistics.fmean(gaps):+.3f} on average, "
                  f"{min(gaps):+.3f} to {max(gaps):+.3f}, positive in {sum(g > 0 for g in gaps)} of {len(gaps)} seeds"
                  + demo_seed_note(pairs, d_og),
                  "", "*Made by " + " and ".join(f"`{c}`" for c in cmds) + " for each seed K of the table (commit "
                  + ", ".join(f"`{c}`" for c in commits) + "); OGRIT only.*"]
    if trend == "rises" and diffs and max(abs(x) for x in diffs) <= 2 * max(sds or [0.0]) \
            and (not gaps or statistics.fmean(gaps) > 0 or min(gaps) < 0 < max(gaps)):
        lines += ["", "So neither more data nor training on Bendplatz alone lowers OGRIT there on average: which "
                  "vehicles a run drew moves it by as much as the nine recordings' extra data, and one run on nine "
                  "recordings against the demo's one run on two compares two draws, not two amounts."]
    return "\n".join(lines + [""])


def demo_seed_note(pairs: dict[int, tuple[float, float, int]], demo: dict) -> str:
    """The end of the seeds line: which seed's two-recording run is the demo's own draw (the same test
    queries and score), and where it stands."""
    k0 = next((k for k, (two, _, n) in pairs.items() if n == demo.get("n_samples")
               and abs(two - demo["true_goal_prob"]) < 5e-4), None)
    if k0 is None:
        return "."
    two, whole, _ = pairs[k0]
    lower = [k for k, (t, w, _) in pairs.items() if w < t]
    where = ("the only seed where the whole split scores lower." if lower == [k0]
             else f"the whole split minus it is {whole - two:+.3f}.")
    return f"; seed {k0}'s two-recording run is the demo's own draw (the same protocol and seed, {two:.3f}), and {where}"


def draws_pairs(files: Docs) -> dict[int, tuple[float, float, int]]:
    """Seed -> (OGRIT at Bendplatz on two recordings per split part, on the whole split, test queries), from
    ``bendplatz_draws/{two,all}/seedK/bendplatz/metrics.json``; seeds whose two runs differ in their test
    queries are left out (not the same test recording)."""
    got: dict[int, dict[str, tuple[float, int]]] = {}
    for k, v in files.items():
        parts = Path(k).parts
        if "bendplatz_draws" in parts and "ogrit" in v.get("models", {}):
            i = parts.index("bendplatz_draws")
            kind, seed = parts[i + 1], int(parts[i + 2].removeprefix("seed"))
            m = v["models"]["ogrit"]
            got.setdefault(seed, {})[kind] = (m["true_goal_prob"], m["n_samples"])
    return {k: (g["two"][0], g["all"][0], g["two"][1]) for k, g in sorted(got.items())
            if {"two", "all"} <= set(g) and g["two"][1] == g["all"][1]}


def _simulated(doc: dict) -> float | None:
    """The minutes the training recordings of a learning-curve document were simulated for (which
    traffic it trained on: two runs of other lengths drew other vehicles)."""
    return doc.get("settings", {}).get("simulated_minutes")


def _amounts(doc: dict) -> set[float]:
    """The training amounts [min] of a learning-curve document."""
    return {p["train_minutes"] for ms in doc["scenarios"].values() for pts in ms.values() for p in pts}


def sharing_block(shared: dict, alone: dict) -> str:
    """What sharing across scenarios does: per scenario, for the models that share (OGRIT, OGRIT-Oracle, the
    LSTM) and GRIT (per scenario in both runs: a check that the two runs saw the same traffic), the
    per-scenario run minus the shared one at each amount both have, paired by seed (mean, range)."""
    import statistics

    lines = ["### Sharing across scenarios: each scenario alone minus shared", "",
             "The two runs above differ only in `--per-scenario`; each cell is the mean true-goal probability of "
             "the model trained on the scenario alone minus the one trained on all four, paired by draw of the "
             "training traffic (mean, and the range over the draws). GRIT's trees are per scenario in both runs, "
             "so its column is 0 when the runs saw the same traffic.", ""]
    models = [m for m in ("ogrit", "ogrit_oracle", "lstm", "grit")
              if all(m in alone["scenarios"].get(sc, {}) for sc in shared["scenarios"])
              and all(m in ms for ms in shared["scenarios"].values())]
    rows = []
    for sc in sorted(shared["scenarios"], key=scenario_key):
        if sc not in alone["scenarios"]:
            continue
        for a in sorted({p["train_minutes"] for p in shared["scenarios"][sc][models[0]]} if models else ()):
            cells = []
            for m in models:
                p = next((x for x in shared["scenarios"][sc][m] if x["train_minutes"] == a), None)
                q = next((x for x in alone["scenarios"][sc][m] if x["train_minutes"] == a), None)
                if not p or not q or len(p.get("per_seed") or ()) != len(q.get("per_seed") or ()) \
                        or not p.get("per_seed"):
                    cells.append("-")
                    continue
                d = [y - x for x, y in zip(p["per_seed"], q["per_seed"])]
                cells.append(f"{statistics.fmean(d):+.3f} ({min(d):+.3f} to {max(d):+.3f})")
            rows.append([sc.capitalize(), f"{a:g}"] + cells)
    lines += [table(["scenario", "training minutes"] + [label(m) for m in models], rows), ""]
    return "\n".join(lines)


def learning_curve_block(key: str, doc: dict) -> str:
    st = doc.get("settings", {})
    seeds = st.get("seeds")
    shared = doc.get("training", "shared") == "shared"
    models = list(dict.fromkeys(m for ms in doc["scenarios"].values() for m in ms))
    amounts = sorted({p["train_minutes"] for ms in doc["scenarios"].values() for pts in ms.values() for p in pts})
    parts = [f"### {', '.join(label(m) for m in models)} at {', '.join(f'{a:g}' for a in amounts)} training minutes",
             "",
             "`ogrit-sim experiment learning-curve`: true-goal probability on the fixed test recordings against "
             "the minutes of simulated training traffic per scenario, spread over the scenario's training recordings "
             "(nested: a smaller amount is the first part of each recording of a larger one"
             + (f"; the recordings simulated for {st['simulated_minutes']:g} minutes" if st.get("simulated_minutes") else "")
             + "); "
             + ("the models that share across scenarios (OGRIT's trees, the LSTM) trained on all the scenarios shown"
                if shared else
                "every model trained on each scenario alone")
             + (f"; {seeds} draw(s) of the training traffic (seeds {', '.join(map(str, st.get('train_seeds', [])))})"
                if seeds else "")
             + (f"; validation and test recordings of {st['valid_test_duration_s']:g} s"
                if st.get("valid_test_duration_s") else "")
             + (f"; IGP2 (which learns nothing) on a seeded subset of at most {st['max_context_queries']} test "
                "queries per scenario" if st.get("max_context_queries") else "")
             + ". Each cell: mean over seeds ± standard error over the test queries (the best in bold); "
             "the spread over seeds is in the file (`seed_sd`). See [Experiments](guide/experiments.md#learning-curve).",
             ""]
    if len(amounts) == 1:
        parts[-1:] = ["A run of one amount: its training recordings are simulated for that amount with the seeds "
                      "above, so they are other traffic than a curve's recordings of the same seeds (a longer "
                      "simulation draws other vehicles from its start), and its points compare with a curve's as "
                      "further draws, not as the same traffic made longer.", ""]
    for sc, models in sorted(doc["scenarios"].items(), key=lambda kv: scenario_key(kv[0])):
        amounts = sorted({p["train_minutes"] for pts in models.values() for p in pts})
        rows = []
        for a in amounts:
            got = {m: next((p for p in pts if p["train_minutes"] == a), None) for m, pts in models.items()}
            best = max((p["true_goal_prob"] for p in got.values() if p), default=None)
            cells = [("-" if p is None else (lambda c: f"**{c}**" if p["true_goal_prob"] == best else c)(
                fmt(p["true_goal_prob"], p.get("sem")))) for p in got.values()]
            queries = {p["queries"] for p in got.values() if p}
            rows.append([f"{a:g}"] + cells + [", ".join(map(str, sorted(queries, reverse=True)))])
        parts += [f"**{sc.capitalize()}**", "", table(["training minutes"] + [label(m) for m in models]
                                                      + ["test queries"], rows), ""]
        extra = [m for m, pts in models.items() if pts and all("cross_entropy" in p for p in pts)]
        if extra:
            rows = []
            for a in amounts:
                got = {m: next((p for p in models[m] if p["train_minutes"] == a), None) for m in extra}
                rows.append([f"{a:g}"] + ["-" if p is None else f"{p['accuracy']:.3f} / {p['cross_entropy']:.3f}"
                                          for p in got.values()])
            parts += [f"*{sc.capitalize()}, accuracy / cross-entropy [nats] (lower is better):*", "",
                      table(["training minutes"] + [label(m) for m in extra], rows), ""]
    figure = Path(key).parent / "learning_curve.png"
    if (DATA / figure).exists():
        parts += [f"![true-goal probability against training minutes](data/{figure.as_posix()})", "",
                  "*True-goal probability against the minutes of training traffic (log scale), one panel per "
                  "scenario, one line per model, bands of ± one standard deviation over seeds.*", ""]
    parts += ["What the curve shows (generated from the numbers above):", ""] + curve_findings(doc) + [""]
    timing = doc.get("timing")
    if timing and timing.get("scenarios"):
        parts += [curve_cost(doc), ""]
    return "\n".join(parts + [made_by(doc), ""])


def curve_cost(doc: dict) -> str:
    """What the run cost, and what the full acceptance curve and ``experiment paper`` would at its rate
    (extraction worker seconds per simulated minute, per scenario; training and scoring not counted)."""
    from experiments.runners.learning_curve import DEFAULT_MINUTES
    from experiments.runners.paper import PAPER_DURATION
    from recognizer.scenario import load_scenario

    timing = doc["timing"]
    cost = timing["scenarios"]
    rate = {sc: c["extraction_s"] / c["simulated_min"] for sc, c in cost.items() if c.get("simulated_min")}
    work = sum(c["extraction_s"] for c in cost.values())
    st = doc.get("settings", {})
    load = timing.get("load_average_at_start")
    where = f"load average {load:g} when the run began" if load is not None else \
        "on a 2-core machine shared with other jobs: the load inflates these times"
    extraction = (f"extracting its {sum(c['simulated_min'] for c in cost.values()):.0f} simulated minutes took "
                  f"{work / 60:.0f} minutes of worker time ({', '.join(f'{sc.capitalize()} {r:.1f} s' for sc, r in rate.items())} "
                  f"a simulated minute, every vehicle the ego, {where}).")
    if timing.get("started_empty"):
        cpu = timing.get("cpu_s_this_invocation")
        text = (f"*Cost: this invocation made the whole run from an empty cache in "
                f"{timing['wall_s_this_invocation'] / 60:.0f} minutes wall on {timing.get('jobs', '?')} jobs"
                + (f" ({cpu / 60:.0f} CPU minutes, its workers' included)" if cpu is not None else "") + ". " + extraction[0].upper() + extraction[1:])
    else:
        text = "*Cost: " + extraction
    if rate and st.get("valid_test_duration_s"):
        held = {sc: sum(len(load_scenario(sc).split.of(p)) for p in ("valid", "test")) * st["valid_test_duration_s"]
                / 60 for sc in rate}
        full = sum(rate[sc] * (DEFAULT_MINUTES[-1] * 3 + held[sc]) for sc in rate)
        paper = sum(rate[sc] * len(load_scenario(sc).split.all) * PAPER_DURATION / 60 for sc in rate)
        text += (f" At these rates the curve of these scenarios to {DEFAULT_MINUTES[-1]:g} minutes with 3 seeds "
                 f"needs about {full / 3600:.1f} hours of extraction worker time, and `experiment paper`'s within part "
                 f"on them about {paper / 3600:.1f} hours "
                 "(divide by the workers: 2 here, a Ray cluster's CPUs there).")
    train = timing.get("training_cpu_s") or {}
    if train:
        total = {a: sum(v.values()) for a, v in train.items()}
        text += (" Training took " + ", ".join(f"{total[a] / 60:.0f} CPU minutes at {a} min" for a in sorted(
            total, key=float)) + f" (all seeds{', each scenario alone' if doc.get('training') == 'per-scenario' else ''}"
                 + "; the LSTM " + ", ".join(f"{100 * train[a].get('lstm', 0.0) / total[a]:.0f} %" for a in sorted(
                     total, key=float) if total[a] > 0) + " of it).")
    return text + "*"


def curve_findings(doc: dict) -> list[str]:
    """Bullet lines: per amount, the model highest over the scenarios (mean of the scenario means) and
    the margin to the next; OGRIT's margin over GRIT; and whether the LSTM is highest overall."""
    import statistics

    scen = doc["scenarios"]
    amounts = sorted({p["train_minutes"] for models in scen.values() for pts in models.values() for p in pts})
    lines, leader = [], None
    for a in amounts:
        mean: dict[str, list[float]] = {}
        per: dict[str, str] = {}
        for sc, models in scen.items():
            got = {m: p["true_goal_prob"] for m, pts in models.items() for p in pts if p["train_minutes"] == a}
            for m, v in got.items():
                mean.setdefault(m, []).append(v)
            if got:
                per[sc] = max(got, key=got.get)
        full = {m: statistics.fmean(v) for m, v in mean.items() if len(v) == len(scen)}
        if not full:
            continue
        order = sorted(full, key=full.get, reverse=True)
        leader = (a, order[0])
        text = f"- {a:g} min: highest over the scenarios {label(order[0])} ({full[order[0]]:.3f})"
        if len(order) > 1:
            text += f", then {label(order[1])} ({full[order[1]]:.3f})"
        for a_, b_ in (("ogrit", "grit"), ("lstm", "ogrit")):
            if {a_, b_} <= set(full):
                text += f"; {label(a_)} - {label(b_)} {full[a_] - full[b_]:+.3f}"
        text += "; highest per scenario: " + ", ".join(f"{sc.capitalize()} {label(m)}" for sc, m in
                                                        sorted(per.items(), key=lambda kv: scenario_key(kv[0])))
        lines.append(text + ".")
    for m in ("ogrit", "ogrit_oracle", "grit", "lstm"):  # the trend from the smallest to the largest amount
        ends = []
        for a in (amounts[0], amounts[-1]) if len(amounts) > 1 else ():
            pts = [p for models in scen.values() for p in models.get(m, ()) if p["train_minutes"] == a]
            if len(pts) == len(scen) and all("cross_entropy" in p for p in pts):
                ends.append({k: statistics.fmean(p[k] for p in pts) for k in ("true_goal_prob", "accuracy",
                                                                             "cross_entropy")})
        if len(ends) == 2:
            lo, hi = ends
            lines.append(f"- {label(m)} from {amounts[0]:g} to {amounts[-1]:g} min (mean over the scenarios): "
                         f"true-goal probability {lo['true_goal_prob']:.3f} -> {hi['true_goal_prob']:.3f}, accuracy "
                         f"{lo['accuracy']:.3f} -> {hi['accuracy']:.3f}, cross-entropy {lo['cross_entropy']:.3f} -> "
                         f"{hi['cross_entropy']:.3f} nats ("
                         + ("better calibrated with more data: the true-goal probability, a linear score, rewards the "
                            "sharper posteriors of less data" if hi["cross_entropy"] < lo["cross_entropy"]
                            and hi["true_goal_prob"] < lo["true_goal_prob"] else
                            "both scores improve" if hi["cross_entropy"] < lo["cross_entropy"] else
                            "the cross-entropy does not improve") + ").")
    lines += paired_over_seeds(scen, amounts[-1]) if amounts else []
    if leader is not None and any("lstm" in models for models in scen.values()):
        lines.append(f"- The paper's \"LSTM highest overall\" {'holds' if leader[1] == 'lstm' else 'does not hold'} "
                     f"at the largest amount here ({leader[0]:g} min per scenario).")
    return lines


def paired_over_seeds(scen: dict, amount: float) -> list[str]:
    """Bullet lines at ``amount``: for each pair of ``findings.PAIRED_COLUMNS`` (the paper's findings as
    differences of two models), the difference of the
    means over the scenarios, paired by seed (the models of one seed trained on the same traffic),
    with its range over the seeds and in how many seeds it is positive; needs ``per_seed`` and more
    than one seed."""
    import statistics

    def seed_means(m: str) -> list[float] | None:
        pts = [p for models in scen.values() for p in models.get(m, ()) if p["train_minutes"] == amount]
        if len(pts) != len(scen) or not all(len(p.get("per_seed") or ()) > 1 for p in pts):
            return None
        if len({len(p["per_seed"]) for p in pts}) != 1:
            return None
        return [statistics.fmean(v) for v in zip(*(p["per_seed"] for p in pts))]

    from experiments.evaluation.findings import PAIRED_COLUMNS

    lines = []
    for a, b in PAIRED_COLUMNS:
        xa, xb = seed_means(a), seed_means(b)
        if xa is None or xb is None or len(xa) != len(xb):
            continue
        d = [u - v for u, v in zip(xa, xb)]
        lines.append(f"- {label(a)} - {label(b)} at {amount:g} min, paired over {len(d)} seeds (mean over the "
                     f"scenarios): {statistics.fmean(d):+.3f} (seeds {min(d):+.3f} to {max(d):+.3f}; positive in "
                     f"{sum(x > 0 for x in d)} of {len(d)}).")
    return lines


@renderer("calibration", "results", "Calibration: parameter recovery", "calibration_recovery*.json",
          "calibration_sensitivity*.json")
def render_calibration(files: Docs) -> str:
    """Each recovery run, then each sensitivity run (of each kind the file without a suffix first, then the
    others, e.g. ``calibration_recovery_1800.json`` with longer trials), the explanations once."""
    def kind(prefix: str) -> list[str]:
        return sorted((k for k in files if Path(k).name.startswith(prefix)),
                      key=lambda k: (Path(k).name != f"{prefix}.json", k))

    parts = [render_recovery(files[k], intro=i == 0) for i, k in enumerate(kind("calibration_recovery"))]
    parts += [render_sensitivity(files[k], intro=i == 0) for i, k in enumerate(kind("calibration_sensitivity"))]
    return "\n".join(parts)


def render_sensitivity(doc: dict, intro: bool = True) -> str:
    """Which parameters a step of ``--step`` moves the objective by more than its noise
    (``benchmarks/calibration_sensitivity.py``); ``intro``: with the heading and what the columns mean."""
    st = doc.get("settings", {})
    step = 100 * st.get("step", 0.1)
    if _of_moments(doc):
        return render_moments_sensitivity(doc, step)
    if not intro:
        lengths = sorted({sc.get("duration") for sc in doc["scenarios"].values() if sc.get("duration")})
        parts = [f"The same measurement with trials of {', '.join(f'{x:g}' for x in lengths) or '?'} s:", ""]
        return "\n".join(parts + _sensitivity_tables(doc, step) + [made_by(doc), ""])
    parts = ["### Which parameters the objective can tell apart", "",
             f"`benchmarks/calibration_sensitivity.py`: at the known parameters of the recovery run, each parameter "
             f"{step:.0f} % below and above its known value, {st.get('seeds', '?')} trial seeds each (the recovery "
             "run's trial length and recorded profile; the known parameters run with the same seeds, so each "
             "difference is paired). A cell is the rise of the distance over the known parameters' (mean ± standard "
             "error over the seeds); a parameter is *identifiable* when both steps raise it by more than two standard "
             f"errors. One that is not cannot be recovered within {step:.0f} % by any search on this objective at "
             "this trial length. *Moves most*: the statistics whose scaled W1 rises most (mean over both steps).", ""]
    if _weighted(doc):
        parts += ["*Weighted*: the same trials, each statistic's W1 divided by its split-half sampling noise in the "
                  "recording instead of its spread (the inverse-noise weighting of the method of simulated moments); "
                  "*seen by*: the statistics that both steps raise by more than two standard errors on their own.", ""]
    return "\n".join(parts + _sensitivity_tables(doc, step) + [made_by(doc), ""])


def _of_moments(doc: dict) -> bool:
    """Whether a sensitivity run measured the moments' objective (files of before: the distributions')."""
    return bool(doc["scenarios"]) and all(sc.get("objective") == "moments" for sc in doc["scenarios"].values())


def render_moments_sensitivity(doc: dict, step: float) -> str:
    """The sensitivity run of the default objective, the moments: per parameter the paired rise of the sum of
    squared residuals, and how far each step shifts the moment made for it, in its standard errors."""
    st = doc.get("settings", {})
    parts = ["#### The default objective: the moments", "",
             f"The same measurement of `--objective moments` (a recovery run of the moments; {st.get('seeds', '?')} "
             "trial seeds, paired). A cell is the rise of the moments' objective, the sum of squared residuals "
             "[se²], over the known parameters'. *Its moment*: the moment made for the parameter, and how far "
             f"the −{step:.0f} % / +{step:.0f} % step shifts it, in its standard errors (the recording's and the "
             "trial's combined; mean over the seeds). A shift within ±2 se is inside the sampling noise: no fit "
             "can place the parameter better than that step. *Moves most*: the moments whose squared residual "
             "rises most (mean over both steps).", ""]
    for name, sc in doc["scenarios"].items():
        fl = sc["floor"]
        rows = []
        for param, dirs in sc["parameters"].items():
            own = dirs.get("own_moment")
            shift = "-" if own is None else \
                f"{own} {dirs['down']['shift_mean'][own]:+.2f} / {dirs['up']['shift_mean'][own]:+.2f}"
            rows.append([param, fmt(sc["truth"][param])]
                        + [f"{dirs[x]['rise_mean']:+.2f} ± {dirs[x]['rise_sem']:.2f}" for x in ("down", "up")]
                        + ["yes" if dirs["identifiable"] else "**no**", shift,
                           ", ".join(f"{k} {v:+.2f}" for k, v in _moves_most(dirs))])
        head = ["parameter", "known", f"-{step:.0f} %", f"+{step:.0f} %", "identifiable", "its moment [se]",
                "moves most"]
        parts += [f"**{name}**: {sc['trials']} trials of {sc['duration']:g} s; objective at the known parameters "
                  f"{fl['mean']:.2f} se² (sd {fl['sd']:.2f} over the seeds).", "", table(head, rows), ""]
    return "\n".join(parts + [made_by(doc), ""])


def _moves_most(dirs: dict, n: int = 2) -> list[tuple[str, float]]:
    """The ``n`` parts of the objective (statistics or moments) a parameter's steps raise most: (name, mean rise
    over both steps), largest first."""
    both = {k: (dirs["down"]["parts_mean"][k] + dirs["up"]["parts_mean"][k]) / 2 for k in dirs["down"]["parts_mean"]}
    return [(k, both[k]) for k in sorted(both, key=both.get, reverse=True)[:n]]


def _weighted(doc: dict) -> bool:
    return all("identifiable_weighted" in d for sc in doc["scenarios"].values() for d in sc["parameters"].values())


def _sensitivity_tables(doc: dict, step: float) -> list[str]:
    """One table a scenario of a sensitivity run."""
    weighted, parts = _weighted(doc), []
    for name, sc in doc["scenarios"].items():
        fl = sc["floor"]
        rows = []
        for param, dirs in sc["parameters"].items():
            row = [param, fmt(sc["truth"][param])] \
                + [f"{dirs[x]['rise_mean']:+.3f} ± {dirs[x]['rise_sem']:.3f}" for x in ("down", "up")] \
                + ["yes" if dirs["identifiable"] else "**no**",
                   ", ".join(f"{k} {v:+.3f}" for k, v in _moves_most(dirs))]
            if weighted:
                row += ["yes" if dirs["identifiable_weighted"] else "**no**", ", ".join(dirs["seen_by"]) or "-"]
            rows.append(row)
        head = ["parameter", "known", f"-{step:.0f} %", f"+{step:.0f} %", "identifiable", "moves most"] \
            + (["weighted: identifiable", "seen by"] if weighted else [])
        length = f" of {sc['duration']:g} s" if sc.get("duration") else ""
        parts += [f"**{name}**: {sc['trials']} trials{length}; distance at the known parameters {fl['mean']:.3f} "
                  f"(sd {fl['sd']:.3f} over the seeds).", "", table(head, rows), ""]
    return parts


def render_recovery(doc: dict, intro: bool = True) -> str:
    """The recovery benchmark's table (``benchmarks/calibration_recovery.py``); ``intro``: with what it does
    and what the columns mean (else one line naming the run's trial length)."""
    st = doc.get("settings", {})
    if not intro:
        known = st.get("truth_drivers") or {}
        also = f", and known drivers further off the scenario's ({', '.join(f'`{k}` {v:g}' for k, v in known.items())})" \
            if known else ""
        parts = [f"The same recovery with {_recovery_search(st)}, {st.get('budget', '?')} trials of "
                 f"{st.get('duration', '?'):g} s{also}:", ""]
        return "\n".join(parts + _recovery_tables(doc) + [made_by(doc), ""])
    parts = [f"`benchmarks/calibration_recovery.py`: {st.get('truth_duration', '?'):g} s of each scenario simulated "
             "with known drivers and turning split, then `ogrit-sim calibrate` of the scenario's own parameters against "
             f"it ({st.get('budget', '?')} trials of {st.get('duration', '?'):g} s, {_recovery_search(st)}, "
             f"{st.get('jobs', '?')} jobs; see [Calibration](guide/calibration.md)). Acceptance: each parameter within "
             "10 %, turning shares within 0.03, the distance 80 % lower, at most 15 minutes. *Distance at the known "
             "parameters* is the floor the recording's own sampling noise sets; *drawn* is the split the known "
             "recording really drew at that entry (of so many vehicles), which counting recovers.", ""]
    return "\n".join(parts + _recovery_tables(doc) + [made_by(doc), ""])


def _recovery_search(settings: dict) -> str:
    """How a recovery run searched: its objective (files of before ``--objective``: distributions) and sampler."""
    objective = settings.get("objective", "distributions")
    return "objective moments (metamodel)" if objective == "moments" else \
        f"objective distributions (sampler {settings.get('sampler', '?')})"


def _recovery_eval(ev: dict | None) -> str:
    """The sentence of a recovery row's independent evaluation run (files of before it: none)."""
    if not ev:
        return ""
    d = ev["distance"]
    return (f" On an independent run of {ev['duration']:g} s (seed {ev['seed']}, which no trial used): "
            f"{fmt(d.get('default'))} -> {fmt(d.get('calibrated'))}, {100 * (ev.get('drop') or 0):.0f} % lower; at the "
            f"known parameters {fmt(d.get('truth'))} ({100 * (ev.get('drop_at_truth') or 0):.0f} % lower)."
            + (" Vehicles teleported there (stuck in a queue): " + ", ".join(f"{k} {n}" for k, n in ev["teleports"].items())
               + f". `calibrate`'s check: {_check_verdict(ev['verdict'])}." if ev.get("teleports") else ""))


def _check_verdict(line: str) -> str:
    """The verdict of a check line (``check over ... : teleports a -> b; holds`` or ``...; FAILED: why``)."""
    v = line.split("; ", 1)[1] if "; " in line else line
    return f"**{v}**" if v.startswith("FAILED") else v


def _recovery_tables(doc: dict) -> list[str]:
    """One table a scenario of a recovery run."""
    parts = []
    for r in doc["rows"]:
        rows = [[p["name"], fmt(p["truth"]), fmt(p["default"]), fmt(p["calibrated"]), f"{100 * p['rel_error']:.1f} %",
                 "yes" if p["ok"] else "**no**"] for p in r["parameters"]]
        rows += [[f"turning {t['entry']} -> goal {t['goal']}", fmt(t["truth"]), "-", fmt(t["calibrated"]),
                  f"{t['abs_error']:.3f} (drawn {fmt(t.get('realised'))} of {t.get('vehicles', '?')}: "
                  f"{fmt(t.get('abs_error_realised'))})", "yes" if t["ok"] else "**no**"] for t in r["turning"]]
        wall = f"{r['wall_s']:.0f} s wall in this invocation" if "fit_wall_s" not in r else \
            f"{r['fit_wall_s']:.0f} s wall in this invocation, {r['wall_s'] - r['fit_wall_s']:.0f} s more for the check"
        parts += [f"**{r['scenario']}**: {r['trials']} trials, {r.get('trial_seconds', 0):.0f} s of trials summed "
                  f"({wall}); realism distance "
                  f"{r['distance_default']:.3f} (scenario's drivers) -> {r['distance_calibrated']:.3f} (calibrated), "
                  f"{100 * r['drop']:.0f} % lower; at the known parameters {fmt(r.get('distance_truth'))} "
                  f"({100 * (r.get('drop_at_truth') or 0):.0f} % lower)."
                  + (f" The moments' squared residuals [se²]: {fmt(r['objective_default'])} -> "
                     f"{fmt(r['objective_calibrated'])}, at the known parameters {fmt(r.get('objective_truth'))}."
                     if r.get("objective") == "moments" else "") + _recovery_eval(r.get("eval")), "",
                  table(["parameter", "truth", "scenario", "calibrated", "error", "within"], rows), ""]
    return parts


# --------------------------------------------------------------------------- performance

@renderer("speed", "performance", "Inference time per target", "speed.json")
def render_speed(files: Docs) -> str:
    doc = files["speed.json"]

    def row(name: str, m: dict) -> list[str]:
        br = ", ".join(f"{k} {v:.2f}" for k, v in m.get("breakdown_ms", {}).items() if k != "total")
        return [name, fmt(m.get("median_ms"), digits=2), fmt(m.get("p95_ms"), digits=2), str(m.get("n", "-")), br]

    rows = [row(label(n), m) for n, m in doc["models"].items()]
    rows += [row(f"{label(n)}, every feature computed", m) for n, m in doc.get("all_features", {}).items()]
    return "\n".join([
        f"`ogrit-sim experiment speed` on the demo's traffic ({doc.get('protocol', '')}; {doc.get('clock', 'wall')} "
        "time). GRIT's time leaves out occlusion detection and the indicators (it reads neither), as in the paper; "
        "\"every feature computed\" is what offline extraction pays. Targets: median <= 1.0 ms and p95 <= 2.5 ms "
        "per target for OGRIT; the paper reports 26 ms.", "",
        table(["model", "median [ms]", "p95 [ms]", "targets", "median breakdown [ms]"], rows), "", made_by(doc), ""])


@renderer("bench", "performance", "Benchmarks", "bench/*.json")
def render_bench(files: Docs) -> str:
    parts = ["Each benchmark is a script in `benchmarks/` that prints its figures and, with `--json-out FILE`, "
             "writes them with their command and provenance.", ""]
    for _, doc in sorted(files.items()):
        has_target = any("target" in f for f in doc["figures"])
        rows = [[f["name"], f"{_num(f['value'])} {f['unit']}".strip()] + ([f.get("target", "")] if has_target else [])
                for f in doc["figures"]]
        clock = f" ({doc['clock']} time)" if doc.get("clock") else ""
        load = doc.get("load_average")
        parts += [f"### {doc['benchmark']}", "", f"{doc['description'][0].upper()}{doc['description'][1:]}{clock}.",
                  "", table(["figure", "value"] + (["target"] if has_target else []), rows), "",
                  made_by(doc) + (f" *Load average {load:g} at the start.*" if load is not None else ""), ""]
    return "\n".join(parts)


def _num(v: Any) -> str:
    if v is None:
        return "-"
    if isinstance(v, str):
        return v
    if isinstance(v, int) or float(v).is_integer() and abs(v) >= 100:
        return f"{int(v):,}"
    return f"{v:.3g}" if abs(v) < 100 else f"{v:,.0f}"


# --------------------------------------------------------------------------- pages

HEADERS = {
    "results": ("# Results",
                "Generated by `tools/render_docs.py` from the result files in `docs/data/`, each of which names the "
                "command, seed, version and commit that made it; do not edit by hand. To regenerate: run the "
                "commands shown, then `python tools/render_docs.py --from-demo DIR [--from KIND=DIR ...]`."),
    "performance": ("# Performance",
                    "Generated by `tools/render_docs.py` from the result files in `docs/data/`; do not edit by "
                    "hand. Each figure names the command that measured it: rerun it to measure your machine. The "
                    "figures here come from a 2-core machine shared with other jobs, so wall times carry its load; "
                    "CPU times are steadier."),
}


def load(data: Path = DATA) -> Docs:
    """Every JSON file under ``data`` by its path relative to it."""
    return {p.relative_to(data).as_posix(): json.loads(p.read_text(encoding="utf-8"))
            for p in sorted(data.rglob("*.json"))}


def render(page: str, docs: Docs) -> str:
    """The markdown of ``page`` ("results" or "performance") from ``docs``."""
    title, intro = HEADERS[page]
    parts = [title, "", intro, ""]
    for r in RENDERERS:
        if r.page != page:
            continue
        files = r.files(docs)
        body = r.render(files).rstrip() if files else ""
        if body:  # a renderer with nothing of its own to show (only the files it reads beside) is left out
            parts += [f"## {r.title}", "", body, ""]
    return "\n".join(parts).rstrip() + "\n"


# --------------------------------------------------------------------------- refreshing docs/data

FROM_KINDS = {  # --from KIND=DIR: files copied (glob under DIR) -> folder under docs/data
    "cross-dataset": (("*/metrics.json",), "cross_dataset"),
    "stress": (("stress.json",), "stress/SCENARIO"),  # SCENARIO: the file's own "scenario"
    "closed-loop": (("closed_loop.json",), ""),
    "closed-loop-models": (("closed_loop.json",), "closed_loop_models"),  # the recognizers compared
    "closed-loop-places": (("closed_loop.json",), "closed_loop_places"),  # the other places' cases
    "realism": (("realism.json",), ""),
    "fidelity": (("network_fidelity.json",), ""),
    "paper": (("within/*/metrics.json", "cross-dataset/*/metrics.json", "timing.json", "within/selection.json",
               "cross-dataset/selection.json"), "paper"),
    "draws": (("all/*/bendplatz/metrics.json", "two/*/bendplatz/metrics.json"), "bendplatz_draws"),
    "paper-alone": (("*/metrics.json",), "paper_alone"),
    "learning-curve": (("learning_curve.json", "learning_curve.png"), "learning_curve"),
    "bench": (("*.json",), "bench"),
}
MERGED_KINDS = ("bench",)  # a folder of independent files: the ones given replace theirs, the others stay
FIGURES = {"cross-dataset": (("true_goal_prob.png", "cross_dataset.png"),),  # (in the run, in docs/) pairs
           "closed-loop": (("closed_loop.png", "closed_loop.png"),),
           "closed-loop-models": (("closed_loop.png", "closed_loop_models.png"),),
           "closed-loop-places": (("closed_loop.png", "closed_loop_places.png"),),
           "paper": (("within/true_goal_prob.png", "paper_true_goal_prob.png"),
                     ("cross-dataset/true_goal_prob.png", "paper_cross_true_goal_prob.png"))}  # stress: tools/stress_docs.py draws its figures


def _scrub(obj: Any, run: Path) -> Any:
    """``obj`` with the run folder's absolute path replaced by its name (no path of this machine)."""
    if isinstance(obj, dict):
        return {k: _scrub(v, run) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_scrub(v, run) for v in obj]
    if isinstance(obj, str):
        return obj.replace(str(run.resolve()), run.name)
    return obj


def _copy_json(src: Path, dst: Path, run: Path) -> None:
    dst.parent.mkdir(parents=True, exist_ok=True)
    doc = _scrub(json.loads(src.read_text(encoding="utf-8")), run)
    if dst.name == "closed_loop.json":  # the part the page shows (the whole file runs to hundreds of kB)
        from experiments.closed_loop.report import summary

        doc = summary(doc)
    dst.write_text(json.dumps(doc, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")


def refresh_from_demo(run: Path, data: Path = DATA) -> list[Path]:
    """Copy the demo's result files (and speed.json / verify.json when present) into ``data``."""
    written = []
    metrics = sorted(run.glob("*/metrics.json"))
    if not metrics:
        raise SystemExit(f"{run}: no SCENARIO/metrics.json (run `ogrit-sim demo --out {run}` first)")
    shutil.rmtree(data / "demo", ignore_errors=True)
    for p in metrics:
        _copy_json(p, data / "demo" / p.parent.name / "metrics.json", run)
        written.append(p)
    for name, dst in (("selection.json", "demo/selection.json"), ("speed.json", "speed.json"),
                      ("verify.json", "verify.json")):
        if (run / name).exists():
            _copy_json(run / name, data / dst, run)
            written.append(run / name)
    if (run / "true_goal_prob.png").exists():
        shutil.copyfile(run / "true_goal_prob.png", data.parent / "true_goal_prob.png")
    return written


def refresh_from(kind: str, run: Path, data: Path = DATA) -> list[Path]:
    """Copy the result files of a ``kind`` run (see :data:`FROM_KINDS`) into ``data``."""
    kind, _, variant = kind.partition("/")  # KIND/NAME: a second run of a kind, kept beside the first
    if kind not in FROM_KINDS:
        raise SystemExit(f"--from {kind}=...: unknown kind (known: {', '.join(FROM_KINDS)})")
    patterns, sub = FROM_KINDS[kind]
    found = [p for pat in patterns for p in sorted(run.glob(pat))]
    if not found:
        raise SystemExit(f"--from {kind}={run}: no {' or '.join(patterns)} there")
    if variant and sub:
        sub = f"{sub}_{variant}"
    if "SCENARIO" in sub:  # one folder per scenario (stress): the file says which
        sub = sub.replace("SCENARIO", json.loads(found[0].read_text(encoding="utf-8"))["scenario"])
    if sub and kind not in MERGED_KINDS:
        shutil.rmtree(data / sub, ignore_errors=True)
    for p in found:
        if p.suffix == ".json":
            _copy_json(p, data / sub / p.relative_to(run), run)
        else:  # a figure kept beside its file (learning_curve.png)
            shutil.copyfile(p, data / sub / p.relative_to(run))
    for src, dst in FIGURES.get(kind, ()):
        if (run / src).exists():
            shutil.copyfile(run / src, data.parent / dst)
    return found


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="only compare: exit 1 when a page differs from its render")
    ap.add_argument("--from-demo", type=Path, metavar="DIR", help="refresh docs/data from a demo's output folder")
    ap.add_argument("--from", dest="runs", action="append", default=[], metavar="KIND=DIR",
                    help=f"refresh docs/data from another run's folder; KIND: {', '.join(FROM_KINDS)} (repeatable)")
    a = ap.parse_args(argv)
    if a.from_demo:
        refresh_from_demo(a.from_demo)
    for spec in a.runs:
        kind, _, folder = spec.partition("=")
        refresh_from(kind, Path(folder))
    docs = load()
    stale = []
    for page, path in PAGES.items():
        text = render(page, docs)
        if a.check:
            if not path.exists() or path.read_text(encoding="utf-8") != text:
                stale.append(path)
        else:
            path.write_text(text, encoding="utf-8")
            print(f"wrote {path.relative_to(ROOT)}")
    if stale:
        print("stale (run python tools/render_docs.py): " + ", ".join(str(p.relative_to(ROOT)) for p in stale))
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
