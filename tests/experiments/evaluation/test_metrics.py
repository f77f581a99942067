import json
import math

import numpy as np
import pytest

from experiments.evaluation.metrics import (MetricsError, by_fraction, evaluate, fraction_bins, per_query,
                                 scenario_metrics)
from recognizer.samples import COLUMNS, Samples


def _samples(sample_id, label, fraction, scenario=None):
    n = len(sample_id)
    cols = {c: np.zeros(n) for c, k in COLUMNS.items() if k == "float64"}
    cols.update(sample_id=np.asarray(sample_id), label=np.asarray(label, dtype=bool),
                fraction=np.asarray(fraction, dtype=float), goal_index=np.zeros(n, dtype=int),
                scenario=scenario or ["heckstrasse"] * n, recording=["0"] * n, ego_id=["e"] * n,
                target_id=["t"] * n, goal_type=["straight-on"] * n)
    return Samples(cols)


def test_per_query_known_numbers():
    # query 0: 3 goals, true goal has 0.5 and is the argmax
    # query 1: 2 goals, true goal has 0.2
    # query 2: 1 goal, true goal with probability 1
    # query 3: true goal not generated (no label row): p_true = 0
    sid = [0, 0, 0, 1, 1, 2, 3, 3]
    label = [True, False, False, False, True, True, False, False]
    p = np.array([0.5, 0.25, 0.25, 0.8, 0.2, 1.0, 0.5, 0.5])
    frac = [0.0, 0.0, 0.0, 0.26, 0.26, 0.95, 1.0, 1.0]
    q = per_query(sid, label, p, frac)
    assert q.true_goal_prob.tolist() == [0.5, 0.2, 1.0, 0.0]
    assert q.accuracy.tolist() == [1.0, 0.0, 1.0, 0.0]
    h0 = -(0.5 * math.log(0.5) + 2 * 0.25 * math.log(0.25))
    h1 = -(0.8 * math.log(0.8) + 0.2 * math.log(0.2))
    assert q.entropy == pytest.approx([h0, h1, 0.0, math.log(2)])
    assert q.norm_entropy == pytest.approx([h0 / math.log(3), h1 / math.log(2), 0.0, 1.0])
    assert q.cross_entropy == pytest.approx([math.log(2), -math.log(0.2), 0.0, -math.log(1e-12)])
    assert q.n_goals.tolist() == [3, 2, 1, 2]
    assert q.fraction.tolist() == [0.0, 0.26, 0.95, 1.0]


def test_argmax_tie_goes_to_first_row():
    q = per_query([7, 7], [False, True], np.array([0.5, 0.5]), [0.1, 0.1])
    assert q.accuracy.tolist() == [0.0]
    q = per_query([7, 7], [True, False], np.array([0.5, 0.5]), [0.1, 0.1])
    assert q.accuracy.tolist() == [1.0]


def test_non_contiguous_sample_ids():
    q = per_query([5, 2, 5, 2], [True, False, False, True], np.array([0.9, 0.3, 0.1, 0.7]), [0.5] * 4)
    assert q.sample_id.tolist() == [2, 5]
    assert q.true_goal_prob.tolist() == pytest.approx([0.7, 0.9])


def test_bins_and_standard_errors():
    assert fraction_bins(np.array([0.0, 0.04, 0.05, 0.16, 0.94, 0.96, 1.0])).tolist() == [0, 0, 0, 2, 9, 10, 10]
    vals = np.array([1.0, 0.0, 0.5, 0.5, 0.2])
    frac = np.array([0.01, 0.02, 0.5, 0.52, 0.9])
    bins = by_fraction(vals, frac)
    assert [b["fraction"] for b in bins] == [0.0, 0.5, 0.9]
    assert bins[0]["true_goal_prob"] == pytest.approx(0.5)
    assert bins[0]["sem"] == pytest.approx(np.std([1.0, 0.0], ddof=1) / math.sqrt(2))
    assert bins[1]["sem"] == pytest.approx(0.0)
    assert bins[2]["sem"] is None and bins[2]["n"] == 1


def test_evaluate_document_and_json():
    s = _samples([0, 0, 1, 1, 2, 2], [True, False, False, True, True, False], [0.0, 0.0, 0.5, 0.5, 0.5, 0.5])
    m = evaluate(s, np.array([0.9, 0.1, 0.6, 0.4, 0.5, 0.5]))
    assert m["n_samples"] == 3
    assert m["true_goal_prob"] == pytest.approx((0.9 + 0.4 + 0.5) / 3)
    assert m["true_goal_prob_sem"] == pytest.approx(np.std([0.9, 0.4, 0.5], ddof=1) / math.sqrt(3))
    assert m["accuracy"] == pytest.approx(2 / 3)
    assert [b["n"] for b in m["by_fraction"]] == [1, 2]
    assert m["by_fraction"][1]["true_goal_prob"] == pytest.approx(0.45)
    json.dumps(m)


