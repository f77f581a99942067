"""IGP2 as a registered model: offline query contexts in, posteriors out (real SUMO traffic)."""

import numpy as np
import pytest

from recognizer.models import ModelError, load_model, make_model


@pytest.fixture(scope="module")
def heck_queries():
    from experiments.data.contexts import extract_with_context
    from ogrit_sim.bridge.simulation import Simulation
    from recognizer.scenario import load_scenario

    sc = load_scenario("heckstrasse")
    with Simulation(sc, seed=2, demand=60.0, rate=700.0) as sim:
        frames = list(sim.frames(40.0))
    samples, ctx = extract_with_context(sc, frames, "r")
    keep = np.isin(samples["sample_id"], np.unique(samples["sample_id"])[:40])  # a few queries are enough
    return samples.select(keep), ctx


@pytest.mark.sumo
def test_igp2_posteriors_from_query_contexts(heck_queries, tmp_path):
    samples, ctx = heck_queries
    m = make_model("igp2").fit(samples)
    with pytest.raises(ModelError, match="needs a QueryContext"):
        m.predict_proba(samples)
    p = m.predict_proba(samples, context=ctx)
    assert np.all(np.isfinite(p)) and np.all((p >= 0) & (p <= 1))
    np.testing.assert_allclose(np.bincount(samples["sample_id"] - samples["sample_id"].min(), weights=p)[
        np.unique(samples["sample_id"] - samples["sample_id"].min())], 1.0)
    # better than uniform on the true goal, on average (vehicles drive towards their goals)
    sizes = np.bincount(samples["sample_id"] - samples["sample_id"].min())[samples["sample_id"] - samples["sample_id"].min()]
    assert p[samples["label"]].mean() > (1.0 / sizes[samples["label"]]).mean()
    assert set(m.last_timing_ms) >= {"planning", "smoothing", "likelihood"}
    text = m.explain(samples, int(np.flatnonzero(samples["label"])[0]), context=ctx)
    assert "Cost of the optimal plan" in text and "differ most" in text
    back = load_model(m.save(tmp_path / "igp2.json"))
    np.testing.assert_array_equal(back.predict_proba(samples, context=ctx), p)  # deterministic
