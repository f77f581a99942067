"""OGRIT / GRIT / OGRIT-Oracle: known trees -> known likelihoods -> known posteriors,
masking of occluded features, explanations, save/load and the CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest
from model_testdata import cells, make_samples

from ogrit_sim.cli import main
from recognizer.trees.explain import describe_condition
from recognizer.models import (GoalRecognitionModel, ModelError, ModelFileError, available_models,
                               load_model, make_model, normalise_groups)
from recognizer.models.grit import GRIT
from recognizer.models.ogrit import OGRIT, OGRITOracle
from recognizer.models.trees import scenario_weights

TREE_MODELS = ("ogrit", "grit", "ogrit_oracle")
from recognizer.schema import NEVER_MISSING


# ----------------------------------------------------------------- data sets
def icl_rows(goal_type: str = "exit-left", **common) -> list[dict]:
    """in_correct_lane separates the labels: 18/2 when true, 2/18 when false."""
    return cells(goal_type, [({"in_correct_lane": 1.0}, 18, 2), ({"in_correct_lane": 0.0}, 2, 18)], **common)


def vif_rows() -> list[dict]:
    """vehicle_in_front_dist predicts the label whether or not the ego can see it."""
    spec = []
    for missing in (0.0, 1.0):
        spec += [({"vehicle_in_front_missing": missing, "vehicle_in_front_dist": 20.0}, 18, 2),
                 ({"vehicle_in_front_missing": missing, "vehicle_in_front_dist": 80.0}, 2, 18)]
    return cells("straight-on", spec)


@pytest.fixture(scope="module")
def icl_model() -> OGRIT:
    return OGRIT().fit(make_samples(icl_rows()))


@pytest.fixture(scope="module")
def vif_samples():
    return make_samples(vif_rows())


def query(*rows: dict, sample_id: int = 0) -> list[dict]:
    return [{"sample_id": sample_id, "goal_index": i, **r} for i, r in enumerate(rows)]


# ----------------------------------------------------------------- interface
def test_base_class_is_abstract():
    with pytest.raises(TypeError):
        GoalRecognitionModel()


def test_registry_and_make_model():
    from recognizer.models import model_class
    from recognizer.models.lstm import LSTMModel

    assert {n: model_class(n) for n in ("ogrit", "grit", "ogrit_oracle", "lstm")} == {
        "ogrit": OGRIT, "grit": GRIT, "ogrit_oracle": OGRITOracle, "lstm": LSTMModel}
    assert set(available_models()) >= {"ogrit", "grit", "ogrit_oracle", "lstm"}
    assert isinstance(make_model("grit", ccp_alpha=0.01), GRIT)
    with pytest.raises(ModelError, match="unknown model 'igp3'.*ogrit.*grit"):
        make_model("igp3")
    with pytest.raises(ModelError, match="no parameter.*depth"):
        make_model("ogrit", depth=3)


def test_not_fitted_and_empty():
    with pytest.raises(ModelError, match="not fitted"):
        OGRIT().likelihood(make_samples(icl_rows()))
    with pytest.raises(ModelError, match="empty"):
        OGRIT().fit(make_samples([]))


# ----------------------------------------------------------------- likelihoods
def test_known_tree_gives_known_likelihoods(icl_model):
    tree = icl_model.trees_["exit-left"]
    assert tree.feature_names_in_[tree.tree_.feature[0]] == "in_correct_lane"
    assert tree.tree_.threshold[0] == 0.5
    q = make_samples([{"goal_type": "exit-left", "in_correct_lane": 1.0},
                      {"goal_type": "exit-left", "in_correct_lane": 0.0}])
    # equal class weights, Laplace alpha 1: (18 + 1) / (20 + 2) and (2 + 1) / (20 + 2)
    np.testing.assert_allclose(icl_model.likelihood(q), [19 / 22, 3 / 22], rtol=1e-12)


def test_posterior_uniform_and_given_priors_unseen_type_is_half(icl_model):
    s = make_samples(query({"goal_type": "exit-left", "in_correct_lane": 1.0}, {"goal_type": "straight-on"})
                     + query({"goal_type": "exit-left", "in_correct_lane": 0.0}, {"goal_type": "u-turn"},
                             sample_id=7))
    np.testing.assert_allclose(icl_model.likelihood(s), [19 / 22, 0.5, 3 / 22, 0.5], rtol=1e-12)
    np.testing.assert_allclose(icl_model.predict_proba(s), [19 / 30, 11 / 30, 3 / 14, 11 / 14], rtol=1e-12)
    # P = 0.2 * 19/22 / (0.2 * 19/22 + 0.8 * 0.5) = 3.8 / 12.6
    p = icl_model.predict_proba(s, priors={"testville": [0.2, 0.8]})
    np.testing.assert_allclose(p[:2], [3.8 / 12.6, 8.8 / 12.6], rtol=1e-12)
    same = OGRIT(priors={"testville": [0.2, 0.8]})
    same.trees_ = icl_model.trees_
    np.testing.assert_array_equal(same.predict_proba(s), p)


def test_all_zero_query_falls_back_to_uniform_and_says_so(icl_model):
    s = make_samples(query({"goal_type": "exit-left"}, {"goal_type": "straight-on"})
                     + [{"sample_id": 1, "goal_index": 2, "goal_type": "straight-on"}])
    post = icl_model.posterior(s, priors={"testville": [0.0, 0.0, 1.0]})
    np.testing.assert_array_equal(post.probability, [0.5, 0.5, 1.0])
    np.testing.assert_array_equal(post.uniform_fallback, [True, True, False])
    prob, flag = normalise_groups(np.array([0.0, 0.0, 0.0, 2.0, 6.0]), np.array([0, 0, 0, 1, 1]))
    np.testing.assert_allclose(prob, [1 / 3, 1 / 3, 1 / 3, 0.25, 0.75])
    np.testing.assert_array_equal(flag, [True, True, True, False, False])


def test_bad_priors_are_rejected(icl_model):
    s = make_samples(icl_rows())
    with pytest.raises(ModelError, match="testville"):
        icl_model.predict_proba(s, priors={"testville": [0.5, -1.0]})
    bad = OGRIT(priors={"testville": []})  # the constructor only stores (scikit-learn's convention) ...
    with pytest.raises(ModelError, match="testville"):
        bad.fit(s)  # ... fit validates


def test_probabilities_are_finite_and_normalised_per_query():
    rng = np.random.default_rng(3)
    types = ["straight-on", "exit-left", "exit-right", "u-turn"]
    rows = []
    for q in range(60):
        for g in range(int(rng.integers(1, 4))):
            rows.append({"sample_id": q, "goal_index": g, "goal_type": types[int(rng.integers(0, 4))],
                         "label": g == 0, "in_correct_lane": float(rng.integers(0, 2)),
                         "angle_in_lane": float(rng.normal(0, 0.3)), "speed": float(rng.uniform(0, 15)),
                         "target_1s_occluded": float(rng.integers(0, 2)),
                         "path_to_goal_length": float(rng.uniform(5, 90))})
    s = make_samples(rows)
    for name in TREE_MODELS:
        p = make_model(name, min_samples_leaf=3).fit(s).predict_proba(s)
        assert np.all(np.isfinite(p)) and np.all(p >= 0)
        np.testing.assert_allclose(np.bincount(s["sample_id"], weights=p), 1.0)


# ----------------------------------------------------------------- occlusion
def test_ogrit_never_reads_an_occluded_feature(vif_samples):
    m = OGRIT().fit(vif_samples)
    t = m.trees_["straight-on"]
    assert t.feature_names_in_[t.tree_.feature[0]] == "vehicle_in_front_missing"
    q = make_samples([{"vehicle_in_front_missing": vm, "vehicle_in_front_dist": d}
                      for vm in (0.0, 1.0) for d in (20.0, 80.0)])
    # seen: the distance decides; occluded: the distance is masked, the 20/20 leaf (21/42)
    np.testing.assert_allclose(m.likelihood(q), [19 / 22, 3 / 22, 0.5, 0.5], rtol=1e-12)
    X = m.mask(q.matrix(m.feature_list))
    col = m.feature_list.index("vehicle_in_front_dist")
    assert np.isnan(X[2:, col]).all() and not np.isnan(X[:2, col]).any()
    assert np.isnan(X[2:, m.feature_list.index("vehicle_in_front_speed")]).all()


def test_a_tree_that_reads_an_occluded_feature_is_caught(vif_samples):
    cheat = OGRIT()
    cheat.trees_ = OGRITOracle().fit(vif_samples).trees_  # splits on the distance even when occluded
    q = make_samples([{"vehicle_in_front_missing": 0.0}, {"vehicle_in_front_missing": 1.0}])
    with pytest.raises(ModelError, match="row 1: the tree of goal type straight-on reads a missing feature"):
        cheat.likelihood(q)


def test_oracle_uses_occluded_values_and_grit_ignores_them(vif_samples):
    q = make_samples([{"vehicle_in_front_missing": 1.0, "vehicle_in_front_dist": d} for d in (20.0, 80.0)])
    oracle = OGRITOracle().fit(vif_samples)
    # one split on the distance over all 80 rows: (36 + 1) / 42 and (4 + 1) / 42
    np.testing.assert_allclose(oracle.likelihood(q), [37 / 42, 5 / 42], rtol=1e-12)
    grit = GRIT().fit(vif_samples)
    assert set(grit.trees_) == {"testville:0:straight-on"}
    assert set(grit.trees_["testville:0:straight-on"].feature_names_in_) <= set(NEVER_MISSING)
    np.testing.assert_array_equal(grit.likelihood(q), [0.5, 0.5])
    with pytest.raises(ModelError, match="cannot use"):
        GRIT(features=["speed", "angle_in_lane"]).fit(vif_samples)


def test_grit_trees_per_scenario_goal_and_ccp_per_scenario():
    rows = icl_rows(scenario="a", goal_index=0) + icl_rows(scenario="b", goal_index=1)
    m = GRIT(ccp_alpha={"a": 0.0, "b": 10.0}).fit(make_samples(rows))
    assert sorted(m.trees_) == ["a:0:exit-left", "b:1:exit-left"]  # one tree per scenario goal and goal type
    assert m.trees_["a:0:exit-left"].ccp_alpha == 0.0 and m.trees_["b:1:exit-left"].tree_.feature[0] == -1
    q = make_samples([{"scenario": "a", "goal_index": 0, "goal_type": "exit-left", "in_correct_lane": 1.0},
                      {"scenario": "b", "goal_index": 1, "goal_type": "exit-left", "in_correct_lane": 1.0},
                      {"scenario": "c", "goal_index": 0, "goal_type": "exit-left", "in_correct_lane": 1.0},
                      {"scenario": "a", "goal_index": 0, "goal_type": "exit-right", "in_correct_lane": 1.0}])
    # scenario a's goal 0 as exit-left has its tree; as exit-right (another type of the same goal) it has none
    np.testing.assert_allclose(m.likelihood(q), [19 / 22, 0.5, 0.5, 0.5], rtol=1e-12)


def test_feature_restriction():
    m = OGRIT(features=["angle_to_goal"]).fit(make_samples(icl_rows()))
    assert m.trees_["exit-left"].feature_names_in_ == ("angle_to_goal",)
    assert m.trees_["exit-left"].tree_.feature[0] == -1  # in_correct_lane is not available
    with pytest.raises(ModelError, match="exit_number .needs exit_number_missing"):
        OGRIT(features=["exit_number", "angle_in_lane"]).fit(make_samples(icl_rows()))
    with pytest.raises(ModelError, match="bogus"):
        OGRIT(features=["bogus"]).fit(make_samples(icl_rows()))


def test_scenario_balancing():
    np.testing.assert_allclose(scenario_weights(np.array(["a", "a", "a", "b"], dtype=object)),
                               [4 / 6, 4 / 6, 4 / 6, 2.0])
    # a: 27/3 and 3/27 ; b: 1/9 and 9/1 (the opposite); weights a 2/3, b 2 cancel the split exactly
    rows = (cells("exit-left", [({"in_correct_lane": 1.0}, 27, 3), ({"in_correct_lane": 0.0}, 3, 27)], scenario="a")
            + cells("exit-left", [({"in_correct_lane": 1.0}, 1, 9), ({"in_correct_lane": 0.0}, 9, 1)], scenario="b"))
    s = make_samples(rows)
    q = make_samples([{"goal_type": "exit-left", "in_correct_lane": 1.0}])
    assert OGRIT().fit(s).likelihood(q)[0] == pytest.approx(0.5, abs=1e-12)
    assert OGRIT(balance_scenarios=False).fit(s).likelihood(q)[0] == pytest.approx(29 / 42, rel=1e-12)


# ----------------------------------------------------------------- explain
def test_explain_reads_like_the_paper(icl_model, vif_samples):
    s = make_samples(query({"goal_type": "exit-left", "in_correct_lane": 1.0}, {"goal_type": "u-turn"}))
    text = icl_model.explain(s, 0)
    assert text.startswith("exit-left (goal 0) has likelihood 0.8636 because in-correct-lane is true (weight 1.73)")
    assert "posterior probability 0.6333 among the 2 goals" in text
    assert "no tree was trained for goal type u-turn" in icl_model.explain(s, 1)
    m = OGRIT().fit(vif_samples)
    q = make_samples([{"vehicle_in_front_missing": 0.0, "vehicle_in_front_dist": 20.0},
                      {"vehicle_in_front_missing": 1.0, "vehicle_in_front_dist": 20.0}])
    assert ("because vehicle-in-front-missing is false (the area ahead is visible) (weight 1), "
            "vehicle-in-front-dist <= 50 m (weight 1.73)") in m.explain(q, 0)
    assert "vehicle-in-front-missing is true (the area ahead is occluded) (weight 1);" in m.explain(q, 1)
    with pytest.raises(ModelError, match="row 5"):
        m.explain(q, 5)


def test_condition_words():
    assert describe_condition("angle_in_lane", -0.61, False) == "angle-in-lane >= 0.61 rad to the right"
    assert describe_condition("angle_in_lane", 0.61, True) == "angle-in-lane > 0.61 rad to the left"
    assert describe_condition("angle_in_lane", 0.2, False) == "angle-in-lane is not more than 0.2 rad to the left"
    assert describe_condition("heading_change_1s", -0.1, True) == "heading-change-1s is less than 0.1 rad to the right"
    assert describe_condition("path_to_goal_length", 84.734, False) == "path-to-goal-length <= 84.73 m"
    assert describe_condition("exit_number", 2.5, True) == "exit-number >= 3"
    assert describe_condition("exit_number", 2.5, False) == "exit-number <= 2"
    assert describe_condition("in_correct_lane", 0.5, False) == "in-correct-lane is false"
    assert describe_condition("exit_number_missing", 0.5, True).startswith("exit-number-missing is true (")


# ----------------------------------------------------------------- files
@pytest.fixture(scope="module")
def mixed_samples():
    rows = icl_rows("exit-left") + vif_rows() + icl_rows("exit-right", scenario="other", goal_index=2)
    for i, r in enumerate(rows):
        r["angle_in_lane"] = 0.01 * (i % 17) - 0.08
    return make_samples(rows)


@pytest.mark.parametrize("name", sorted(TREE_MODELS))
def test_save_load_predicts_identically(name, mixed_samples, tmp_path):
    m = make_model(name, min_samples_leaf=2, priors={"other": [1.0, 2.0, 3.0]}).fit(mixed_samples)
    path = m.save(tmp_path / "sub" / "m.json")
    assert not [p for p in path.parent.iterdir() if p.suffix == ".tmp"]
    doc = json.loads(path.read_text())
    assert (doc["format"], doc["version"], doc["model"]) == ("ogrit-sim-model", 1, name)
    back = load_model(path)
    assert type(back) is type(m) and back.get_params() == m.get_params()
    np.testing.assert_array_equal(back.likelihood(mixed_samples), m.likelihood(mixed_samples))
    np.testing.assert_array_equal(back.predict_proba(mixed_samples), m.predict_proba(mixed_samples))
    assert back.explain(mixed_samples, 3) == m.explain(mixed_samples, 3)


def test_bad_model_files(icl_model, tmp_path):
    good = icl_model.save(tmp_path / "good.json")
    text = good.read_text()
    cases = {
        "corrupt.json": (b"\x89PNG\r\n\x1a\n\x00\xff", "corrupt or truncated"),
        "truncated.json": (text[: len(text) // 2].encode(), "corrupt or truncated"),
        "foreign.json": (b'{"hello": "world"}', "not an ogrit-sim model file"),
        "list.json": (b"[1, 2]", "not an ogrit-sim model file"),
        "v2.json": (text.replace('"version": 1', '"version": 2', 1).encode(), "version 2 is not supported"),
        "igp3.json": (text.replace('"model": "ogrit"', '"model": "igp3"', 1).encode(), "unknown model 'igp3'"),
        "param.json": (text.replace('"max_depth"', '"depth"', 1).encode(), "no parameter"),
        "tree.json": (text.replace('"children_left"', '"kids"', 1).encode(), "tree 'exit-left' is malformed"),
        "cols.json": (json.dumps({**json.loads(text), "params": {**json.loads(text)["params"],
                                                                "features": ["angle_to_goal"]}}).encode(),
                      "reads features"),
    }
    for name, (content, msg) in cases.items():
        (tmp_path / name).write_bytes(content)
        with pytest.raises(ModelFileError, match=msg):
            load_model(tmp_path / name)
    with pytest.raises(ModelFileError, match="no such model file"):
        load_model(tmp_path / "absent.json")


# ----------------------------------------------------------------- CLI
def test_cli_train_explain_draw(mixed_samples, tmp_path, capsys):
    data = mixed_samples.write_parquet(tmp_path / "train.parquet")
    out = tmp_path / "ogrit.json"
    assert main(["train", "--samples", str(data), "--model", "ogrit", "--ccp-alpha", "1e-4",
                 "--min-samples-leaf", "2", "--out", str(out)]) == 0
    m = load_model(out)
    assert m.ccp_alpha == 1e-4 and sorted(m.trees_) == ["exit-left", "exit-right", "straight-on"]
    assert main(["explain", str(out), "--samples", str(data), "--row", "0"]) == 0
    assert "exit-left (goal 0) has likelihood" in capsys.readouterr().out
    assert main(["explain", str(out), "--samples", str(data), "--sample-id", "41"]) == 0
    assert capsys.readouterr().out.startswith("row 41: straight-on (goal 0) has likelihood")
    for suffix, head in ((".txt", "in_correct_lane"), (".dot", "digraph"), (".png", "\x89PNG")):
        target = tmp_path / f"tree{suffix}"
        assert main(["draw-tree", str(out), "--goal-type", "exit-left", "--out", str(target)]) == 0
        assert target.read_bytes()[:40].decode("latin-1").find(head) >= 0
    capsys.readouterr()
    assert main(["draw-tree", str(out), "--goal-type", "cross-road", "--out", str(tmp_path / "x.txt")]) == 2
    assert "no tree 'cross-road'" in capsys.readouterr().err
    (tmp_path / "bad.json").write_text("{")
    assert main(["explain", str(tmp_path / "bad.json"), "--samples", str(data), "--row", "0"]) == 2
    assert main(["train", "--samples", str(data), "--model", "ogrit", "--features", "exit_number",
                 "--out", str(tmp_path / "x.json")]) == 2
