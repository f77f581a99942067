"""Dataset extraction: a Frame stream in, a :class:`recognizer.samples.Samples` table out.

The paper's protocol (section "Datasets") with the authors' details:

* samples at multiples of ``sample_interval`` (1 s): the frame nearest each multiple;
* every car / truck_bus that is not parked and lives at least ``min_ego_lifetime``
  (1 s) is in turn the ego (``max_egos_per_step`` draws a seeded random subset per
  sample time to bound the cost; the default ``None`` is the paper's protocol);
* for each other target vehicle (car / truck_bus, not parked, reaching a scenario
  goal, see :mod:`experiments.data.labels`) from its first appearance until it first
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
from dataclasses import dataclass, field
from typing import Any, Iterable

import numpy as np

from experiments.data.labels import TrueGoal, collect_tracks, goal_gates, true_goals
from recognizer.errors import OgritSimError
from recognizer.frame import TARGET_CLASSES, Frame
from recognizer.features import QueryBuilder, query_samples
from recognizer.samples import Samples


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


class DatasetExtractor:
    """Extract samples for one scenario. Build once, call :meth:`extract` per recording.

    The queries come from the one :class:`~recognizer.features.queries.QueryBuilder` that the online
    recognizer uses too; this class adds the sample times, the egos and the labels.
    ``road_map`` defaults to the scenario's network (``RoadMap.from_scenario``),
    ``features`` to ``recognizer.features.extractor.FeatureExtractor(road_map, scenario)`` and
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
        self._gates = goal_gates(self.road_map, scenario)
        self.features = features
        self.detector = detector or OcclusionDetector(scenario.buildings, radius=config.occlusion_radius)
        self.stats = ExtractionStats()
        self.builder: QueryBuilder | None = None  # the last recording's builder (its sightings, history)

    # ------------------------------------------------------------------ driver
    def extract(self, frames: Iterable[Frame], recording: str, *, on_sample=None) -> Samples:
        """All samples of one recording (the frames are buffered: labels need whole trajectories).

        ``on_sample(builder, time, egos, queries)``, if given, is called at each sample time with
        the egos whose view was recorded there and the queries kept (e.g. to collect the query
        contexts of models that need them, or to replay the same queries online)."""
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
        rows = _Rows(scenario=self.scenario.name, recording=str(recording))
        self.builder = qb = QueryBuilder(self.road_map, self.scenario, detector=self.detector,
                                         features=self.features)
        qb.warm_up()  # the static map caches and compiled kernels (cheap when already warm)
        for i, frame in enumerate(frames):
            qb.observe(frame)
            if i in sample_at:
                self.stats.sample_times += 1
                viewed, kept = self._sample_time(qb, frame, goals, egos, rng, rows)
                if on_sample is not None:
                    on_sample(qb, float(frame.time), viewed, kept)
        out = rows.samples()
        self.stats.queries, self.stats.rows = rows.n_queries, len(out)
        for stage, key in (("goals", "goals"), ("base", "base"), ("occlusions", "occlusion"),
                           ("indicators", "indicators")):
            self.stats.seconds[key] = qb.timing[stage]
        return out

    # ------------------------------------------------------------------ one sample time
    def _sample_time(self, qb: QueryBuilder, frame: Frame, goals: dict[str, TrueGoal], egos: set[str],
                     rng: np.random.Generator, rows: "_Rows") -> tuple[list[str], list]:
        t = float(frame.time)
        ids = np.asarray(frame.ids).astype(str)
        targets = [v for v in ids if v in goals and goals[v].first_time <= t < goals[v].goal_time]
        # an ego with no possible target needs no occlusion (and a frame holding only the ego has none)
        ego_list = [v for v in ids if v in egos and any(u != v for u in targets)]
        for e in ego_list:  # every ego's view is recorded (the visibility memory), chosen or not
            qb.view(e)
        kept = []
        for e in self._choose_egos(ego_list, rng):
            queries, skipped = qb.queries(e, [v for v in targets if v != e])
            for why in skipped.values():
                self._count_skip(why)
            for q in queries:
                tg = goals[q.target]
                label = q.goal_index == tg.goal_index
                if not label.any():
                    self.stats.true_goal_missing += 1
                rows.add(q, label, float(tg.fraction(t)))
            kept += queries
        return ego_list, kept

    def _count_skip(self, why) -> None:
        if why.kind == "hidden":
            self.stats.hidden += 1
        elif why.kind == "no_goal":
            self.stats.no_goal += 1
        elif why.kind == "off_map":
            self.stats.off_map += 1
            self.stats.last_skip = why.message

    def _choose_egos(self, ego_list: list[str], rng: np.random.Generator) -> list[str]:
        """Every ego, or a seeded random subset of ``max_egos_per_step`` (in frame order)."""
        k = self.config.max_egos_per_step
        if k is None or len(ego_list) <= k:
            return ego_list
        pick = set(rng.choice(ego_list, size=k, replace=False).tolist())
        return [e for e in ego_list if e in pick]


@dataclass
class _Rows:
    """Queries accumulated during one recording, with their labels and fractions."""

    scenario: str
    recording: str
    queries: list = field(default_factory=list)
    labels: list = field(default_factory=list)
    fractions: list = field(default_factory=list)

    @property
    def n_queries(self) -> int:
        return len(self.queries)

    def add(self, query, label: np.ndarray, fraction: float) -> None:
        self.queries.append(query)
        self.labels.append(label)
        self.fractions.append(fraction)

    def samples(self) -> Samples:
        if not self.queries:
            return Samples.empty()
        return query_samples(self.queries, self.scenario, recording=self.recording, labels=self.labels,
                             fractions=self.fractions)


def extract_samples(scenario, frames: Iterable[Frame], *, recording: str = "0",
                    config: ExtractionConfig = ExtractionConfig(), road_map=None) -> Samples:
    """Samples of one recording of ``scenario`` (a :class:`Scenario` or its name)."""
    if isinstance(scenario, str):
        from recognizer.scenario import load_scenario

        scenario = load_scenario(scenario)
    ex = DatasetExtractor(scenario, road_map=road_map, config=config)
    return ex.extract(frames, recording)
