"""Goal-recognition metrics over a samples table and one probability per row.

A *query* is one ``sample_id`` of :class:`recognizer.samples.Samples` (one ego,
target and time); its rows are the target's goals and ``probs`` holds the model's
posterior over them. Per query:

==================  ===============================================================
true_goal_prob      probability of the row whose ``label`` is true (0 when the true
                    goal was not among the generated goals)
accuracy            1 when the true goal is the arg-max (first maximal row, as
                    ``numpy.argmax``), else 0
entropy             -sum p ln p [nats]
norm_entropy        entropy / ln(number of goals); 0 for a single goal
cross_entropy       -ln(max(true_goal_prob, 1e-12)) [nats]; *not* divided by the
                    number of goals (the authors' code divides, we keep the plain
                    cross-entropy so that it is comparable across scenarios)
==================  ===============================================================

Aggregates are the mean over queries with standard errors ``std(ddof=1)/sqrt(n)``
(``None`` when n < 2), overall and in the 11 bins ``round(fraction, 1)`` of the
fraction of trajectory completed. Everything is vectorised with ``np.bincount``.

A model's entry of ``metrics.json`` (:func:`summarize`) holds every metric and its standard error
(``NAME``, ``NAME_sem``) and ``n_samples`` (queries), and ``by_fraction``: one entry per non-empty bin,
``{"fraction", "true_goal_prob", "sem", "n"}`` (``sem``: of the true-goal probability) followed by every
other metric and its standard error (``accuracy``, ``accuracy_sem``, ``entropy``, ...).

The document of a scenario also holds ``paired``: for every two models, the mean difference of their
true-goal probabilities on the queries both scored (:func:`paired_differences`), with a standard error
that treats each target vehicle as one cluster (its queries, seen by many egos at many times, are not
independent, so the per-query standard error would be too small) and its 95 % interval.

>>> import numpy as np
>>> q = per_query(np.array([0, 0, 1, 1]), np.array([True, False, False, True]),
...               np.array([0.75, 0.25, 0.5, 0.5]), np.array([0.0, 0.0, 0.5, 0.5]))
>>> q.true_goal_prob.tolist(), q.accuracy.tolist()
([0.75, 0.5], [1.0, 0.0])
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from recognizer.samples import Samples
from recognizer.errors import OgritSimError

METRIC_NAMES = ("true_goal_prob", "accuracy", "entropy", "norm_entropy", "cross_entropy")
N_BINS = 11  # fractions 0.0, 0.1, ..., 1.0
CE_CLIP = 1e-12  # [-] probability floor of the cross entropy (log of 0)


class MetricsError(OgritSimError, ValueError):
    """Predictions do not fit the samples table (wrong length, NaN, negative, ...)."""


@dataclass(frozen=True)
class QueryMetrics:
    """Per-query metric arrays, each of shape (n_queries,), plus the query's fraction."""

    sample_id: np.ndarray
    fraction: np.ndarray
    n_goals: np.ndarray
    true_goal_prob: np.ndarray
    accuracy: np.ndarray
    entropy: np.ndarray
    norm_entropy: np.ndarray
    cross_entropy: np.ndarray

    def __len__(self) -> int:
        return len(self.sample_id)

    def metric(self, name: str) -> np.ndarray:
        if name not in METRIC_NAMES:
            raise KeyError(f"unknown metric {name!r} (known: {', '.join(METRIC_NAMES)})")
        return getattr(self, name)


def _check(n: int, probs: np.ndarray, model: str) -> np.ndarray:
    p = np.asarray(probs, dtype=float)
    if p.shape != (n,):
        raise MetricsError(f"{model}: {p.shape[0] if p.ndim else 0} probabilities for {n} sample rows")
    bad = ~np.isfinite(p) | (p < 0) | (p > 1 + 1e-9)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise MetricsError(f"{model}: probability at row {i} is {p[i]!r} (must be finite, in [0, 1])")
    return p


