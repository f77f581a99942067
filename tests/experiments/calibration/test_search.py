"""The search gives the same trials whatever order an executor finishes a batch in: the only thing the
local pool, Ray or a cluster change (``calibrate --executor ray`` against the local pool, by hand: the
same trial files apart from their ``seconds``; docs/guide/scale-out.md)."""

from __future__ import annotations

import json
import time

import pytest

pytest.importorskip("optuna")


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

    def __init__(self, workers: int, reverse: bool):
        self.workers, self.reverse = workers, reverse

    def map_unordered(self, fn, items):
        done = [(i, fn(x)) for i, x in enumerate(items)]
        yield from (reversed(done) if self.reverse else done)


def _search(tmp_path, name, sampler, reverse, workers=3, budget=21):
    from experiments.calibration.objective import PARAMETERS
    from experiments.calibration.search import search

    setup = {"defaults": {p.name: (p.low + p.high) / 2 for p in PARAMETERS}, "trial": {"seed": 0}}
    state = tmp_path / name
    order = []
    trials = search(setup, state, budget=budget, seed=7, executor=FinishingOrder(workers, reverse),
                    trial_fn=quadratic_trial, on_trial=lambda t, _: order.append(t.number), parameters=PARAMETERS,
                    sampler=sampler)
    files = {}
    for p in sorted((state / "trials").glob("*.json")):
        rec = json.loads(p.read_text())
        rec.pop("seconds")
        files[p.name] = rec
    return trials, files, order


@pytest.mark.parametrize("sampler", ["cmaes", "tpe"])
def test_the_trials_do_not_depend_on_the_order_a_batch_finishes_in(tmp_path, sampler):
    if sampler == "cmaes":
        pytest.importorskip("cmaes")
    ahead, files_ahead, order_ahead = _search(tmp_path, "in-order", sampler, reverse=False)
    behind, files_behind, order_behind = _search(tmp_path, "reversed", sampler, reverse=True)
    assert order_ahead != order_behind  # the executors did finish in other orders
    assert [(t.number, t.params, t.value) for t in ahead] == [(t.number, t.params, t.value) for t in behind]
    assert files_ahead == files_behind and len(files_ahead) == 21
    # 21 trials of 3 per batch reach the third CMA-ES generation (8 parameters: 10 a generation), and the search moves
    assert len({json.dumps(t.params, sort_keys=True) for t in ahead}) == 21
    assert min(t.value for t in ahead[10:]) < ahead[0].value
