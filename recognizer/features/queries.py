"""The one query builder: frames in, query rows out, for the online recognizer and offline extraction.

A *query* is one (ego, target, time): the target's generated goals (one per scenario goal,
nearest first, unless ``scenario_goals_only=False``), its base features (computed once per
target and time, shared by every ego) and the indicator features from that ego's view. The
online :class:`~recognizer.pipeline.Recognizer` and the offline extraction
(:mod:`experiments.data.extract`) both use :class:`QueryBuilder`; extraction only adds the sample
times, the choice of egos and the labels.

**Visibility memory.** Each time an ego's view is computed (:meth:`QueryBuilder.view`: at an
inference, at a sample time, or every frame with ``observe(frame, egos=...)``), the builder
records for every car / truck-bus in the frame whether that ego sees it. From these records:

* ``target_1s_occluded`` is true when the target is hidden now, or was hidden at the record
  1 s earlier, or there is no such record: the latest record at or before ``t - 1 s`` counts
  if it is no older than ``t - 1.5 s`` (the reference's "occluded now or at the previous 1 s
  sample"; at 1 s sampling this is exactly the previous sample); also when the target has been
  observed for less than 1 s;
* the *first visible state* (for ``exit_number_missing``) is the target's state at the first
  record where the ego saw it.

**As seen.** Each query also holds the possibly-missing features as the ego sees them
(``Query.seen``, the ``seen_*`` columns of :mod:`recognizer.schema`): the vehicles hidden in the
ego's view (:meth:`QueryBuilder.unseen`) are absent, the exit number is judged from the first
visible state, the heading change needs the record 1 s earlier. They are computed here, beside
the indicators, so extraction and the online recognizer get the same values.

Records older than the kept history (at least :data:`VISIBILITY_MEMORY`) are dropped; the
first visible state is kept. A :class:`~recognizer.features.context.QueryContext` reads the records
as the target's visibility along its observed trajectory.

Timing of the stages is accumulated in :attr:`QueryBuilder.timing` [s]: ``goals``,
``occlusions``, ``base`` and ``indicators`` (the as-seen values included).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable, Iterable, Sequence

import numpy as np

from recognizer.errors import OgritSimError
from recognizer.features.extractor import FeatureError, FeatureExtractor
from recognizer.frame import TARGET_CLASSES, Frame
from recognizer.goals import Goal, generate_goals, start_lanes_many
from recognizer.occlusion import History, HistoryError
from recognizer.map import MapError, RoadMap
from recognizer.occlusion import OcclusionDetector, OcclusionResult
from recognizer.samples import Samples
from recognizer.schema import ALL_FEATURES, BASE_FEATURES, INDICATOR_FEATURES, OPTIONAL_FEATURES, SEEN_FEATURES
from recognizer.occlusion import ONE_SECOND, RECORD_MAX_AGE, VISIBILITY_MEMORY, Sighting, visible_at  # noqa: F401
from recognizer.features.warmup import warm_up

STAGES = ("goals", "occlusions", "base", "indicators")


Reads = Callable[[str, "str | None", "int | None"], frozenset]
"""``(goal_type, scenario, goal_index) -> feature names`` a model reads for a goal (see :meth:`QueryBuilder.query`);
``goal_index`` as in the samples' column (-1: the goal matches no scenario goal)."""


class QueryError(OgritSimError, ValueError):
    """The builder is misused: no frame observed yet, or the ego is not in the newest frame."""


@dataclass(frozen=True)
class TargetGoals:
    """A target at one time: its goals, their scenario-goal indices (-1: none) and base features."""

    goals: tuple[Goal, ...]
    goal_index: np.ndarray  # (n_goals,) int64
    base: np.ndarray  # (n_goals, len(BASE_FEATURES))


@dataclass(frozen=True)
class Query:
    """One (ego, target, time) with a row per goal: ``features`` (n_goals, len(ALL_FEATURES)) and
    ``seen`` (n_goals, len(SEEN_FEATURES)), the possibly-missing features as the ego sees them
    (None: not computed; see :mod:`recognizer.schema`)."""

    ego: str
    target: str
    time: float  # [s]
    goals: tuple[Goal, ...]
    goal_index: np.ndarray
    features: np.ndarray
    seen: np.ndarray | None = None


@dataclass(frozen=True)
class Skip:
    """Why a (ego, target) got no query: ``kind`` is ``hidden``, ``no_goal``, ``off_map``, ``absent``."""

    kind: str
    message: str


