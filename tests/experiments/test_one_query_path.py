"""One recognition path: the same frames through offline extraction and the online recognizer
give identical query rows and feature values (real SUMO traffic, real map and occlusions)."""

import numpy as np
import pytest

from experiments.extract import DatasetExtractor
from recognizer.map import RoadMap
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
def test_extraction_and_online_recognizer_give_identical_rows():
    from ogrit_sim.sim import Simulation

    sc = load_scenario("heckstrasse")
    with Simulation(sc, seed=3, demand=60.0, rate=900.0) as sim:
        frames = list(sim.frames(45.0))
    road_map = RoadMap.from_scenario(sc)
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
