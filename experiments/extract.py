"""Dataset extraction: a Frame stream in, a :class:`recognizer.samples.Samples` table out.

The paper's protocol (section "Datasets") with the authors' details:

* samples at multiples of ``sample_interval`` (1 s): the frame nearest each multiple;
* every car / truck_bus that is not parked and lives at least ``min_ego_lifetime``
  (1 s) is in turn the ego (``max_egos_per_step`` draws a seeded random subset per
  sample time to bound the cost; the default ``None`` is the paper's protocol);
* for each other target vehicle (car / truck_bus, not parked, reaching a scenario
  goal, see :mod:`experiments.labels`) from its first appearance until it first
  reaches its true goal, and not fully occluded from the ego, one row per generated
  goal that matches a scenario goal (``Goal.scenario_goal``; the first generated goal
  per scenario goal is kept). ``label`` is true on the true goal's row; a query whose
  true goal was not generated is kept (its true-goal probability is then 0).

Cost: goals and base features are computed once per (target, time) (they do not
depend on the ego), occlusion once per (ego, time) (cheap vectorised hidden flags;
the shapely region is built only when an indicator needs it), and indicators per
(ego, target, time).
"""

from __future__ import annotations

import dataclasses
import time as _time
from dataclasses import dataclass, field
from typing import Any, Iterable

import numpy as np

from experiments.labels import TrueGoal, collect_tracks, true_goals
from recognizer.frame import TARGET_CLASSES, Frame
from recognizer.samples import COLUMNS, Samples
from recognizer.schema import ALL_FEATURES, BASE_FEATURES, INDICATOR_FEATURES
from recognizer.errors import OgritSimError


class ExtractionError(OgritSimError, ValueError):
    """The frame stream cannot be turned into samples (names the recording and the problem)."""


@dataclass(frozen=True)
class ExtractionConfig:
    """Settings of the extraction (all part of the cache key).

    Attributes:
        sample_interval: [s] time between sample times (multiples of it are sampled).
        min_ego_lifetime: [s] vehicles living less than this are never the ego.
        max_egos_per_step: at most this many egos per sample time (seeded random
            subset), None = every vehicle (the paper's protocol).
        seed: seed of that subset draw.
        occlusion_radius: [m] the ego sees nothing farther.
    """

    sample_interval: float = 1.0
    min_ego_lifetime: float = 1.0
    max_egos_per_step: int | None = None
    seed: int = 0
    occlusion_radius: float = 100.0

    def __post_init__(self):
        if not self.sample_interval > 0:
            raise ExtractionError(f"sample_interval must be positive, got {self.sample_interval!r}")
        if self.max_egos_per_step is not None and self.max_egos_per_step < 1:
            raise ExtractionError(f"max_egos_per_step must be >= 1 or None, got {self.max_egos_per_step!r}")

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


@dataclass
class ExtractionStats:
    """Counters and timings [s] of one extraction."""

    frames: int = 0
    sample_times: int = 0
    targets: int = 0
    queries: int = 0
    rows: int = 0
    hidden: int = 0  # (ego, target, time) skipped: target fully occluded
    no_goal: int = 0  # (target, time) skipped: no generated goal matches a scenario goal
    off_map: int = 0  # skipped: off the network / off its goal path (MapError, FeatureError)
    true_goal_missing: int = 0  # queries whose true goal was not generated
    last_skip: str = ""  # the reason of the last off_map skip (for diagnosis)
    seconds: dict[str, float] = field(default_factory=lambda: {"goals": 0.0, "base": 0.0, "occlusion": 0.0,
                                                                "indicators": 0.0})

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def sample_frame_indices(times: np.ndarray, interval: float) -> np.ndarray:
    """Indices of the frames nearest each multiple of ``interval`` [s] (within half a frame).

    ``times`` (n,) [s] must be increasing.
    """
    times = np.asarray(times, dtype=float)
    if len(times) < 2:
        return np.arange(len(times))
    dt = float(np.median(np.diff(times)))
    k = np.rint(times / interval)
    near = np.abs(times - k * interval) <= dt / 2 + 1e-9
    idx = np.flatnonzero(near)
    _, first = np.unique(k[idx], return_index=True)
    return idx[np.sort(first)]


