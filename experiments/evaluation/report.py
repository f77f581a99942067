"""Result tables (markdown for ``report.md``, plain text for the console) and the report.

Everything is rendered from ``metrics.json`` documents, so a report can be rebuilt
from result files. The report records the provenance of its numbers (the exact command, the seeds,
the package version and the git commit, :mod:`experiments.provenance`) and says how to read them
(:data:`METRIC_HELP`; entropies in nats).
"""

from __future__ import annotations

import datetime as _dt
from pathlib import Path
from typing import Mapping, Sequence

from recognizer.atomic import write_text
from experiments.evaluation.plots import model_style

_COLUMNS = (("true_goal_prob", "P(true goal)"), ("accuracy", "accuracy"), ("entropy", "entropy [nats]"),
            ("norm_entropy", "norm. entropy"), ("cross_entropy", "cross-entropy [nats]"))

METRIC_HELP = (
    "Each number is a mean over the test queries (one query: an ego, a target it sees and a time) with its "
    "standard error; higher is better for the first two, lower for the rest.",
    "**P(true goal)**: the probability the model gives the goal the target really drove to [0-1].",
    "**accuracy**: the share of queries whose most likely goal is the true one [0-1].",
    "**entropy** of the posterior over the target's goals, -sum p ln p [nats]; **norm. entropy**: divided by "
    "ln(number of goals) [0-1].",
    "**cross-entropy**: -ln P(true goal) [nats], not divided by the number of goals (the authors' code divides).",
    "**queries**: how many the model was scored on (IGP2 on a seeded subset, see the notes).",
)
"""The report's legend of the metrics (units in brackets)."""


def _fmt(v, sem=None, digits: int = 3) -> str:
    if v is None:
        return "-"
    s = f"{v:.{digits}f}"
    if sem is not None:
        s += f" ± {sem:.{digits}f}"
    return s


def overall_rows(documents: Sequence[Mapping]) -> list[list[str]]:
    """One row per (scenario, model): names, each metric with its standard error, n."""
    rows = []
    for doc in documents:
        for model, m in doc["models"].items():
            rows.append([str(doc["scenario"]), model_style(model)["label"]]
                        + [_fmt(m.get(k), m.get(f"{k}_sem")) for k, _ in _COLUMNS]
                        + [str(m.get("n_samples", 0))])
    return rows


def _header() -> list[str]:
    return ["scenario", "model"] + [label for _, label in _COLUMNS] + ["queries"]


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def text_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """Fixed-width table for the console."""
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows)] if rows else [len(h) for h in header]
    fmt = "  ".join(f"{{:<{w}}}" for w in widths)
    out = [fmt.format(*header), fmt.format(*("-" * w for w in widths))]
    out += [fmt.format(*r) for r in rows]
    return "\n".join(out)


def overall_markdown(documents: Sequence[Mapping]) -> str:
    return markdown_table(_header(), overall_rows(documents))


def overall_text(documents: Sequence[Mapping]) -> str:
    return text_table(_header(), overall_rows(documents))


def fraction_markdown(doc: Mapping) -> str:
    """True-goal probability per fraction bin (rows) and model (columns) for one scenario."""
    models = list(doc["models"])
    bins: dict[float, dict[str, str]] = {}
    for model in models:
        for b in doc["models"][model].get("by_fraction", []):
            bins.setdefault(b["fraction"], {})[model] = f"{_fmt(b['true_goal_prob'], b.get('sem'))} (n={b['n']})"
    rows = [[f"{f:.1f}"] + [bins[f].get(m, "-") for m in models] for f in sorted(bins)]
    return markdown_table(["fraction"] + [model_style(m)["label"] for m in models], rows)


def verify_comparison(status: str, paper_status: str | None) -> str:
    """How one verification result stands to the paper's: a vacuous (or timed-out) result
    is never a reproduction, whatever the paper found."""
    if status in ("vacuous", "unknown"):
        return f"{status}: not a reproduction"
    if paper_status is None:
        return "-"
    return "reproduces the paper" if status == paper_status else f"differs from the paper ({paper_status})"


def verify_text(propositions: Sequence[Mapping]) -> str:
    """The verification table (``verify.json``'s propositions) for the console, each
    result set against the paper's verdict."""
    rows = [[p["name"], p["status"], p.get("paper_status") or "-",
             verify_comparison(p["status"], p.get("paper_status")), f"{p['seconds']:.2f}"] for p in propositions]
    return text_table(["proposition", "status", "paper", "reproduction", "seconds"], rows)


def render_report(title: str, documents: Sequence[Mapping], *, command: str, seeds: Mapping[str, object],
                  figure: str | None = None, notes: Sequence[str] = (),
                  sections: Sequence[tuple[str, str]] = (), provenance: Mapping | None = None) -> str:
    """The markdown text of ``report.md`` (``provenance``: the result files' ``provenance`` object)."""
    now = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    parts = [f"# {title}", "", f"Generated {now} by:", "", "```", command, "```", ""]
    if seeds:
        parts += ["Seeds: " + ", ".join(f"`{k}={v}`" for k, v in seeds.items()), ""]
    if provenance:
        parts += [f"ogrit-sim `{provenance.get('version')}`, commit `{provenance.get('commit') or 'unknown'}` "
                  "(every `metrics.json` carries the same `provenance`).", ""]
    if figure:
        parts += [f"![true-goal probability against fraction of trajectory completed]({figure})", "",
                  "*Mean true-goal probability (line) and its standard error (band) against the fraction of the "
                  "target's trajectory completed, one panel per scenario, one line per model.*", ""]
    if documents:
        parts += ["## How to read the tables", ""] + [f"- {h}" for h in METRIC_HELP] + [""]
        parts += ["## Overall (mean ± standard error over queries)", "", overall_markdown(documents), ""]
        for doc in documents:
            parts += [f"## {doc['scenario']}: true-goal probability by fraction of trajectory completed", "",
                      fraction_markdown(doc), ""]
    for heading, body in sections:
        parts += [f"## {heading}", "", body.rstrip(), ""]
    if notes:
        parts += ["## Notes", ""] + [f"- {n}" for n in notes] + [""]
    return "\n".join(parts)


def write_report(path: str | Path, title: str, documents: Sequence[Mapping], **kwargs) -> Path:
    """Render and write ``report.md`` atomically."""
    return write_text(path, render_report(title, documents, **kwargs))
