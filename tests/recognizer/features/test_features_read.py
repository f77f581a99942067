"""The online recognizer computes only what the model reads: the costly indicators
(``OPTIONAL_FEATURES``) are left NaN for goals whose tree does not test them, and the
posteriors are exactly those of the full rows."""

import numpy as np
import pytest

from recognizer.models.ogrit import OGRIT
from recognizer.pipeline import Recognizer
from recognizer.samples import Samples, SamplesError
from recognizer.schema import ALL_FEATURES, OPTIONAL_FEATURES
from recognizer.trees.learner import OcclusionAwareTree

from tests.experiments.data.test_one_query_path import Capture as Seen


def test_tree_reports_the_features_it_tests():
    x = np.array([[0.0, 5.0], [1.0, 5.0]] * 20)
    tree = OcclusionAwareTree(possibly_missing={}, min_samples_leaf=1).fit(x, x[:, 0] > 0.5, feature_names=["a", "b"])
    assert tree.features_tested() == frozenset({"a"})  # b is constant: never tested


def _samples(n_per_type: int = 40, seed: int = 0) -> Samples:
    """Rows whose label is vehicle_in_front_missing for straight-on, speed > 5 m/s for exit-left."""
    rng = np.random.default_rng(seed)
    n = 2 * n_per_type
    cols = {f: np.zeros(n) for f in ALL_FEATURES}
    cols["speed"] = rng.uniform(0, 10, n)
    cols["vehicle_in_front_missing"] = (rng.uniform(size=n) < 0.5).astype(float)
    types = np.array(["straight-on"] * n_per_type + ["exit-left"] * n_per_type, dtype=object)
    label = np.where(types == "straight-on", cols["vehicle_in_front_missing"] > 0.5, cols["speed"] > 5.0)
    cols.update(sample_id=np.arange(n), scenario=np.full(n, "heckstrasse", object),
                recording=np.full(n, "r", object), ego_id=np.full(n, "e", object),
                target_id=np.full(n, "t", object), time=np.zeros(n), fraction=np.zeros(n),
                goal_index=np.zeros(n, np.int64), goal_type=types, goal_x=np.zeros(n), goal_y=np.zeros(n),
                label=label)
    return Samples(cols)


def test_ogrit_reads_per_goal_type_the_tested_features_and_their_indicators():
    m = OGRIT(min_samples_leaf=2, ccp_alpha=0.0).fit(_samples())
    assert m.features_read("straight-on") == {"vehicle_in_front_missing"}
    # speed is possibly missing: its indicator target_1s_occluded is read too (the mask needs it)
    assert m.features_read("exit-left") == {"speed", "target_1s_occluded"}
    assert m.features_read("u-turn") == frozenset()  # no tree: a constant likelihood


def test_partial_tables_allow_nan_only_where_named_and_cannot_be_stored(tmp_path):
    s = _samples(5)
    cols = s.columns
    cols["oncoming_vehicle_missing"] = np.full(len(s), np.nan)
    with pytest.raises(SamplesError, match="oncoming_vehicle_missing"):
        Samples(cols)
    part = Samples(cols, not_computed=["oncoming_vehicle_missing"])
    assert part.select(np.arange(3)).not_computed == {"oncoming_vehicle_missing"}
    assert Samples.concat([part, s]).not_computed == {"oncoming_vehicle_missing"}
    with pytest.raises(SamplesError, match="cannot be stored"):
        part.write_parquet(tmp_path / "x.parquet")
    assert not (tmp_path / "x.parquet").exists()
    with pytest.raises(SamplesError, match="may be left not computed"):
        Samples(s.columns, not_computed=["speed"])
    bad = s.columns
    bad["speed"] = np.full(len(s), np.nan)
    with pytest.raises(SamplesError, match="speed"):
        Samples(bad, not_computed=["oncoming_vehicle_missing"])


class Capture(Seen):
    """Wraps a model: keeps every samples table it is asked about, answers with the model."""

    def __init__(self, model):
        super().__init__()
        self.model = model

    def features_read(self, *a):
        return self.model.features_read(*a)

    def predict_proba(self, samples):
        super().predict_proba(samples)
        return self.model.predict_proba(samples)


