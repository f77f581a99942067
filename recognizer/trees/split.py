"""Split scoring of the occlusion-aware tree (:mod:`recognizer.trees.learner`): class weights and
Laplace pseudo-count (:class:`Weights`), the binary entropy [nat] and the vectorised
best-threshold search of every column at once (:func:`best_splits`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from recognizer.trees.arrays import UNDEFINED


@dataclass(frozen=True)
class Weights:
    """Class weights and the Laplace pseudo-count of one training set."""

    w_goal: float
    w_other: float
    alpha: float      # effective pseudo-count (alpha * mean sample weight)
    root_mass: float  # class-weighted mass of the training set

    @classmethod
    def from_labels(cls, y: np.ndarray, sw: np.ndarray, alpha: float) -> "Weights":
        a = alpha * float(sw.mean())
        s, sg = float(sw.sum()), float(sw[y].sum())
        wg, wo = (s + 2 * a) / (sg + a), (s + 2 * a) / (s - sg + a)
        return cls(wg, wo, a, wg * sg + wo * (s - sg))

    def likelihood(self, g, o):
        """L_n from the sample-weighted goal / other counts (arrays broadcast)."""
        pg = self.w_goal * (np.asarray(g) + self.alpha)
        return pg / (pg + self.w_other * (np.asarray(o) + self.alpha))

    def cost(self, g, o):
        """Leaf cost q_n = m_n H(L_n) / m_root (without the lambda term)."""
        p = self.likelihood(g, o)
        mass = self.w_goal * np.asarray(g) + self.w_other * np.asarray(o)
        return mass * entropy(p) / self.root_mass


def entropy(p):
    """Binary entropy [nat] of a probability (array)."""
    p = np.clip(np.asarray(p, dtype=float), 1e-300, 1.0)
    q = np.clip(1.0 - p, 1e-300, 1.0)
    return -(p * np.log(p) + q * np.log(q))


def best_splits(V: np.ndarray, g: np.ndarray, o: np.ndarray, weights: Weights,
                min_samples_leaf: int) -> tuple[np.ndarray, np.ndarray]:
    """Best threshold of every column of V (m, k) at once.

    g, o (m,) are the rows' sample weights of the goal / other class. Each column is
    sorted once; cumulative sums give the class counts left of every candidate
    threshold. Returns (impurity decrease (k,), threshold (k,)); -inf / UNDEFINED for
    a column without a valid split (both children >= min_samples_leaf rows).
    """
    m, k = V.shape
    lo, hi = min_samples_leaf - 1, m - min_samples_leaf  # split after sorted row i, lo <= i < hi
    if hi <= lo or k == 0:
        return np.full(k, -np.inf), np.full(k, UNDEFINED)
    order = np.argsort(V, axis=0)  # ties are never split, so their order does not matter
    v = np.take_along_axis(V, order, axis=0)
    distinct = v[lo:hi] < v[lo + 1:hi + 1]
    G, O = float(g.sum()), float(o.sum())
    cg = np.cumsum(g[order], axis=0)[lo:hi][distinct]
    co = np.cumsum(o[order], axis=0)[lo:hi][distinct]
    gain = np.full(distinct.shape, -np.inf)
    gain[distinct] = (weights.cost(G, O) - weights.cost(cg, co)
                      - weights.cost(np.maximum(G - cg, 0.0), np.maximum(O - co, 0.0)))
    best = np.argmax(gain, axis=0)
    cols = np.arange(k)
    score = gain[best, cols]
    a, b = v[lo + best, cols], v[lo + best + 1, cols]
    thr = a + (b - a) / 2.0
    thr = np.where(thr >= b, a, thr)  # adjacent floats: keep a <= thr < b
    return score, np.where(np.isfinite(score), thr, UNDEFINED)
