"""The online recognizer: frames in, goal posteriors of the vehicles an ego sees out.

For ``infer(ego)`` at the newest frame, the one :class:`~recognizer.features.queries.QueryBuilder`
(shared with offline extraction) gives the ego's occluded region (once per frame), every
visible target's goals and base features (once per target and frame, shared by every ego)
and the indicators from the ego's view; one :class:`~recognizer.samples.Samples` table of
all targets goes to the model, whose posterior is returned per target. A model that needs
more than the feature rows (``needs_context``, e.g. IGP2) also gets a
:class:`~recognizer.features.context.QueryContext`.

The builder remembers, per (ego, target), when the ego saw the target: that gives
``target_1s_occluded`` and the first state of the target the ego saw
(``exit_number_missing``); see :mod:`recognizer.features.queries`. Call :meth:`Recognizer.observe`
with ``egos=`` to record visibility at frames where no inference is made.

A model whose posterior depends on a vehicle's earlier queries (IGP2 with ``smoothing="previous"``)
keeps that state in :attr:`Recognizer.memory`, given to every query context
(:attr:`~recognizer.features.context.QueryContext.memory`); a pair is forgotten when either vehicle
leaves the frame.

Timing of the last call: ``last_timing`` [s] and ``last_timing_ms`` [ms] with the stages
``goals``, ``occlusions``, ``features`` (``base`` + ``indicators``, also given apart),
``trees`` (samples table and model) and ``total``.

>>> rec = Recognizer(model, RoadMap.from_scenario(sc), sc)     # doctest: +SKIP
>>> for frame in frames:                                         # doctest: +SKIP
...     rec.observe(frame)
>>> rec.infer("ego")["17"]                                       # doctest: +SKIP
[(Goal(x=62.1, y=-47.13, type='straight-on', ...), 0.83), ...]
"""

from __future__ import annotations

import time
from typing import Callable, Iterable, Sequence

import numpy as np

from recognizer.frame import TARGET_CLASSES, Frame
from recognizer.goals import Goal
from recognizer.map import RoadMap
from recognizer.occlusion import OcclusionDetector, OcclusionResult
from recognizer.features import Query, QueryBuilder, QueryError, query_samples
from recognizer.schema import ALL_FEATURES

STAGES = ("goals", "occlusions", "features", "trees")


class RecognizerError(QueryError):
    """The recognizer is misused: no frame observed yet, or the ego is not in the newest frame."""


