"""Smoothing IGP2's goal posterior over a vehicle's queries: the two rules of the authors' code.

IGP2's posterior of one query is a batch posterior over the whole observed trajectory
(P(g | o) = L(o | g) P(g) / Z, :mod:`~recognizer.baselines.igp2.inverse`). The code the OGRIT
paper ran its IGP2 baseline with (the ``ogrit`` branch of IGP2) does not return it as it is:

- ``"prior"``, what that code computes: for each goal with a likelihood L > 0, the average
  of its prior and its unnormalised Bayes numerator, (P(g) + P(g) L) / 2, normalised over the
  goals; a goal with L = 0 (no plan) gets 0. Its comment: "try to smooth the probability to
  avoid sharp changing". The priors are never overwritten there (each update deep-copies the
  previous result, whose priors are the configured ones), so nothing is carried between
  queries: with L = exp(Delta) <= 1 (the resampled reward) a goal's weight lies between
  P(g) / 2 and P(g), and the posterior stays within a factor 2 of the prior;
- ``"previous"``, the vehicle's previous smoothed posterior in place of the prior (how that
  smoothing is usually read: a moving average over the vehicle's queries): P~_k = normalise((P~_{k-1} + P_k) / 2) over the goals with L > 0, carried over the
  vehicle's queries in time order, with P~_0 the prior (the authors' loop starts from a
  goal distribution that holds the priors); an exponential moving average with weight 1/2
  on the newest posterior. A goal of query k that query k-1 did not have (the generated
  goals follow the vehicle's pose) enters with its prior; goals that left are dropped and
  the rest renormalised.

Both are off by default in :class:`~recognizer.models.igp2.IGP2` (``smoothing=None``): the
OGRIT paper describes IGP2's posterior as the batch posterior, and either rule keeps a
wrong early belief for several queries (``"previous"``) or caps how sure IGP2 may be
(``"prior"``). They are offered to compare with the authors' numbers.
"""

from __future__ import annotations

from collections.abc import Hashable, Mapping, Sequence

import numpy as np

SMOOTHINGS = ("previous", "prior")


def _normalised(w: np.ndarray) -> tuple[np.ndarray, bool]:
    """``w`` / sum, or uniform (and True) when the sum is 0."""
    total = float(w.sum())
    if not total > 0:
        return np.full(len(w), 1.0 / max(len(w), 1)), True
    return w / total, False


def average_with_prior(prior: np.ndarray, likelihood: np.ndarray) -> tuple[np.ndarray, bool]:
    """The ``"prior"`` rule for one query: ``prior`` (n,) and raw ``likelihood`` L (n,) >= 0 of its
    goals -> (probabilities ∝ (P + P L) / 2 where L > 0, else 0; uniform_fallback)."""
    p = np.asarray(prior, dtype=float)
    lik = np.asarray(likelihood, dtype=float)
    return _normalised(np.where(lik > 0, 0.5 * (p + p * lik), 0.0))


def average_with_previous(previous: np.ndarray, posterior: np.ndarray,
                          alive: np.ndarray) -> tuple[np.ndarray, bool]:
    """The ``"previous"`` rule for one query: the carried distribution ``previous`` (n,), this
    query's batch ``posterior`` (n,) and ``alive`` (n,) bool (L > 0) -> (normalise((previous +
    posterior) / 2) over the alive goals; uniform_fallback)."""
    w = 0.5 * (np.asarray(previous, dtype=float) + np.asarray(posterior, dtype=float))
    return _normalised(np.where(np.asarray(alive, dtype=bool), w, 0.0))


def carried(state: Mapping[Hashable, float] | None, goals: Sequence[Hashable], prior: np.ndarray) -> np.ndarray:
    """The previous distribution over this query's ``goals`` (keys): ``state`` (goal -> probability
    after the previous query, None at the vehicle's first query) restricted to them, a goal it
    lacks taking its (normalised) ``prior``; normalised (the prior when nothing is carried)."""
    p = np.asarray(prior, dtype=float)
    p = p / p.sum() if p.sum() > 0 else np.full(len(p), 1.0 / max(len(p), 1))
    if state is None:
        return p
    q = np.array([state.get(g, pk) for g, pk in zip(goals, p)], dtype=float)
    return q / q.sum() if q.sum() > 0 else p


def fold_previous(queries: Sequence[tuple[Sequence[Hashable], np.ndarray, np.ndarray, np.ndarray]],
                  state: Mapping[Hashable, float] | None = None) -> list[tuple[np.ndarray, bool]]:
    """The ``"previous"`` rule over one vehicle's queries in time order: each query is (goal keys,
    prior (n,), batch posterior (n,), alive (n,)); ``state`` what is carried in (None: start
    from the prior). Returns each query's (probabilities, uniform_fallback)."""
    out = []
    for goals, prior, post, alive in queries:
        prob, fallback = average_with_previous(carried(state, goals, prior), post, alive)
        out.append((prob, fallback))
        state = dict(zip(goals, prob.tolist()))
    return out


__all__ = ["SMOOTHINGS", "average_with_prior", "average_with_previous", "carried", "fold_previous"]
