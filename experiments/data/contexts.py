"""Query contexts of recorded or simulated traffic, for the models that need more than rows.

A model with ``needs_context`` (IGP2's inverse planning) reads each query's observed
trajectory and the ego's visibility along it (:class:`recognizer.features.context.QueryContext`). The
samples cache holds only rows, so the context of a recording is made by running the same
deterministic extraction again (:func:`extract_with_context`): it gives the same queries in the
same order, and each query's key ``(recording, ego, target, time)`` finds its context.

Memory: a target's trajectory is stored once per recording; each query's track is a prefix
view of it (no copy) plus its visibility flags.
"""

from __future__ import annotations

from typing import Iterable, Sequence

import numpy as np

from experiments.data.extract import DatasetExtractor, ExtractionConfig
from recognizer.features import ObservedTrack, QueryContext, QueryInfo
from recognizer.frame import Frame
from recognizer.features import visible_at
from recognizer.samples import Samples

_TOL = 1e-6  # [s]


def extract_with_context(scenario, frames: Iterable[Frame], recording: str, *,
                         config: ExtractionConfig = ExtractionConfig(), road_map=None
                         ) -> tuple[Samples, QueryContext]:
    """The samples of one recording (as :class:`DatasetExtractor` gives them) and their context."""
    ex = DatasetExtractor(scenario, road_map=road_map, config=config)
    pending = []

    def on_sample(qb, t, egos, queries):
        for q in queries:
            s = qb.sightings[(q.ego, q.target)]
            pending.append((q, np.asarray(s.times, float), np.asarray(s.visible, bool)))

    samples = ex.extract(frames, str(recording), on_sample=on_sample)
    ctx = QueryContext()
    if ex.builder is None:
        return samples, ctx
    history, full = ex.builder.history, {}
    for q, rt, rv in pending:
        tr = full.get(q.target)
        if tr is None:
            tr = full[q.target] = history.trajectory(q.target)
        n = int(np.searchsorted(tr.time, q.time + _TOL, side="right"))
        track = ObservedTrack(tr.time[:n], tr.x[:n], tr.y[:n], tr.heading[:n], tr.speed[:n],
                              visible_at(rt, rv, tr.time[:n]))
        ctx.add(ex.road_map, scenario, str(recording), QueryInfo(q, track, None))
    return samples, ctx


def context_for_jobs(jobs: Sequence, log=lambda s: None, *, progress: bool = False) -> QueryContext | None:
    """The merged context of extraction jobs (``experiments.data.dataset.ExtractionJob``: scenario, source,
    config), recomputed serially, with a progress bar (one step a recording) when ``progress``."""
    from tqdm import tqdm

    from recognizer.map import RoadMap
    from recognizer.scenario import load_scenario

    ctx = None
    with tqdm(total=len(jobs), desc="query contexts", unit="rec", disable=not progress) as bar:
        for job in jobs:
            sc = load_scenario(job.scenario)
            log(f"query contexts of {sc.name} recording {job.recording} ...")
            bar.set_postfix_str(f"{sc.name} {job.recording}", refresh=True)
            _, c = extract_with_context(sc, job.source.frames(), job.recording, config=job.config,
                                        road_map=RoadMap.from_scenario(sc))
            ctx = c if ctx is None else ctx.merge(c)
            bar.update(1)
    return ctx
