"""Recorded trajectories driven through SUMO (see :mod:`ogrit_sim.replay.replayer`).

>>> from ogrit_sim.replay import replay
>>> sc = load_scenario("heckstrasse")                                       # doctest: +SKIP
>>> report = replay(sc, read_recording("data/30_tracks.csv", sc))           # doctest: +SKIP
>>> print(report.format())                                                  # doctest: +SKIP
"""

from __future__ import annotations

from ogrit_sim.replay.replayer import VRU_CLASSES, EgoSpec, Replayer, ReplayError, replay
from ogrit_sim.replay.report import ReplayReport
from ogrit_sim.replay.routes import track_route

__all__ = ["replay", "Replayer", "ReplayReport", "ReplayError", "EgoSpec", "VRU_CLASSES", "track_route"]
