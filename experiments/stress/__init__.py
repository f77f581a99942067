"""``experiment stress``: goal recognition under synthetic occluders, on a fixed query set.

* :mod:`~experiments.stress.runner`: the sweep (registered as ``stress``): jobs per (recording,
  perturbation) on the executor, models trained once, ``stress.json``.
* :mod:`~experiments.stress.occluders`: the perturbations, from none to heavy.
* :mod:`~experiments.stress.scoring`: the fixed query set, the remaining queries, paired differences.
* :mod:`~experiments.stress.decisions`: conflicts with the ego's route, AUROC and false-go rate.
* :mod:`~experiments.stress.figure`: the figure, tables and acceptance checks, drawn from ``stress.json`` alone.
"""

from __future__ import annotations


__all__ = []
