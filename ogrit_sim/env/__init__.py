"""The gymnasium environment, its ego policies and what an episode measures.

* :mod:`~ogrit_sim.env.environment`: :class:`GoalRecognitionEnv` (``ogrit_sim/GoalRecognition-v0``)
  and :func:`register`.
* :mod:`~ogrit_sim.env.scene`: the ego's junction, conflicts between paths, what a policy knows.
* :mod:`~ogrit_sim.env.episode`: an episode's start: the ego's route and entry, the traffic.
* :mod:`~ogrit_sim.env.policies`: when to go through the junction (``blind``, ``naive``, ``cautious``,
  ``recognizer:MODEL@T``, ``oracle_visible``, ``oracle``), one yield rule for all;
  :mod:`~ogrit_sim.env.phantoms`: the cautious policy's phantom vehicles.
* :mod:`~ogrit_sim.env.cases`: the closed-loop cases of the scenario files in SUMO (routes, timing).
* :mod:`~ogrit_sim.env.agents`: who drives the others (``reactive``, ``yielding``, ``replay``).
* :mod:`~ogrit_sim.env.replay_slots`: the ego's slots in a recording (``replay`` agents).
* :mod:`~ogrit_sim.env.safety`: SUMO's SSM device and collision checks, nuPlan's fault rule.
* :mod:`~ogrit_sim.env.measures`: an episode's record.
* :mod:`~ogrit_sim.env.render`: top-down pictures of an episode.
"""

from __future__ import annotations

from ogrit_sim.env.agents import AGENTS, AgentsError
from ogrit_sim.env.cases import MEET_WINDOW, CaseError, CasePlan, NaiveExposure, naive_exposures
from ogrit_sim.env.environment import ENV_ID, OCCLUSION_LEVELS, EnvError, GoalRecognitionEnv, register
from ogrit_sim.env.policies import DEFAULT_THRESHOLD, POLICY_NAMES, Policy, PolicyError, parse_policy
from ogrit_sim.env.render import background, draw_scene
from ogrit_sim.env.replay_slots import Slot, find_slots
from ogrit_sim.env.safety import UNSAFE_DRAC, UNSAFE_PET, UNSAFE_TTC
from ogrit_sim.env import environment  # noqa: E402  (submodules)

__all__ = ["ENV_ID", "OCCLUSION_LEVELS", "GoalRecognitionEnv", "EnvError", "register", "parse_policy", "Policy",
           "PolicyError", "POLICY_NAMES", "DEFAULT_THRESHOLD", "background", "draw_scene", "environment", "AGENTS",
           "AgentsError", "CaseError", "CasePlan", "MEET_WINDOW", "UNSAFE_TTC", "UNSAFE_PET", "UNSAFE_DRAC", "Slot",
           "find_slots", "NaiveExposure", "naive_exposures"]