def test_scenario_metrics_selects_rows():
    s = _samples([0, 0, 1, 1], [True, False, True, False], [0.0] * 4,
                 scenario=["heckstrasse", "heckstrasse", "bendplatz", "bendplatz"])
    doc = scenario_metrics("bendplatz", s, {"ogrit": np.array([0.9, 0.1, 0.3, 0.7])})
    assert doc["scenario"] == "bendplatz"
    assert doc["models"]["ogrit"]["true_goal_prob"] == pytest.approx(0.3)


@pytest.mark.parametrize("bad", [np.array([0.5, np.nan]), np.array([0.5]), np.array([-0.1, 1.1])])
def test_bad_predictions_are_rejected(bad):
    with pytest.raises(MetricsError, match="ogrit"):
        per_query([0, 0], [True, False], bad, [0.0, 0.0], model="ogrit")


def test_a_model_on_a_seeded_subset_is_scored_on_its_queries_and_says_so():
    from experiments.evaluation.metrics import scenario_metrics
    from experiments.evaluation.training import context_subset

    n = 40
    s = _samples(np.repeat(np.arange(n), 2), np.tile([True, False], n), np.repeat(np.linspace(0, 1, n), 2),
                 scenario=["a"] * (2 * n))
    keep = context_subset(s, 10, seed=3)
    assert len(np.unique(s["sample_id"][keep])) == 10 and np.array_equal(keep, context_subset(s, 10, seed=3))
    p = np.full(len(s), np.nan)
    p[keep] = np.tile([0.8, 0.2], 10)
    doc = scenario_metrics("a", s, {"full": np.tile([0.5, 0.5], n), "igp2": p})
    assert doc["models"]["full"]["n_samples"] == n and "subset" not in doc["models"]["full"]
    assert doc["models"]["igp2"]["n_samples"] == 10 and doc["models"]["igp2"]["true_goal_prob"] == pytest.approx(0.8)
    assert doc["models"]["igp2"]["subset"] == "a seeded subset of 10 of the 40 test queries"


def test_by_fraction_carries_every_metric_with_its_standard_error():
    s = _samples([0, 0, 1, 1, 2, 2], [True, False, False, True, True, False], [0.0, 0.0, 0.5, 0.5, 0.52, 0.52])
    m = evaluate(s, np.array([0.9, 0.1, 0.6, 0.4, 0.5, 0.5]))
    b0, b5 = m["by_fraction"]
    assert list(b0)[:4] == ["fraction", "true_goal_prob", "sem", "n"]  # the contract's keys first, unchanged
    assert b5["true_goal_prob"] == pytest.approx(0.45) and b5["accuracy"] == pytest.approx(0.5)
    assert b5["entropy"] == pytest.approx(-(0.6 * np.log(0.6) + 0.4 * np.log(0.4) + np.log(0.5)) / 2)
    assert b5["cross_entropy"] == pytest.approx((-np.log(0.4) - np.log(0.5)) / 2)
    assert b0["accuracy_sem"] is None and b5["norm_entropy_sem"] is not None
    for name in ("accuracy", "entropy", "norm_entropy", "cross_entropy"):
        assert name in b0 and f"{name}_sem" in b0


def test_a_sequential_model_gets_whole_ego_target_sequences():
    from experiments.evaluation.training import context_subset
    from recognizer.samples import Samples

    n = 60  # queries of 12 (ego, target) pairs of 2-8 queries each, interleaved
    sizes = [2, 8, 3, 7, 4, 6, 5, 5, 6, 4, 7, 3]
    pair = np.repeat(np.arange(12), sizes)
    s = _samples(np.repeat(np.arange(n), 2), np.tile([True, False], n), np.repeat(np.linspace(0, 1, n), 2),
                 scenario=["a"] * (2 * n))
    cols = {c: s[c] for c in s.columns}
    cols["target_id"] = np.repeat([f"t{k}" for k in pair], 2).astype(object)
    s = Samples(cols)
    keep = context_subset(s, 20, seed=1, whole_pairs=True)
    chosen = set(s["target_id"][keep].tolist())
    assert 0 < len(np.unique(s["sample_id"][keep])) <= 20
    for t in chosen:  # every query of a chosen pair, none of the others
        assert keep[s["target_id"] == t].all()
    assert not keep[~np.isin(s["target_id"], list(chosen))].any()
    assert np.array_equal(keep, context_subset(s, 20, seed=1, whole_pairs=True))


