"""IGP2's posterior smoothed over time (``smoothing=``): where the previous posterior lives, offline and online.

The planner is replaced by known likelihoods, so that the posteriors are a known sequence."""

from __future__ import annotations

import numpy as np
import pytest

from model_testdata import make_samples
from recognizer.baselines.igp2.temporal import average_with_prior, fold_previous
from recognizer.features import QueryContext
from recognizer.models import ModelError, load_model, make_model

# per (target, time): likelihoods of goals 0 and 1
LIK = {("t1", 1.0): (1.0, 0.2), ("t1", 2.0): (1.0, 0.5), ("t1", 3.0): (0.1, 1.0),
       ("t2", 1.0): (0.3, 1.0), ("t2", 2.0): (0.0, 1.0), ("t2", 3.0): (1.0, 1.0)}


def table(keys):
    rows, sid = [], 0
    for target, t in keys:
        for g in (0, 1):
            rows.append({"sample_id": sid, "target_id": target, "time": t, "goal_index": g, "label": g == 0})
        sid += 1
    return make_samples(rows)


def fitted(monkeypatch, smoothing):
    m = make_model("igp2", smoothing=smoothing).fit(table(LIK))

    def known(samples, context):
        lik = np.array([LIK[(str(samples["target_id"][r]), float(samples["time"][r]))][int(samples["goal_index"][r])]
                        for r in range(len(samples))])
        return lik, lik

    monkeypatch.setattr(m, "_likelihoods", known)
    return m


def expected_previous(target):
    """The rule on the target's batch posteriors (uniform prior) at t = 1, 2, 3."""
    goals, prior = ((0, "straight-on"), (1, "straight-on")), np.full(2, 0.5)
    liks = [np.array(LIK[(target, t)]) for t in (1.0, 2.0, 3.0)]
    return [p for p, _ in fold_previous([(goals, prior, lik / lik.sum(), lik > 0) for lik in liks])]


def probs(samples, p):
    """(target, time) -> the posterior over goals 0, 1."""
    out = {}
    for r in range(len(samples)):
        out.setdefault((str(samples["target_id"][r]), float(samples["time"][r])), [0.0, 0.0])[
            int(samples["goal_index"][r])] = float(p[r])
    return out


def test_offline_each_pair_is_folded_in_time_order(monkeypatch):
    m = fitted(monkeypatch, "previous")
    keys = [("t2", 3.0), ("t1", 2.0), ("t1", 3.0), ("t2", 1.0), ("t1", 1.0), ("t2", 2.0)]  # rows not in time order
    s = table(keys)
    got = probs(s, m.predict_proba(s, context=QueryContext()))
    for target in ("t1", "t2"):
        np.testing.assert_allclose([got[(target, t)] for t in (1.0, 2.0, 3.0)], expected_previous(target))
    assert got[("t2", 2.0)] == [0.0, 1.0]  # a goal without a plan gets 0, not half its previous probability
    np.testing.assert_allclose(probs(s, m.predict_proba(s, context=QueryContext()))[("t1", 3.0)], got[("t1", 3.0)])
    post = m.posterior(s, context=QueryContext())
    lik = np.array([LIK[(str(s["target_id"][r]), float(s["time"][r]))][int(s["goal_index"][r])] for r in range(len(s))])
    np.testing.assert_array_equal(post.likelihood, lik)  # the likelihood is the query's own, never smoothed
    plain = fitted(monkeypatch, None)
    np.testing.assert_allclose(probs(s, plain.predict_proba(s, context=QueryContext()))[("t1", 3.0)],
                               np.array(LIK[("t1", 3.0)]) / sum(LIK[("t1", 3.0)]))


def test_online_the_memory_carries_the_previous_posterior_between_calls(monkeypatch):
    m = fitted(monkeypatch, "previous")
    ctx = QueryContext(memory={})
    seen = {}
    for t in (1.0, 2.0, 3.0):  # one call per frame, as the Recognizer makes them
        s = table([("t1", t), ("t2", t)])
        seen.update(probs(s, m.predict_proba(s, context=ctx)))
    for target in ("t1", "t2"):
        np.testing.assert_allclose([seen[(target, t)] for t in (1.0, 2.0, 3.0)], expected_previous(target))
    s = table([("t1", 3.0)])  # asked again at the same frame: the same answer
    np.testing.assert_allclose(probs(s, m.predict_proba(s, context=ctx))[("t1", 3.0)], seen[("t1", 3.0)])
    s = table([("t1", 1.0)])  # time went back (a new run): starts again from the prior
    np.testing.assert_allclose(probs(s, m.predict_proba(s, context=ctx))[("t1", 1.0)], expected_previous("t1")[0])
    assert set(ctx.memory) == {("testville", "00", "ego", "t1"), ("testville", "00", "ego", "t2")}


def test_prior_rule_is_per_query(monkeypatch):
    m = fitted(monkeypatch, "prior")
    s = table(list(LIK))
    got = probs(s, m.predict_proba(s, context=QueryContext(memory={})))
    for key, lik in LIK.items():
        np.testing.assert_allclose(got[key], average_with_prior(np.full(2, 0.5), np.array(lik))[0])
    assert m.sequential is False and fitted(monkeypatch, "previous").sequential is True


def test_smoothing_is_a_saved_parameter(tmp_path):
    m = make_model("igp2", smoothing="previous").fit(table(LIK))
    assert load_model(m.save(tmp_path / "igp2.json")).smoothing == "previous"
    assert make_model("igp2").smoothing is None
    with pytest.raises(ModelError, match="smoothing must be None or one of"):
        make_model("igp2", smoothing="average").fit(table(LIK))


def test_the_model_offers_the_library_rules():
    import recognizer.models.igp2 as igp2_model
    from recognizer.baselines import SMOOTHINGS

    assert igp2_model.SMOOTHINGS == SMOOTHINGS
