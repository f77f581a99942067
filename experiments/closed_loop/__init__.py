"""``experiment closed-loop``: policies driving an ego through occluded junctions, measured by SUMO's instruments.

* :mod:`~experiments.closed_loop.runner`: the sweep (registered as ``closed-loop``) and its flags.
* :mod:`~experiments.closed_loop.jobs`: one episode as an independent, cached job.
* :mod:`~experiments.closed_loop.models`: the recognizer models of ``recognizer:MODEL@T`` policies.
* :mod:`~experiments.closed_loop.replay`: the project's recordings and the ego's slots (``--agents replay``).
* :mod:`~experiments.closed_loop.stats`: rows, McNemar and paired-bootstrap tests.
* :mod:`~experiments.closed_loop.report`: ``closed_loop.json``, the table and the acceptance checks.
* :mod:`~experiments.closed_loop.figure`: safety against efficiency, one figure per case and all side by side
  (``closed_loop.png``, one legend).
"""

from __future__ import annotations

from experiments.closed_loop.jobs import FORMAT, EpisodeJob, Settings, episode_env, file_sha, run_episode
from experiments.closed_loop.models import ClosedLoopError, quick_model_path
from experiments.closed_loop.replay import slot_for
from experiments.closed_loop.runner import DEFAULT_POLICIES, run_closed_loop

__all__ = ["ClosedLoopError", "DEFAULT_POLICIES", "run_closed_loop", "EpisodeJob", "Settings", "FORMAT", "episode_env",
           "file_sha", "run_episode", "quick_model_path", "slot_for"]
