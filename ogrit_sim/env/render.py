"""Top-down pictures of :class:`ogrit_sim.env.environment.GoalRecognitionEnv`: the environment's
``rgb_array`` render and the frames of ``ogrit-sim render-episode``.

Lanes and buildings (:func:`recognizer.plotting.draw_map`), the ego's occluded region
shaded grey, the ego orange, visible vehicles blue, hidden ones red; with a model each
visible target is labelled with its most likely goal (type and scenario goal index) and
its probability. The view is the road map's bounding box; the picture is
``FIGSIZE * DPI`` pixels.
"""

from __future__ import annotations

import numpy as np

FIGSIZE = (6.0, 6.0)  # [inch]
DPI = 80  # picture: 480 x 480 pixels


def background(env):
    """A figure with the map drawn once per environment (cached), and its axes limits."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from recognizer.plotting import draw_map

    fig, ax = plt.subplots(figsize=FIGSIZE, dpi=DPI)
    draw_map(env.road_map, ax, scenario=env.scenario, centre_lines=False)
    ax.set_xlabel("")
    ax.set_ylabel("")
    ax.tick_params(labelsize=6)
    return fig, ax


def best_goal_labels(posteriors: dict) -> dict[str, str]:
    """``{target: "type #goal p"}`` for the most likely goal of each target.

    >>> from recognizer.goals.generation import Goal
    >>> g0, g1 = Goal(0, 0, "straight-on", ("a",), 0), Goal(1, 1, "exit-left", ("b",), 2)
    >>> best_goal_labels({"7": [(g0, 0.25), (g1, 0.75)]})
    {'7': 'exit-left #2 0.75'}
    """
    out = {}
    for vid, gp in posteriors.items():
        if gp:
            g, p = max(gp, key=lambda x: x[1])
            idx = "" if g.scenario_goal is None else f" #{g.scenario_goal}"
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
                ax.fill(*poly.exterior.xy, color="0.2", alpha=0.35, lw=0, zorder=7)
        hidden = env._occlusion.hidden
    else:
        hidden = np.zeros(len(f), bool)
    labels = best_goal_labels(env._posteriors)
    for k, box in enumerate(f.corners()):
        vid = str(f.ids[k])
        colour = "orange" if vid == "ego" else ("red" if hidden[k] else
                                                 ("0.45" if f.cls[k] == "parked" else "tab:blue"))
        ax.fill(box[:, 0], box[:, 1], color=colour, lw=0, zorder=8)
        if vid in labels:
            ax.annotate(labels[vid], (f.x[k], f.y[k]), xytext=(4, 4), textcoords="offset points", fontsize=6,
                        zorder=9, bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8))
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