def _skippable() -> tuple[type[Exception], ...]:
    """Errors that skip one (target, time) instead of failing the recording: the target is
    off the network or off its goal path (``MapError``, ``FeatureError``)."""
    from recognizer.map import MapError

    try:
        from recognizer.features import FeatureError
    except ImportError:  # pragma: no cover
        return (MapError,)
    return (MapError, FeatureError)


@dataclass
class _TargetAtTime:
    goals: list  # generated goals matched to scenario goals (recognizer.goals.Goal)
    goal_index: np.ndarray
    base: np.ndarray  # (n_goals, len(BASE_FEATURES))


class DatasetExtractor:
    """Extract samples for one scenario. Build once, call :meth:`extract` per recording.

    ``road_map`` defaults to the scenario's network (``RoadMap.from_scenario``),
    ``features`` to ``recognizer.features.FeatureExtractor(road_map, scenario)`` and
    ``detector`` to an ``OcclusionDetector`` with the scenario's buildings (both can be
    replaced, e.g. by instrumented ones in tests).
    """

    def __init__(self, scenario, *, road_map=None, config: ExtractionConfig = ExtractionConfig(),
                 features=None, detector=None):
        from recognizer.map import RoadMap
        from recognizer.occlusion import OcclusionDetector

        self.scenario = scenario
        self.config = config
        self.road_map = road_map if road_map is not None else RoadMap.from_scenario(scenario)
        from experiments.labels import goal_gates

        self._gates = goal_gates(self.road_map, scenario)
        if features is None:
            from recognizer.features import FeatureExtractor

            features = FeatureExtractor(self.road_map, scenario)
        self.features = features
        self.detector = detector or OcclusionDetector(scenario.buildings, radius=config.occlusion_radius)
        self.stats = ExtractionStats()

    # ------------------------------------------------------------------ driver
    def extract(self, frames: Iterable[Frame], recording: str) -> Samples:
        """All samples of one recording (the frames are buffered: labels need whole trajectories)."""
        from recognizer.history import History

        frames = list(frames)
        self.stats = ExtractionStats(frames=len(frames))
        if not frames:
            return Samples.empty()
        times = np.array([f.time for f in frames], dtype=float)
        if np.any(np.diff(times) <= 0):
            i = int(np.flatnonzero(np.diff(times) <= 0)[0])
            raise ExtractionError(f"recording {recording!r}: frame times not increasing at frame {i + 1} "
                                  f"(t={times[i]} then t={times[i + 1]})")
        tracks = collect_tracks(frames)
        goals = true_goals(tracks, self.scenario.goal_points, self.scenario.goal_threshold, self._gates)
        egos = {v for v, tr in tracks.items() if tr.cls in TARGET_CLASSES and not tr.is_parked
                and tr.lifetime >= self.config.min_ego_lifetime - 1e-9}
        self.stats.targets = len(goals)
        rng = np.random.default_rng(self.config.seed)
        sample_at = set(sample_frame_indices(times, self.config.sample_interval).tolist())
        state = _RunState(scenario=self.scenario.name, recording=str(recording))
        history = History()
        for i, frame in enumerate(frames):
            history.add(frame)
            if i in sample_at:
                self.stats.sample_times += 1
                self._sample_time(history, frame, goals, egos, rng, state)
        out = state.samples()
        self.stats.queries, self.stats.rows = state.n_queries, len(out)
        return out

    # ------------------------------------------------------------------ one sample time
    def _sample_time(self, history, frame: Frame, goals: dict[str, TrueGoal], egos: set[str],
                     rng: np.random.Generator, st: "_RunState") -> None:
        t = float(frame.time)
        ids = np.asarray(frame.ids).astype(str)
        targets = [v for v in ids if v in goals and goals[v].first_time <= t < goals[v].goal_time]
        # an ego with no possible target needs no occlusion (and a frame holding only the ego has none)
        ego_list = [v for v in ids if v in egos and any(u != v for u in targets)]
        occ, visible = self._visibility(frame, ids, ego_list, targets)
        for e, seen in visible.items():
            for v in seen:
                st.first_seen.setdefault((e, v), t)
        one_step = st.prev_time is not None and \
            abs(t - st.prev_time - self.config.sample_interval) < 0.5 * self.config.sample_interval
        prev_vis = st.prev_visible if one_step else {}
        cache: dict[str, _TargetAtTime | None] = {}
        for e in self._choose_egos(ego_list, rng):
            for v in targets:
                if v == e:
                    continue
                if v not in visible[e]:
                    self.stats.hidden += 1
                    continue
                if v not in cache:
                    cache[v] = self._target_at(history, frame, v, t)
                if cache[v] is not None:
                    self._query(history, st, e, v, t, goals[v], cache[v], occ[e], v in prev_vis.get(e, ()))
        st.prev_time, st.prev_visible = t, visible

    def _visibility(self, frame: Frame, ids: np.ndarray, ego_list: list[str], targets: list[str]):
        """Occlusion of each ego and the set of targets it sees (not fully hidden)."""
        t0 = _time.perf_counter()
        row_of = {v: k for k, v in enumerate(ids)}
        occ = {e: self.detector.for_frame(frame, e) for e in ego_list}
        visible = {e: {v for v in targets if v != e and not occ[e].hidden[row_of[v]]} for e in ego_list}
        self.stats.seconds["occlusion"] += _time.perf_counter() - t0
        return occ, visible

    def _choose_egos(self, ego_list: list[str], rng: np.random.Generator) -> list[str]:
        """Every ego, or a seeded random subset of ``max_egos_per_step`` (in frame order)."""
        k = self.config.max_egos_per_step
        if k is None or len(ego_list) <= k:
            return ego_list
        pick = set(rng.choice(ego_list, size=k, replace=False).tolist())
        return [e for e in ego_list if e in pick]

    def _query(self, history, st: "_RunState", ego: str, target: str, t: float, tg: TrueGoal,
               info: "_TargetAtTime", occlusion, visible_1s_ago: bool) -> None:
        """Indicators of one (ego, target, time) and its rows."""
        t0 = _time.perf_counter()
        first = history.state(target, st.first_seen[(ego, target)])
        try:
            ind = self.features.indicators(history, target, t, info.goals, occlusion, True, bool(visible_1s_ago),
                                           first, base=info.base)
        except _skippable() as err:
            self.stats.off_map += 1
            self.stats.last_skip = f"{target} seen by {ego} at t={t}: {err}"
            return
        finally:
            self.stats.seconds["indicators"] += _time.perf_counter() - t0
        self._add_query(st, ego, target, t, tg, info, np.asarray(ind, dtype=float))

    def _target_at(self, history, frame: Frame, vid: str, t: float) -> _TargetAtTime | None:
        """Goals (matched to scenario goals) and base features of one target at one time."""
        from recognizer.goals import generate_goals
        from recognizer.map import MapError

        r = frame.index(vid)
        t0 = _time.perf_counter()
        try:
            gen = generate_goals(self.road_map, float(frame.x[r]), float(frame.y[r]), float(frame.heading[r]),
                                 scenario=self.scenario)
        except MapError as err:
            self.stats.off_map += 1
            self.stats.last_skip = f"{vid} at t={t}: {err}"
            return None
        finally:
            self.stats.seconds["goals"] += _time.perf_counter() - t0
        kept, idx = [], []
        for g in gen:
            if g.scenario_goal is not None and g.scenario_goal not in idx:
                kept.append(g)
                idx.append(int(g.scenario_goal))
        if not kept:
            self.stats.no_goal += 1
            return None
        t0 = _time.perf_counter()
        try:
            base = np.asarray(self.features.base(history, vid, t, kept), dtype=float)
        except _skippable() as err:  # e.g. the target is off its goal path
            self.stats.off_map += 1
            self.stats.last_skip = f"{vid} at t={t}: {err}"
            return None
        finally:
            self.stats.seconds["base"] += _time.perf_counter() - t0
        if base.shape != (len(kept), len(BASE_FEATURES)):
            raise ExtractionError(f"vehicle {vid!r} at t={t}: base features have shape {base.shape}, "
                                  f"expected {(len(kept), len(BASE_FEATURES))}")
        return _TargetAtTime(kept, np.array(idx, dtype=np.int64), base)

    def _add_query(self, st: "_RunState", ego: str, target: str, t: float, tg: TrueGoal,
                   info: _TargetAtTime, ind: np.ndarray) -> None:
        n = len(info.goals)
        if ind.shape != (n, len(INDICATOR_FEATURES)):
            raise ExtractionError(f"vehicle {target!r} seen by {ego!r} at t={t}: indicators have shape "
                                  f"{ind.shape}, expected {(n, len(INDICATOR_FEATURES))}")
        label = info.goal_index == tg.goal_index
        if not label.any():
            self.stats.true_goal_missing += 1
        st.add(ego, target, t, float(tg.fraction(t)), info, label, np.hstack([info.base, ind]))


