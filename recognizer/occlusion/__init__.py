"""Occlusion from the ego's point of view: what it cannot see, and what it has seen.

* :mod:`~recognizer.occlusion.detector`: :class:`OcclusionDetector` (the paper's shadows of
  buildings and vehicles, a 100 m range; a vehicle is hidden only when its whole box is) and
  its per-ego :class:`OcclusionResult`.
* :mod:`~recognizer.occlusion.region`: the drawable occluded region (shapely), for plots.
* :mod:`~recognizer.occlusion.lane_pieces`: :class:`OccludedPieces`, the occluded pieces of
  lanes that the indicator features test; :mod:`~recognizer.occlusion.piece_ops` their operations.
* :mod:`~recognizer.occlusion.history` (:class:`History`) and
  :mod:`~recognizer.occlusion.sightings`: the visibility memory (what the ego saw, and when).
* :mod:`~recognizer.occlusion.warmup`: :func:`warm_kernels`, loading (or compiling, once per machine, and saying so) the compiled kernels once.
* :mod:`recognizer.occlusion.kernels`: the compiled (numba) kernels beside the numpy
  reference they are tested against.
"""

from __future__ import annotations

from recognizer.occlusion.detector import OcclusionDetector, OcclusionResult
from recognizer.occlusion.history import History, HistoryError, VehicleState
from recognizer.occlusion.lane_pieces import OccludedPieces
from recognizer.occlusion.piece_ops import (FRONT_LOOKAHEAD, MAX_OCCLUDED_DIST, MIN_MIDLINE_OVERLAP,
    MIN_OCCLUDED_AREA, PIECE_JOIN, may_be_relevant)
from recognizer.occlusion.sightings import ONE_SECOND, RECORD_MAX_AGE, VISIBILITY_MEMORY, Sighting, visible_at
from recognizer.occlusion.warmup import kernels_cached, warm_kernels

__all__ = ["OcclusionDetector", "OcclusionResult", "History", "HistoryError", "VehicleState", "OccludedPieces",
           "FRONT_LOOKAHEAD", "MAX_OCCLUDED_DIST", "MIN_MIDLINE_OVERLAP", "MIN_OCCLUDED_AREA", "PIECE_JOIN",
           "may_be_relevant", "ONE_SECOND", "RECORD_MAX_AGE", "VISIBILITY_MEMORY", "Sighting", "visible_at",
           "kernels_cached", "warm_kernels"]
