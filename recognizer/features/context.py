"""What a model may need beyond the feature rows: the query context.

A :class:`QueryContext` gives, for each query of a samples table, the road map and scenario,
the generated goals (with their lane paths), the target's observed trajectory up to the query
time with the frames where the ego could not see it (:class:`ObservedTrack`), and the ego's
view (the :class:`~recognizer.occlusion.detector.OcclusionResult`). An inverse-planning model (IGP2)
and a trajectory model need these; tree models ignore them.

Queries are found by their key ``(scenario, recording, ego_id, target_id, time)``, so a context
stays valid when samples tables (of several scenarios) are concatenated or their ``sample_id``
renumbered; each scenario has its road map in the context.

Visibility along the track comes from the builder's visibility memory
(:class:`~recognizer.occlusion.sightings.Sighting`): a frame counts as seen when the latest record at or
before it says so. Online with ``observe(frame, egos=...)`` that is exact at every frame;
offline the records are the 1 s sample times, so a gap is known to that resolution.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Iterator, Sequence

import numpy as np

from recognizer.errors import OgritSimError

if TYPE_CHECKING:  # pragma: no cover
    from recognizer.occlusion import OcclusionResult
    from recognizer.features.queries import Query, QueryBuilder

Key = tuple[str, str, str, str, float]
"""A query's key: (scenario, recording, ego id, target id, time [s] rounded to 1 ms)."""


class ContextError(OgritSimError, ValueError):
    """A query of a samples table has no entry in the context, or a track is malformed."""


def query_key(scenario: str, recording: str, ego: str, target: str, t: float) -> Key:
    return (str(scenario), str(recording), str(ego), str(target), round(float(t), 3))


@dataclass(frozen=True)
class ObservedTrack:
    """The target's trajectory up to the query time, in time order: arrays (n,) ``times`` [s],
    ``x, y`` [m], ``heading`` [rad], ``speed`` [m/s], and ``visible`` (bool): whether the ego saw
    the target at that frame."""

    times: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    speed: np.ndarray
    visible: np.ndarray

    def __post_init__(self):
        n = len(self.times)
        for name in ("x", "y", "heading", "speed", "visible"):
            if len(getattr(self, name)) != n:
                raise ContextError(f"ObservedTrack: {name} has {len(getattr(self, name))} values, times has {n}")
        if n and (not np.all(np.isfinite(np.column_stack([self.times, self.x, self.y, self.heading, self.speed])))
                  or np.any(np.diff(self.times) <= 0)):
            raise ContextError("ObservedTrack: values must be finite and times increasing")

    def __len__(self) -> int:
        return len(self.times)


@dataclass(frozen=True)
class QueryInfo:
    """One query's context: its goals (row order), the target's track and the ego's view."""

    query: "Query"
    track: ObservedTrack
    view: "OcclusionResult | None" = None


@dataclass
class QueryContext:
    """The context of many queries (see the module docstring): ``maps`` scenario name ->
    (RoadMap, Scenario), ``entries`` query key -> :class:`QueryInfo`.

    ``memory``: what a model carries over a vehicle's queries from one call to the next, keyed by
    the pair (scenario, recording, ego id, target id), its values the model's own (e.g. IGP2's
    posterior smoothed over time). The online :class:`~recognizer.pipeline.Recognizer` gives every
    context it makes its one memory (it forgets a pair when either vehicle leaves the frame);
    None (offline): a model that needs earlier queries folds over the ones in the samples table
    it is given, so its output depends on that table alone."""

    maps: dict[str, tuple[object, object]] = field(default_factory=dict)
    entries: dict[Key, QueryInfo] = field(default_factory=dict)
    memory: dict | None = None

    def add(self, road_map, scenario, recording: str, info: QueryInfo) -> None:
        self.maps.setdefault(scenario.name, (road_map, scenario))
        q = info.query
        self.entries[query_key(scenario.name, recording, q.ego, q.target, q.time)] = info

    def road_map(self, scenario: str):
        """The RoadMap of scenario ``scenario`` (ContextError if the context has none)."""
        try:
            return self.maps[str(scenario)][0]
        except KeyError:
            raise ContextError(f"the query context has no road map of scenario {scenario!r}") from None

    def get(self, scenario: str, recording: str, ego: str, target: str, t: float) -> QueryInfo:
        try:
            return self.entries[query_key(scenario, recording, ego, target, t)]
        except KeyError:
            raise ContextError(f"no context for the query of target {target!r} seen by {ego!r} at t={t} s in "
                               f"recording {recording!r} of {scenario!r}") from None

    def __len__(self) -> int:
        return len(self.entries)

    def for_samples(self, samples) -> Iterator[tuple[np.ndarray, QueryInfo]]:
        """(row indices of one query, its context) for every query of ``samples``, in sample order."""
        _, group = samples.group_index()
        order = np.argsort(group, kind="stable")
        starts = np.flatnonzero(np.r_[True, np.diff(group[order]) != 0])
        for k, s in enumerate(starts):
            rows = order[s:starts[k + 1] if k + 1 < len(starts) else len(order)]
            r = int(rows[0])
            yield rows, self.get(samples["scenario"][r], samples["recording"][r], samples["ego_id"][r],
                                 samples["target_id"][r], float(samples["time"][r]))

    def merge(self, other: "QueryContext") -> "QueryContext":
        for k, v in other.maps.items():
            self.maps.setdefault(k, v)
        self.entries.update(other.entries)
        return self

    @classmethod
    def from_builder(cls, qb: "QueryBuilder", queries: Sequence["Query"], *, recording: str = "online",
                     with_views: bool = True, memory: dict | None = None) -> "QueryContext":
        """The context of ``queries`` made by ``qb`` at its newest frame (``memory``: see the class)."""
        ctx = cls(memory=memory)
        for q in queries:
            ctx.add(qb.road_map, qb.scenario, recording, QueryInfo(q, observed_track(qb, q.ego, q.target, q.time),
                                                                   qb.view(q.ego) if with_views else None))
        return ctx


def observed_track(qb: "QueryBuilder", ego: str, target: str, t: float) -> ObservedTrack:
    """The target's trajectory in the builder's history up to ``t`` [s], with the ego's visibility."""
    tr = qb.history.trajectory(target, -np.inf, t)
    s = qb.sightings.get((ego, target))
    visible = s.visible_at(tr.time) if s is not None else np.zeros(len(tr), bool)
    return ObservedTrack(tr.time, tr.x, tr.y, tr.heading, tr.speed, visible)
