"""Extraction protocol on hand-made heckstrasse traffic (real map, goals and occlusion;
instrumented feature extractor so that every call can be counted)."""

from collections import Counter

import numpy as np
import pytest

from experiments.data.extract import DatasetExtractor, ExtractionConfig, ExtractionError, sample_frame_indices
from handmade import SPEED, heck_map, traffic
from recognizer.schema import ALL_FEATURES, BASE_FEATURES, INDICATOR_FEATURES


@pytest.fixture(scope="module")
def heck():
    return heck_map()


class CountingFeatures:
    """Base features: speed column = target speed, angle_to_goal column = scenario goal index."""

    def __init__(self):
        self.base_calls = Counter()
        self.ind_calls = []

    def base(self, history, target_id, t, goals):
        self.base_calls[(target_id, t)] += 1
        out = np.zeros((len(goals), len(BASE_FEATURES)))
        out[:, BASE_FEATURES.index("speed")] = history.state(target_id, t).speed
        out[:, BASE_FEATURES.index("angle_to_goal")] = [g.scenario_goal for g in goals]
        return out

    def indicators(self, history, target_id, t, goals, occlusion, visible_now, visible_1s_ago, first_visible,
                   base=None):
        assert visible_now and first_visible.id == target_id and first_visible.time <= t
        assert base is not None and base.shape == (len(goals), len(BASE_FEATURES))  # base rows are reused
        self.ind_calls.append((target_id, t, visible_1s_ago))
        out = np.zeros((len(goals), len(INDICATOR_FEATURES)))
        out[:, INDICATOR_FEATURES.index("target_1s_occluded")] = 0.0 if visible_1s_ago else 1.0
        return out


def _true_goal_time(frames, vid, goal_xy, threshold):
    for f in frames:
        if vid in f.ids:
            r = f.index(vid)
            if np.hypot(f.x[r] - goal_xy[0], f.y[r] - goal_xy[1]) < threshold:
                return f.time
    raise AssertionError(f"{vid} never reaches its goal")


def test_sample_times_are_multiples_of_the_interval():
    t = np.round(np.arange(1, 200) * 0.04, 6)
    idx = sample_frame_indices(t, 1.0)
    assert t[idx].tolist() == [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
    t30 = np.arange(1, 100) * 0.033366  # openDD frame period
    assert np.allclose(np.rint(t30[sample_frame_indices(t30, 1.0)]), [1.0, 2.0, 3.0])


def test_protocol_labels_fractions_and_call_counts(heck):
    sc, m = heck
    frames = traffic(heck)
    feats = CountingFeatures()
    ex = DatasetExtractor(sc, road_map=m, features=feats)
    s = ex.extract(frames, "30")
    assert len(s) and set(s["recording"]) == {"30"} and set(s["scenario"]) == {"heckstrasse"}
    assert set(s["target_id"]) <= {"A", "B", "C"} and set(s["ego_id"]) <= {"A", "B", "C"}
    assert not (s["ego_id"] == s["target_id"]).any()
    assert np.allclose(s["time"], np.rint(s["time"]))
    # goal rows are scenario goals; goal_index is what the generated goal matched
    assert np.array_equal(s["goal_index"], s["angle_to_goal"].astype(int))
    truth = {"A": 1, "B": 0, "C": 0}
    ids, inv = np.unique(s["sample_id"], return_inverse=True)
    for k in range(len(ids)):
        rows = inv == k
        tgt = s["target_id"][rows][0]
        assert s["label"][rows].sum() == 1 and s["goal_index"][rows][s["label"][rows]][0] == truth[tgt]
    # fraction = (t - first time) / (goal time - first time), goal time from the frames themselves
    for vid, g in truth.items():
        first = next(f.time for f in frames if vid in f.ids)
        t_goal = _true_goal_time(frames, vid, (sc.goals[g].x, sc.goals[g].y), sc.goal_threshold)
        rows = s["target_id"] == vid
        assert np.allclose(s["fraction"][rows], (s["time"][rows] - first) / (t_goal - first))
        assert s["time"][rows].max() < t_goal
    # base features once per (target, time); indicators once per (ego, target, time) query
    assert max(feats.base_calls.values()) == 1
    assert len(feats.ind_calls) == ex.stats.queries == len(ids)
    assert s["speed"].tolist() == [SPEED] * len(s)
    # every (ego, target, time) pair is either a query or skipped as hidden
    pairs = 0
    for f in frames:
        if abs(f.time - round(f.time)) > 1e-9:
            continue
        present = [v for v in ("A", "B", "C") if v in f.ids]
        for e in present:
            for v in present:
                if v != e and f.time < _true_goal_time(frames, v, (sc.goals[truth[v]].x, sc.goals[truth[v]].y),
                                                       sc.goal_threshold):
                    pairs += 1
    assert ex.stats.queries + ex.stats.hidden == pairs
    # the first query of each (ego, target) pair has no state 1 s before: target_1s_occluded
    seen = set()
    order = np.lexsort((s["time"], s["target_id"], s["ego_id"]))
    for r in order:
        key = (s["ego_id"][r], s["target_id"][r])
        if key not in seen:
            assert s["target_1s_occluded"][r] == 1.0
            seen.add(key)
    assert list(s.columns)[-len(ALL_FEATURES):] == list(ALL_FEATURES)


def test_ego_subsampling_is_seeded_and_bounded(heck):
    sc, m = heck
    frames = traffic(heck)
    runs = []
    for _ in range(2):
        ex = DatasetExtractor(sc, road_map=m, features=CountingFeatures(),
                              config=ExtractionConfig(max_egos_per_step=1, seed=5))
        s = ex.extract(frames, "30")
        runs.append(s)
        for t in np.unique(s["time"]):
            assert len(set(s["ego_id"][s["time"] == t])) == 1
    assert runs[0]["ego_id"].tolist() == runs[1]["ego_id"].tolist()


def test_times_must_increase(heck):
    sc, m = heck
    frames = traffic(heck)[:30]
    frames[10] = frames[9]
    with pytest.raises(ExtractionError, match="recording '7': frame times not increasing at frame 10"):
        DatasetExtractor(sc, road_map=m, features=CountingFeatures()).extract(frames, "7")


def test_real_features_on_handmade_traffic(heck):
    """The real feature extractor: known speeds, path lengths shrinking by ~10 m per second."""
    sc, m = heck
    s = DatasetExtractor(sc, road_map=m).extract(traffic(heck), "30")
    assert len(s) and np.allclose(s["speed"], SPEED)
    for f in ALL_FEATURES:
        assert np.all(np.isfinite(s[f])), f
    # target A as seen by B: on its true goal, path_to_goal_length drops by SPEED * 1 s per sample
    rows = (s["target_id"] == "A") & (s["ego_id"] == "B") & s["label"]
    t, path = s["time"][rows], s["path_to_goal_length"][rows]
    assert len(t) >= 2
    assert np.allclose(np.diff(path) / np.diff(t), -SPEED, atol=0.5)
    # heading towards the true goal: |angle_to_goal| of the true goal below that of the other goal early on
    first = s["sample_id"][rows][0]
    q = s["sample_id"] == first
    assert abs(s["angle_to_goal"][q & s["label"]][0]) < abs(s["angle_to_goal"][q & ~s["label"]][0])
