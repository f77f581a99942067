"""The stress experiment's figure, tables and acceptance checks, drawn from a ``stress.json`` document alone.

The figure has a panel per occluder kind: the true-goal probability against the measured
hidden-target share, one colour per model, the fixed query set solid (with its standard-error
band) and the remaining queries dashed; each point is labelled with its nominal level.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Sequence

from experiments.evaluation import model_style, save_png_svg

STRESS_COLOURS = {"ogrit": "tab:blue", "ogrit_oracle": "black", "grit": "tab:orange", "grit_unaware": "tab:purple",
                  "lstm": "tab:green", "igp2": "tab:red"}
STRESS_LABELS = {"ogrit_oracle": "OGRIT-Oracle (all features visible: upper bound)",
                 "grit_unaware": "GRIT-unaware (ignores occlusion)"}
MIN_DROP = 0.05  # [-] the issue's acceptance: OGRIT's fixed-set true-goal probability falls at least this much
MIN_AUROC = 0.8  # [-] the issue's acceptance: OGRIT's conflict AUROC without occlusion


def _style(model: str, k: int) -> dict:
    st = model_style(model, k)
    return {"color": STRESS_COLOURS.get(model, st["color"]), "label": STRESS_LABELS.get(model, st["label"])}


def _sorted(entries: list[dict]):
    """Entries and x (hidden-target share) along the measured axis (a level may hide less than a lighter one)."""
    import numpy as np

    x = np.array([e["occlusion"]["target_hidden"] or 0.0 for e in entries], float)
    order = np.argsort(x, kind="stable")
    return [entries[i] for i in order], x[order]


def draw_stress_figure(doc: dict):
    """A matplotlib Figure: a panel per kind (see the module docstring)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import numpy as np
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    from experiments.stress.occluders import UNITS

    kinds = list(doc["kinds"])
    n = max(len(kinds), 1)
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    fig = Figure(figsize=(3.6 * cols + 0.4, 3.1 * rows + 1.0), constrained_layout=True)
    axes = fig.subplots(rows, cols, sharey=True, squeeze=False).reshape(-1)
    names = list(dict.fromkeys(m for es in doc["kinds"].values() for e in es for m in e["models"]))
    for ax, kind in zip(axes, kinds):
        entries, x = _sorted(doc["kinds"][kind])
        for k, model in enumerate(names):
            st = _style(model, k)
            fixed = [e["models"].get(model, {}).get("fixed", {}) for e in entries]
            rem = [e["models"].get(model, {}).get("remaining", {}) for e in entries]
            y = np.array([_num(f.get("true_goal_prob")) for f in fixed])
            s = np.array([_num(f.get("sem"), 0.0) for f in fixed])
            ax.plot(x, y, color=st["color"], linestyle="-", marker="o", markersize=3, linewidth=1.5)
            ax.fill_between(x, y - s, y + s, color=st["color"], alpha=0.15, linewidth=0)
            ax.plot(x, [_num(r.get("true_goal_prob")) for r in rem], color=st["color"], linestyle="--",
                    linewidth=1.0, alpha=0.8)
        for i, (xi, e) in enumerate(zip(x, entries)):  # nominal levels, staggered where points crowd
            ax.annotate(f"{e['level']:.3g}", (xi, 0.03 + 0.05 * (i % 2)), xycoords=("data", "axes fraction"),
                        fontsize="x-small", ha="center", color="0.35")
        ax.set_title(f"{kind} ({UNITS.get(kind, 'level')})", fontsize="small")
        ax.set_xlabel("hidden-target share (measured)")
        ax.grid(True, alpha=0.3)
    for ax in axes[len(kinds):]:
        ax.set_visible(False)
    lo, hi = _y_range(doc)
    axes[0].set_ylim(lo, hi)  # shared: every panel on the same scale
    for ax in axes[::cols]:
        ax.set_ylabel("true goal probability")
    handles = [Line2D([], [], color=_style(m, k)["color"], linewidth=2, label=_style(m, k)["label"])
               for k, m in enumerate(names)]
    handles += [Line2D([], [], color="0.3", linestyle="-", label="fixed query set (hidden target: uniform)"),
                Line2D([], [], color="0.3", linestyle="--", label="remaining queries (old protocol)")]
    fig.legend(handles=handles, loc="outside lower center", ncol=min(4, len(handles)), fontsize="x-small",
               frameon=False)
    title = f"{doc.get('scenario', '')}: true-goal probability under synthetic occluders".strip(": ")
    fig.suptitle(title, fontsize="small")
    return fig


