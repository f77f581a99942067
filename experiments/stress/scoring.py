"""The stress tests' measures of one level: the fixed query set, the remaining queries, paired
differences, the indicators' own effect and the decisions.

**The fixed query set.** A level is scored on the queries of the unperturbed run: the same
(recording, ego, target, time). The occluders of every kind but ``traffic`` leave the simulation
as it is (same seed, same vehicles, the occluders are no SUMO vehicles), and they can only hide
more, so each unperturbed query is either there at the level (the same goals and labels; the
indicators and as-seen values as the occluders make them) or its target is hidden from the ego;
a hidden target gets the uniform posterior over its goals. Per model:

==================  ===================================================================
true_goal_prob      mean over the fixed queries of the true goal's probability (a hidden
                    target: 1 / its number of goals), ``sem`` its standard error
accuracy            mean of 1 when the arg-max goal (the first maximal row) is the true
                    goal; a hidden target counts 1 / its number of goals (the uniform
                    posterior's expected accuracy with a random tie-break)
recognised_share    share of the fixed queries whose target is visible *and* whose arg-max
                    goal is the true one (a hidden target is never recognised)
==================  ===================================================================

``traffic`` changes the simulation itself (more trucks and buses, other gaps), so its queries are
matched to the unperturbed ones by (recording, ego, target, time) where both runs have them; the
fixed set is then the matched queries (scored on the level's own goals and labels) and
:func:`match_counts` says how many matched.

**OGRIT-Oracle** (a model with ``all_visible``) is the all-features-visible upper bound: on the
fixed set it is scored as if nothing were occluded, every query with its unperturbed rows (the
target seen, every feature true), so its fixed line is flat at its unperturbed score; under
``traffic`` it is scored on the level's own rows.

**The remaining queries** (``remaining``) are the old protocol: every query the level's run has,
a set that shrinks as occlusion grows.

**Paired differences** (:func:`paired`) are per-query differences of the true-goal probability on
the fixed set (model a - model b, or perturbed - unperturbed), with the standard error of the
mean difference.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping, Sequence

import numpy as np

from experiments.evaluation import per_query
from experiments.stress.decisions import THRESHOLD, auroc, conflict_probability, decision_scores
from recognizer.errors import OgritSimError
from recognizer.samples import Samples
from recognizer.schema import INDICATOR_FEATURES, SEEN_FEATURES, SEEN_PREFIX


class ScoringError(OgritSimError, RuntimeError):
    """A level cannot be paired with the unperturbed run (its rows differ where they must agree)."""


@dataclass(frozen=True)
class Run:
    """One level's extracted test queries: the samples, their decision flags (n_rows,) int8
    (:mod:`experiments.stress.decisions`) and each model's probabilities (n_rows,)."""

    samples: Samples
    flags: np.ndarray
    probs: Mapping[str, np.ndarray]