@pytest.mark.sumo
def test_posteriors_equal_with_and_without_the_unread_indicators(heck_traffic):
    from experiments.data.extract import DatasetExtractor

    sc, road_map, frames = heck_traffic
    data = DatasetExtractor(sc, road_map=road_map).extract(frames, "r")
    # a model that reads the front indicator for straight-on and the oncoming one for the turns
    cols = data.columns
    kind = cols["goal_type"]
    cols["label"] = np.where(kind == "straight-on", cols["vehicle_in_front_missing"] > 0.5,
                             np.where(kind == "exit-left", cols["speed"] > np.median(cols["speed"]),
                                      cols["oncoming_vehicle_missing"] > 0.5))
    model = OGRIT(min_samples_leaf=2, ccp_alpha=0.0).fit(Samples(cols))
    reads = {t: model.features_read(t) for t in set(kind.tolist())}
    assert any(set(OPTIONAL_FEATURES) & r for r in reads.values())
    assert any(not set(OPTIONAL_FEATURES) <= r for r in reads.values())

    lazy, full = Capture(model), Capture(model)
    recs = [Recognizer(lazy, road_map, sc), Recognizer(full, road_map, sc, all_features=True)]
    posts = [[], []]
    for i, frame in enumerate(frames):
        for r in recs:
            r.observe(frame)
        if i % 25 == 0 and i >= 100:
            for e in [str(v) for v in frame.ids[:4]]:
                for k, r in enumerate(recs):
                    posts[k].append(r.infer(e))
    assert posts[0] == posts[1] and sum(len(p) for p in posts[0]) > 30
    a = np.vstack([s.matrix(ALL_FEATURES) for s in lazy.seen])
    b = np.vstack([s.matrix(ALL_FEATURES) for s in full.seen])
    nan = np.isnan(a)
    assert nan.any() and not np.isnan(b).any()
    assert set(np.flatnonzero(nan.any(axis=0))) <= {ALL_FEATURES.index(f) for f in OPTIONAL_FEATURES}
    np.testing.assert_array_equal(a[~nan], b[~nan])
    types = np.concatenate([s["goal_type"] for s in lazy.seen])
    for j, f in ((ALL_FEATURES.index(f), f) for f in OPTIONAL_FEATURES):  # NaN exactly where not read
        np.testing.assert_array_equal(nan[:, j], [f not in reads.get(t, frozenset()) for t in types])


@pytest.mark.sumo
def test_every_generated_goal_and_a_per_scenario_goal_model(heck_traffic):
    """scenario_goals_only=False gives goals without a scenario goal (goal_index -1): a model keyed
    per scenario goal (GRIT) is asked about them like its rows say, and gets no crash."""
    from experiments.data.extract import DatasetExtractor
    from recognizer.models.grit import GRIT

    sc, road_map, frames = heck_traffic
    model = GRIT(min_samples_leaf=2).fit(DatasetExtractor(sc, road_map=road_map).extract(frames, "r"))
    rec = Recognizer(model, road_map, sc, scenario_goals_only=False)
    out = {}
    for i, frame in enumerate(frames):  # until a target leaving on an exit road (its dead end is no scenario goal)
        rec.observe(frame)
        if i % 25 == 24:
            out.update(rec.infer(str(frame.ids[0])))
            if any(g.scenario_goal is None for goals in out.values() for g, _ in goals):
                break
    assert out and any(g.scenario_goal is None for goals in out.values() for g, _ in goals)
    for goals in out.values():
        assert abs(sum(p for _, p in goals) - 1.0) < 1e-9


@pytest.mark.parametrize("answer", [None, "speed", ["speed", "not_a_feature"]])
def test_a_model_whose_features_read_is_malformed_gets_a_clear_error(heck_traffic, answer):
    from recognizer.pipeline import RecognizerError

    class Odd(Seen):
        def features_read(self, *a):
            return answer

    sc, road_map, frames = heck_traffic
    rec = Recognizer(Odd(), road_map, sc)
    with pytest.raises(RecognizerError, match="features_read"):
        for i, frame in enumerate(frames):
            rec.observe(frame)
            if i % 25 == 0:
                for e in [str(v) for v in frame.ids]:
                    rec.infer(e)


@pytest.mark.sumo
def test_what_a_target_reads_is_asked_once_per_frame_for_every_ego(heck_traffic):
    """The query builder asks ``reads`` about a target's goals once per frame, whatever the number
    of egos that see it; the rows are those each ego gets alone."""
    from recognizer.features.queries import QueryBuilder

    sc, road_map, frames = heck_traffic
    asked = []

    def reads(goal_type, scenario, goal_index):
        asked.append((goal_type, goal_index))
        return frozenset({"vehicle_in_front_missing"}) if goal_type == "straight-on" else frozenset()

    shared, alone = QueryBuilder(road_map, sc), QueryBuilder(road_map, sc)
    last = max(range(200, len(frames), 25), key=lambda i: len(frames[i].ids))  # the busiest second
    for frame in frames[:last + 1]:
        shared.observe(frame)
        alone.observe(frame)
    egos = [str(v) for v in frames[last].ids]
    rows = {}
    for e in egos:
        qs, _ = shared.queries(e, reads=reads)
        rows.update({(e, q.target): q.features for q in qs})
    goals_seen = {q_target: len(shared.target(q_target).goals) for _, q_target in rows}
    assert len(egos) > 3 and len({t for _, t in rows}) > 3
    assert len(asked) == sum(goals_seen.values())  # once per target, not once per (ego, target)
    for e in egos:
        qs, _ = alone.queries(e, reads=reads)
        for q in qs:
            np.testing.assert_array_equal(q.features, rows[(e, q.target)])
