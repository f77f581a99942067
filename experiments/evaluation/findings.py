"""The paper's qualitative findings, checked on ``metrics.json`` documents one by one.

Each :class:`Finding` states what the paper found and why it matters; :func:`check_findings` gives one
:class:`Check` per scenario (or one over all scenarios) with PASS or FAIL. A FAIL says why in one
sentence: the analysis of that case when the docs have one (e.g. Heckstrasse's OGRIT against GRIT,
``docs/heckstrasse_analysis.md``), else that this run differs from the runs the docs analyse.

>>> docs = [{"scenario": "a", "models": {"ogrit": {"true_goal_prob": 0.8}, "grit": {"true_goal_prob": 0.7}}}]
>>> [c.line for c in check_findings(docs)]
['PASS a: OGRIT 0.800 > GRIT 0.700']
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from experiments.config import OGRIT_ORACLE_TOLERANCE

LATE_FRACTION = 0.6
"""The fraction of the trajectory after which the paper finds the LSTM's lead largest (cross-dataset)."""
RESULTS_PAGE = "docs/results.md"
"""The docs page (in the ogrit-sim repository) that analyses the findings on the demo's traffic."""


@dataclass(frozen=True)
class Finding:
    """One of the paper's findings: a key, a title, what the paper says, and the known reasons it fails
    here (scenario or ``"overall"`` -> (one sentence, page))."""

    key: str
    title: str
    paper: str
    known: Mapping[str, tuple[str, str]]

    @property
    def anchor(self) -> str:
        """The heading anchor of the finding on the results page."""
        return self.title.lower().replace(" ", "-")

    def why(self, scope: str) -> tuple[str, str]:
        """(one sentence, page) explaining a FAIL in ``scope`` (a scenario or ``"overall"``)."""
        return self.known.get(scope, ("this run differs from the runs the docs analyse: compare its numbers "
                                      "with theirs", f"{RESULTS_PAGE}#{self.anchor}"))


FINDINGS = (
    Finding("ogrit_above_grit", "OGRIT above GRIT",
            "OGRIT's true-goal probability is above GRIT's in every scenario: its indicators tell a tree when a "
            "feature is missing, where GRIT only reads the features that are never missing.",
            {"heckstrasse": ("Heckstrasse's test recordings hold only 47-63 vehicles and over five seeds GRIT and "
                             "OGRIT trade places (OGRIT ahead in 2 of 5), so one seed's order is noise",
                             "docs/heckstrasse_analysis.md"),
             "bendplatz": ("with hours of Bendplatz's traffic, trees fitted for this one junction (GRIT's) do better "
                           "than OGRIT's trees shared by four scenarios (OGRIT trained on Bendplatz alone closes much of "
                           "the gap), and occluded features carry little goal information there",
                           f"{RESULTS_PAGE}#at-the-datasets-scale-the-paper-preset")}),
    Finding("oracle_close", "OGRIT close to OGRIT-Oracle",
            f"OGRIT is close to OGRIT-Oracle, which sees every feature even when occluded (here: within "
            f"{OGRIT_ORACLE_TOLERANCE} true-goal probability).",
            {"bendplatz": ("over five seeds of the demo's settings Bendplatz's OGRIT-Oracle - OGRIT averages 0 and "
                           "changes sign, every interval of whole test vehicles containing 0, so one seed beyond the "
                           "tolerance is a tail draw of some 60 test vehicles", "docs/heckstrasse_analysis.md")}),
    Finding("ogrit_above_igp2", "OGRIT above IGP2",
            "OGRIT is above IGP2 (inverse planning), except possibly at Heckstrasse.",
            {"heckstrasse": ("the paper found IGP2 ahead at Heckstrasse too", f"{RESULTS_PAGE}#ogrit-above-igp2")}),
    Finding("lstm_highest", "LSTM highest overall",
            "The LSTM has the highest mean true-goal probability over the scenarios (it is not interpretable "
            "and cannot be verified, which is OGRIT's point).",
            {"overall": ("the LSTM here learns from two 300 s recordings per split part, far fewer trajectories "
                         "than the datasets' hours, where a network of ~200k weights per goal type loses to "
                         "small trees", f"{RESULTS_PAGE}#lstm-highest-overall")}),
)
CROSS_FINDINGS = (
    Finding("cross_lstm_above_ogrit", "LSTM above OGRIT across datasets",
            "Trained on openDD and tested on Neuweiler (rounD), the LSTM is above OGRIT, especially once more "
            f"than {LATE_FRACTION:g} of the trajectory is completed: it reads the whole history, OGRIT only the "
            "current features (here angle-to-goal alone).", {}),
    Finding("cross_ogrit_above_igp2", "OGRIT above IGP2 across datasets",
            "OGRIT still achieves reasonable accuracy on the unseen dataset and significantly outperforms IGP2 "
            "(here: its paired interval excludes 0 where the run has one).", {}),
)
"""The paper's cross-dataset findings (its Section "Cross-Dataset Generalisation"), checked by
:func:`check_cross_findings` on the cross-dataset run's documents."""
FINDING = {f.key: f for f in (*FINDINGS, *CROSS_FINDINGS)}