def per_query(sample_id: np.ndarray, label: np.ndarray, probs: np.ndarray, fraction: np.ndarray,
              *, model: str = "model") -> QueryMetrics:
    """Per-query metrics from row arrays (see the module docstring)."""
    sample_id = np.asarray(sample_id)
    label = np.asarray(label, dtype=bool)
    p = _check(len(sample_id), probs, model)
    ids, inv = np.unique(sample_id, return_inverse=True)
    g = len(ids)
    n_goals = np.bincount(inv, minlength=g)
    p_true = np.bincount(inv, weights=np.where(label, p, 0.0), minlength=g)
    plogp = np.where(p > 0, p * np.log(np.where(p > 0, p, 1.0)), 0.0)
    entropy = np.maximum(-np.bincount(inv, weights=plogp, minlength=g), 0.0)
    log_n = np.log(np.maximum(n_goals, 1))
    norm_entropy = np.where(n_goals > 1, entropy / np.where(n_goals > 1, log_n, 1.0), 0.0)
    gmax = np.full(g, -np.inf)
    np.maximum.at(gmax, inv, p)
    rows = np.arange(len(p))
    first = np.full(g, len(p))
    at_max = p == gmax[inv]
    np.minimum.at(first, inv[at_max], rows[at_max])
    accuracy = label[first].astype(float) if len(p) else np.zeros(0)
    frac = np.zeros(g)
    frac[inv] = np.asarray(fraction, dtype=float)  # rows of one query share the fraction
    return QueryMetrics(ids, frac, n_goals, p_true, accuracy, entropy, norm_entropy,
                        -np.log(np.maximum(p_true, CE_CLIP)))


def query_metrics(samples: Samples, probs: np.ndarray, *, model: str = "model") -> QueryMetrics:
    """Per-query metrics of ``probs`` (one per row of ``samples``)."""
    return per_query(samples["sample_id"], samples["label"], probs, samples["fraction"], model=model)


def _mean_sem(values: np.ndarray) -> tuple[float | None, float | None]:
    n = len(values)
    if n == 0:
        return None, None
    mean = float(values.mean())
    sem = float(values.std(ddof=1) / math.sqrt(n)) if n > 1 else None
    return mean, sem


def fraction_bins(fraction: np.ndarray) -> np.ndarray:
    """Bin index 0..10 of each fraction: ``round(fraction, 1) * 10``."""
    return np.clip(np.rint(np.round(np.asarray(fraction, dtype=float), 1) * 10), 0, N_BINS - 1).astype(int)


def by_fraction(values: np.ndarray, fraction: np.ndarray) -> list[dict]:
    """Mean, standard error and count of ``values`` in each non-empty fraction bin."""
    b = fraction_bins(fraction)
    n = np.bincount(b, minlength=N_BINS)
    s = np.bincount(b, weights=values, minlength=N_BINS)
    s2 = np.bincount(b, weights=values * values, minlength=N_BINS)
    out = []
    for k in range(N_BINS):
        if n[k] == 0:
            continue
        mean = s[k] / n[k]
        sem = None
        if n[k] > 1:
            var = max(s2[k] - n[k] * mean * mean, 0.0) / (n[k] - 1)
            sem = math.sqrt(var / n[k])
        out.append({"fraction": round(k / 10, 1), "true_goal_prob": float(mean), "sem": sem, "n": int(n[k])})
    return out


def by_fraction_all(q: QueryMetrics) -> list[dict]:
    """Every metric per fraction bin: :func:`by_fraction` of the true-goal probability, each bin extended
    with the other metrics' means and standard errors (``NAME``, ``NAME_sem``)."""
    bins = by_fraction(q.true_goal_prob, q.fraction)
    for name in METRIC_NAMES[1:]:
        for b, other in zip(bins, by_fraction(q.metric(name), q.fraction)):
            b[name], b[f"{name}_sem"] = other["true_goal_prob"], other["sem"]
    return bins


def summarize(q: QueryMetrics) -> dict:
    """Named aggregate metrics of one model (the ``metrics.json`` model entry, see the module docstring)."""
    out: dict = {}
    for name in METRIC_NAMES:
        mean, sem = _mean_sem(q.metric(name))
        out[name] = mean
        out[f"{name}_sem"] = sem
    out["n_samples"] = len(q)
    out["by_fraction"] = by_fraction_all(q)
    return out


