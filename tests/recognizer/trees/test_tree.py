"""Tests of the occlusion-aware decision tree on tiny data sets whose right tree is known."""

from __future__ import annotations

import copy
import json
import math

import numpy as np
import pytest

from recognizer.trees.learner import OcclusionAwareTree, TreeError, best_splits
from recognizer.trees.export import export_dot, export_text, node_kinds, plot_tree


def H(p: float) -> float:
    """Binary entropy [nat], written out independently of the module."""
    return -(p * math.log(p) + (1 - p) * math.log(1 - p))


def fit(X, y, names, **kw):
    sw = kw.pop("sample_weight", None)
    return OcclusionAwareTree(**kw).fit(np.asarray(X, float), np.asarray(y, bool),
                                        feature_names=names, sample_weight=sw)


# ---------------------------------------------------------------- (a) one split
def test_single_threshold_feature_gives_midpoint_and_pure_leaves():
    x = np.arange(40.0)[:, None]
    tree = fit(x, x[:, 0] >= 20, ["angle_to_goal"])
    t = tree.tree_
    assert t.node_count == 3 and t.feature.tolist() == [0, -1, -1]
    assert t.threshold[0] == 19.5
    # N=40, N_G=20, alpha=1: w_G = w_notG = 42/21 = 2.
    # right (x > 19.5): 20 goal -> 2*21 / (2*21 + 2*1) = 21/22; left: 1/22.
    assert t.value[0] == pytest.approx(0.5, abs=1e-15)
    assert t.value[t.children_right[0]] == pytest.approx(21 / 22, rel=1e-12)
    assert t.value[t.children_left[0]] == pytest.approx(1 / 22, rel=1e-12)
    assert tree.edge_weight(int(t.children_right[0])) == pytest.approx(21 / 11)
    np.testing.assert_allclose(tree.predict([[3.0], [19.5], [19.6], [100.0]]),
                               [1 / 22, 1 / 22, 21 / 22, 21 / 22], rtol=1e-12)


def test_sample_weights_enter_the_counts_and_scaling_them_changes_nothing():
    x = np.arange(40.0)[:, None]
    y = x[:, 0] >= 20
    sw = np.where(y, 3.0, 1.0)
    t = fit(x, y, ["a"], sample_weight=sw).tree_
    # N=80, N_G=60, a = 1 * mean(sw) = 2; w_G = 84/62, w_notG = 84/22.
    # right: w_G*62 / (w_G*62 + w_notG*2) = 11/12; left: w_G*2 / (w_G*2 + w_notG*22) = 1/32.
    assert t.value[t.children_right[0]] == pytest.approx(11 / 12, rel=1e-12)
    assert t.value[t.children_left[0]] == pytest.approx(1 / 32, rel=1e-12)
    t10 = fit(x, y, ["a"], sample_weight=10 * sw).tree_
    np.testing.assert_allclose(t10.value, t.value, rtol=1e-12)


# --------------------------------------------------------- (b) class weighting
def test_class_weights_balance_a_90_10_data_set():
    x = np.r_[np.zeros(90), np.ones(10)][:, None]
    y = np.r_[np.zeros(85, bool), np.ones(5, bool), np.zeros(5, bool), np.ones(5, bool)]
    t = fit(x, y, ["in_correct_lane"]).tree_
    assert t.threshold[0] == 0.5
    # N=100, N_G=10: w_G = 102/11, w_notG = 102/91 -> the root's L is 0.5 exactly.
    wg, wo = 102 / 11, 102 / 91
    assert t.value[0] == pytest.approx(0.5, abs=1e-15)
    assert t.value[t.children_left[0]] == pytest.approx(wg * 6 / (wg * 6 + wo * 86), rel=1e-12)
    assert t.value[t.children_right[0]] == pytest.approx(91 / 102, rel=1e-12)
    # unweighted smoothing would give 6/92 and 0.5: the class weights matter here
    assert t.value[t.children_left[0]] == pytest.approx(546 / 1492)