def _y_range(doc: dict) -> tuple[float, float]:
    """A y-range around every fixed and remaining mean (+- SE), at least 0.3 wide, inside [0, 1.02]."""
    vals = []
    for es in doc["kinds"].values():
        for e in es:
            for m in e["models"].values():
                f, r = m.get("fixed", {}), m.get("remaining", {})
                if f.get("true_goal_prob") is not None:
                    vals.append((f["true_goal_prob"], _num(f.get("sem"), 0.0)))
                if r.get("true_goal_prob") is not None:
                    vals.append((r["true_goal_prob"], 0.0))
    if not vals:
        return 0.0, 1.02
    lo = min(p - s for p, s in vals) - 0.05
    hi = max(p + s for p, s in vals) + 0.05
    if hi - lo < 0.3:
        mid = (hi + lo) / 2
        lo, hi = mid - 0.15, mid + 0.15
    return max(0.0, lo), min(1.02, hi)


def _num(v, default=float("nan")) -> float:
    return default if v is None else float(v)


def _f(v, fmt: str = ".3f") -> str:
    return "-" if v is None else format(v, fmt)


def save_stress_figure(doc: dict, out_stem: str | Path) -> list[Path]:
    """Write ``out_stem.png`` and ``out_stem.svg`` atomically."""
    return save_png_svg(draw_stress_figure(doc), out_stem, dpi=110)


