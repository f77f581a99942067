"""Synthetic inputs for tests and benchmarks (nothing here is used by the recognizer itself).

* :mod:`~recognizer.synthetic.samples`: a seeded samples table with a learnable signal, and a model trained on it.
* :mod:`~recognizer.synthetic.traffic`: vehicles on random lane routes of a map, as Frames.
"""

from __future__ import annotations

from recognizer.synthetic.samples import synthetic_model, synthetic_samples
from recognizer.synthetic.traffic import RouteTraffic

__all__ = ["synthetic_model", "synthetic_samples", "RouteTraffic"]