def test_single_class_gives_a_root_leaf_at_one_half():
    tree = fit(np.arange(30.0)[:, None], np.zeros(30, bool), ["a"])
    assert tree.tree_.node_count == 1
    np.testing.assert_allclose(tree.predict([[1.0], [50.0]]), 0.5)


# ------------------------------------------------------------ (c) look-ahead
NAMES_C = ["angle_in_lane", "speed", "target_1s_occluded"]


def lookahead_data() -> tuple[np.ndarray, np.ndarray]:
    """40 rows with the target occluded 1 s ago (speed missing, 20/20 goal), 40 rows
    visible where speed > 5 is exactly the goal; angle_in_lane is balanced noise."""
    ind = np.r_[np.ones(40), np.zeros(40)]
    y = np.tile(np.r_[np.ones(20, bool), np.zeros(20, bool)], 2)
    speed = np.where(ind == 1, np.nan, np.where(y, 10.0, 0.0) + np.tile(np.arange(20.0), 4) / 10)
    angle = np.tile([0.0, 1.0], 40)
    return np.c_[angle, speed, ind], y


def test_lookahead_reaches_a_feature_hidden_behind_a_useless_indicator():
    X, y = lookahead_data()
    tree = fit(X, y, NAMES_C)
    t = tree.tree_
    assert tree.feature_names_in_[t.feature[0]] == "target_1s_occluded" and t.threshold[0] == 0.5
    false_child, true_child = t.children_left[0], t.children_right[0]
    assert tree.feature_names_in_[t.feature[false_child]] == "speed"
    assert t.threshold[false_child] == pytest.approx((1.9 + 10.0) / 2)
    assert t.feature[true_child] == -1 and t.value[true_child] == pytest.approx(0.5)
    # rows with speed missing are predicted through the indicator without looking at speed
    np.testing.assert_allclose(tree.predict(X[:40]), 0.5)
    assert (tree.predict(X[40:]) > 0.9).sum() == 20
    assert [k for k in node_kinds(tree) if k != "leaf"] == ["indicator", "missing"]


def test_without_lookahead_the_hidden_feature_is_unreachable():
    X, y = lookahead_data()
    tree = fit(X, y, NAMES_C, lookahead=False)
    assert tree.tree_.node_count == 1
    # an oracle-style tree (nothing possibly missing) uses speed directly, after imputing it
    Xo = X.copy()
    Xo[:40, 1] = 5.0
    oracle = fit(Xo, y, NAMES_C, possibly_missing={})
    assert "speed" in {oracle.feature_names_in_[f] for f in oracle.tree_.feature if f >= 0}


def test_predicting_a_missing_value_raises_naming_row_and_feature():
    X, y = lookahead_data()
    tree = fit(X, y, NAMES_C)
    bad = np.array([[0.0, 1.0, 0.0], [0.0, np.nan, 0.0]])
    with pytest.raises(ValueError, match=r"row 1: feature 'speed' is NaN"):
        tree.predict(bad)


def rare_indicator_data(n_true: int) -> tuple[np.ndarray, np.ndarray]:
    """200 rows: speed > 5 is exactly the goal where the target was seen for 1 s; the
    target was occluded (speed missing) on the first ``n_true`` rows."""
    rng = np.random.default_rng(0)
    y = np.arange(200) % 2 == 0
    speed = np.where(y, 10.0, 0.0) + rng.uniform(0, 1, 200)
    ind = (np.arange(200) < n_true).astype(float)
    speed[ind == 1] = np.nan
    angle = np.tile([0.0, 0.0, 1.0, 1.0], 50)  # balanced noise
    return np.c_[angle, speed, ind], y


