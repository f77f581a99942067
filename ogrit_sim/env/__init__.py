"""The gymnasium environment and its ego policies.

* :mod:`~ogrit_sim.env.environment`: :class:`GoalRecognitionEnv` (``ogrit_sim/GoalRecognition-v0``)
  and :func:`register`.
* :mod:`~ogrit_sim.env.scene`: the ego's junction and what a policy knows about it.
* :mod:`~ogrit_sim.env.policies`: when to go through the junction (``naive``, ``cautious``,
  ``recognizer:MODEL@T``, ``oracle``, ...).
* :mod:`~ogrit_sim.env.safety`: collisions and time to collision in one frame.
* :mod:`~ogrit_sim.env.render`: top-down pictures of an episode.
"""

from __future__ import annotations

from ogrit_sim.env.environment import ENV_ID, OCCLUSION_LEVELS, GoalRecognitionEnv, register
from ogrit_sim.env.policies import parse_policy, PolicyError
from ogrit_sim.env.render import background, draw_scene
from ogrit_sim.env import environment  # noqa: E402  (submodules)

__all__ = ["ENV_ID", "OCCLUSION_LEVELS", "GoalRecognitionEnv", "register", "parse_policy", "PolicyError", "background",
           "draw_scene", "environment"]