def query_index(samples: Samples) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(key per query (n_q,) object, the query of every row (n_rows,), the first row of every query
    (n_q,)); queries in increasing ``sample_id``, the key ``recording|ego|target|time [ms]``."""
    _, first, group = np.unique(samples["sample_id"], return_index=True, return_inverse=True)
    rec, ego, tgt = (samples[c][first].tolist() for c in ("recording", "ego_id", "target_id"))
    ms = np.rint(samples["time"][first] * 1000.0).astype(np.int64).tolist()
    keys = np.array([f"{a}|{b}|{c}|{d}" for a, b, c, d in zip(rec, ego, tgt, ms)], dtype=object)
    return keys, group.astype(np.int64), first.astype(np.int64)


@dataclass(frozen=True)
class FixedSet:
    """The fixed query set of one level (see the module docstring).

    ``table``: its rows (the unperturbed run's, or for ``traffic`` the level's matched ones);
    ``group`` (n_rows,): the query of each row; ``visible`` (n_q,); ``level_row`` (n_rows,): the
    row of the level's run with the same query and goal (-1: the target is hidden); ``flags``
    (n_rows,): the decision flags; ``base_row`` (n_rows,): the unperturbed run's row of the same
    query and goal (-1: none, e.g. unmatched ``traffic`` goals)."""

    table: Samples
    group: np.ndarray
    visible: np.ndarray
    level_row: np.ndarray
    base_row: np.ndarray
    flags: np.ndarray
    matched: int
    unmatched_base: int
    unmatched_level: int
    same_traffic: bool = True

    @property
    def n(self) -> int:
        return len(self.visible)


def _row_keys(samples: Samples, keys: np.ndarray, group: np.ndarray) -> list[str]:
    return [f"{k}#{g}" for k, g in zip(keys[group].tolist(), samples["goal_index"].tolist())]


def fixed_set(base: Run, level: Run, *, same_traffic: bool = True) -> FixedSet:
    """The fixed query set of ``level`` against the unperturbed ``base`` (module docstring).

    With ``same_traffic`` every query of ``level`` must be one of ``base`` with the same goal rows
    (ScoringError otherwise: the occluders changed the traffic or the goals)."""
    bk, bg, _ = query_index(base.samples)
    lk, lg, _ = query_index(level.samples)
    b_rows = {k: i for i, k in enumerate(_row_keys(base.samples, bk, bg))}
    l_rows = {k: i for i, k in enumerate(_row_keys(level.samples, lk, lg))}
    in_base, in_level = set(bk.tolist()), set(lk.tolist())
    if same_traffic:
        extra = in_level - in_base
        if extra:
            raise ScoringError(f"{len(extra)} queries of the perturbed run are not in the unperturbed run (e.g. "
                               f"{sorted(extra)[0]}): the occluders changed the traffic")
        rk = _row_keys(base.samples, bk, bg)
        level_row = np.array([l_rows.get(k, -1) for k in rk], np.int64)
        visible = np.array([k in in_level for k in bk.tolist()], bool)
        if np.any((level_row < 0) & visible[bg]) or \
                len(l_rows) != int((level_row >= 0).sum()):
            raise ScoringError("a query of the perturbed run has other goals than in the unperturbed run")
        return FixedSet(base.samples, bg, visible, level_row, np.arange(len(bg), dtype=np.int64), base.flags,
                        int(visible.sum()), 0, 0)
    keep = np.array([k in in_base for k in lk.tolist()], bool)
    rows = np.flatnonzero(keep[lg])
    table = level.samples.select(rows)
    tk, tg, _ = query_index(table)
    base_row = np.array([b_rows.get(k, -1) for k in _row_keys(table, tk, tg)], np.int64)
    return FixedSet(table, tg, np.ones(len(tk), bool), rows.astype(np.int64), base_row, level.flags[rows],
                    int(keep.sum()), len(in_base - in_level), int((~keep).sum()), same_traffic=False)


@dataclass(frozen=True)
class QueryScores:
    """Per fixed query (n_q,): true-goal probability, accuracy, recognised, n goals, and the
    probabilities of the fixed set's rows (n_rows,)."""

    true_goal_prob: np.ndarray
    accuracy: np.ndarray
    recognised: np.ndarray
    probs: np.ndarray


def fixed_scores(fs: FixedSet, level_probs: np.ndarray, model: str = "model", *,
                 base_probs: np.ndarray | None = None) -> QueryScores:
    """One model's per-query scores on the fixed set (hidden targets: the uniform posterior).
    ``base_probs`` (the unperturbed run's probabilities): score as if nothing were occluded (an
    all-features-visible upper bound: every target visible, the unperturbed rows)."""
    t = fs.table
    n_goals = np.bincount(fs.group, minlength=fs.n)
    if base_probs is not None:
        visible = np.ones(fs.n, bool)
        probs = np.asarray(base_probs, float)[fs.base_row]
    else:
        visible = fs.visible
        probs = np.where(visible[fs.group], np.asarray(level_probs, float)[np.maximum(fs.level_row, 0)],
                         1.0 / np.maximum(n_goals[fs.group], 1))
    q = per_query(fs.group, t["label"], probs, t["fraction"], model=model)
    has_true = np.bincount(fs.group, weights=t["label"].astype(float), minlength=fs.n) > 0
    accuracy = np.where(visible, q.accuracy, has_true / np.maximum(n_goals, 1))
    return QueryScores(q.true_goal_prob, accuracy, visible & (q.accuracy > 0.5), probs)


def mean_sem(values: np.ndarray) -> tuple[float | None, float | None]:
    """(mean, standard error std(ddof=1)/sqrt(n)); None where undefined (n = 0, or n < 2 for the SE)."""
    v = np.asarray(values, float)
    if not len(v):
        return None, None
    return float(v.mean()), (float(v.std(ddof=1) / np.sqrt(len(v))) if len(v) > 1 else None)


