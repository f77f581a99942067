"""``ogrit-sim realism``: how humanly the simulated traffic drives, held against human reference bands
and, with ``--recordings``, against the user's own drone recordings of the same place.

* :mod:`~experiments.realism.runner`: the command (registered as ``realism``), ``realism.json``.
* :mod:`~experiments.realism.recorded`: finding and reading a scenario's recordings in a folder.
* :mod:`~experiments.realism.figure`: the distributions, simulated beside recorded, one figure a scenario.

The statistics themselves are :mod:`ogrit_sim.traffic.realism` (reused by calibration).
"""

from __future__ import annotations

from experiments.realism.recorded import NoRecordingsError, recordings

__all__ = ["NoRecordingsError", "recordings"]
