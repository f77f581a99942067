"""Top-down pictures of :class:`ogrit_sim.env.environment.GoalRecognitionEnv`: the environment's
``rgb_array`` render and the frames of ``ogrit-sim render-episode``.

Lanes and buildings (:func:`recognizer.plotting.draw_map`), the ego's occluded region
shaded grey, the ego orange, visible vehicles blue, hidden ones red, parked cars grey, with a
legend under the map, scenario goals as purple stars (``goal N``); with a model each visible target is labelled with its most likely goal
(type and scenario goal index) and its probability. The view is the road map's bounding box;
the picture is ``FIGSIZE * DPI`` pixels.
"""

from __future__ import annotations

import numpy as np

FIGSIZE = (6.0, 6.6)  # [inch] the map and, under it, the legend
DPI = 80  # picture: 480 x 528 pixels
EGO, VISIBLE, HIDDEN, PARKED = "orange", "tab:blue", "red", "0.45"
"""Vehicle colours: the ego, the vehicles it sees, those it cannot see, parked cars."""
OCCLUDED = dict(color="0.2", alpha=0.35)
"""The ego's occluded area."""
LABEL_SIZE = 7  # [pt] goal labels


def background(env):
    """A figure with the map drawn once per environment (cached), and its axes limits."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from recognizer.plotting import draw_map

    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    from recognizer.plotting import GOAL_MARKER

    fig, ax = plt.subplots(figsize=FIGSIZE, dpi=DPI)
    fig.subplots_adjust(left=0.08, right=0.98, top=0.95, bottom=0.14)
    draw_map(env.road_map, ax, scenario=env.scenario, centre_lines=False, compact_goals=True)
    ax.set_xlabel("")
    ax.set_ylabel("")
    ax.tick_params(labelsize=6)
    handles = [Patch(color=EGO, label="ego"), Patch(color=VISIBLE, label="visible"),
               Patch(color=HIDDEN, label="hidden"), Patch(color=PARKED, label="parked"),
               Patch(**OCCLUDED, label="occluded area"),
               Line2D([], [], linestyle="none", label="scenario goal", **GOAL_MARKER)]
    fig.legend(handles=handles, loc="lower center", ncol=6, fontsize=7, frameon=False, handlelength=1.2,
               columnspacing=1.0)
    return fig, ax


def best_goal_labels(posteriors: dict) -> dict[str, str]:
    """``{target: "type (goal N) p"}`` for the most likely goal of each target (N: the scenario goal).

    >>> from recognizer.goals.generation import Goal
    >>> g0, g1 = Goal(0, 0, "straight-on", ("a",), 0), Goal(1, 1, "exit-left", ("b",), 2)
    >>> best_goal_labels({"7": [(g0, 0.25), (g1, 0.75)]})
    {'7': 'exit-left (goal 2) 0.75'}
    """
    out = {}
    for vid, gp in posteriors.items():
        if gp:
            g, p = max(gp, key=lambda x: x[1])
            idx = "" if g.scenario_goal is None else f" (goal {g.scenario_goal})"
            out[vid] = f"{g.type}{idx} {p:.2f}"
    return out


def draw_scene(env, ax) -> None:
    """Draw the environment's current frame on ``ax`` (whose map is already drawn)."""
    import shapely

    f = env._frame
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    if env._occlusion is not None and "ego" in set(f.ids):
        occ = env._occlusion.as_geometry((x0, y0, x1, y1))
        for poly in getattr(occ, "geoms", [occ]):
            if isinstance(poly, shapely.Polygon) and not poly.is_empty:
                ax.fill(*poly.exterior.xy, **OCCLUDED, lw=0, zorder=7)
        hidden = env._occlusion.hidden
    else:
        hidden = np.zeros(len(f), bool)
    labels = best_goal_labels(env._posteriors)
    for k, box in enumerate(f.corners()):
        vid = str(f.ids[k])
        colour = EGO if vid == "ego" else (HIDDEN if hidden[k] else (PARKED if f.cls[k] == "parked" else VISIBLE))
        ax.fill(box[:, 0], box[:, 1], color=colour, lw=0, zorder=8)
        if vid in labels:
            ax.annotate(labels[vid], (f.x[k], f.y[k]), xytext=(5, 5), textcoords="offset points",
                        fontsize=LABEL_SIZE, zorder=9, arrowprops=dict(arrowstyle="-", lw=0.6, color="0.3"),
                        bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="0.6", lw=0.4, alpha=0.9))
    ax.set_title(f"{env.scenario.name}  t = {f.time:.1f} s  (occlusion: {env.occlusion})", fontsize=8)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)


def render_rgb(env) -> np.ndarray:
    """The picture (H, W, 3) uint8 of the environment's current frame."""
    import matplotlib.pyplot as plt

    fig, ax = background(env)
    try:
        draw_scene(env, ax)
        fig.canvas.draw()
        return np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
    finally:
        plt.close(fig)
