"""One recognition path: the same frames through offline extraction and the online recognizer
give identical query rows and feature values (real SUMO traffic, real map and occlusions)."""

import numpy as np
import pytest

from experiments.data.extract import DatasetExtractor
from recognizer.map.road_map import RoadMap
from recognizer.pipeline import Recognizer
from recognizer.scenario import load_scenario
from recognizer.schema import ALL_FEATURES


class Capture:
    """A duck-typed model that keeps every samples table it is asked about."""

    def __init__(self):
        self.seen = []

    def predict_proba(self, samples):
        self.seen.append(samples)
        return np.full(len(samples), 0.5)


@pytest.mark.sumo
def test_extraction_and_online_recognizer_give_identical_rows(heck_traffic):
    sc, road_map, frames = heck_traffic
    at: dict[float, tuple[list[str], list]] = {}
    offline = DatasetExtractor(sc, road_map=road_map).extract(
        frames, "r", on_sample=lambda qb, t, egos, queries: at.__setitem__(t, (list(egos), list(queries))))
    n_queries = sum(len(q) for _, q in at.values())
    assert n_queries > 50 and offline.matrix(["target_1s_occluded"]).any()  # occlusion happened

    cap = Capture()
    rec = Recognizer(cap, road_map, sc, history_seconds=60.0)
    online = []
    for frame in frames:
        rec.observe(frame)
        if float(frame.time) not in at:
            continue
        egos, queries = at[float(frame.time)]
        for e in egos:  # the same views recorded as offline
            rec.occlusion(e)
        for e in dict.fromkeys(q.ego for q in queries):
            wanted = [q.target for q in queries if q.ego == e]
            before = len(cap.seen)
            out = rec.infer(e, targets=wanted)
            assert set(out) == set(wanted), rec.skipped
            online.extend(cap.seen[before:])
    rows = sum(len(s) for s in online)
    assert rows == len(offline)
    on = np.vstack([s.matrix(ALL_FEATURES) for s in online])
    np.testing.assert_array_equal(on, offline.matrix(ALL_FEATURES))
    for col in ("ego_id", "target_id", "goal_index", "goal_type", "time"):
        np.testing.assert_array_equal(np.concatenate([s[col] for s in online]), offline[col])


class NeedsContext:
    """A model that needs the query context: likelihood = share of the track the ego saw."""

    needs_context = True

    def __init__(self):
        self.infos = []

    def predict_proba(self, samples, *, context=None):
        out = np.zeros(len(samples))
        for rows, info in context.for_samples(samples):
            self.infos.append(info)
            out[rows] = 1.0 / len(rows)
        return out


@pytest.mark.sumo
def test_query_context_online_and_offline_agree():
    from experiments.data.contexts import extract_with_context
    from ogrit_sim.bridge.simulation import Simulation

    sc = load_scenario("heckstrasse")
    with Simulation(sc, seed=3, demand=60.0, rate=900.0) as sim:
        frames = list(sim.frames(30.0))
    road_map = RoadMap.from_scenario(sc)
    samples, ctx = extract_with_context(sc, frames, "r", road_map=road_map)
    assert len(ctx) == len(np.unique(samples["sample_id"])) > 0
    model = NeedsContext()
    rec = Recognizer(model, road_map, sc, history_seconds=60.0)
    r = int(np.flatnonzero(samples["time"] == samples["time"].max())[0])
    ego, target, t = samples["ego_id"][r], samples["target_id"][r], float(samples["time"][r])
    for f in frames:
        rec.observe(f)
        if f.time >= t - 1e-9:
            break
    rec.infer(ego, targets=[target])
    online = model.infos[-1].track
    offline = ctx.get(sc.name, "r", ego, target, t).track
    np.testing.assert_array_equal(online.times, offline.times)
    np.testing.assert_array_equal(online.x, offline.x)
    assert offline.visible[-1] and len(offline) == len(online)  # seen at the query (else no query)
