"""Calibration searches without SUMO (tests of the search's independence of the executor).

``quadratic_trial`` stands in for a SUMO trial; Ray workers cannot import this file: register it with
``ray.cloudpickle.register_pickle_by_value(search_runs)`` first.
"""

from __future__ import annotations

import json
import time
from pathlib import Path


def quadratic_trial(spec):
    """A cheap, deterministic stand-in for a SUMO trial: the distance of the parameters from a known point,
    with a wall time that differs from run to run (as a trial's ``seconds`` does)."""
    t0 = time.perf_counter()
    value = sum((v - 0.4 * (i + 1)) ** 2 for i, v in enumerate(spec["params"].values()))
    return {"number": spec["number"], "params": dict(spec["params"]), "value": value,
            "seconds": time.perf_counter() - t0}


class FinishingOrder:
    """An executor of ``workers`` that runs a batch inline and yields it in order, or in reverse (the last
    task of a batch finishing first)."""

    kind = "test"

    def __init__(self, workers: int, reverse: bool = False):
        self.workers, self.reverse = workers, reverse

    def map_unordered(self, fn, items):
        done = [(i, fn(x)) for i, x in enumerate(items)]
        yield from (reversed(done) if self.reverse else done)


def run_search(state: Path, executor, sampler: str = "cmaes", budget: int = 21, seed: int = 7):
    """(trials, their files without ``seconds``, the order they finished in) of a search with
    :func:`quadratic_trial` on ``executor``."""
    from experiments.calibration.objective import PARAMETERS
    from experiments.calibration.search import search

    setup = {"defaults": {p.name: (p.low + p.high) / 2 for p in PARAMETERS}, "trial": {"seed": 0}}
    order = []
    trials = search(setup, state, budget=budget, seed=seed, executor=executor, trial_fn=quadratic_trial,
                    on_trial=lambda t, _: order.append(t.number), parameters=PARAMETERS, sampler=sampler)
    files = {}
    for p in sorted((state / "trials").glob("*.json")):
        rec = json.loads(p.read_text())
        rec.pop("seconds")
        files[p.name] = rec
    return trials, files, order
