"""The paper's figure: average true-goal probability against fraction of trajectory
completed, one panel per scenario, one line per model, standard-error bands, the legend
outside the panels (right), so that it never hides a line.

Input is the ``metrics.json`` documents (``experiments.evaluation.metrics.scenario_metrics``), so
a figure can be redrawn from result files alone. Written as PNG and SVG with the
non-interactive Agg backend, atomically.
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

from recognizer.atomic import atomic_path

# Line style per model name: OGRIT solid, OGRIT-Oracle dashed, GRIT, baselines...
MODEL_STYLE: dict[str, dict] = {
    "ogrit": {"label": "OGRIT", "color": "tab:blue", "linestyle": "-"},
    "ogrit_oracle": {"label": "OGRIT-Oracle", "color": "tab:blue", "linestyle": "--"},
    "grit": {"label": "GRIT", "color": "tab:orange", "linestyle": "-"},
    "lstm": {"label": "LSTM", "color": "tab:green", "linestyle": "-"},
    "igp2": {"label": "IGP2", "color": "tab:red", "linestyle": "-"},
}
_FALLBACK_COLORS = ("tab:purple", "tab:brown", "tab:pink", "tab:gray", "tab:olive", "tab:cyan")


def model_style(name: str, k: int = 0) -> dict:
    """Matplotlib style (label, color, linestyle) of a model, with a fallback for new names."""
    if name in MODEL_STYLE:
        return dict(MODEL_STYLE[name])
    return {"label": name, "color": _FALLBACK_COLORS[k % len(_FALLBACK_COLORS)], "linestyle": "-."}


def _series(by_fraction: list[dict]):
    import numpy as np

    x = np.array([b["fraction"] for b in by_fraction], dtype=float)
    y = np.array([b["true_goal_prob"] for b in by_fraction], dtype=float)
    e = np.array([b["sem"] if b.get("sem") is not None else 0.0 for b in by_fraction], dtype=float)
    return x, y, e


def draw_figure(documents: Sequence[dict], *, title: str | None = None):
    """A matplotlib Figure with one panel per ``metrics.json`` document."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    n = max(len(documents), 1)
    fig = Figure(figsize=(3.2 * n + 1.8, 3.2), constrained_layout=True)  # + the legend's column
    axes = fig.subplots(1, n, sharey=True, squeeze=False)[0]
    for ax, doc in zip(axes, documents):
        for k, (model, m) in enumerate(doc["models"].items()):
            bins = m.get("by_fraction") or []
            if not bins:
                continue
            st = model_style(model, k)
            x, y, e = _series(bins)
            ax.plot(x, y, color=st["color"], linestyle=st["linestyle"], label=st["label"], linewidth=1.6)
            ax.fill_between(x, y - e, y + e, color=st["color"], alpha=0.18, linewidth=0)
        ax.set_title(str(doc["scenario"]).capitalize())
        ax.set_xlim(0.0, 1.0)
        ax.set_ylim(0.0, 1.02)
        ax.set_xlabel("fraction of trajectory completed")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("true goal probability")
    legend_outside(fig, axes)
    if title:
        fig.suptitle(title)
    return fig


def legend_outside(fig, axes) -> None:
    """One legend for the figure, right of the panels (so that it never hides a line): every model's
    line once, in the order the panels draw them."""
    seen: dict[str, object] = {}
    for ax in axes:
        for h, label in zip(*ax.get_legend_handles_labels()):
            seen.setdefault(label, h)
    if seen:
        fig.legend(list(seen.values()), list(seen), loc="outside right center", fontsize="small")


def save_figure(documents: Sequence[dict], out_stem: str | Path, *, title: str | None = None) -> list[Path]:
    """Draw and write ``out_stem.png`` and ``out_stem.svg``; return both paths."""
    return save_png_svg(draw_figure(documents, title=title), out_stem, dpi=150)


def save_png_svg(fig, out_stem: str | Path, *, dpi: int) -> list[Path]:
    """Write ``fig`` as ``out_stem.png`` and ``out_stem.svg`` (each atomically); return both paths."""
    written = []
    for ext in ("png", "svg"):
        path = Path(out_stem).with_suffix(f".{ext}")
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=ext, dpi=dpi)
        written.append(path)
    return written


def draw_learning_curve(doc: dict):
    """A matplotlib Figure of a ``learning_curve.json`` document: one panel per scenario, true-goal
    probability against training minutes (log x), one line per model, a band of ± one standard
    deviation over seeds."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import numpy as np
    from matplotlib.figure import Figure

    scenarios = list(doc["scenarios"].items())
    n = max(len(scenarios), 1)
    fig = Figure(figsize=(3.2 * n + 1.8, 3.2), constrained_layout=True)
    axes = fig.subplots(1, n, sharey=True, squeeze=False)[0]
    for ax, (sc, models) in zip(axes, scenarios):
        for k, (model, pts) in enumerate(models.items()):
            st = model_style(model, k)
            x = np.array([p["train_minutes"] for p in pts], dtype=float)
            y = np.array([p["true_goal_prob"] for p in pts], dtype=float)
            sd = np.array([p.get("seed_sd") or 0.0 for p in pts], dtype=float)
            ax.plot(x, y, color=st["color"], linestyle=st["linestyle"], label=st["label"], marker="o",
                    markersize=3, linewidth=1.6)
            ax.fill_between(x, y - sd, y + sd, color=st["color"], alpha=0.18, linewidth=0)
        ax.set_xscale("log")
        ticks = sorted({p["train_minutes"] for pts in models.values() for p in pts})
        ax.set_xticks(ticks, [f"{t:g}" for t in ticks])
        ax.minorticks_off()
        ax.set_title(str(sc).capitalize())
        ax.set_ylim(0.0, 1.02)
        ax.set_xlabel("training traffic [min]")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("true goal probability")
    legend_outside(fig, axes)
    return fig


def save_learning_curve(doc: dict, out_stem: str | Path) -> list[Path]:
    """Draw a ``learning_curve.json`` document and write ``out_stem.png`` and ``.svg``."""
    return save_png_svg(draw_learning_curve(doc), out_stem, dpi=150)
