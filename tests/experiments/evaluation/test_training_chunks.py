"""A slow model is evaluated in chunks (a progress step each) that change no posterior."""

from __future__ import annotations

import numpy as np
import pytest
from model_testdata import two_scenario_table

from experiments.evaluation.training import _predict_in_chunks
from recognizer.samples import Samples


class _History:
    """A stand-in for a model whose posterior of a query depends on the earlier queries of its (scenario,
    recording, ego, target) sequence in the same call (``sequential``), or only on the query itself."""

    def __init__(self, sequential: bool):
        self.sequential = sequential

    def predict_proba(self, samples, context=None):
        if not self.sequential:
            return 1.0 / (1.0 + np.abs(samples["angle_to_goal"]))
        key = [f"{s}|{a}|{b}|{c}" for s, a, b, c in zip(samples["scenario"], samples["recording"], samples["ego_id"],
                                                         samples["target_id"])]
        seen: dict[str, int] = {}
        out = np.empty(len(samples))
        for i, k in enumerate(key):  # rows in time order: the k-th row of a sequence gets 1 / (k + 1)
            seen[k] = seen.get(k, 0) + 1
            out[i] = 1.0 / seen[k]
        return out


@pytest.mark.parametrize("sequential", [False, True])
def test_chunks_give_what_one_call_gives(sequential):
    t = two_scenario_table(300, 0)
    cols = dict(t.columns)
    cols["target_id"] = np.repeat([f"t{i % 7}" for i in range(300)], 2).astype(object)  # 7 interleaved sequences
    t = Samples(cols)
    model = _History(sequential)
    assert np.array_equal(_predict_in_chunks("m", model, t, None, progress=False), model.predict_proba(t))