@dataclass(frozen=True)
class Check:
    """One checked finding in one scope: ``line`` is the console's PASS/FAIL line."""

    finding: str
    scope: str
    ok: bool
    line: str

    def markdown(self) -> str:
        """The report's line: a FAIL says why, with the page of its analysis."""
        if self.ok:
            return self.line
        sentence, page = FINDING[self.finding].why(self.scope)
        return f"{self.line}. Why: {sentence} (analysis: `{page}`)"


def _prob(doc: Mapping) -> dict[str, float | None]:
    return {k: v.get("true_goal_prob") for k, v in doc.get("models", {}).items()}


def check_findings(docs: Sequence[Mapping]) -> list[Check]:
    """Every finding the models of ``docs`` allow, per scenario in order, then the overall one."""
    out = []
    for d in docs:
        p, sc = _prob(d), d["scenario"]
        if p.get("ogrit") is not None and p.get("grit") is not None:
            ok = p["ogrit"] > p["grit"]
            out.append(Check("ogrit_above_grit", sc, ok,
                             f"{'PASS' if ok else 'FAIL'} {sc}: OGRIT {p['ogrit']:.3f} > GRIT {p['grit']:.3f}"))
        if p.get("ogrit") is not None and p.get("ogrit_oracle") is not None:
            gap = p["ogrit_oracle"] - p["ogrit"]
            ok = gap <= OGRIT_ORACLE_TOLERANCE
            out.append(Check("oracle_close", sc, ok, f"{'PASS' if ok else 'FAIL'} {sc}: OGRIT-Oracle - OGRIT = "
                                                     f"{gap:+.3f} (<= {OGRIT_ORACLE_TOLERANCE})"))
        if p.get("ogrit") is not None and p.get("igp2") is not None:
            ok = p["ogrit"] > p["igp2"]
            note = " (the paper: not at Heckstrasse)" if sc == "heckstrasse" else ""
            out.append(Check("ogrit_above_igp2", sc, ok, f"{'PASS' if ok else 'FAIL'} {sc}: OGRIT {p['ogrit']:.3f} "
                                                         f"> IGP2 {p['igp2']:.3f}{note}"))
    means: dict[str, list[float]] = {}
    for d in docs:
        for k, v in _prob(d).items():
            if v is not None:
                means.setdefault(k, []).append(v)
    if "lstm" in means and len(means) > 1:
        avg = {k: float(np.mean(v)) for k, v in means.items()}
        best = max(avg, key=avg.get)
        ranked = ", ".join(f"{k} {v:.3f}" for k, v in sorted(avg.items(), key=lambda kv: -kv[1]))
        out.append(Check("lstm_highest", "overall", best == "lstm",
                         f"{'PASS' if best == 'lstm' else 'FAIL'} overall: LSTM highest mean true-goal probability "
                         f"({ranked})"))
    return out


def fraction_gap(doc: Mapping, a: str, b: str, split: float = LATE_FRACTION) -> tuple[float, float] | None:
    """(A - B before ``split``, A - B from ``split`` on): the difference of the two models' mean true-goal
    probability over the queries before and after that fraction of the trajectory completed, from the
    ``by_fraction`` bins (both models scored on the same queries, so the bins' counts weight both)."""
    ms = doc.get("models", {})
    if a not in ms or b not in ms:
        return None
    fa = {r["fraction"]: r for r in ms[a].get("by_fraction") or ()}
    fb = {r["fraction"]: r for r in ms[b].get("by_fraction") or ()}
    out = []
    for early in (True, False):
        keys = [f for f in fa if f in fb and (f < split - 1e-9) == early and fa[f].get("n")]
        n = np.array([fa[f]["n"] for f in keys], dtype=float)
        if not n.sum():
            return None
        d = np.array([fa[f]["true_goal_prob"] - fb[f]["true_goal_prob"] for f in keys])
        out.append(float((n * d).sum() / n.sum()))
    return out[0], out[1]


