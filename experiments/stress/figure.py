"""The stress experiment's figure and table, drawn from a ``stress.json`` document alone:
true-goal probability against the measured hidden-target share, a panel per occluder kind.
"""

from __future__ import annotations

from pathlib import Path

from experiments.evaluation import model_style, save_png_svg


def draw_stress_figure(doc: dict):
    """A matplotlib Figure: a panel per kind, true-goal probability against the hidden-target share."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    import numpy as np

    from experiments.stress.occluders import UNITS

    kinds = list(doc["kinds"])
    n = max(len(kinds), 1)
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    fig = Figure(figsize=(3.4 * cols + 0.4, 3.0 * rows + 0.3), constrained_layout=True)
    axes = fig.subplots(rows, cols, sharey=True, squeeze=False).reshape(-1)
    for ax, kind in zip(axes, kinds):
        entries = doc["kinds"][kind]
        x = np.array([e["occlusion"]["target_hidden"] or 0.0 for e in entries], float)
        order = np.argsort(x, kind="stable")  # along the measured axis (a level may hide less than a lighter one)
        entries, x = [entries[i] for i in order], x[order]
        names = list(dict.fromkeys(m for e in entries for m in e["models"]))
        for k, model in enumerate(names):
            st = model_style(model, k)
            y = np.array([_num(e["models"].get(model, {}).get("true_goal_prob")) for e in entries])
            s = np.array([_num(e["models"].get(model, {}).get("sem"), 0.0) for e in entries])
            ax.plot(x, y, color=st["color"], linestyle=st["linestyle"], marker="o", markersize=3,
                    label=st["label"], linewidth=1.5)
            ax.fill_between(x, y - s, y + s, color=st["color"], alpha=0.18, linewidth=0)
        for xi, e in zip(x, entries):
            ax.annotate(f"{e['level']:g}", (xi, 0.03), xycoords=("data", "axes fraction"), fontsize="x-small",
                        ha="center", color="0.35")
        ax.set_title(f"{kind} ({UNITS.get(kind, 'level')})", fontsize="small")
        ax.set_xlabel("hidden-target share (measured)")
        ax.grid(True, alpha=0.3)
    for ax in axes[len(kinds):]:
        ax.set_visible(False)
    lo, hi = _y_range(doc)
    axes[0].set_ylim(lo, hi)  # shared: every panel on the same scale
    for ax in axes[::cols]:
        ax.set_ylabel("true goal probability")
    handles, labels = axes[0].get_legend_handles_labels()
    if handles:
        axes[0].legend(handles, labels, loc="upper right", fontsize="x-small")
    return fig


def _y_range(doc: dict) -> tuple[float, float]:
    """A y-range around every mean +- SE, at least 0.3 wide, inside [0, 1.02]."""
    vals = [(_num(m.get("true_goal_prob")), _num(m.get("sem"), 0.0)) for es in doc["kinds"].values()
            for e in es for m in e["models"].values() if m.get("true_goal_prob") is not None]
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


def save_stress_figure(doc: dict, out_stem: str | Path) -> list[Path]:
    """Write ``out_stem.png`` and ``out_stem.svg`` atomically."""
    return save_png_svg(draw_stress_figure(doc), out_stem, dpi=110)


def stress_table(doc: dict) -> str:
    """Markdown table: per kind and level, the hidden share and each model's true-goal probability."""
    models = list(dict.fromkeys(m for es in doc["kinds"].values() for e in es for m in e["models"]))
    lines = ["| kind | level | hidden share | " + " | ".join(models) + " |", "|---" * (3 + len(models)) + "|"]
    for kind, entries in doc["kinds"].items():
        for e in entries:
            h = e["occlusion"]["target_hidden"]
            cells = [f"{_num(e['models'][m]['true_goal_prob']):.3f}" for m in models]
            lines.append(f"| {kind} | {e['level']:g} | {'-' if h is None else f'{h:.3f}'} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