def evaluate(samples: Samples, probs: np.ndarray, *, model: str = "model") -> dict:
    """``summarize(query_metrics(samples, probs))``."""
    return summarize(query_metrics(samples, probs, model=model))


Z95 = 1.959964  # two-sided 95 % quantile of the normal distribution


def clustered_mean_se(values: np.ndarray, cluster: np.ndarray) -> tuple[float, float | None, int]:
    """Mean of ``values``, its cluster-robust standard error (clusters ``cluster``: the sandwich estimator
    ``G/(G-1) * sum_c (sum_{i in c} (v_i - mean))^2 / N^2``) and the number of clusters G; the standard
    error is None with fewer than two clusters.

    >>> m, se, g = clustered_mean_se(np.array([1.0, 1.0, 0.0, 0.0]), np.array(["a", "a", "b", "b"]))
    >>> m, round(se, 3), g
    (0.5, 0.5, 2)
    """
    v = np.asarray(values, dtype=float)
    _, inv = np.unique(np.asarray(cluster), return_inverse=True)
    g, n = int(inv.max()) + 1 if len(v) else 0, len(v)
    if n == 0:
        return float("nan"), None, 0
    mean = float(v.mean())
    if g < 2:
        return mean, None, g
    e = np.bincount(inv, weights=v - mean, minlength=g)
    return mean, float(math.sqrt(g / (g - 1) * float(e @ e)) / n), g


def paired_differences(samples: Samples, probs_by_model: dict[str, np.ndarray]) -> dict[str, dict]:
    """``"A-B"`` -> the paired difference of A's and B's true-goal probability on the queries both scored
    (a model evaluated on a subset, NaN elsewhere, pairs on its subset), for every two models in the order
    given: ``diff``, ``se`` (target vehicles as clusters: :func:`clustered_mean_se`), ``ci95``, ``queries``
    and ``vehicles``."""
    q = {}
    for m, p in probs_by_model.items():
        p = np.asarray(p, dtype=float)
        have = ~np.isnan(p)
        q[m] = query_metrics(samples.select(have), p[have], model=m)
    ids, first = np.unique(np.asarray(samples["sample_id"]), return_index=True)
    vehicle = np.char.add(np.char.add(np.asarray(samples["recording"], dtype=str)[first], "/"),
                          np.asarray(samples["target_id"], dtype=str)[first])  # aligned with ids (sorted)
    names = list(probs_by_model)
    out = {}
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            common, ia, ib = np.intersect1d(q[a].sample_id, q[b].sample_id, return_indices=True)
            if len(common) == 0:
                continue
            d = q[a].true_goal_prob[ia] - q[b].true_goal_prob[ib]
            mean, se, g = clustered_mean_se(d, vehicle[np.searchsorted(ids, common)])
            out[f"{a}-{b}"] = {"diff": mean, "se": se,
                               "ci95": None if se is None else [mean - Z95 * se, mean + Z95 * se],
                               "queries": int(len(common)), "vehicles": g}
    return out


def scenario_metrics(scenario: str, samples: Samples, probs_by_model: dict[str, np.ndarray]) -> dict:
    """The ``metrics.json`` document of one scenario: ``{"scenario": ..., "models": {...}}``.

    ``samples`` may hold several scenarios; only rows of ``scenario`` are used.
    A model whose probabilities are NaN on some queries (evaluated on a subset, e.g. IGP2 on a
    seeded subset of the test queries) is scored on the queries it has, and says so (``subset``).
    """
    mask = samples["scenario"] == scenario
    sub = samples.select(mask)
    out = {}
    for m, p in probs_by_model.items():
        p = np.asarray(p, dtype=float)[mask]
        have = ~np.isnan(p)
        if have.all():
            out[m] = evaluate(sub, p, model=m)
        else:
            out[m] = {**evaluate(sub.select(have), p[have], model=m),
                      "subset": f"a seeded subset of {int(len(np.unique(sub['sample_id'][have])))} of the "
                                f"{int(len(np.unique(sub['sample_id'])))} test queries"}
    doc = {"scenario": scenario, "models": out}
    if len(probs_by_model) > 1 and len(sub):
        doc["paired"] = paired_differences(sub, {m: np.asarray(p, dtype=float)[mask] for m, p in probs_by_model.items()})
    return doc
