"""Drawing the road map with matplotlib: lane polygons (from centreline + width),
junction-internal lanes lighter, buildings grey with a yellow hatch (as the paper's
Fig. 3), scenario goals as red dots labelled with their index and goal types, and
optionally generated goals.

>>> from recognizer.map.road_map import RoadMap
>>> from recognizer.plotting import save_map
>>> save_map(RoadMap.from_scenario(sc), "/tmp/heck.png", scenario=sc)  # doctest: +SKIP
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Sequence

import numpy as np

from recognizer.atomic import atomic_path
from recognizer.map import RoadMap

NORMAL_COLOUR = "0.35"
INTERNAL_COLOUR = "0.7"
NON_DRIVING_COLOUR = "0.85"
BUILDING_FACE = "0.55"
BUILDING_HATCH = "gold"


def lane_polygons(road_map: RoadMap, lane_ids: Sequence[str]) -> list[np.ndarray]:
    """Outline (k, 2) [m] of each lane: its centreline buffered by half its width, flat ends."""
    import shapely

    shapes = [road_map.lane(i).shape for i in lane_ids]
    lines = shapely.linestrings(np.concatenate(shapes), indices=np.repeat(np.arange(len(shapes)),
                                                                          [len(s) for s in shapes]))
    widths = np.array([road_map.lane(i).width for i in lane_ids]) / 2
    polys = shapely.buffer(lines, widths, cap_style="flat", join_style="round")
    out = []
    for p in polys:
        for part in getattr(p, "geoms", [p]):
            if not part.is_empty:
                out.append(np.asarray(part.exterior.coords))
    return out


GOAL_MARKER = dict(marker="*", color="purple", markersize=10)
"""How :func:`draw_map` marks a scenario goal with ``compact_goals`` (distinct from any vehicle's colour)."""


def draw_map(road_map: RoadMap, ax=None, *, scenario=None, goals=None, centre_lines: bool = True,
             compact_goals: bool = False):
    """Draw ``road_map`` on ``ax`` (a new figure when None); returns the axes.

    ``scenario``: a :class:`~recognizer.scenario.Scenario` whose buildings and goals are drawn;
    ``goals``: generated :class:`~recognizer.goals.generation.Goal` objects drawn as blue crosses;
    ``compact_goals``: scenario goals as :data:`GOAL_MARKER` labelled ``goal N`` only (for pictures
    with vehicles on them), instead of red dots labelled with their index and goal types.
    """
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection, PolyCollection
    from matplotlib.patches import Polygon

    if scenario is not None and not hasattr(scenario, "buildings"):
        raise TypeError(f"draw_map takes a Scenario, got {type(scenario).__name__} {scenario!r}")
    if ax is None:
        _, ax = plt.subplots(figsize=(10, 10))
    groups = {
        NON_DRIVING_COLOUR: [i for i in road_map.lane_ids if not road_map.lane(i).allows_cars],
        NORMAL_COLOUR: [i for i in road_map.lane_ids
                        if road_map.lane(i).allows_cars and not road_map.lane(i).is_internal],
        INTERNAL_COLOUR: [i for i in road_map.lane_ids
                          if road_map.lane(i).allows_cars and road_map.lane(i).is_internal],
    }
    for z, (colour, ids) in enumerate(groups.items()):
        if ids:
            ax.add_collection(PolyCollection(lane_polygons(road_map, ids), facecolors=colour,
                                             edgecolors="none", alpha=0.9, zorder=1 + z * 0.1))
    if centre_lines:
        normal = [road_map.lane(i).shape for i in groups[NORMAL_COLOUR]]
        ax.add_collection(LineCollection(normal, colors="white", linewidths=0.5, linestyles="--", zorder=2))
    if scenario is not None:
        for poly in scenario.buildings:
            ax.add_patch(Polygon(poly, closed=True, facecolor=BUILDING_FACE, edgecolor=BUILDING_HATCH,
                                 hatch="//", linewidth=0.8, zorder=3))
        for i, g in enumerate(scenario.goals):
            if compact_goals:
                ax.plot(g.x, g.y, linestyle="none", zorder=5, **GOAL_MARKER)
                ax.annotate(f"goal {i}", (g.x, g.y), xytext=(6, -10), textcoords="offset points",
                            color=GOAL_MARKER["color"], fontsize=7, zorder=6,
                            bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8))
                continue
            ax.plot(g.x, g.y, "o", color="red", markersize=7, zorder=5)
            ax.annotate(f"{i}: {', '.join(g.types)}", (g.x, g.y), xytext=(5, 5), textcoords="offset points",
                        color="darkred", fontsize=8, zorder=6,
                        bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="none", alpha=0.7))
    for g in goals or ():
        ax.plot(g.x, g.y, "x", color="blue", markersize=8, zorder=5)
        ax.annotate(g.type, (g.x, g.y), xytext=(5, -10), textcoords="offset points", color="blue", fontsize=7)
    x0, y0, x1, y1 = road_map.bounds
    pad = 5.0
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(y0 - pad, y1 + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if scenario is not None:
        ax.set_title(scenario.name)
    return ax


def save_map(road_map: RoadMap, out: str | os.PathLike, *, scenario=None, goals=None, dpi: int = 150) -> Path:
    """Draw the map and write it to ``out`` (PNG) atomically; returns the path."""
    import matplotlib.pyplot as plt

    out = Path(out)
    if out.parent and not out.parent.exists():
        raise FileNotFoundError(f"{out.parent}: output folder does not exist")
    ax = draw_map(road_map, scenario=scenario, goals=goals)
    fig = ax.figure
    try:
        with atomic_path(out) as tmp:
            fig.savefig(str(tmp), format=out.suffix.lstrip(".") or "png", dpi=dpi, bbox_inches="tight")
    finally:
        plt.close(fig)
    return out
