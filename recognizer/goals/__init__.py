"""Goal generation and matching.

* :mod:`~recognizer.goals.generation`: :func:`generate_goals` searches the lane graph from a
  vehicle's lane(s) to the next junction exits, roundabout exits and dead ends and types each
  :class:`Goal` (straight-on, cross-road, exit/enter-left/right, exit-roundabout, u-turn).
* :mod:`~recognizer.goals.matching`: placing a generated goal on the scenario's goal list.
"""

from __future__ import annotations

from recognizer.goals.generation import DEFAULT_MAX_DEPTH, MERGE_RADIUS, generate_goals, Goal, start_lanes_many
from recognizer.goals.matching import match_scenario_goal, place_on_scenario_goal

__all__ = ["DEFAULT_MAX_DEPTH", "MERGE_RADIUS", "generate_goals", "Goal", "start_lanes_many", "match_scenario_goal",
           "place_on_scenario_goal"]