@dataclass
class _RunState:
    """Rows accumulated during one recording, plus the per-ego visibility memory."""

    scenario: str
    recording: str
    first_seen: dict[tuple[str, str], float] = field(default_factory=dict)
    prev_time: float | None = None
    prev_visible: dict[str, set[str]] = field(default_factory=dict)
    parts: list[dict[str, np.ndarray]] = field(default_factory=list)
    n_queries: int = 0

    def add(self, ego: str, target: str, t: float, fraction: float, info: _TargetAtTime,
            label: np.ndarray, feats: np.ndarray) -> None:
        n = len(info.goals)
        rep = lambda v: np.full(n, v, dtype=object)  # noqa: E731
        self.parts.append({
            "sample_id": np.full(n, self.n_queries, dtype=np.int64), "ego_id": rep(ego), "target_id": rep(target),
            "time": np.full(n, t), "fraction": np.full(n, fraction), "goal_index": info.goal_index,
            "goal_type": np.array([g.type for g in info.goals], dtype=object),
            "goal_x": np.array([g.x for g in info.goals], dtype=float),
            "goal_y": np.array([g.y for g in info.goals], dtype=float), "label": label, "features": feats,
        })
        self.n_queries += 1

    def samples(self) -> Samples:
        if not self.parts:
            return Samples.empty()
        cols: dict[str, Any] = {c: np.concatenate([p[c] for p in self.parts])
                                for c in self.parts[0] if c != "features"}
        feats = np.vstack([p["features"] for p in self.parts])
        for j, f in enumerate(ALL_FEATURES):
            cols[f] = feats[:, j]
        n = len(cols["sample_id"])
        cols["scenario"] = np.full(n, self.scenario, dtype=object)
        cols["recording"] = np.full(n, self.recording, dtype=object)
        missing = [c for c in COLUMNS if c not in cols]
        if missing:  # pragma: no cover - guards the column list above against schema changes
            raise ExtractionError(f"internal: columns not filled: {missing}")
        return Samples(cols, source=f"{self.scenario}/{self.recording}")


def extract_samples(scenario, frames: Iterable[Frame], *, recording: str = "0",
                    config: ExtractionConfig = ExtractionConfig(), road_map=None) -> Samples:
    """Samples of one recording of ``scenario`` (a :class:`Scenario` or its name)."""
    if isinstance(scenario, str):
        from recognizer.scenario import load_scenario

        scenario = load_scenario(scenario)
    ex = DatasetExtractor(scenario, road_map=road_map, config=config)
    return ex.extract(frames, recording)