def stress_table(doc: dict) -> str:
    """Two markdown tables: per kind and level the hidden shares and each model's true-goal probability
    (fixed set, remaining in parentheses); then recognised share, conflict AUROC and false-go rate."""
    models = list(dict.fromkeys(m for es in doc["kinds"].values() for e in es for m in e["models"]))
    head = "| kind | level | hidden | fixed hidden | "
    lines = [head + " | ".join(f"{m} fixed (remaining)" for m in models) + " |", "|---" * (4 + len(models)) + "|"]
    dec = ["| kind | level | " + " | ".join(f"{m} recognised / AUROC / false-go" for m in models) + " |",
           "|---" * (2 + len(models)) + "|"]
    for kind, entries in doc["kinds"].items():
        for e in entries:
            occ, ms = e["occlusion"], e["models"]
            cells = [f"{_f(ms[m]['fixed']['true_goal_prob'])} ({_f(ms[m]['remaining']['true_goal_prob'])})"
                     for m in models]
            lines.append(f"| {kind} | {e['level']:g} | {_f(occ['target_hidden'])} | {_f(occ.get('fixed_hidden'))} | "
                         + " | ".join(cells) + " |")
            cells = [f"{_f(ms[m]['fixed']['recognised_share'])} / {_f(ms[m]['conflict_auroc'])} / "
                     f"{_f(ms[m]['false_go_rate'])}" for m in models]
            dec.append(f"| {kind} | {e['level']:g} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n\n" + "\n".join(dec)


# --------------------------------------------------------------------------- acceptance

def _fixed(e: dict, model: str, key: str = "true_goal_prob"):
    return e["models"].get(model, {}).get("fixed", {}).get(key)


def _hidden_information(ordered: Sequence[dict]) -> str:
    """The check line's evidence of what the hidden values are worth: GRIT-unaware's own trees
    reading the true values minus the as-seen ones, paired, where they differ ('' when not measured)."""
    info = [e["models"]["grit_unaware"].get("hidden_information") for e in ordered]
    if not all(info):
        return ""
    return ("; the hidden values are worth to GRIT-unaware's trees (true - as-seen values, where they differ) "
            + ", ".join(f"{x['diff']:+.3f}+-{_f(x['se'])} (n={x['n']})" if x["diff"] is not None else "n/a (n=0)"
                        for x in info))


def stress_checks(doc: dict) -> list[str]:
    """The issue's acceptance claims, each a ``PASS`` / ``FAIL`` / ``SKIP`` line with its numbers."""
    out: list[str] = []
    kinds = doc["kinds"]
    for kind in ("range", "dropout"):
        es = kinds.get(kind)
        if not es or _fixed(es[0], "ogrit") is None:
            out.append(f"SKIP OGRIT falls with {kind}: not in this run")
            continue
        p = [_fixed(e, "ogrit") for e in es]
        r = [_fixed(e, "ogrit", "recognised_share") for e in es]
        mono = all(b <= a + 1e-12 for a, b in zip(p, p[1:]))
        ok = mono and p[0] - p[-1] >= MIN_DROP and r[-1] < r[0]
        out.append(f"{'PASS' if ok else 'FAIL'} OGRIT fixed-set true-goal probability falls with {kind}: "
                   + " > ".join(f"{v:.3f}" for v in p) + f" ({'monotone' if mono else 'not monotone'}, "
                   f"drop {p[0] - p[-1]:.3f}, needed >= {MIN_DROP}); recognised share {r[0]:.3f} -> {r[-1]:.3f}")
    for kind in ("parked", "boxes", "buildings"):
        es = kinds.get(kind)
        if not es or "vs_ogrit" not in es[0]["models"].get("grit_unaware", {}):
            out.append(f"SKIP OGRIT - GRIT-unaware grows with {kind}: not in this run")
            continue
        ordered = _sorted(es)[0]
        d = [e["models"]["grit_unaware"]["vs_ogrit"] for e in ordered]
        vis = [e["models"]["grit_unaware"].get("vs_ogrit_visible", {}).get("diff") for e in ordered]
        heavy = ordered[-1]["models"]
        eff = {m: heavy[m]["indicator_effect"] for m in ("ogrit", "grit_unaware")}
        growth = d[-1]["diff"] - d[0]["diff"]
        # the growth must exceed twice its standard error (the levels' errors combined as if independent:
        # conservative, the levels share their queries), or it is noise
        se = math.hypot(d[0]["se"] or 0.0, d[-1]["se"] or 0.0)
        ok = growth > 2.0 * se
        out.append(f"{'PASS' if ok else 'FAIL'} OGRIT - GRIT-unaware (fixed set, paired) grows with the hidden share "
                   f"under {kind}: " + ", ".join(f"{x['diff']:+.3f}+-{_f(x['se'])}" for x in d)
                   + f" (growth {growth:+.3f}, needed > 2 se = {2.0 * se:.3f})"
                   + "; on the visible queries " + ", ".join(_f(v, "+.3f") for v in vis)
                   + f"; where the indicators turn true (n={eff['ogrit']['n']}, heaviest level) OGRIT "
                   f"{_f(eff['ogrit']['diff'], '+.3f')}, GRIT-unaware {_f(eff['grit_unaware']['diff'], '+.3f')}"
                   + _hidden_information(ordered))
    base = next((es[0] for es in kinds.values() if es), None)
    auc = None if base is None else base["models"].get("ogrit", {}).get("conflict_auroc")
    if auc is None:
        out.append("SKIP OGRIT conflict AUROC without occlusion: no decision queries")
    else:
        m, ref = base["models"]["ogrit"], base.get("uniform_decisions", {})
        out.append(f"{'PASS' if auc >= MIN_AUROC else 'FAIL'} OGRIT conflict AUROC without occlusion "
                   f"{auc:.3f} (needed >= {MIN_AUROC}; {m.get('decisions')} decision queries; the uniform "
                   f"posterior gets {_f(ref.get('conflict_auroc'))}); on the {m.get('ambiguous')} ambiguous ones "
                   f"(goals that conflict and goals that do not) {_f(m.get('conflict_auroc_ambiguous'))}, "
                   f"uniform {_f(ref.get('conflict_auroc_ambiguous'))}")
    if base is not None and {"ogrit", "ogrit_oracle"} <= set(base["models"]):
        o, g = _fixed(base, "ogrit_oracle"), _fixed(base, "ogrit")
        out.append(f"{'PASS' if o >= g else 'FAIL'} OGRIT-Oracle (upper bound) >= OGRIT without occlusion: "
                   f"{o:.3f} vs {g:.3f}")
    return out


def results_markdown(doc: dict) -> str:
    """The results block of the docs page for one ``stress.json``: the command and provenance, the
    tables and the acceptance checks (rendered, never typed; a test compares the page with the files)."""
    prov = doc.get("provenance") or {}
    head = (f"`{prov.get('command', '?')}` (seed {prov.get('seed', '?')}, ogrit-sim {prov.get('version', '?')}, "
            f"commit `{str(prov.get('commit'))[:12]}`)")
    checks = "\n".join(f"- {line}" for line in stress_checks(doc))
    return f"{head}\n\n{stress_table(doc)}\n\n{checks}"


__all__ = ["draw_stress_figure", "results_markdown", "save_stress_figure", "stress_checks", "stress_table"]