def check_cross_findings(docs: Sequence[Mapping]) -> list[Check]:
    """The paper's cross-dataset findings (:data:`CROSS_FINDINGS`) on each test scenario's document: the LSTM
    above OGRIT (with the gap before and after :data:`LATE_FRACTION` of the trajectory), and OGRIT above IGP2,
    significantly: the paired interval above 0 when the document has one, else the point estimate."""
    out = []
    for d in docs:
        p, sc = _prob(d), d["scenario"]
        if p.get("lstm") is not None and p.get("ogrit") is not None:
            ok = p["lstm"] > p["ogrit"]
            g = fraction_gap(d, "lstm", "ogrit")
            late = (f"; LSTM - OGRIT {g[0]:+.3f} before {LATE_FRACTION:g} of the trajectory, {g[1]:+.3f} after"
                    + (" (the lead larger late, as in the paper)" if g[1] > g[0] else
                       " (the lead not larger late, unlike the paper)") if g else "")
            out.append(Check("cross_lstm_above_ogrit", sc, ok, f"{'PASS' if ok else 'FAIL'} {sc}: LSTM "
                                                               f"{p['lstm']:.3f} > OGRIT {p['ogrit']:.3f}{late}"))
        if p.get("ogrit") is not None and p.get("igp2") is not None:
            e = paired(d, "ogrit", "igp2")
            sig = e is not None and e.get("ci95") is not None
            ok = e["ci95"][0] > 0 if sig else p["ogrit"] > p["igp2"]
            out.append(Check("cross_ogrit_above_igp2", sc, ok,
                             f"{'PASS' if ok else 'FAIL'} {sc}: OGRIT {p['ogrit']:.3f} > IGP2 {p['igp2']:.3f}"
                             + ("" if sig else " (no paired interval in this run: the point estimates)")))
    return out


def findings_markdown(checks: Sequence[Check], docs: Sequence[Mapping] = ()) -> str:
    """The report's section: each finding checked, what the paper says, then its PASS/FAIL lines, each
    with its paired difference when ``docs`` have one (:func:`evidence`)."""
    parts = []
    for f in (*FINDINGS, *CROSS_FINDINGS):
        mine = [c for c in checks if c.finding == f.key]
        if mine:
            parts += [f"**{f.title}.** {f.paper}", ""] + [f"- {c.markdown()}{evidence(c, docs)}" for c in mine] + [""]
    return "\n".join(parts).rstrip() or "-"


FINDING_PAIRS = {"ogrit_above_grit": ("ogrit", "grit"), "oracle_close": ("ogrit_oracle", "ogrit"),
                 "ogrit_above_igp2": ("ogrit", "igp2"), "cross_lstm_above_ogrit": ("lstm", "ogrit"),
                 "cross_ogrit_above_igp2": ("ogrit", "igp2")}
"""The paired difference A - B that carries each per-scenario finding."""


def combined(entries: Sequence[Mapping]) -> dict | None:
    """The mean of per-scenario paired differences, its interval combining theirs as independent."""
    from experiments.evaluation.metrics import Z95

    if not entries or any(e is None or e.get("se") is None for e in entries):
        return None
    mean = float(np.mean([e["diff"] for e in entries]))
    se = float(np.sqrt(sum(e["se"] ** 2 for e in entries)) / len(entries))
    return {"diff": mean, "se": se, "ci95": [mean - Z95 * se, mean + Z95 * se],
            "vehicles": int(sum(e.get("vehicles", 0) for e in entries))}