@pytest.mark.parametrize("n_true", [0, 1, 5])
def test_a_rare_indicator_does_not_lock_its_feature_out(n_true):
    X, y = rare_indicator_data(n_true)
    tree = fit(X, y, NAMES_C, min_samples_leaf=10)
    t = tree.tree_
    assert tree.feature_names_in_[t.feature[0]] == "target_1s_occluded" and t.threshold[0] == 0.5
    false_child, true_child = t.children_left[0], t.children_right[0]
    assert t.feature[true_child] == -1 and t.n_node_samples[true_child] == n_true  # a small leaf
    assert tree.feature_names_in_[t.feature[false_child]] == "speed"
    # the leaf minimum still holds for the split beneath
    for k in (t.children_left[false_child], t.children_right[false_child]):
        assert t.n_node_samples[k] >= 10
    visible = X[:, 2] == 0
    assert ((tree.predict(X[visible]) > 0.5) == y[visible]).all()
    tree.predict(X[~visible])  # the missing speed is never looked at


def test_entropy_is_in_nats():
    from recognizer.trees.learner import entropy

    assert float(entropy(0.5)) == pytest.approx(math.log(2))
    x = np.arange(40.0)[:, None]
    t = fit(x, x[:, 0] >= 20, ["a"]).tree_
    assert t.impurity[0] == pytest.approx(math.log(2))
    assert t.impurity[1] == pytest.approx(H(1 / 22))


# ---------------------------------------------------------------- (d) pruning
def test_split_below_lambda_is_pruned_and_above_is_kept():
    x = np.r_[np.zeros(20), np.ones(20)][:, None]
    y = np.r_[np.ones(8, bool), np.zeros(12, bool), np.ones(12, bool), np.zeros(8, bool)]
    # w_G = w_notG = 2; children L = 9/22 and 13/22, masses half each, root H = ln 2
    gain = math.log(2) - 0.5 * H(9 / 22) - 0.5 * H(13 / 22)
    assert fit(x, y, ["a"], ccp_alpha=0.9 * gain).tree_.node_count == 3
    assert fit(x, y, ["a"], ccp_alpha=1.1 * gain).tree_.node_count == 1


def test_pruning_removes_the_weak_lower_split_only():
    x1 = np.r_[np.zeros(40), np.ones(40)]
    x2 = np.tile(np.r_[np.zeros(20), np.ones(20)], 2)
    y = np.r_[np.ones(2), np.zeros(18), np.ones(2), np.zeros(18),  # x1=0: b carries nothing
              np.ones(16), np.zeros(4), np.ones(20)].astype(bool)  # x1=1: 16/4 and 20/0 by b
    wg = wo = 82 / 41
    L = lambda g, o: wg * (g + 1) / (wg * (g + 1) + wo * (o + 1))  # noqa: E731
    m = lambda g, o: (wg * g + wo * o) / (wg * 40 + wo * 40)  # noqa: E731
    root_gain = H(0.5) - m(4, 36) * H(L(4, 36)) - m(36, 4) * H(L(36, 4))
    low_gain = m(36, 4) * H(L(36, 4)) - m(16, 4) * H(L(16, 4)) - m(20, 0) * H(L(20, 0))
    assert low_gain < root_gain
    X = np.c_[x1, x2]
    full = fit(X, y, ["a", "b"], ccp_alpha=0.0).tree_
    assert full.node_count == 5
    t = fit(X, y, ["a", "b"], ccp_alpha=(low_gain + root_gain) / 2).tree_
    assert t.node_count == 3 and t.feature[0] == 0


# -------------------------------------------------------- (e) property tests
PROP_NAMES = ["angle_to_goal", "in_correct_lane", "speed", "acceleration", "vehicle_in_front_dist",
              "exit_number", "target_1s_occluded", "vehicle_in_front_missing", "exit_number_missing"]


