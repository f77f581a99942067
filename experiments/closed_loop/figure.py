"""The closed loop's figure: safety against efficiency, one panel per case.

Per (scenario, case, agents) a panel: each policy at each occlusion level is a point at its mean
time to clear [s] (x, with its 95 % interval) and its unsafe rate (y, Wilson 95 % interval), colour
by policy, marker by level, over all episodes (``conflict == "all"``). Written as
``OUT/closed_loop_SCENARIO_CASE_AGENTS.png`` (atomically), one file per panel, and all panels side by
side as ``OUT/closed_loop.png`` (the docs' figure).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

MARKERS = {"none": "o", "buildings": "^", "full": "s"}


def draw_case(ax, rows: list[dict[str, Any]], title: str, policies: list[str] | None = None,
              legend: bool = True) -> None:
    """Draw the rows of one (scenario, case, agents) on ``ax``; ``policies`` fixes the colour order
    (default: as they come), ``legend`` puts a legend of policy and level on the panel."""
    policies = policies or list(dict.fromkeys(r["policy"] for r in rows))
    for r in rows:
        if r["time_to_clear_s"] is None or r["unsafe_rate"] is None:
            continue
        k = policies.index(r["policy"])
        x, y = r["time_to_clear_s"], r["unsafe_rate"]
        xerr = None if r.get("time_to_clear_ci_s") is None else [[max(x - r["time_to_clear_ci_s"][0], 0.0)],
                                                              [max(r["time_to_clear_ci_s"][1] - x, 0.0)]]
        yerr = None if r.get("unsafe_ci") is None else [[max(y - r["unsafe_ci"][0], 0.0)],
                                                    [max(r["unsafe_ci"][1] - y, 0.0)]]
        ax.errorbar(x, y, xerr=xerr, yerr=yerr, fmt=MARKERS.get(r["level"], "D"), color=f"C{k % 10}", capsize=2,
                    ms=5, lw=0.8, label=f"{r['policy']} ({r['level']})")
    ax.set_xlabel("time to clear the junction [s]")
    ax.set_ylabel("unsafe rate (collision, TTC/PET/DRAC)")
    ax.set_ylim(-0.02, 1.02)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    if legend:
        ax.legend(fontsize=6, ncol=2)


def legend_handles(policies: list[str], levels: list[str]) -> list:
    """Legend entries for a figure of several panels: a colour per policy, a marker per level."""
    from matplotlib.lines import Line2D

    return ([Line2D([], [], color=f"C{k % 10}", marker="o", ls="", label=p) for k, p in enumerate(policies)]
            + [Line2D([], [], color="0.3", marker=MARKERS.get(lv, "D"), ls="", label=f"level {lv}") for lv in levels])


def save_figures(doc: dict[str, Any], out: Path) -> list[Path]:
    """One PNG per (scenario, case, agents) of ``doc["rows"]`` (conflict ``all``); returns the paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from recognizer.atomic import atomic_path

    groups: dict[tuple[str, str, str], list[dict]] = {}
    for r in doc["rows"]:
        if r["conflict"] == "all":
            groups.setdefault((r["scenario"], r["case"], r["agents"]), []).append(r)
    paths = []

    def save(fig, name: str) -> None:
        path = Path(out) / name
        with atomic_path(path) as tmp:
            fig.savefig(str(tmp), format="png", dpi=110)
        paths.append(path)

    for (sc, case, agents), rows in groups.items():
        fig, ax = plt.subplots(figsize=(6.5, 4.8))
        try:
            draw_case(ax, rows, f"{sc} case {case} ({agents} agents): safety against efficiency, 95 % intervals")
            fig.tight_layout()
            save(fig, f"closed_loop_{sc}_{case}_{agents}.png")
        finally:
            plt.close(fig)
    if groups:
        n = len(groups)
        cols = min(n, 4)
        fig, axes = plt.subplots((n + cols - 1) // cols, cols, figsize=(5.0 * cols, 4.2 * ((n + cols - 1) // cols)),
                                 squeeze=False)
        policies = list(dict.fromkeys(r["policy"] for rows in groups.values() for r in rows))
        levels = list(dict.fromkeys(r["level"] for rows in groups.values() for r in rows))
        try:
            for ax, ((sc, case, agents), rows) in zip(axes.flat, groups.items()):
                name = "all cases pooled" if case == "all" else f"case {case}"
                draw_case(ax, rows, f"{sc} {name} ({agents} agents)", policies, legend=False)
            for ax in list(axes.flat)[n:]:
                ax.axis("off")
            handles = legend_handles(policies, levels)
            fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8, frameon=False)
            fig.tight_layout(rect=(0, 0.07 / ((n + cols - 1) // cols), 1, 1))
            save(fig, "closed_loop.png")
        finally:
            plt.close(fig)
    return paths


__all__ = ["draw_case", "legend_handles", "save_figures", "MARKERS"]
