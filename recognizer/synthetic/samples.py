"""Synthetic samples: a seeded random table with a learnable signal, for benchmarks and tests.

The true goal of each query has a small ``angle_to_goal`` [rad] (N(0, 0.2)), the other
goals a large one (N(0, 1.5)); every other feature is noise of its kind (binary, integer,
scalar). Nothing here is used by the recognizer itself.

>>> s = synthetic_samples(n_queries=10, goals_per_query=3, seed=0)
>>> len(s), int(s["label"].sum())
(30, 10)
"""

from __future__ import annotations

import numpy as np

from recognizer.samples import Samples
from recognizer.schema import ALL_FEATURES, FEATURE_KIND, GOAL_TYPES


def synthetic_samples(*, n_queries: int = 600, goals_per_query: int = 3, seed: int = 0) -> Samples:
    """A valid :class:`Samples` table of ``n_queries`` queries with ``goals_per_query`` goals each."""
    rng = np.random.default_rng(seed)
    nq, k = int(n_queries), int(goals_per_query)
    n = nq * k
    cols = {}
    for f in ALL_FEATURES:
        kind = FEATURE_KIND[f]
        cols[f] = ((rng.random(n) < 0.4).astype(float) if kind == "binary" else
                   rng.integers(0, 5, n).astype(float) if kind == "integer" else rng.normal(0, 10, n))
    label = np.tile(np.arange(k), nq) == np.repeat(rng.integers(0, k, nq), k)
    cols["angle_to_goal"] = np.where(label, rng.normal(0, 0.2, n), rng.normal(0, 1.5, n))
    cols.update(sample_id=np.repeat(np.arange(nq), k), label=label, goal_type=rng.choice(GOAL_TYPES, n),
                scenario=np.full(n, "synthetic"), recording=np.full(n, "0"), ego_id=np.full(n, "e"),
                target_id=np.full(n, "t"), time=np.zeros(n), fraction=np.zeros(n),
                goal_index=np.tile(np.arange(k), nq), goal_x=np.zeros(n), goal_y=np.zeros(n))
    return Samples(cols, source="<synthetic>")


def synthetic_model(*, n_queries: int = 600, seed: int = 0):
    """An OGRIT model fitted on :func:`synthetic_samples`."""
    from recognizer.models import make_model

    return make_model("ogrit").fit(synthetic_samples(n_queries=n_queries, seed=seed))
