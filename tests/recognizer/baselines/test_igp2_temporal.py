"""The authors' rules for smoothing IGP2's posterior over time, on known sequences of posteriors."""

from __future__ import annotations

import numpy as np
import pytest

from recognizer.baselines.igp2.temporal import average_with_previous, average_with_prior, carried, fold_previous


def test_previous_rule_on_a_known_sequence():
    prior = np.array([0.5, 0.5])
    alive = np.array([True, True])
    posts = [np.array([0.9, 0.1]), np.array([0.9, 0.1]), np.array([0.1, 0.9]), np.array([0.1, 0.9])]
    out = fold_previous([(("a", "b"), prior, p, alive) for p in posts])
    # P~_0 = prior; P~_k = (P~_{k-1} + P_k) / 2
    expected = [[0.7, 0.3], [0.8, 0.2], [0.45, 0.55], [0.275, 0.725]]
    np.testing.assert_allclose([p for p, _ in out], expected)
    assert not any(fb for _, fb in out)
    # carried in from an earlier call: the same as folding the whole sequence at once
    state = dict(zip(("a", "b"), out[1][0]))
    again = fold_previous([(("a", "b"), prior, p, alive) for p in posts[2:]], state)
    np.testing.assert_allclose([p for p, _ in again], expected[2:])


def test_previous_rule_zero_likelihood_goal_gets_zero_and_goal_sets_change():
    p, fb = average_with_previous(np.array([0.6, 0.4]), np.array([0.0, 1.0]), np.array([False, True]))
    np.testing.assert_allclose(p, [0.0, 1.0])  # (0.6 + 0) / 2 dropped: the goal has no plan
    assert not fb
    p, fb = average_with_previous(np.array([0.6, 0.4]), np.zeros(2), np.array([False, False]))
    np.testing.assert_allclose(p, [0.5, 0.5])  # nothing alive: uniform, flagged
    assert fb
    # a goal that left is dropped and the rest renormalised; a new goal enters with its prior
    state = {"a": 0.6, "b": 0.3, "c": 0.1}
    np.testing.assert_allclose(carried(state, ("a", "b"), np.array([1.0, 1.0])), [2 / 3, 1 / 3])
    np.testing.assert_allclose(carried(state, ("a", "d"), np.array([1.0, 1.0])), [0.6 / 1.1, 0.5 / 1.1])
    np.testing.assert_allclose(carried(None, ("a", "b"), np.array([3.0, 1.0])), [0.75, 0.25])


def test_prior_rule_on_known_likelihoods():
    prior = np.full(4, 0.25)
    p, fb = average_with_prior(prior, np.array([1.0, 0.5, 1e-305, 0.0]))
    np.testing.assert_allclose(p, np.array([2.0, 1.5, 1.0, 0.0]) / 4.5)
    assert not fb
    # whatever the likelihoods (<= 1, the resampled reward), a goal stays within a factor 2 of its prior
    rng = np.random.default_rng(0)
    for _ in range(200):
        q, _ = average_with_prior(prior, rng.uniform(1e-300, 1.0, 4))
        assert np.all(q <= 0.4 + 1e-12)  # at most 2 / (2 + 3): L = 1 for it, L -> 0 for the others
        assert np.all(q >= prior / 2 - 1e-12)
    p, fb = average_with_prior(prior, np.zeros(4))
    assert fb and np.allclose(p, 0.25)


@pytest.mark.parametrize("rule", ["prior", "previous"])
def test_rules_return_distributions(rule):
    rng = np.random.default_rng(1)
    for _ in range(50):
        n = int(rng.integers(1, 6))
        lik = rng.uniform(0, 1, n) * (rng.uniform(size=n) > 0.2)
        prior = rng.uniform(0.1, 1, n)
        if rule == "prior":
            p, _ = average_with_prior(prior, lik)
        else:
            post = prior * lik / (prior * lik).sum() if (prior * lik).sum() > 0 else np.full(n, 1 / n)
            p, _ = average_with_previous(rng.dirichlet(np.ones(n)), post, lik > 0)
        assert np.isclose(p.sum(), 1.0) and np.all(p >= 0)