def scenario_goals(goals: Sequence[Goal]) -> list[Goal]:
    """The first generated goal matched to each scenario goal (goals come nearest first)."""
    seen, out = set(), []
    for g in goals:
        if g.scenario_goal is not None and g.scenario_goal not in seen:
            seen.add(g.scenario_goal)
            out.append(g)
    return out


class QueryBuilder:
    """Visibility memory, goals, base and indicator features, query rows (see the module docstring).

    Args:
        road_map: the scenario's :class:`RoadMap`.
        scenario: the :class:`~recognizer.scenario.Scenario` (buildings, goals).
        detector: an :class:`OcclusionDetector` (default: the scenario's buildings, 100 m range).
        features: a :class:`FeatureExtractor` (default: on ``road_map``).
        history_seconds: keep this much history [s] (None: everything, as offline extraction needs).
        scenario_goals_only: keep only generated goals matched to a scenario goal (one per
            scenario goal, as in the datasets); False: every generated goal.
        clock: the timer of :attr:`timing` [s].
    """

    def __init__(self, road_map: RoadMap, scenario, *, detector: OcclusionDetector | None = None,
                 features: FeatureExtractor | None = None, history_seconds: float | None = None,
                 scenario_goals_only: bool = True, clock: Callable[[], float] = time.perf_counter):
        if history_seconds is not None and not history_seconds >= ONE_SECOND:
            raise QueryError(f"history_seconds must be at least 1 s, got {history_seconds!r}")
        self.road_map = road_map
        self.scenario = scenario
        self.detector = detector if detector is not None else OcclusionDetector.from_scenario(scenario)
        self.features = features if features is not None else FeatureExtractor(road_map, scenario)
        self.history = History(max_age=history_seconds)
        self.scenario_goals_only = scenario_goals_only
        self.clock = clock
        self.timing: dict[str, float] = dict.fromkeys(STAGES, 0.0)
        self.sightings: dict[tuple[str, str], Sighting] = {}
        self._memory = None if history_seconds is None else max(VISIBILITY_MEMORY, float(history_seconds))
        self._t: float | None = None
        self._views: dict[str, OcclusionResult] = {}
        self._unseen: dict[str, frozenset[str]] = {}  # ego -> ids it does not see (newest frame)
        self._targets: dict[str, TargetGoals | Skip] = {}
        self._rows: dict[str, int] = {}  # vehicle id -> its (first) row in the newest frame
        self._starts: dict[str, list[str]] | None = None  # vehicle id -> start lanes at the newest frame
        self._target_reads: dict[tuple, list] = {}  # (vehicle id, reads) -> per goal, what is read (newest frame)
        self._rows_of_targets: list[tuple[int, str]] | None = None  # (row, id) of the newest frame's targets

    def warm_up(self) -> int:
        """Fill the static map caches and load the compiled kernels before the first query
        (:func:`recognizer.features.warmup.warm_up`); returns the number of goal paths prepared."""
        return warm_up(self.road_map, self.scenario)

    # ------------------------------------------------------------------ input
    def observe(self, frame: Frame, *, egos: Iterable[str] = ()) -> None:
        """Add a frame (the newest); for each of ``egos`` also record what it sees."""
        self.history.add(frame)
        for ego in egos:
            self.view(str(ego))

    @property
    def frame(self) -> Frame:
        """The newest frame (QueryError before the first :meth:`observe`)."""
        try:
            frame = self.history.latest_frame
        except LookupError:
            raise QueryError("no frame observed yet: call observe(frame) first") from None
        if self._t != frame.time:
            self._t, self._views, self._targets, self._unseen = frame.time, {}, {}, {}
            self._rows, self._starts, self._target_reads, self._rows_of_targets = {}, None, {}, None
            for k, vid in enumerate(frame.ids.tolist()):
                self._rows.setdefault(vid, k)
        return frame

    def reset_timing(self) -> None:
        self.timing = dict.fromkeys(STAGES, 0.0)

    # ------------------------------------------------------------------ views
    def view(self, ego: str) -> OcclusionResult:
        """The occluded region of ``ego`` at the newest frame (cached), its sightings recorded."""
        frame = self.frame
        occ = self._views.get(ego)
        if occ is not None:
            return occ
        t0 = self.clock()
        if ego not in self._rows:
            raise QueryError(f"ego {ego!r} is not in the frame at t={frame.time} s")
        occ = self._views[ego] = self.detector.for_frame(frame, ego)
        t = float(frame.time)
        hidden = occ.hidden.tolist()
        sightings = self.sightings
        for k, vid in self._target_rows():
            if vid == ego:
                continue
            s = sightings.get((ego, vid))
            if s is None:
                s = sightings[(ego, vid)] = Sighting(memory=self._memory)
            vis = not hidden[k]
            s.record(t, vis)
            if vis and s.first_visible is None:
                s.first_visible = self.history.state(vid, t)
        self.timing["occlusions"] += self.clock() - t0
        return occ

    def _target_rows(self) -> list[tuple[int, str]]:
        """(row, id) of every car / truck-bus of the newest frame (once per frame)."""
        frame = self.frame
        if self._rows_of_targets is None:
            self._rows_of_targets = [(k, v) for k, (v, c) in enumerate(zip(frame.ids.tolist(), frame.cls.tolist()))
                                     if c in TARGET_CLASSES]
        return self._rows_of_targets

    def _row(self, vid: str) -> int:
        """Row of ``vid`` in the newest frame; KeyError if absent."""
        self.frame  # noqa: B018 (resets the per-frame caches when a frame was added)
        row = self._rows.get(vid)
        if row is None:
            raise KeyError(f"vehicle {vid!r} not in frame at t={self.frame.time}")
        return row

    def sees(self, ego: str, vid: str) -> bool:
        """Whether ``ego`` sees ``vid`` at the newest frame (computes the view if needed)."""
        occ = self.view(ego)
        return not bool(occ.hidden[self._row(vid)])

    # ------------------------------------------------------------------ targets
    def target(self, vid: str) -> TargetGoals | Skip:
        """Goals and base features of ``vid`` at the newest frame (cached per time; shared by every ego)."""
        frame = self.frame
        hit = self._targets.get(vid)
        if hit is not None:
            return hit
        t = float(frame.time)
        t0 = self.clock()
        try:
            st = self.history.state(vid, t)
            goals = generate_goals(self.road_map, st.x, st.y, st.heading, scenario=self.scenario,
                                   lanes=self._start_lanes(vid))
        except (MapError, HistoryError) as e:
            hit = Skip("off_map", f"{vid} at t={t}: {e}")
        else:
            if self.scenario_goals_only:
                goals = scenario_goals(goals)
            hit = Skip("no_goal", f"{vid} at t={t}: no goal ahead") if not goals else None
        t1 = self.clock()
        self.timing["goals"] += t1 - t0
        if hit is None:
            try:
                base = np.asarray(self.features.base(self.history, vid, t, goals), dtype=float)
            except (MapError, FeatureError) as e:  # e.g. off its goal path
                hit = Skip("off_map", f"{vid} at t={t}: {e}")
            else:
                if base.shape != (len(goals), len(BASE_FEATURES)):
                    raise QueryError(f"vehicle {vid!r} at t={t}: base features have shape {base.shape}, "
                                     f"expected {(len(goals), len(BASE_FEATURES))}")
                idx = np.array([-1 if g.scenario_goal is None else g.scenario_goal for g in goals], dtype=np.int64)
                hit = TargetGoals(tuple(goals), idx, base)
            self.timing["base"] += self.clock() - t1
        self._targets[vid] = hit
        return hit

    def _start_lanes(self, vid: str) -> list[str] | None:
        """The start lanes of ``vid`` at the newest frame, found for every car / truck-bus of the
        frame in one :func:`~recognizer.goals.generation.start_lanes_many` call at the first request (None: not one of them)."""
        if self._starts is None:
            f = self.frame
            rows = [k for k, c in enumerate(f.cls.tolist()) if c in TARGET_CLASSES]
            lanes = start_lanes_many(self.road_map, np.stack([f.x[rows], f.y[rows]], axis=1), f.heading[rows]) \
                if rows else []
            ids = f.ids.tolist()
            self._starts = {}
            for k, ln in zip(rows, lanes):
                self._starts.setdefault(ids[k], ln)
        return self._starts.get(vid)

    # ------------------------------------------------------------------ queries
    def query(self, ego: str, vid: str, *, reads: Reads | None = None) -> Query | Skip:
        """The query of ``vid`` as ``ego`` sees it at the newest frame, or why there is none.

        ``reads(goal_type, scenario, goal_index)``: the features a model reads for a goal (e.g. its
        :meth:`~recognizer.models.base.GoalRecognitionModel.features_read`); the
        :data:`~recognizer.schema.OPTIONAL_FEATURES` it does not read are NaN (not computed). None:
        every feature, as extraction needs."""
        seen = self._visible(ego, vid)
        if isinstance(seen, Skip):
            return seen
        return self._query(ego, vid, seen, self._reads(reads, vid, seen))

    def _visible(self, ego: str, vid: str, hidden: np.ndarray | None = None) -> TargetGoals | Skip:
        """The target's goals when ``ego`` sees ``vid`` at the newest frame, else why not
        (``hidden``: the ego's view's flags, when the caller has them)."""
        if hidden is None:
            hidden = self.view(ego).hidden  # (also resets the per-frame caches when a frame was added)
        if vid == ego:
            return Skip("absent", "is the ego")
        row = self._rows.get(vid)
        if row is None:
            return Skip("absent", "not in the frame")
        if hidden[row]:
            return Skip("hidden", "hidden from the ego")
        return self.target(vid)

    def _reads(self, reads: Reads | None, vid: str, info: TargetGoals) -> list[frozenset[str]] | None:
        """Per goal of ``info`` (the goals of ``vid`` at the newest frame), the features ``reads``
        says the model reads (None: all); asked once per target and frame, shared by every ego."""
        if reads is None:
            return None
        key = (vid, reads)
        hit = self._target_reads.get(key)
        if hit is None:
            name = getattr(self.scenario, "name", None)
            hit = self._target_reads[key] = [reads(g.type, name, int(i))  # -1: no scenario goal
                                             for g, i in zip(info.goals, info.goal_index.tolist())]
        return hit

    def _query(self, ego: str, vid: str, info: TargetGoals, goal_reads: list | None) -> Query | Skip:
        """The query of a target ``ego`` sees (``info``: its goals; ``goal_reads``: :meth:`_reads`)."""
        t = float(self.frame.time)
        occ = self.view(ego)
        s = self.sightings[(ego, vid)]
        t0 = self.clock()
        try:
            seen = self._seen(ego, vid, info, s)
            kw = {} if goal_reads is None else {"reads": goal_reads}
            if seen is not None:
                kw["seen"] = seen
            ind = np.asarray(self.features.indicators(self.history, vid, t, info.goals, occ, True,
                                                      s.visible_1s_before(t), s.first_visible, base=info.base,
                                                      **kw), dtype=float)
        except (MapError, FeatureError) as e:
            return Skip("off_map", f"{vid} seen by {ego} at t={t}: {e}")
        finally:
            self.timing["indicators"] += self.clock() - t0
        if ind.shape != (len(info.goals), len(INDICATOR_FEATURES)):
            raise QueryError(f"vehicle {vid!r} seen by {ego!r} at t={t}: indicators have shape {ind.shape}, "
                             f"expected {(len(info.goals), len(INDICATOR_FEATURES))}")
        return Query(ego, vid, t, info.goals, info.goal_index, np.concatenate([info.base, ind], axis=1), seen)

    def _seen(self, ego: str, vid: str, info: TargetGoals, s: Sighting) -> np.ndarray | None:
        """The as-seen values of ``vid``'s query by ``ego`` (None when the feature extractor, a
        duck-typed one, has no ``seen``)."""
        seen_fn = getattr(self.features, "seen", None)
        if seen_fn is None:
            return None
        t = float(self.frame.time)
        return np.asarray(seen_fn(self.history, vid, t, info.goals, info.base, self.unseen(ego),
                                  s.visible_1s_before(t), s.first_visible), dtype=float)

    def unseen(self, ego: str) -> frozenset[str]:
        """Ids of the vehicles of the newest frame that ``ego`` does not see (cached per frame)."""
        occ = self.view(ego)
        hit = self._unseen.get(ego)
        if hit is None:
            ids = self.frame.ids
            hit = self._unseen[ego] = frozenset(str(v) for v in ids[occ.hidden].tolist()) if occ.hidden.any() \
                else frozenset()
        return hit

    def queries(self, ego: str, targets: Sequence[str] | None = None, *,
                reads: Reads | None = None) -> tuple[list[Query], dict[str, Skip]]:
        """Queries of every target ``ego`` sees (default: every car / truck-bus but the ego), in
        frame order, and the skipped targets with the reason (``reads``: see :meth:`query`). The
        occluded lane pieces the visible targets' indicators need are computed first, in one batch."""
        self.frame  # noqa: B018 (resets the per-frame caches when a frame was added)
        if targets is None:
            targets = [v for _, v in self._target_rows() if v != ego]
        hidden = self.view(ego).hidden
        seen = [(vid, self._visible(ego, vid, hidden)) for vid in map(str, targets)]
        todo = [(vid, info, self._reads(reads, vid, info)) for vid, info in seen if not isinstance(info, Skip)]
        self._prepare(ego, todo, reads is not None)
        out, skipped = [], {}
        queries = iter(self._query(ego, vid, info, rd) for vid, info, rd in todo)
        for vid, info in seen:
            q = info if isinstance(info, Skip) else next(queries)
            if isinstance(q, Skip):
                skipped[vid] = q
            else:
                out.append(q)
        return out, skipped

    def _prepare(self, ego: str, todo: Sequence[tuple[str, TargetGoals, list | None]], partial: bool) -> None:
        """The ego's occluded lane pieces that the visible targets ``todo`` (id, goals, reads) need, in one batch."""
        prepare = getattr(self.features, "prepare", None)  # optional (a duck-typed extractor may lack it)
        if prepare is None or not todo:
            return
        t = float(self.frame.time)
        occ = self.view(ego)
        goal_sets = [(self.history.state(vid, t), info.goals) for vid, info, _ in todo]
        t0 = self.clock()
        if partial:
            prepare(occ, goal_sets, reads=[rd for _, _, rd in todo])
        else:
            prepare(occ, goal_sets)
        self.timing["indicators"] += self.clock() - t0