def test_paired_differences_cluster_a_vehicles_queries_and_pair_a_subset_on_its_queries():
    """Two target vehicles of two queries each: model A beats B by 0.4 on one vehicle and 0 on the
    other. The paired mean is 0.2; with the vehicles as clusters its standard error is that of two
    independent observations (0.4 and 0), not of four."""
    from experiments.evaluation.metrics import Z95, clustered_mean_se, paired_differences

    s = _samples(np.repeat([0, 1, 2, 3], 2), np.tile([True, False], 4), np.zeros(8), scenario=["a"] * 8)
    s = Samples({**{c: s[c] for c in s.columns}, "target_id": np.repeat(["v1", "v1", "v2", "v2"], 2)})
    a = np.array([0.9, 0.1, 0.9, 0.1, 0.5, 0.5, 0.5, 0.5])
    b = np.array([0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5])
    half = np.array([0.7, 0.3, np.nan, np.nan, 0.5, 0.5, np.nan, np.nan])  # queries 0 and 2 only
    got = paired_differences(s, {"a": a, "b": b, "sub": half})
    assert list(got) == ["a-b", "a-sub", "b-sub"]
    ab = got["a-b"]
    assert ab["diff"] == pytest.approx(0.2) and ab["queries"] == 4 and ab["vehicles"] == 2
    # per vehicle: mean differences 0.4 and 0.0 -> residual sums 2*(0.2) and 2*(-0.2); G/(G-1) = 2
    assert ab["se"] == pytest.approx(math.sqrt(2 * (0.4 ** 2 + 0.4 ** 2)) / 4)
    assert ab["ci95"] == pytest.approx([0.2 - Z95 * ab["se"], 0.2 + Z95 * ab["se"]])
    assert got["a-sub"]["queries"] == 2 and got["a-sub"]["diff"] == pytest.approx((0.2 + 0.0) / 2)
    assert got["b-sub"]["diff"] == pytest.approx((-0.2 + 0.0) / 2)
    # one cluster: no standard error
    assert clustered_mean_se(np.array([0.1, 0.3]), np.array(["x", "x"]))[1:] == (None, 1)
    doc = scenario_metrics("a", s, {"a": a, "b": b})
    assert doc["paired"]["a-b"]["diff"] == pytest.approx(0.2)
    assert "paired" not in scenario_metrics("a", s, {"a": a})


def test_each_finding_carries_its_paired_difference_and_says_whether_it_is_more_than_noise():
    from experiments.evaluation.findings import check_findings, combined, evidence, findings_markdown

    def doc(sc, og, gr, ls, d_og_gr, d_ls_og, se):
        return {"scenario": sc, "models": {"ogrit": {"true_goal_prob": og}, "grit": {"true_goal_prob": gr},
                                           "ogrit_oracle": {"true_goal_prob": og + 0.01},
                                           "lstm": {"true_goal_prob": ls}},
                "paired": {"ogrit-grit": {"diff": d_og_gr, "se": se, "ci95": [d_og_gr - 1.96 * se, d_og_gr + 1.96 * se],
                                          "vehicles": 100},
                           "ogrit-ogrit_oracle": {"diff": -0.01, "se": 0.02, "ci95": [-0.0492, 0.0292], "vehicles": 100},
                           "ogrit-lstm": {"diff": -d_ls_og, "se": se, "ci95": [-d_ls_og - 1.96 * se, -d_ls_og + 1.96 * se],
                                          "vehicles": 100},
                           "ogrit_oracle-lstm": {"diff": 0.0, "se": se, "ci95": [-1.96 * se, 1.96 * se], "vehicles": 100},
                           "grit-lstm": {"diff": -0.2, "se": se, "ci95": [-0.2 - 1.96 * se, -0.2 + 1.96 * se],
                                         "vehicles": 100}}}

    docs = [doc("a", 0.7, 0.6, 0.75, 0.1, 0.05, 0.01), doc("b", 0.6, 0.59, 0.62, 0.01, 0.02, 0.01)]
    checks = {(c.finding, c.scope): c for c in check_findings(docs)}
    assert evidence(checks[("ogrit_above_grit", "a")], docs) == (
        "; paired ogrit - grit = +0.100 [+0.080, +0.120] over 100 target vehicles (the interval excludes 0)")
    assert evidence(checks[("ogrit_above_grit", "b")], docs).endswith("(the interval includes 0: no clear order)")
    # OGRIT-Oracle - OGRIT, stored as ogrit - ogrit_oracle: its sign turned, judged against the tolerance
    assert evidence(checks[("oracle_close", "a")], docs) == (
        "; paired ogrit_oracle - ogrit = +0.010 [-0.029, +0.049] over 100 target vehicles "
        "(the whole interval within the tolerance)")
    lstm = evidence(checks[("lstm_highest", "overall")], docs)
    assert lstm.startswith("; paired, mean over the scenarios: lstm - ogrit_oracle = +0.000")
    assert "lstm - ogrit = +0.035" in lstm and "lstm - grit = +0.200" in lstm
    both = combined([{"diff": 0.1, "se": 0.03}, {"diff": 0.0, "se": 0.04}])
    assert both["diff"] == pytest.approx(0.05) and both["se"] == pytest.approx(0.025)
    assert combined([{"diff": 0.1, "se": None}]) is None
    assert "paired ogrit - grit" in findings_markdown(list(checks.values()), docs)
    assert "paired" not in findings_markdown(list(checks.values()))
