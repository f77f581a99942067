"""``experiment stress``: goal recognition under synthetic occluders.

* :mod:`~experiments.stress.runner`: the sweep (registered as ``stress``).
* :mod:`~experiments.stress.occluders`: the perturbations, from none to heavy.
* :mod:`~experiments.stress.figure`: the figure and table, drawn from ``stress.json`` alone.
"""

from __future__ import annotations


__all__ = []
