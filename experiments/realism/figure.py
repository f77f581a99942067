"""The figure of ``ogrit-sim realism``: one panel per statistic, the simulated distribution beside the
recorded one (when there is one), the human reference band shaded and the quantile it is held
against marked. Drawn from the samples of the run (``realism.json`` keeps their quantiles), written as
PNG with the non-interactive Agg backend, atomically.
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import numpy as np

from recognizer.atomic import atomic_path

COLUMNS = 5
STYLE = {"simulated": {"color": "tab:blue", "label": "simulated"},
         "recorded": {"color": "tab:orange", "label": "recorded"},
         "default": {"color": "tab:gray", "label": "scenario's drivers"},
         "calibrated": {"color": "tab:blue", "label": "calibrated"}}


def draw(scenario: str, samples: Mapping[str, Mapping[str, np.ndarray]], stats: Mapping[str, Mapping[str, dict]]):
    """A matplotlib Figure: ``samples[source][stat]`` (source ``simulated`` / ``recorded``) as step
    histograms (density), ``stats[source][stat]`` their quantiles (see ``realism.json``)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    from ogrit_sim.traffic import STAT_NAMES, band

    rows = -(-len(STAT_NAMES) // COLUMNS)
    fig = Figure(figsize=(3.0 * COLUMNS, 2.3 * rows + 0.6), constrained_layout=True)
    axes = fig.subplots(rows, COLUMNS, squeeze=False).ravel()
    for ax, name in zip(axes, STAT_NAMES):
        b = band(name)
        pooled = [np.asarray(v[name], float) for v in samples.values() if len(v.get(name, ()))]
        pooled = [v[np.isfinite(v)] for v in pooled]
        lo, hi = _range(pooled, b)
        ax.axvspan(b.low, b.high, color="tab:green", alpha=0.12, lw=0)
        for source, vals in samples.items():
            v = np.asarray(vals.get(name, ()), float)
            v = v[np.isfinite(v)]
            if not len(v):
                continue
            st = STYLE.get(source, {"color": "tab:gray", "label": source})
            ax.hist(np.clip(v, lo, hi), bins=40, range=(lo, hi), density=True, histtype="step",
                    color=st["color"], label=st["label"], linewidth=1.3)
            q = stats.get(source, {}).get(name, {}).get(b.quantity)
            if q is not None:
                ax.axvline(q, color=st["color"], linestyle="--", linewidth=1.0)
        ax.set_title(f"{name} ({b.quantity} in [{b.low:g}, {b.high:g}])", fontsize=8)
        ax.set_xlabel(b.unit, fontsize=7)
        ax.tick_params(labelsize=7)
        ax.set_yticks([])
    for ax in axes[len(STAT_NAMES):]:
        ax.set_axis_off()
    handles, labels = axes[0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="lower right", fontsize=8)
    fig.suptitle(f"{scenario}: distributions (dashed: the quantile held against the shaded human band)", fontsize=10)
    return fig


def _range(pooled: list[np.ndarray], b) -> tuple[float, float]:
    """x range of a panel: the band and the 0.5-99.5 % of the samples."""
    lo, hi = b.low, b.high
    if pooled:
        allv = np.concatenate(pooled)
        if len(allv):
            lo, hi = min(lo, float(np.percentile(allv, 0.5))), max(hi, float(np.percentile(allv, 99.5)))
    return (lo, hi) if hi > lo else (lo - 1.0, hi + 1.0)


def write(out: Path, scenario: str, samples, stats) -> Path:
    """Draw and write ``out/realism_SCENARIO.png`` (atomically); returns its path."""
    path = Path(out) / f"realism_{scenario}.png"
    fig = draw(scenario, samples, stats)
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=90, format="png")
    return path


__all__ = ["draw", "write"]