def fixed_summary(qs: QueryScores) -> dict[str, Any]:
    """The ``fixed`` entry of one model (see the module docstring)."""
    p, sem = mean_sem(qs.true_goal_prob)
    n = len(qs.true_goal_prob)
    return {"true_goal_prob": p, "sem": sem, "accuracy": float(qs.accuracy.mean()) if n else None,
            "recognised_share": float(qs.recognised.mean()) if n else None, "n": int(n)}


def remaining_summary(samples: Samples, probs: np.ndarray, model: str = "model") -> dict[str, Any]:
    """The ``remaining`` entry: every query of the level's run."""
    if not len(samples):
        return {"true_goal_prob": None, "sem": None, "accuracy": None, "n": 0}
    _, group = samples.group_index()
    q = per_query(group, samples["label"], probs, samples["fraction"], model=model)
    p, sem = mean_sem(q.true_goal_prob)
    return {"true_goal_prob": p, "sem": sem, "accuracy": float(q.accuracy.mean()), "n": len(q)}


def paired(a: np.ndarray, b: np.ndarray) -> dict[str, Any]:
    """Mean per-query difference ``a - b``, its standard error and the number of pairs."""
    d, se = mean_sem(np.asarray(a, float) - np.asarray(b, float))
    return {"diff": d, "se": se, "n": int(len(a))}


def indicator_turned(fs: FixedSet, base: Samples, level: Samples) -> np.ndarray:
    """(n_q,) bool: the fixed queries visible at the level, paired with an unperturbed query of the
    same goals, of which some goal's indicator is false unperturbed and true at the level."""
    ok = fs.visible[fs.group] & (fs.base_row >= 0) & (fs.level_row >= 0)
    turned = np.zeros(len(fs.group), bool)
    for name in INDICATOR_FEATURES:
        b = base[name][np.maximum(fs.base_row, 0)]
        lv = level[name][np.maximum(fs.level_row, 0)]
        turned |= (b < 0.5) & (lv > 0.5)
    whole = np.bincount(fs.group, weights=ok.astype(float), minlength=fs.n) == np.bincount(fs.group, minlength=fs.n)
    return whole & (np.bincount(fs.group, weights=(ok & turned).astype(float), minlength=fs.n) > 0)


def base_scores(fs: FixedSet, base: Run, model: str) -> np.ndarray:
    """(n_q,) the unperturbed true-goal probability of each fixed query (NaN without a paired query)."""
    ok = fs.base_row >= 0
    p = np.where(ok, np.asarray(base.probs[model], float)[np.maximum(fs.base_row, 0)], 0.0)
    tgp = np.bincount(fs.group, weights=np.where(fs.table["label"] & ok, p, 0.0), minlength=fs.n)
    whole = np.bincount(fs.group, weights=ok.astype(float), minlength=fs.n) == np.bincount(fs.group, minlength=fs.n)
    return np.where(whole, tgp, np.nan)


def decisions(fs: FixedSet, probs: np.ndarray, threshold: float = THRESHOLD) -> dict[str, Any]:
    """Decision scores of one model on the fixed set's decision queries (:mod:`experiments.stress.decisions`),
    with ``conflict_auroc_ambiguous``: the AUROC on the *ambiguous* ones, whose goals do not all agree
    (some conflict, some do not), where only recognition can tell; ``ambiguous`` counts them."""
    label = fs.table["label"]
    is_decision = np.bincount(fs.group, weights=(fs.flags >= 0).astype(float), minlength=fs.n) > 0
    truth = np.bincount(fs.group, weights=(label & (fs.flags == 1)).astype(float), minlength=fs.n) > 0
    has_true = np.bincount(fs.group, weights=label.astype(float), minlength=fs.n) > 0
    n_conflicting = np.bincount(fs.group, weights=(fs.flags == 1).astype(float), minlength=fs.n)
    ambiguous = (n_conflicting > 0) & (n_conflicting < np.bincount(fs.group, minlength=fs.n))
    use = is_decision & has_true
    pc = conflict_probability(probs, fs.flags, fs.group, fs.n)
    out = decision_scores(pc[use], truth[use], threshold)
    amb = use & ambiguous
    out["conflict_auroc_ambiguous"] = auroc(pc[amb], truth[amb])
    out["ambiguous"] = int(amb.sum())
    return out


def uniform_decisions(fs: FixedSet, threshold: float = THRESHOLD) -> dict[str, Any]:
    """:func:`decisions` of the uniform posterior over every fixed query: the model-free reference (what
    the geometry alone gives; a recognizer must beat it)."""
    n_goals = np.bincount(fs.group, minlength=fs.n)
    return decisions(fs, 1.0 / n_goals[fs.group], threshold)


