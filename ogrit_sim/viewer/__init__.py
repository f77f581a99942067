"""The episode viewer: one self-contained HTML page to scrub through what an ego saw and inferred.

* :mod:`~ogrit_sim.viewer.trace`: :class:`Trace`, what a view holds (frames, each ego's view,
  each model's posteriors, a closed-loop episode's decisions and SSM encounters), quantised.
* :mod:`~ogrit_sim.viewer.feed`: :func:`recognize`, a Frame stream through the online recognizer
  into a trace; :func:`check_egos`.
* :mod:`~ogrit_sim.viewer.sources`: the frames of a window of a recording or of a simulation,
  checked before anything runs (a replay: :mod:`ogrit_sim.commands.view`).
* :mod:`~ogrit_sim.viewer.episode`: a closed-loop episode (the environment and its policy) into a trace.
* :mod:`~ogrit_sim.viewer.geometry`: the map (lanes, junction areas, buildings, goals).
* :mod:`~ogrit_sim.viewer.page`: packing, compressing and embedding it all in the page template
  (``static/viewer.html``, ``viewer.js``, ``viewer.css``: Canvas 2D, no libraries).
"""

from __future__ import annotations

from ogrit_sim.viewer.errors import ViewerError
from ogrit_sim.viewer.feed import check_egos, load_models, recognize
from ogrit_sim.viewer.geometry import map_arrays, map_origin
from ogrit_sim.viewer.page import FORMAT, document, pack, render, unpack, write_view
from ogrit_sim.viewer.episode import decision_reason, episode_source, episode_title, record_episode
from ogrit_sim.viewer.sources import (DEFAULT_DURATION, MAX_DURATION, SIMULATION_WARMUP, check_window, read,
                                      recorded_frames, recording_window, simulated_frames)
from ogrit_sim.viewer.trace import CLASSES, Trace

__all__ = ["ViewerError", "check_egos", "load_models", "recognize", "map_arrays", "map_origin", "FORMAT", "document", "pack",
           "render", "unpack", "write_view", "CLASSES", "Trace", "DEFAULT_DURATION", "MAX_DURATION", "SIMULATION_WARMUP", "check_window",
           "read", "recorded_frames", "recording_window", "simulated_frames", "decision_reason", "episode_source",
           "episode_title", "record_episode"]