def random_data(seed: int):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(200, 1200))
    X = rng.normal(size=(n, len(PROP_NAMES)))
    X[:, 1] = rng.random(n) < 0.5
    X[:, 5] = rng.integers(0, 5, n)
    for col, pm in ((6, (2, 3)), (7, (4,)), (8, (5,))):
        X[:, col] = rng.random(n) < rng.uniform(0.05, 0.6)
    score = X[:, 0] + 0.8 * X[:, 2] - 0.6 * X[:, 4] + 0.3 * X[:, 5] + rng.normal(size=n)
    y = score > rng.uniform(-0.5, 1.0)
    for col, pm in ((6, (2, 3)), (7, (4,)), (8, (5,))):
        X[np.ix_(X[:, col] == 1, list(pm))] = np.nan  # missing values must never be looked at
    params = dict(max_depth=int(rng.integers(2, 8)), min_samples_leaf=int(rng.integers(3, 15)),
                  ccp_alpha=float(rng.choice([0.0, 1e-4, 1e-3])), lookahead=bool(rng.random() < 0.8))
    return X, y, params


@pytest.mark.parametrize("seed", range(12))
def test_fitted_trees_keep_the_invariants(seed):
    X, y, params = random_data(seed)
    tree = fit(X, y, PROP_NAMES, **params)
    t, names = tree.tree_, tree.feature_names_in_
    leaves = np.flatnonzero(t.is_leaf)
    # the leaf minimum holds but for the true side of an indicator split (may be small, even empty)
    ind_true = {int(t.children_right[n]) for n in range(t.node_count)
                if t.feature[n] >= 0 and names[t.feature[n]] in set(tree.possibly_missing_.values())}
    small = [n for n in leaves if t.n_node_samples[n] < params["min_samples_leaf"]]
    assert set(small) <= ind_true
    assert t.max_depth <= params["max_depth"]
    assert t.value[0] == pytest.approx(0.5, abs=1e-12)
    for node in range(t.node_count):
        feature = names[t.feature[node]] if t.feature[node] >= 0 else None
        known_false, path_weight, child = set(), 1.0, node
        while t.parent[child] >= 0:
            parent = t.parent[child]
            if child == t.children_left[parent]:
                known_false.add(names[t.feature[parent]])
            path_weight *= tree.edge_weight(int(child))
            child = parent
        if feature in tree.possibly_missing_:
            assert tree.possibly_missing_[feature] in known_false, (node, feature)
        assert 0.5 * path_weight == pytest.approx(t.value[node], rel=1e-9)
    leaf_of_row = tree.apply(X)  # never looks at a NaN
    np.testing.assert_array_equal(np.bincount(leaf_of_row, minlength=t.node_count)[leaves],
                                  t.n_node_samples[leaves])
    np.testing.assert_array_equal(np.bincount(leaf_of_row, weights=y, minlength=t.node_count)[leaves],
                                  t.n_node_goal[leaves])


def reference_best_split(v, g, o, msl):
    """Loop over thresholds with the formulas written out (the slow, obvious way)."""
    a = (g.sum() + o.sum()) / len(g)
    s, sg = g.sum() + o.sum(), g.sum()
    wg, wo = (s + 2 * a) / (sg + a), (s + 2 * a) / (s - sg + a)
    root = wg * sg + wo * (s - sg)

    def q(mask):
        gg, oo = g[mask].sum(), o[mask].sum()
        return (wg * gg + wo * oo) * H(wg * (gg + a) / (wg * (gg + a) + wo * (oo + a))) / root

    best, thr = -np.inf, None
    vals = np.unique(v)
    for lo, hi in zip(vals[:-1], vals[1:]):
        c = (lo + hi) / 2
        right = v > c
        if right.sum() < msl or (~right).sum() < msl:
            continue
        gain = q(np.ones_like(right)) - q(right) - q(~right)
        if gain > best + 1e-15:
            best, thr = gain, c
    return best, thr