def seen_differs(fs: FixedSet, level: Samples) -> np.ndarray:
    """(n_q,) bool: the fixed queries visible at the level of which some goal's as-seen value of a
    possibly-missing feature differs from the true one (False without the as-seen columns)."""
    if not level.has_seen or not len(level):
        return np.zeros(fs.n, bool)
    rows = np.maximum(fs.level_row, 0)
    differs = np.zeros(len(fs.group), bool)
    for seen in SEEN_FEATURES:
        differs |= level[seen][rows] != level[seen[len(SEEN_PREFIX):]][rows]
    differs &= fs.level_row >= 0
    return fs.visible & (np.bincount(fs.group, weights=differs.astype(float), minlength=fs.n) > 0)


UNAWARE = "grit_unaware"
TRUE_TWIN = "grit_unaware@true"
"""The key of the level probabilities of ``grit_unaware``'s trees reading the true values
(:meth:`recognizer.models.unaware.GRITUnaware.reading_true_values`)."""


def score_level(fs: FixedSet, base: Run, level: Run, models: Sequence[str], threshold: float = THRESHOLD,
                all_visible: Sequence[str] = ()) -> dict[str, dict[str, Any]]:
    """The ``models`` entry of one level: per model ``fixed``, ``remaining``, ``conflict_auroc``,
    ``false_go_rate``, ``false_yield_rate``, ``conflict_auroc_ambiguous``, ``decisions`` /
    ``ambiguous`` / ``conflicts`` (counts),
    ``indicator_effect`` (perturbed - unperturbed true-goal probability on the fixed queries whose
    indicators turn true), ``vs_ogrit`` (OGRIT - this model on the fixed set, paired),
    ``vs_ogrit_visible`` (the same on the fixed queries whose target is visible at the level: a hidden
    target is uniform for both) and ``vs_ogrit_seen_differs`` (on the visible queries where the ego
    sees some possibly-missing feature otherwise than it is). The models in ``all_visible`` are scored as if nothing were
    occluded (their unperturbed rows, every target visible) where the traffic is the same.

    ``grit_unaware`` also gets ``hidden_information``: its own trees reading the true values minus
    reading the as-seen ones, paired, on the queries where the two differ (what the hidden values are
    worth to a tree recognizer; needs the level's :data:`TRUE_TWIN` probabilities)."""
    out: dict[str, dict[str, Any]] = {}
    per_model = {m: fixed_scores(fs, level.probs[m], m, base_probs=base.probs[m] if m in all_visible
                                 and fs.same_traffic else None) for m in models}
    turned = indicator_turned(fs, base.samples, level.samples)
    differs = seen_differs(fs, level.samples)
    for m in models:
        qs = per_model[m]
        dec = decisions(fs, qs.probs, threshold)
        before = base_scores(fs, base, m)
        out[m] = {"fixed": fixed_summary(qs), "remaining": remaining_summary(level.samples, level.probs[m], m),
                  "conflict_auroc": dec.pop("conflict_auroc"), "false_go_rate": dec.pop("false_go_rate"), **dec,
                  "indicator_effect": paired(qs.true_goal_prob[turned], before[turned])}
        if "ogrit" in per_model and m != "ogrit":
            a = per_model["ogrit"].true_goal_prob
            out[m]["vs_ogrit"] = paired(a, qs.true_goal_prob)
            out[m]["vs_ogrit_visible"] = paired(a[fs.visible], qs.true_goal_prob[fs.visible])
            out[m]["vs_ogrit_seen_differs"] = paired(a[differs], qs.true_goal_prob[differs])
        if m == UNAWARE and TRUE_TWIN in level.probs:
            twin = fixed_scores(fs, level.probs[TRUE_TWIN], m)
            out[m]["hidden_information"] = paired(twin.true_goal_prob[differs], qs.true_goal_prob[differs])
    return out


def match_counts(fs: FixedSet) -> dict[str, int]:
    """How the level's queries matched the unperturbed ones (``traffic``)."""
    return {"matched": fs.matched, "unperturbed_only": fs.unmatched_base, "perturbed_only": fs.unmatched_level}


__all__ = ["TRUE_TWIN", "UNAWARE", "FixedSet", "QueryScores", "Run", "ScoringError", "base_scores", "decisions", "fixed_scores", "fixed_set",
           "fixed_summary", "indicator_turned", "match_counts", "mean_sem", "paired", "query_index",
           "remaining_summary", "score_level", "seen_differs", "uniform_decisions"]
