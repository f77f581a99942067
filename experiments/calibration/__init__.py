"""``ogrit-sim calibrate``: fit a scenario's simulated drivers to a user's own recordings of the place.

* :mod:`~experiments.calibration.runner`: the command (registered as ``calibrate``), the overlay it writes.
* :mod:`~experiments.calibration.counts`: what is counted from the tracks (arrival rates, turning shares,
  class mix, car sizes).
* :mod:`~experiments.calibration.objective`: the fitted parameters, one trial, the distance of the distributions.
* :mod:`~experiments.calibration.moments`: one statistic per parameter and its sampling error (the default
  objective, ``--objective moments``).
* :mod:`~experiments.calibration.metamodel`: the moments' fit, a sequential linear metamodel over the executor.
* :mod:`~experiments.calibration.search`: Optuna's CMA-ES or TPE for ``--objective distributions``; the
  resumable trial files both fits share.
* :mod:`~experiments.calibration.check`: the answer against the scenario's own drivers on a longer run with
  another seed (``--check-duration``): does it do better there, and does it jam.

Optuna is the ``calibrate`` extra (``pip install 'ogrit-sim[calibrate]'``), needed by ``--objective
distributions`` only.
"""

from __future__ import annotations

__all__ = []
