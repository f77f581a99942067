"""The search gives the same trials whatever order an executor finishes a batch in: the only thing the
local pool, Ray or a cluster change (on Ray: ``tests/experiments/test_executors.py``; ``calibrate
--executor ray`` against the local pool, by hand: the same trial files apart from their ``seconds``)."""

from __future__ import annotations

import json

import pytest
from search_runs import FinishingOrder, run_search

pytest.importorskip("optuna")


@pytest.mark.parametrize("sampler", ["cmaes", "tpe"])
def test_the_trials_do_not_depend_on_the_order_a_batch_finishes_in(tmp_path, sampler):
    if sampler == "cmaes":
        pytest.importorskip("cmaes")
    ahead, files_ahead, order_ahead = run_search(tmp_path / "in-order", FinishingOrder(3), sampler)
    behind, files_behind, order_behind = run_search(tmp_path / "reversed", FinishingOrder(3, reverse=True), sampler)
    assert order_ahead != order_behind  # the executors did finish in other orders
    assert [(t.number, t.params, t.value) for t in ahead] == [(t.number, t.params, t.value) for t in behind]
    assert files_ahead == files_behind and len(files_ahead) == 21
    # 21 trials of 3 a batch reach the third CMA-ES generation (8 parameters: 10 a generation), and the search moves
    assert len({json.dumps(t.params, sort_keys=True) for t in ahead}) == 21
    assert min(t.value for t in ahead[10:]) < ahead[0].value
