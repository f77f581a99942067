"""``ogrit-sim calibrate``: fit a scenario's simulated drivers to a user's own recordings of the place.

* :mod:`~experiments.calibration.runner`: the command (registered as ``calibrate``), the overlay it writes.
* :mod:`~experiments.calibration.counts`: what is counted from the tracks (arrival rates, turning shares,
  class mix, car sizes).
* :mod:`~experiments.calibration.objective`: the searched parameters and the distance of the distributions.
* :mod:`~experiments.calibration.search`: Optuna's TPE over the executor, resumable trial files.

Optuna is the ``calibrate`` extra: ``pip install 'ogrit-sim[calibrate]'``.
"""

from __future__ import annotations

__all__ = []