def evidence(check: Check, docs: Sequence[Mapping]) -> str:
    """``"; paired A - B = +d [lo, hi] over N target vehicles (...)"`` for a check, from the documents'
    ``paired`` blocks ("" without them): per scenario the finding's pair; overall (the LSTM) the LSTM minus
    each other model's mean over the scenarios, the closest first. Whether the 95 % interval excludes 0
    says if the order is more than noise (for OGRIT-Oracle: whether the gap is within the tolerance)."""
    def verdict(e: Mapping, tol: float | None = None) -> str:
        lo, hi = e["ci95"]
        if tol is not None:
            return ("the whole interval within the tolerance" if hi <= tol else
                    "the whole interval beyond the tolerance" if lo > tol else "the interval straddles the tolerance")
        return "the interval excludes 0" if lo > 0 or hi < 0 else "the interval includes 0: no clear order"

    def cell(e: Mapping) -> str:  # (+ 0.0: a bound turned round from 0 is 0, not -0)
        return f"{e['diff'] + 0.0:+.3f} [{e['ci95'][0] + 0.0:+.3f}, {e['ci95'][1] + 0.0:+.3f}]"

    if check.finding in FINDING_PAIRS:
        doc = next((d for d in docs if d.get("scenario") == check.scope), None)
        e = paired(doc, *FINDING_PAIRS[check.finding]) if doc else None
        if not e or not e.get("ci95"):
            return ""
        a, b = FINDING_PAIRS[check.finding]
        tol = OGRIT_ORACLE_TOLERANCE if check.finding == "oracle_close" else None
        return f"; paired {a} - {b} = {cell(e)} over {e['vehicles']} target vehicles ({verdict(e, tol)})"
    if check.finding == "lstm_highest":
        others = sorted({m for d in docs for m in d.get("models", {})} - {"lstm"})
        got = {m: combined([paired(d, "lstm", m) for d in docs]) for m in others}
        got = {m: e for m, e in got.items() if e is not None}
        if not got:
            return ""
        order = sorted(got, key=lambda m: got[m]["diff"])
        return "; paired, mean over the scenarios: " + ", ".join(
            f"lstm - {m} = {cell(got[m])} ({verdict(got[m])})" for m in order)
    return ""


PAIRED_COLUMNS = (("ogrit", "grit"), ("ogrit_oracle", "ogrit"), ("ogrit", "igp2"), ("lstm", "ogrit"))
"""The paper's findings as paired differences A - B (the paired table's columns)."""


def paired(doc: dict, a: str, b: str) -> dict | None:
    """The paired difference A - B of a metrics document's ``paired`` block (stored as A-B or B-A)."""
    pd = doc.get("paired") or {}
    if f"{a}-{b}" in pd:
        return pd[f"{a}-{b}"]
    e = pd.get(f"{b}-{a}")
    if e is None:
        return None
    ci = e.get("ci95")
    return {**e, "diff": -e["diff"], "ci95": None if ci is None else [-ci[1], -ci[0]]}


def paired_cell(e: dict | None) -> str:
    if e is None:
        return "-"
    ci = e.get("ci95")
    return f"{e['diff']:+.3f}" + (f" [{ci[0]:+.3f}, {ci[1]:+.3f}]" if ci else "")


def paired_table(docs: list[dict]) -> str:
    """Scenario rows x :data:`PAIRED_COLUMNS` of paired differences with their 95 % intervals, and a row
    for the mean over the scenarios (their intervals combined as independent); "" when no document has
    one of the columns' pairs."""
    from experiments.evaluation.plots import model_style
    from experiments.evaluation.report import markdown_table

    def label(m: str) -> str:
        return model_style(m)["label"]

    cols = [(a, b) for a, b in PAIRED_COLUMNS if any(paired(d, a, b) for d in docs)]
    if not cols:
        return ""
    rows = []
    for d in docs:
        rows.append([d["scenario"].capitalize()] + [paired_cell(paired(d, a, b)) for a, b in cols]
                    + [str(max((paired(d, a, b) or {}).get("vehicles", 0) for a, b in cols))])
    overall = []
    for a, b in cols:
        e = combined([paired(d, a, b) for d in docs])
        overall.append(paired_cell(e) if e else "-")
    rows.append(["mean of the scenarios"] + overall + ["-"])
    return markdown_table(["scenario"] + [f"{label(a)} - {label(b)}" for a, b in cols] + ["target vehicles"], rows)


__all__ = ["CROSS_FINDINGS", "Check", "FINDINGS", "FINDING_PAIRS", "Finding", "LATE_FRACTION", "PAIRED_COLUMNS",
           "check_cross_findings", "check_findings", "combined", "evidence", "findings_markdown", "fraction_gap",
           "paired", "paired_table"]
