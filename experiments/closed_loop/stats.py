"""The closed loop's statistics: rows per (scenario, case, level, agents, conflict, policy) and paired tests.

Episodes are **paired by seed**: episode ``k`` of every policy and level starts from the same
traffic, ego route and scripted vehicle (``reset(seed=seed + k)``), so policies are compared with
paired tests over the same episodes:

* ``unsafe``: McNemar's exact test (the binomial test of the discordant pairs, scipy);
* ``time_to_clear``: a paired bootstrap of the mean difference (``BOOTSTRAP`` resamples, seeded),
  over the pairs in which neither episode collided; two-sided p = twice the smaller tail.

A row (DESIGN.md's ``closed_loop.json``) holds ``episodes``, ``unsafe``, ``unsafe_rate``,
``collisions``, ``at_fault_collisions``, ``time_to_clear_s`` and its standard error (episodes
without a collision; one that never cleared counts with its full length), ``hidden_share``,
``false_go_rate`` and ``false_yield_rate`` (per deciding step, against ``oracle_visible``'s
decision in the same scene), plus ``unsafe_ci`` (Wilson 95 %), ``time_to_clear_ci_s``,
``min_ttc_s`` / ``min_pet_s`` (medians over the episodes with an SSM encounter against a
conflicting vehicle), ``priority_braking_mps2`` (median of the strongest braking of vehicles with
right of way over the ego), ``cleared`` and ``time_to_clear_diff_s`` (the paired mean difference
to ``oracle_visible`` with its 95 % bootstrap interval).
"""

from __future__ import annotations

import math
from typing import Any, Sequence

import numpy as np

BOOTSTRAP = 4000  # resamples of the paired bootstrap
Z95 = 1.959963984540054
REFERENCE = "oracle_visible"


def wilson(k: int, n: int) -> tuple[float, float] | None:
    """Wilson 95 % interval of a rate ``k / n`` (None without episodes).

    >>> [round(x, 3) for x in wilson(0, 20)], [round(x, 3) for x in wilson(10, 20)]
    ([0.0, 0.161], [0.299, 0.701])
    """
    if n == 0:
        return None
    p, z2 = k / n, Z95 ** 2
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = Z95 * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return (max(0.0, centre - half), min(1.0, centre + half))


def mcnemar(a: Sequence[bool], b: Sequence[bool]) -> tuple[float, float]:
    """(rate of ``a`` minus rate of ``b``, exact McNemar p-value) over paired flags.

    >>> d, p = mcnemar([True] * 9 + [False] * 11, [False] * 20)
    >>> round(d, 2), round(p, 4)
    (0.45, 0.0039)
    """
    from scipy.stats import binomtest

    a, b = np.asarray(a, bool), np.asarray(b, bool)
    n01, n10 = int((~a & b).sum()), int((a & ~b).sum())
    diff = float(a.mean() - b.mean()) if len(a) else float("nan")
    if n01 + n10 == 0:
        return diff, 1.0
    return diff, float(binomtest(n10, n01 + n10, 0.5).pvalue)


def paired_bootstrap(a: Sequence[float], b: Sequence[float], *, seed: int = 0,
                     resamples: int = BOOTSTRAP) -> tuple[float, float, tuple[float, float] | None]:
    """(mean of ``a - b``, two-sided bootstrap p-value, 95 % percentile interval) over paired values."""
    d = np.asarray(a, float) - np.asarray(b, float)
    if not len(d):
        return float("nan"), float("nan"), None
    rng = np.random.default_rng(seed)
    means = d[rng.integers(0, len(d), size=(resamples, len(d)))].mean(axis=1)
    if np.all(d == d[0]):
        return float(d.mean()), (1.0 if d[0] == 0 else 0.0), (float(d[0]), float(d[0]))
    p = 2 * min(float((means <= 0).mean()), float((means >= 0).mean()))
    lo, hi = np.percentile(means, [2.5, 97.5])
    return float(d.mean()), min(1.0, max(p, 1.0 / resamples)), (float(lo), float(hi))


def _median(values) -> float | None:
    v = [x for x in values if x is not None]
    return float(np.median(v)) if v else None


