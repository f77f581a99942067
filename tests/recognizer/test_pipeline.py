"""The online recognizer on hand-made frames: posteriors, hidden targets, visibility memory."""

from __future__ import annotations

import numpy as np
import pytest

from recognizer.scenario import load_scenario
from recognizer.features.extractor import FeatureExtractor
from recognizer.frame import Frame
from recognizer.goals.generation import generate_goals
from recognizer.map.road_map import RoadMap
from recognizer.occlusion.detector import OcclusionDetector
from recognizer.pipeline import STAGES, Recognizer, RecognizerError
from recognizer.features.queries import Query, query_samples
from recognizer.samples import Samples
from recognizer.synthetic.samples import synthetic_model as _synthetic_model
from recognizer.schema import ALL_FEATURES, INDICATOR_FEATURES


def synthetic_model(seed: int = 0):
    """OGRIT fitted on random samples whose true goal has a small angle_to_goal (seeded)."""
    return _synthetic_model(n_queries=300, seed=seed)


class Capture:
    """A test double for a model: uniform posterior, remembers the samples it was given."""

    def __init__(self):
        self.seen: list[Samples] = []

    def predict_proba(self, samples: Samples) -> np.ndarray:
        self.seen.append(samples)
        _, inv = samples.group_index()
        return 1.0 / np.bincount(inv)[inv]


def frame(t, rows) -> Frame:
    ids, x, y, h, cls, ln, wd = zip(*rows)
    n = len(ids)
    return Frame(t, np.array(ids, object), np.array(x, float), np.array(y, float), np.array(h, float),
                 np.full(n, 5.0), np.zeros(n), np.array(ln, float), np.array(wd, float),
                 np.array(cls, object), np.array([""] * n, object))


@pytest.fixture(scope="module")
def scene():
    sc = load_scenario("heckstrasse")
    m = RoadMap.from_scenario(sc)
    lane = m.nearest_lanes([(9.5, -6.2)], None, 4.0)[0][0]
    s0 = m.project(lane, (9.5, -6.2))[0]

    def on_lane(ds):
        x, y = m.point_at(lane, s0 + ds)
        return x, y, m.heading_at(lane, s0 + ds)

    ex, ey, eh = on_lane(0.0)     # the ego
    vx, vy, vh = on_lane(8.0)     # a van right in front of it (parked: an obstacle)
    tx, ty, th = on_lane(30.0)    # a car hidden behind the van

    def rows(van_present: bool, t: float):
        r = [("ego", ex, ey, eh, "car", 4.5, 1.8), ("hidden", tx, ty, th, "car", 4.5, 1.8)]
        if van_present:
            r.append(("van", vx, vy, vh, "parked", 6.0, 3.0))
        return r

    return sc, m, rows


def test_posteriors_hidden_targets_and_timing(scene):
    sc, m, rows = scene
    rec = Recognizer(synthetic_model(), m, sc)
    with pytest.raises(RecognizerError, match="observe"):
        rec.infer("ego")
    for k in range(30):
        rec.observe(frame(k / 25, rows(True, k / 25)))
    assert rec.infer("ego") == {}
    assert rec.skipped == {"hidden": "hidden from the ego"}
    rec2 = Recognizer(synthetic_model(), m, sc)
    for k in range(30):
        rec2.observe(frame(k / 25, rows(False, k / 25)))
    out = rec2.infer("ego")
    assert set(out) == {"hidden"}
    goals = [g for g, _ in out["hidden"]]
    p = np.array([p for _, p in out["hidden"]])
    assert p.sum() == pytest.approx(1.0) and np.all(p >= 0)
    st = rec2.history.state("hidden", rec2.history.latest_time)
    expect = [g for g in generate_goals(m, st.x, st.y, st.heading, scenario=sc) if g.scenario_goal is not None]
    assert [(g.x, g.y, g.type) for g in goals] == [(g.x, g.y, g.type) for g in expect][:len(goals)]
    assert set(rec2.last_timing) == set(STAGES) | {"total", "base", "indicators"}
    assert rec2.last_timing["features"] == pytest.approx(rec2.last_timing["base"] + rec2.last_timing["indicators"])
    assert all(v >= 0 for v in rec2.last_timing.values())
    assert sum(rec2.last_timing[k] for k in STAGES) <= rec2.last_timing["total"] + 1e-9
    assert rec2.last_timing_ms["total"] == pytest.approx(rec2.last_timing["total"] * 1e3)
    with pytest.raises(RecognizerError, match="'nobody'"):
        rec2.infer("nobody")