@pytest.mark.parametrize("seed", range(5))
def test_vectorised_split_search_matches_a_loop(seed):
    from recognizer.trees.learner import Weights

    rng = np.random.default_rng(100 + seed)
    n = 150
    V = np.c_[rng.normal(size=n), rng.integers(0, 6, n), rng.random(n) < 0.3]
    y = (V[:, 0] + 0.4 * V[:, 1] + rng.normal(size=n)) > 1
    sw = rng.uniform(0.5, 2.0, n)
    g, o = np.where(y, sw, 0), np.where(y, 0, sw)
    gains, thrs = best_splits(V, g, o, Weights.from_labels(y, sw, 1.0), 7)
    for k in range(V.shape[1]):
        ref_gain, ref_thr = reference_best_split(V[:, k], g, o, 7)
        assert gains[k] == pytest.approx(ref_gain, rel=1e-9)
        assert thrs[k] == pytest.approx(ref_thr)


def test_allowed_features_restrict_the_splits():
    x = np.arange(40.0)
    X = np.c_[x, -x + np.tile([0.0, 0.3], 20)]
    tree = fit(X, x >= 20, ["a", "b"], allowed_features=["b"])
    assert set(tree.tree_.feature[tree.tree_.feature >= 0]) == {1}


# ------------------------------------------------------- (f) dicts, exporters
def test_dict_round_trip_through_json_gives_identical_predictions():
    X, y, params = random_data(3)
    tree = fit(X, y, PROP_NAMES, **params)
    back = OcclusionAwareTree.from_dict(json.loads(json.dumps(tree.to_dict())))
    np.testing.assert_array_equal(back.predict(X), tree.predict(X))
    assert export_text(back) == export_text(tree)
    assert back.get_params() == tree.get_params()


def _corrupt(d, what):
    d = copy.deepcopy(d)
    nodes = d["nodes"]
    if what == "missing key":
        del d["nodes"]
    elif what == "child out of range":
        nodes["children_left"][0] = 99
    elif what == "cycle":
        nodes["children_right"][nodes["children_left"][0]] = 0
        nodes["children_left"][nodes["children_left"][0]] = 0
        nodes["feature"][nodes["children_left"][0]] = 0
    elif what == "short array":
        nodes["value"].pop()
    elif what == "bad value":
        nodes["value"][1] = 1.5
    elif what == "unknown param":
        d["params"]["max_dpth"] = 3
    elif what == "wrong format":
        d["format"] = "sklearn"
    return d


@pytest.mark.parametrize("what", ["missing key", "child out of range", "cycle", "short array",
                                  "bad value", "unknown param", "wrong format"])
def test_corrupt_dicts_raise(what):
    x = np.arange(40.0)[:, None]
    d = fit(x, x[:, 0] >= 20, ["a"]).to_dict()
    with pytest.raises(ValueError, match="tree dict"):
        OcclusionAwareTree.from_dict(_corrupt(d, what))


def test_exporters_mark_indicator_and_missing_nodes(tmp_path):
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.patches import Ellipse, RegularPolygon

    X, y = lookahead_data()
    tree = fit(X, y, NAMES_C)
    text = export_text(tree)
    assert text.splitlines()[0].startswith("target_1s_occluded  (indicator)")
    assert "speed > 5.950  (possibly missing)" in text
    dot = export_dot(tree)
    assert 'shape=oval, color=red' in dot and 'shape=octagon, color=blue' in dot
    assert dot.count("->") == 4
    ax = plot_tree(tree)
    assert sum(isinstance(p, Ellipse) for p in ax.patches) == 1
    assert sum(isinstance(p, RegularPolygon) and p.numvertices == 8 for p in ax.patches) == 1
    labels = [t.get_text() for t in ax.texts]
    assert any(s.startswith("L=0.50") for s in labels) and any(s.startswith("F x") for s in labels)
    ax.figure.savefig(tmp_path / "tree.png")
    assert (tmp_path / "tree.png").stat().st_size > 1000