def query_samples(queries: Sequence[Query], scenario: str, *, recording: str = "online",
                  labels: Sequence[np.ndarray] | None = None, fractions: Sequence[float] | None = None,
                  first_sample_id: int = 0, partial: bool = False) -> Samples:
    """One :class:`Samples` table: one ``sample_id`` per query, rows in goal order. ``labels`` (one
    bool array per query) and ``fractions`` (one per query) default to False and 0 (unknown online).
    ``partial``: the queries were built with ``reads`` (NaN allowed in the
    :data:`~recognizer.schema.OPTIONAL_FEATURES`, named in :attr:`Samples.not_computed`)."""
    sizes = [len(q.goals) for q in queries]
    n = int(sum(sizes))
    feats = np.vstack([q.features for q in queries]) if queries else np.zeros((0, len(ALL_FEATURES)))
    goals = [g for q in queries for g in q.goals]
    rep = lambda vals, dtype: np.repeat(np.asarray(vals, dtype=dtype), sizes)  # noqa: E731
    cols = {
        "sample_id": np.repeat(np.arange(first_sample_id, first_sample_id + len(queries), dtype=np.int64), sizes),
        "scenario": np.full(n, scenario, dtype=object), "recording": np.full(n, recording, dtype=object),
        "ego_id": rep([q.ego for q in queries], object), "target_id": rep([q.target for q in queries], object),
        "time": rep([q.time for q in queries], float),
        "fraction": rep(np.zeros(len(queries)) if fractions is None else fractions, float),
        "goal_index": np.concatenate([q.goal_index for q in queries]).astype(np.int64) if queries
        else np.zeros(0, np.int64),
        "goal_type": np.array([g.type for g in goals], dtype=object),
        "goal_x": np.array([g.x for g in goals], dtype=float), "goal_y": np.array([g.y for g in goals], dtype=float),
        "label": np.concatenate(labels).astype(bool) if labels is not None and queries else np.zeros(n, bool),
    }
    for j, f in enumerate(ALL_FEATURES):
        cols[f] = feats[:, j]
    with_seen = {q.seen is not None for q in queries}
    if len(with_seen) > 1:
        raise QueryError("query_samples: some queries have the as-seen values and some do not")
    if with_seen == {True}:
        seen = np.vstack([q.seen for q in queries])
        for j, f in enumerate(SEEN_FEATURES):
            cols[f] = seen[:, j]
    not_computed = [f for f in OPTIONAL_FEATURES if np.isnan(cols[f]).any()] if partial else ()
    return Samples(cols, source=f"{scenario}/{recording}", not_computed=not_computed)


__all__ = ["Query", "QueryBuilder", "QueryError", "Sighting", "Skip", "TargetGoals", "query_samples",
           "scenario_goals", "visible_at", "STAGES", "VISIBILITY_MEMORY"]