def summarize(records: Sequence[dict]) -> dict[str, Any]:
    """The row metrics of one policy over ``records`` (episode records, see the module docstring)."""
    n = len(records)
    unsafe = [bool(r["unsafe"]) for r in records]
    col = [bool(r["collision"]) for r in records]
    t = np.array([r["time_to_clear_s"] for r, c in zip(records, col) if not c], float)
    hid = [r["scripted"]["hidden_share"] for r in records if r.get("scripted") and
           r["scripted"].get("hidden_share") is not None]
    decisions = sum(r["decisions"]["deciding"] for r in records)
    fgo = sum(r["decisions"]["false_go"] for r in records)
    fyield = sum(r["decisions"]["false_yield"] for r in records)
    se = float(t.std(ddof=1) / math.sqrt(len(t))) if len(t) > 1 else None
    ci = wilson(sum(unsafe), n)
    return {"episodes": n, "unsafe": int(sum(unsafe)), "unsafe_rate": (sum(unsafe) / n) if n else None,
            "unsafe_ci": list(ci) if ci else None, "collisions": int(sum(col)),
            "at_fault_collisions": int(sum(bool(r["at_fault_collision"]) for r in records)),
            "collisions_seen_only_by": {  # SUMO's check, or the project's body cross-check, alone
                "sumo": int(sum(bool(r["collisions"]) and r.get("box_collision") is None for r in records)),
                "cross_check": int(sum(not r["collisions"] and r.get("box_collision") is not None for r in records))},
            "time_to_clear_s": float(t.mean()) if len(t) else None, "time_to_clear_se_s": se,
            "time_to_clear_ci_s": ([float(t.mean()) - Z95 * se, float(t.mean()) + Z95 * se] if se else None),
            "cleared": int(sum(bool(r["cleared"]) for r in records)),
            "hidden_share": float(np.mean(hid)) if hid else None,
            "false_go_rate": (fgo / decisions) if decisions else None,
            "false_yield_rate": (fyield / decisions) if decisions else None,
            "min_ttc_s": _median(r["min_ttc_s"] for r in records),
            "min_pet_s": _median(r["min_pet_s"] for r in records),
            "priority_braking_mps2": _median(r["priority_braking_mps2"] for r in records)}


def clear_times(records: Sequence[dict]) -> np.ndarray:
    """(n,) time to clear [s] per episode, NaN for an episode that collided."""
    return np.array([np.nan if r["collision"] else r["time_to_clear_s"] for r in records], float)


def pair_tests(by_policy: dict[str, list[dict]], *, seed: int = 0) -> list[dict[str, Any]]:
    """Paired tests between every two policies (same seeds, same order): ``unsafe`` (McNemar) and
    ``time_to_clear`` (paired bootstrap, pairs without a collision)."""
    names = list(by_policy)
    out = []
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            ra, rb = by_policy[a], by_policy[b]
            diff, p = mcnemar([r["unsafe"] for r in ra], [r["unsafe"] for r in rb])
            out.append({"a": a, "b": b, "metric": "unsafe", "diff": diff, "p_value": p, "pairs": len(ra)})
            ta, tb = clear_times(ra), clear_times(rb)
            ok = ~(np.isnan(ta) | np.isnan(tb))
            d, p, ci = paired_bootstrap(ta[ok], tb[ok], seed=seed)
            out.append({"a": a, "b": b, "metric": "time_to_clear", "diff": d if ok.any() else None,
                        "p_value": p if ok.any() else None, "ci": list(ci) if ci else None, "pairs": int(ok.sum())})
    return out


def time_diff(records: list[dict], reference: list[dict], *, seed: int = 0) -> dict[str, Any] | None:
    """The paired mean difference of the time to clear to ``reference`` [s] with its 95 % interval."""
    ta, tb = clear_times(records), clear_times(reference)
    ok = ~(np.isnan(ta) | np.isnan(tb))
    if not ok.any():
        return None
    d, _, ci = paired_bootstrap(ta[ok], tb[ok], seed=seed)
    return {"diff": d, "ci": list(ci) if ci else None, "pairs": int(ok.sum())}


__all__ = ["wilson", "mcnemar", "paired_bootstrap", "summarize", "pair_tests", "time_diff", "clear_times",
           "BOOTSTRAP", "REFERENCE"]
