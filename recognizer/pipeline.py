"""The online recognizer: frames in, goal posteriors of the vehicles an ego sees out.

For ``infer(ego)`` at the newest frame: the ego's occluded region (once), then for every
target the ego sees (not hidden, class car or truck/bus): its goals (goal search cached
per lane by :mod:`recognizer.goals`), base features (cached per target and time, so
several egos share them), indicator features from the ego's view, and one
:class:`~recognizer.samples.Samples` table for all targets given to the model, whose
posterior is returned per target.

The recognizer remembers, per (ego, target), when the ego saw the target: that gives
``target_1s_occluded`` (hidden now or at the inference about 1 s earlier, or no such
inference yet) and the first state of the target the ego saw (``exit_number_missing``).
Call :meth:`Recognizer.observe` with ``egos=`` to record visibility at frames where no
inference is made.

Timing of the last call: ``last_timing`` [s] and ``last_timing_ms`` [ms] with the stages
``goals``, ``occlusions``, ``features`` (base + indicators), ``trees`` (samples table and
model) and ``total``.

>>> rec = Recognizer(model, RoadMap.from_scenario(sc), sc)     # doctest: +SKIP
>>> for frame in frames:                                         # doctest: +SKIP
...     rec.observe(frame)
>>> rec.infer("ego")["17"]                                       # doctest: +SKIP
[(Goal(x=62.1, y=-47.13, type='straight-on', ...), 0.83), ...]
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass, field
from typing import Callable, Iterable, Sequence

import numpy as np

from recognizer.features import FeatureError, FeatureExtractor
from recognizer.frame import TARGET_CLASSES, Frame
from recognizer.goals import Goal, generate_goals
from recognizer.history import History, VehicleState
from recognizer.map import MapError, RoadMap
from recognizer.occlusion import OcclusionDetector, OcclusionResult
from recognizer.samples import Samples
from recognizer.schema import ALL_FEATURES
from recognizer.errors import OgritSimError

STAGES = ("goals", "occlusions", "features", "trees")
VISIBILITY_MEMORY = 5.0  # [s] of per-(ego, target) visibility kept
_TOL = 1e-6


class RecognizerError(OgritSimError, ValueError):
    """The recognizer is misused: no frame observed yet, or the ego is not in the newest frame."""


@dataclass
class _Sighting:
    """What one ego saw of one target: inference times [s] with visibility, and the first seen state."""

    times: deque = field(default_factory=deque)
    visible: deque = field(default_factory=deque)
    first_visible: VehicleState | None = None

    def record(self, t: float, vis: bool) -> None:
        if self.times and t <= self.times[-1] + _TOL:
            return
        self.times.append(t)
        self.visible.append(vis)
        while self.times and self.times[0] < t - VISIBILITY_MEMORY:
            self.times.popleft()
            self.visible.popleft()

    def visible_1s_before(self, t: float) -> bool:
        """Visible at the latest record at or before ``t - 1 s`` (False when there is none)."""
        best = None
        for ti, v in zip(self.times, self.visible):
            if ti <= t - 1.0 + _TOL:
                best = v
        return bool(best)


class Recognizer:
    """Online OGRIT: ``observe(frame)`` every frame, ``infer(ego_id)`` when a posterior is wanted.

    Args:
        model: a fitted :class:`~recognizer.model.GoalRecognitionModel`.
        road_map: the scenario's :class:`RoadMap`.
        scenario: the :class:`~recognizer.scenario.Scenario` (buildings, goals, name).
        history_seconds: how much history to keep [s] (at least 1 s is needed).
        detector: an :class:`OcclusionDetector` (default: the scenario's buildings, 100 m range).
        scenario_goals_only: keep only generated goals matched to a scenario goal (one per
            scenario goal, as in the datasets the models are trained on); False: every generated goal.
        clock: the timer of the breakdown [s] (``time.process_time`` measures CPU time only).
    """

    def __init__(self, model, road_map: RoadMap, scenario, *, history_seconds: float = 10.0,
                 detector: OcclusionDetector | None = None, scenario_goals_only: bool = True,
                 clock: Callable[[], float] = time.perf_counter):
        if history_seconds < 1.0:
            raise RecognizerError(f"history_seconds must be at least 1 s, got {history_seconds!r}")
        self.model = model
        self.road_map = road_map
        self.scenario = scenario
        self.history = History(max_age=history_seconds)
        self.features = FeatureExtractor(road_map, scenario)
        self.detector = detector if detector is not None else OcclusionDetector.from_scenario(scenario)
        self.scenario_goals_only = scenario_goals_only
        self.clock = clock
        self._sightings: dict[tuple[str, str], _Sighting] = {}
        self._per_time: dict[str, tuple[list[Goal], np.ndarray]] = {}  # target -> goals, base at _per_time_t
        self._per_time_t: float | None = None
        self._occ: dict[str, OcclusionResult] = {}  # ego -> occlusion at _per_time_t
        self.last_timing: dict[str, float] = {}
        self.skipped: dict[str, str] = {}  # target -> why it got no posterior in the last call

    # ------------------------------------------------------------------ input
    def observe(self, frame: Frame, *, egos: Iterable[str] = ()) -> None:
        """Add a frame; for each of ``egos`` also record which vehicles it sees."""
        self.history.add(frame)
        for ego in egos:
            self._visibility(str(ego), frame)

    @property
    def last_timing_ms(self) -> dict[str, float]:
        """Breakdown of the last :meth:`infer` call [ms]."""
        return {k: v * 1e3 for k, v in self.last_timing.items()}

    # ------------------------------------------------------------------ inference
    def _frame_now(self) -> Frame:
        try:
            frame = self.history.latest_frame
        except LookupError:
            raise RecognizerError("no frame observed yet: call observe(frame) before infer()") from None
        if self._per_time_t != frame.time:
            self._per_time_t, self._per_time, self._occ = frame.time, {}, {}
        return frame

    def occlusion(self, ego_id: str) -> OcclusionResult:
        """The occluded region of ``ego_id`` at the newest frame (cached); ``hidden`` per frame row."""
        frame = self._frame_now()
        occ = self._occ.get(ego_id)
        if occ is None:
            if ego_id not in set(frame.ids.tolist()):
                raise RecognizerError(f"ego {ego_id!r} is not in the frame at t={frame.time} s")
            occ = self._occ[ego_id] = self.detector.for_frame(frame, ego_id)
        return occ

    def _visibility(self, ego_id: str, frame: Frame) -> np.ndarray:
        """Hidden flags per row for ``ego_id`` at ``frame`` (the newest), recorded per target."""
        occ = self.occlusion(ego_id)
        t = float(frame.time)
        for k, vid in enumerate(frame.ids.tolist()):
            if vid == ego_id or frame.cls[k] not in TARGET_CLASSES:
                continue
            s = self._sightings.get((ego_id, vid))
            if s is None:
                s = self._sightings[(ego_id, vid)] = _Sighting()
            vis = not bool(occ.hidden[k])
            s.record(t, vis)
            if vis and s.first_visible is None:
                s.first_visible = self.history.state(vid, t)
        return occ.hidden

    def _goals_and_base(self, vid: str, t: float) -> tuple[list[Goal], np.ndarray]:
        hit = self._per_time.get(vid)
        if hit is None:
            st = self.history.state(vid, t)
            t0 = self.clock()
            goals = generate_goals(self.road_map, st.x, st.y, st.heading, scenario=self.scenario)
            if self.scenario_goals_only:
                goals = _scenario_goals(goals)
            t1 = self.clock()
            base = self.features.base(self.history, vid, t, goals)
            t2 = self.clock()
            self._clock["goals"] += t1 - t0
            self._clock["features"] += t2 - t1
            hit = self._per_time[vid] = (goals, base)
        return hit

    def infer(self, ego_id: str, targets: Sequence[str] | None = None) -> dict[str, list[tuple[Goal, float]]]:
        """Posterior over goals of each target ``ego_id`` sees at the newest frame.

        ``targets``: restrict to these vehicle ids (default: every car / truck-bus but the ego).
        Hidden targets, targets off the network and targets without goals get no entry
        (the reason is in :attr:`skipped`).
        """
        t_start = self.clock()
        self._clock = {k: 0.0 for k in STAGES}
        frame = self._frame_now()
        t = float(frame.time)
        ego_id = str(ego_id)
        t0 = self.clock()
        hidden = self._visibility(ego_id, frame)
        occ = self.occlusion(ego_id)
        self._clock["occlusions"] += self.clock() - t0
        row_of = {v: k for k, v in enumerate(frame.ids.tolist())}
        wanted = [v for v in row_of if v != ego_id and frame.cls[row_of[v]] in TARGET_CLASSES] \
            if targets is None else [str(v) for v in targets]
        self.skipped = {}
        queries = []  # (target, goals, features (n_goals, n_all))
        for vid in wanted:
            k = row_of.get(vid)
            if k is None or vid == ego_id:
                self.skipped[vid] = "not in the frame" if k is None else "is the ego"
                continue
            if hidden[k]:
                self.skipped[vid] = "hidden from the ego"
                continue
            try:
                goals, base = self._goals_and_base(vid, t)
                if not goals:
                    self.skipped[vid] = "no goal ahead"
                    continue
                t1 = self.clock()
                s = self._sightings[(ego_id, vid)]
                ind = self.features.indicators(self.history, vid, t, goals, occ, True, s.visible_1s_before(t),
                                               s.first_visible, base=base)
                self._clock["features"] += self.clock() - t1
            except (MapError, FeatureError) as e:
                self.skipped[vid] = str(e)
                continue
            queries.append((vid, goals, np.hstack([base, ind])))
        t2 = self.clock()
        out = self._posteriors(ego_id, t, queries)
        self._clock["trees"] += self.clock() - t2
        self.last_timing = {**self._clock, "total": self.clock() - t_start}
        return out

    def _posteriors(self, ego_id: str, t: float, queries) -> dict[str, list[tuple[Goal, float]]]:
        if not queries:
            return {}
        samples = build_samples(self.scenario.name, ego_id, t, queries)
        prob = np.asarray(self.model.predict_proba(samples), dtype=float)
        out: dict[str, list[tuple[Goal, float]]] = {}
        i = 0
        for vid, goals, _ in queries:
            out[vid] = [(g, float(p)) for g, p in zip(goals, prob[i:i + len(goals)])]
            i += len(goals)
        return out


def _scenario_goals(goals: list[Goal]) -> list[Goal]:
    """The first generated goal matched to each scenario goal (goals come nearest first)."""
    seen, out = set(), []
    for g in goals:
        if g.scenario_goal is not None and g.scenario_goal not in seen:
            seen.add(g.scenario_goal)
            out.append(g)
    return out


def build_samples(scenario: str, ego_id: str, t: float, queries, *, recording: str = "online") -> Samples:
    """One :class:`Samples` table for ``queries`` = [(target_id, goals, features (n_goals, n_all))]:
    one query (``sample_id``) per target, rows in goal order; ``goal_index`` is the matched
    scenario goal or -1; ``label`` False and ``fraction`` 0 (unknown online)."""
    n = sum(len(g) for _, g, _ in queries)
    feats = np.vstack([f for _, _, f in queries]) if queries else np.zeros((0, len(ALL_FEATURES)))
    goals = [g for _, gs, _ in queries for g in gs]
    cols = {
        "sample_id": np.repeat(np.arange(len(queries)), [len(g) for _, g, _ in queries]),
        "scenario": np.full(n, scenario, dtype=object), "recording": np.full(n, recording, dtype=object),
        "ego_id": np.full(n, ego_id, dtype=object),
        "target_id": np.array([v for v, gs, _ in queries for _ in gs], dtype=object),
        "time": np.full(n, t), "fraction": np.zeros(n),
        "goal_index": np.array([-1 if g.scenario_goal is None else g.scenario_goal for g in goals], dtype=np.int64),
        "goal_type": np.array([g.type for g in goals], dtype=object),
        "goal_x": np.array([g.x for g in goals], dtype=float), "goal_y": np.array([g.y for g in goals], dtype=float),
        "label": np.zeros(n, bool),
    }
    for j, f in enumerate(ALL_FEATURES):
        cols[f] = feats[:, j]
    return Samples(cols, source=f"{scenario}/{ego_id}@{t:.2f}s")


__all__ = ["Recognizer", "RecognizerError", "build_samples", "STAGES"]