def test_same_posterior_as_the_offline_path(scene):
    sc, m, rows = scene
    model = synthetic_model(1)
    rec = Recognizer(model, m, sc)
    frames = [frame(k / 25, rows(False, k / 25)) for k in range(40)]
    for f in frames:
        rec.observe(f)
        rec.infer("ego")  # every frame: the visibility memory fills up
    out = rec.infer("ego")
    t = rec.history.latest_time
    fx = FeatureExtractor(m, sc)
    goals = [g for g, _ in out["hidden"]]
    base = fx.base(rec.history, "hidden", t, goals)
    occ = OcclusionDetector.from_scenario(sc).for_frame(frames[-1], "ego")
    ind = fx.indicators(rec.history, "hidden", t, goals, occ, True, True, rec.history.first_state("hidden"))
    idx = np.array([-1 if g.scenario_goal is None else g.scenario_goal for g in goals])
    samples = query_samples([Query("ego", "hidden", t, tuple(goals), idx, np.hstack([base, ind]))], sc.name)
    np.testing.assert_allclose([p for _, p in out["hidden"]], model.predict_proba(samples))


def test_visibility_memory_drives_target_1s_occluded_and_first_visible_state(scene):
    sc, m, rows = scene
    cap = Capture()
    rec = Recognizer(cap, m, sc)
    col = INDICATOR_FEATURES.index("target_1s_occluded")
    # 0 .. 1 s: the van hides the car; then it is gone and the car is seen
    for k in range(80):
        t = k / 25
        rec.observe(frame(t, rows(t < 1.0, t)))
        res = rec.infer("ego")
        if t < 1.0:
            assert res == {}
        elif t < 2.0 - 1e-9:
            # seen now, but not at the inference 1 s earlier
            assert cap.seen[-1].matrix(INDICATOR_FEATURES)[:, col].min() == 1.0, t
        elif t > 2.01:
            assert cap.seen[-1].matrix(INDICATOR_FEATURES)[:, col].max() == 0.0, t
    first = rec.queries.sightings[("ego", "hidden")].first_visible
    assert first is not None and first.time == pytest.approx(1.0)


def test_observe_with_egos_records_visibility_without_inference(scene):
    sc, m, rows = scene
    cap = Capture()
    rec = Recognizer(cap, m, sc)
    for k in range(30):
        rec.observe(frame(k / 25, rows(False, k / 25)), egos=["ego"])
    rec.infer("ego")
    col = ALL_FEATURES.index("target_1s_occluded")
    assert cap.seen[-1].matrix(ALL_FEATURES)[:, col].max() == 0.0


def test_query_samples_is_a_valid_table(scene):
    sc, m, rows = scene
    x, y, h = rows(False, 0)[1][1:4]
    goals = generate_goals(m, x, y, h, scenario=sc)
    feats = np.zeros((len(goals), len(ALL_FEATURES)))
    idx = np.array([-1 if g.scenario_goal is None else g.scenario_goal for g in goals])
    s = query_samples([Query("ego", "a", 1.0, tuple(goals), idx, feats),
                       Query("ego", "b", 1.0, tuple(goals[:1]), idx[:1], feats[:1])], "heckstrasse")
    assert len(s) == len(goals) + 1
    np.testing.assert_array_equal(s["sample_id"], [0] * len(goals) + [1])
    assert list(s["goal_type"][:len(goals)]) == [g.type for g in goals]
    assert set(s["goal_index"].tolist()) <= set(range(-1, len(sc.goals)))


def test_infer_all_equals_infer_per_ego(scene):
    sc, m, rows = scene
    cap1, cap2 = Capture(), Capture()
    one, batch = Recognizer(cap1, m, sc), Recognizer(cap2, m, sc)
    for k in range(40):
        f = frame(k / 25, rows(False, k / 25))
        one.observe(f)
        batch.observe(f)
    egos = [str(v) for v in f.ids if str(v) != "parked"]
    each = {e: one.infer(e) for e in egos}
    every = batch.infer_all(egos)
    assert set(every) == set(egos) and any(every.values())
    for e in egos:
        assert {v: [p for _, p in gp] for v, gp in every[e].items()} == {v: [p for _, p in gp] for v, gp in each[e].items()}
    assert len(cap2.seen) == 1  # one model call for all egos