class Recognizer:
    """Online OGRIT (or any registered model): ``observe(frame)`` every frame, ``infer(ego_id)``
    when a posterior is wanted.

    Args:
        model: a fitted :class:`~recognizer.models.base.GoalRecognitionModel`.
        road_map: the scenario's :class:`RoadMap`.
        scenario: the :class:`~recognizer.scenario.Scenario` (buildings, goals, name).
        history_seconds: how much history to keep [s] (at least 1 s is needed).
        detector: an :class:`OcclusionDetector` (default: the scenario's buildings, 100 m range).
        scenario_goals_only: keep only generated goals matched to a scenario goal (one per
            scenario goal, as in the datasets the models are trained on); False: every generated goal.
        clock: the timer of the breakdown [s] (``time.process_time`` measures CPU time only).
        all_features: compute every feature of every query. Default False: the costly
            indicators (:data:`~recognizer.schema.OPTIONAL_FEATURES`) are computed only for the
            goals whose model reads them (:meth:`~recognizer.models.base.GoalRecognitionModel.features_read`,
            asked once per goal type and scenario goal; refitting the model needs a new
            Recognizer); the posteriors are the same either way.
    """

    def __init__(self, model, road_map: RoadMap, scenario, *, history_seconds: float = 10.0,
                 detector: OcclusionDetector | None = None, scenario_goals_only: bool = True,
                 clock: Callable[[], float] = time.perf_counter, all_features: bool = False):
        if history_seconds < 1.0:
            raise RecognizerError(f"history_seconds must be at least 1 s, got {history_seconds!r}")
        self.model = model
        self.road_map = road_map
        self.scenario = scenario
        self.queries = QueryBuilder(road_map, scenario, detector=detector, history_seconds=history_seconds,
                                    scenario_goals_only=scenario_goals_only, clock=clock)
        self.queries.warm_up()  # the static map caches (tens of ms; the first queries would pay them)
        self.clock = clock
        read = None if all_features else getattr(model, "features_read", None)
        self._reads = None if read is None else _cached_reads(read)
        self.last_timing: dict[str, float] = {}
        self.skipped: dict[str, str] = {}  # target -> why it got no posterior in the last call
        self.memory: dict = {}  # what the model carries over a pair's queries (QueryContext.memory)

    @property
    def history(self):
        return self.queries.history

    @property
    def features(self):
        return self.queries.features

    @property
    def detector(self):
        return self.queries.detector

    def reset(self) -> None:
        """Forget every frame, sighting and the model's memory (a new episode); the static caches and the
        model stay."""
        self.queries.reset()
        self.skipped = {}
        self.memory = {}

    # ------------------------------------------------------------------ input
    def observe(self, frame: Frame, *, egos: Iterable[str] = ()) -> None:
        """Add a frame; for each of ``egos`` also record which vehicles it sees."""
        try:
            self.queries.observe(frame, egos=egos)
        except QueryError as e:
            raise RecognizerError(str(e)) from None
        if self.memory:  # forget the pairs of vehicles that left
            here = {str(v) for v in frame.ids.tolist()}
            for key in [k for k in self.memory if k[2] not in here or k[3] not in here]:
                del self.memory[key]

    @property
    def last_timing_ms(self) -> dict[str, float]:
        """Breakdown of the last :meth:`infer` call [ms]."""
        return {k: v * 1e3 for k, v in self.last_timing.items()}

    def occlusion(self, ego_id: str) -> OcclusionResult:
        """The occluded region of ``ego_id`` at the newest frame (cached); ``hidden`` per frame row."""
        try:
            return self.queries.view(str(ego_id))
        except QueryError as e:
            raise RecognizerError(str(e)) from None

    # ------------------------------------------------------------------ inference
    def infer(self, ego_id: str, targets: Sequence[str] | None = None) -> dict[str, list[tuple[Goal, float]]]:
        """Posterior over goals of each target ``ego_id`` sees at the newest frame.

        ``targets``: restrict to these vehicle ids (default: every car / truck-bus but the ego).
        Hidden targets, targets off the network and targets without goals get no entry
        (the reason is in :attr:`skipped`).
        """
        t_start = self.clock()
        qb = self.queries
        qb.reset_timing()
        ego_id = str(ego_id)
        self.occlusion(ego_id)
        queries, skipped = qb.queries(ego_id, None if targets is None else [str(v) for v in targets],
                                      reads=self._reads)
        self.skipped = {v: s.message for v, s in skipped.items()}
        t2 = self.clock()
        out = self._posteriors(queries)
        self.last_timing = self._timing(t2, t_start)
        return out

    def _timing(self, t_model: float, t_start: float) -> dict[str, float]:
        tm = self.queries.timing
        return {"goals": tm["goals"], "occlusions": tm["occlusions"], "features": tm["base"] + tm["indicators"],
                "trees": self.clock() - t_model, "total": self.clock() - t_start,
                "base": tm["base"], "indicators": tm["indicators"]}

    def infer_all(self, egos: Sequence[str] | None = None) -> dict[str, dict[str, list[tuple[Goal, float]]]]:
        """:meth:`infer` for every ego of the newest frame at once (default: every car / truck-bus):
        ``{ego: {target: [(Goal, probability), ...]}}``. Shared work is done once per frame (each
        target's goals and base features, the scene), each ego's view once, and the model is called
        once on one samples table of all egos' queries. ``last_timing`` covers the whole call."""
        t_start = self.clock()
        qb = self.queries
        qb.reset_timing()
        frame = qb.frame
        if egos is None:
            egos = [v for v, c in zip(frame.ids.tolist(), frame.cls.tolist()) if c in TARGET_CLASSES]
        per_ego: list[tuple[str, list[Query]]] = []
        self.skipped = {}
        for ego in map(str, egos):
            self.occlusion(ego)
            queries, skipped = qb.queries(ego, reads=self._reads)
            per_ego.append((ego, queries))
            self.skipped.update({f"{ego}->{v}": s.message for v, s in skipped.items()})
        t2 = self.clock()
        flat = [q for _, qs in per_ego for q in qs]
        post = self._posteriors(flat, by="pair")
        out = {ego: {q.target: post[(ego, q.target)] for q in qs} for ego, qs in per_ego}
        self.last_timing = self._timing(t2, t_start)
        return out

    def context(self, queries: Sequence[Query]):
        """The :class:`~recognizer.features.context.QueryContext` of ``queries`` (for models that need one)."""
        from recognizer.features import QueryContext

        return QueryContext.from_builder(self.queries, queries, memory=self.memory)

    def _posteriors(self, queries: Sequence[Query], by: str = "target") -> dict:
        if not queries:
            return {}
        samples = query_samples(queries, self.scenario.name, partial=self._reads is not None)
        if getattr(self.model, "needs_context", False):
            prob = self.model.predict_proba(samples, context=self.context(queries))
        else:  # a duck-typed model needs only predict_proba(samples)
            prob = self.model.predict_proba(samples)
        prob = np.asarray(prob, dtype=float)
        out: dict = {}
        i = 0
        for q in queries:
            out[q.target if by == "target" else (q.ego, q.target)] = [
                (g, float(p)) for g, p in zip(q.goals, prob[i:i + len(q.goals)])]
            i += len(q.goals)
        return out


def _cached_reads(read: Callable) -> Callable:
    """``read(goal_type, scenario, goal_index)`` asked once per argument triple; an answer that is
    not a collection of feature names is a :class:`RecognizerError` naming it."""
    cache: dict = {}

    def reads(goal_type: str, scenario: str | None, goal_index: int | None) -> frozenset:
        key = (goal_type, scenario, goal_index)
        hit = cache.get(key)
        if hit is None:
            got = read(goal_type, scenario, goal_index)
            try:
                hit = frozenset(got) if not isinstance(got, str) else None
            except TypeError:
                hit = None
            if hit is None or not hit <= set(ALL_FEATURES):
                raise RecognizerError(f"the model's features_read({goal_type!r}, {scenario!r}, {goal_index!r}) "
                                      f"returned {got!r}: expected a collection of names from "
                                      f"recognizer.schema.ALL_FEATURES")
            cache[key] = hit
        return hit
    return reads


__all__ = ["Recognizer", "RecognizerError", "STAGES"]
