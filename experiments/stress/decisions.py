"""Decisions, not only probabilities: does P(the target's goal conflicts with the ego's route) > T
say the true conflict?

**Decision queries.** A query (ego, target, time) is one when the ego is approaching a junction
``J`` (the next junction it drives through, from the lanes it really drives: SUMO's lane in the
frames; it is not yet inside ``J``) and the target is approaching ``J`` too (at least one of its
generated goals' lane paths passes ``J`` and the target is not inside it). A goal of the target
*conflicts* when its path through ``J`` (:func:`recognizer.map.junction_via`) conflicts with the
ego's (:func:`recognizer.map.paths_conflict`: they cross or merge, the closed loop's notion).
The true conflict is that of the target's true goal.

:class:`ConflictFlags` records, during extraction, one flag per samples row (the ``on_sample``
hook of :class:`~experiments.data.DatasetExtractor`): ``-1`` for the rows of a query that is no
decision query, else ``1`` (the goal conflicts) or ``0``.

**Scores** (:func:`decision_scores`), over the decision queries whose true goal was generated:
``P(conflict)`` is the summed posterior of the conflicting goals; ``conflict_auroc`` is the area
under the ROC curve of ``P(conflict)`` against the true conflict (Mann-Whitney, ties counted
half: no dependency for one rank statistic); at threshold ``T`` (0.4, the closed loop's
:data:`DEFAULT_THRESHOLD`) the ego yields when ``P(conflict) > T``, so ``false_go_rate`` is the
share of true conflicts with ``P(conflict) <= T`` and ``false_yield_rate`` the share of
non-conflicts with ``P(conflict) > T``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Iterable, Sequence

import numpy as np

from recognizer.map import junction_via, paths_conflict

THRESHOLD = 0.4  # [-] P(conflict) above which the ego yields (the closed loop's recognizer policy default)
PASSAGE_GAP = 1.0  # [s] lanes of one junction seen this far apart are two passages


@dataclass(frozen=True)
class Passage:
    """A vehicle's drive through one junction: first and last time on its internal lanes [s], the
    junction id and the internal lanes of its connection (in order)."""

    junction: str
    t_in: float
    t_out: float
    via: tuple[str, ...]


def junction_passages(road_map, frames: Iterable) -> dict[str, list[Passage]]:
    """Each vehicle's junction passages in time order, from the frames' lane ids (SUMO's lane of
    every vehicle; frames without lanes give none)."""
    runs: dict[str, list[list]] = {}  # id -> [[junction, t_in, t_out, via], ...]
    for f in frames:
        t = float(f.time)
        for vid, lane in zip(f.ids.tolist(), f.lane.tolist()):
            if not lane or lane[0] != ":" or lane not in road_map:
                continue
            conn = road_map.connection_of(lane)
            if conn is None:
                continue
            lst = runs.setdefault(str(vid), [])
            if lst and lst[-1][0] == conn.junction and t - lst[-1][2] <= PASSAGE_GAP:
                lst[-1][2] = t
            else:
                lst.append([conn.junction, t, t, tuple(conn.via) or (lane,)])
    return {v: [Passage(*r) for r in lst] for v, lst in runs.items()}


def next_passage(passages: Sequence[Passage], t: float) -> Passage | None:
    """The passage the vehicle has not begun at ``t`` [s] and drives next; None when it is inside
    a junction at ``t`` or passes none later."""
    for p in passages:
        if p.t_out < t:
            continue
        return None if p.t_in <= t else p
    return None


@dataclass
class ConflictFlags:
    """``on_sample`` hook of the extraction: per samples row, -1 / 0 / 1 (module docstring)."""

    road_map: Any
    passages: dict[str, list[Passage]]
    flags: list[np.ndarray] = field(default_factory=list)

    @classmethod
    def from_frames(cls, road_map, frames: Sequence) -> "ConflictFlags":
        return cls(road_map, junction_passages(road_map, frames))

    def __call__(self, builder, t: float, egos, queries) -> None:
        for q in queries:
            self.flags.append(self.query_flags(q.ego, q.goals, t))

    def query_flags(self, ego: str, goals: Sequence, t: float) -> np.ndarray:
        """(n_goals,) int8 flags of one query (see the module docstring)."""
        out = np.full(len(goals), -1, np.int8)
        p = next_passage(self.passages.get(str(ego), ()), t)
        if p is None or not goals:
            return out
        rm = self.road_map
        if any(_in_junction(rm, g.lane_path[0], p.junction) for g in goals):
            return out  # the target is inside the ego's junction: past the decision
        vias = [junction_via(rm, g.lane_path, p.junction) for g in goals]
        if not any(vias):
            return out  # none of its goals passes the ego's junction
        return np.array([paths_conflict(rm, p.via, v) for v in vias], np.int8)

    def array(self) -> np.ndarray:
        """All rows' flags (n_rows,) int8."""
        return np.concatenate(self.flags).astype(np.int8) if self.flags else np.zeros(0, np.int8)


def _in_junction(road_map, lane: str, junction: str) -> bool:
    conn = road_map.connection_of(lane) if road_map.lane(lane).is_internal else None
    return conn is not None and conn.junction == junction


# --------------------------------------------------------------------------- scores

def auroc(score: np.ndarray, truth: np.ndarray) -> float | None:
    """Area under the ROC curve of ``score`` for the boolean ``truth`` (Mann-Whitney U / (n1 n0),
    ties counted half); None when either class is empty."""
    score, truth = np.asarray(score, float), np.asarray(truth, bool)
    n1, n0 = int(truth.sum()), int((~truth).sum())
    if n1 == 0 or n0 == 0:
        return None
    order = np.argsort(score, kind="stable")
    s = score[order]
    ranks = np.empty(len(s))
    _, start, counts = np.unique(s, return_index=True, return_counts=True)
    avg = start + (counts + 1) / 2.0  # 1-based mean rank of each tie group
    ranks[order] = np.repeat(avg, counts)
    u = ranks[truth].sum() - n1 * (n1 + 1) / 2.0
    return float(u / (n1 * n0))


def conflict_probability(probs: np.ndarray, flags: np.ndarray, group: np.ndarray, n_queries: int) -> np.ndarray:
    """Per query (n_queries,), the summed probability of its conflicting rows (``flags == 1``);
    ``group``: the query of each row (0..n_queries-1)."""
    return np.bincount(group, weights=np.where(flags == 1, probs, 0.0), minlength=n_queries)


def decision_scores(p_conflict: np.ndarray, truth: np.ndarray, threshold: float = THRESHOLD) -> dict[str, Any]:
    """``conflict_auroc``, ``false_go_rate``, ``false_yield_rate`` and the counts of the decision
    queries given (``p_conflict`` and ``truth`` (n,), see the module docstring)."""
    p, truth = np.asarray(p_conflict, float), np.asarray(truth, bool)
    go = p <= threshold
    n1, n0 = int(truth.sum()), int((~truth).sum())
    return {"conflict_auroc": auroc(p, truth),
            "false_go_rate": float((go & truth).sum() / n1) if n1 else None,
            "false_yield_rate": float((~go & ~truth).sum() / n0) if n0 else None,
            "decisions": int(len(p)), "conflicts": n1}


__all__ = ["THRESHOLD", "ConflictFlags", "Passage", "auroc", "conflict_probability", "decision_scores",
           "junction_passages", "next_passage"]