def test_decision_path_explains_the_prediction():
    X, y = lookahead_data()
    tree = fit(X, y, NAMES_C)
    steps = tree.decision_path(X[60])
    assert [(s.feature, s.went_right) for s in steps] == [("target_1s_occluded", False), ("speed", False)]
    assert 0.5 * math.prod(s.edge_weight for s in steps) == pytest.approx(tree.predict(X[60:61])[0])


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize("mutate, message", [
    (lambda X, y: (np.c_[X, X[:, :1]], y), r"shape \(80, 4\), expected \(n, 3\)"),
    (lambda X, y: (X, y[:-1]), r"y has shape"),
    (lambda X, y: (np.where(np.arange(3) == 0, np.nan, X), y), r"row 0: feature 'angle_in_lane' is NaN"),
    (lambda X, y: (np.where((np.arange(80) == 41)[:, None] & (np.arange(3) == 1), np.nan, X), y),
     r"row 41: feature 'speed' is NaN but its indicator 'target_1s_occluded' is 0"),
    (lambda X, y: (np.where(np.arange(3) == 2, 0.5, X), y), r"indicator 'target_1s_occluded' = 0.5"),
    (lambda X, y: (X, np.where(y, 2, 0)), r"y row 0: label 2"),
])
def test_bad_training_data_raises_clear_errors(mutate, message):
    X, y = lookahead_data()
    Xb, yb = mutate(X, y)
    with pytest.raises(TreeError, match=message):
        OcclusionAwareTree().fit(Xb, yb, feature_names=NAMES_C)


def test_bad_params_and_unfitted_use_raise():
    X, y = lookahead_data()
    with pytest.raises(TreeError, match="alpha"):
        OcclusionAwareTree(alpha=0).fit(X, y, feature_names=NAMES_C)
    with pytest.raises(TreeError, match="indicator 'target_1s_occluded' of feature 'speed'"):
        OcclusionAwareTree().fit(X[:, :2], y, feature_names=NAMES_C[:2])
    with pytest.raises(TreeError, match="not fitted"):
        OcclusionAwareTree().predict(X)
    with pytest.raises(TypeError):
        OcclusionAwareTree(7)  # keyword-only


def test_root_leaf_trees_export_and_numpy_params_serialise():
    tree = fit(np.arange(30.0)[:, None], np.zeros(30, bool), ["a"], max_depth=np.int64(3))
    assert export_text(tree).startswith("leaf L=0.500 n=30 goal=0")
    assert export_dot(tree).count("->") == 0
    json.dumps(tree.to_dict())
    import matplotlib
    matplotlib.use("Agg")
    assert len(plot_tree(tree).texts) == 1


def test_module_docstring_example_runs():
    import doctest

    import recognizer.trees.learner

    assert doctest.testmod(recognizer.trees.learner).failed == 0


def test_apply_row_by_row_matches_the_array_walk():
    """Small batches (an online query) take the row-by-row walk: the same leaves as the array walk."""
    from recognizer.trees.learner import SMALL_BATCH

    rng = np.random.default_rng(5)
    X = rng.normal(size=(400, 3))
    y = (X[:, 0] + 0.5 * X[:, 1] > 0) ^ (rng.uniform(size=400) < 0.1)
    tree = OcclusionAwareTree(possibly_missing={}, min_samples_leaf=3, max_depth=6).fit(X, y, feature_names=["a", "b", "c"])
    assert tree.tree_.node_count > 7
    big = tree.apply(X)  # > SMALL_BATCH rows: the array walk
    small = np.concatenate([tree.apply(X[i:i + SMALL_BATCH]) for i in range(0, len(X), SMALL_BATCH)])
    np.testing.assert_array_equal(small, big)
    edge = X[:SMALL_BATCH].copy()
    edge[:, tree.tree_.feature[0]] = tree.tree_.threshold[0]  # exactly on the root's threshold: the left branch on both walks
    np.testing.assert_array_equal(tree.apply(edge), tree.apply(np.vstack([edge] * 2))[:SMALL_BATCH])
    bad = X[:2].copy()
    bad[1, tree.tree_.feature[0]] = np.nan
    with pytest.raises(ValueError, match="row 1"):
        tree.apply(bad)
