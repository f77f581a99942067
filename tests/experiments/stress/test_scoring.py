"""The stress measures on small, known cases: the fixed query set (a hidden target gets the uniform
posterior and is not recognised), traffic matching, the indicators' effect, AUROC and false-go rate."""

from __future__ import annotations

import numpy as np
import pytest

from experiments.stress.decisions import ConflictFlags, Passage, auroc, decision_scores, next_passage
from experiments.stress.scoring import Run, ScoringError, fixed_set, score_level
from model_testdata import make_samples


def _table(queries):
    """Rows from ``[(target, [(goal_index, label, extra columns), ...]), ...]``: one query per
    entry (ego "e", time 1 s, recording "15")."""
    rows = []
    for sid, (target, goals) in enumerate(queries):
        for gi, label, extra in goals:
            rows.append({"sample_id": sid, "recording": "15", "ego_id": "e", "target_id": target, "time": 1.0,
                         "goal_index": gi, "label": label, **extra})
    return make_samples(rows)


def _run(queries, probs, flags=None):
    s = _table(queries)
    return Run(s, np.full(len(s), -1, np.int8) if flags is None else np.asarray(flags, np.int8),
               {"ogrit": np.asarray(probs, float), "grit_unaware": np.asarray(probs, float)})


# three queries of two goals each; the true goal is goal 0
BASE_Q = [(t, [(0, True, {}), (1, False, {})]) for t in ("a", "b", "c")]
BASE_P = [0.9, 0.1, 0.6, 0.4, 0.2, 0.8]  # recognised, recognised, wrong


def test_a_hidden_target_gets_the_uniform_posterior_and_is_not_recognised():
    base = _run(BASE_Q, BASE_P)
    level = _run([BASE_Q[0], BASE_Q[2]], [0.9, 0.1, 0.2, 0.8])  # b is hidden at this level
    fs = fixed_set(base, level)
    assert fs.n == 3 and fs.visible.tolist() == [True, False, True]
    m = score_level(fs, base, level, ["ogrit"])["ogrit"]
    assert m["fixed"]["true_goal_prob"] == pytest.approx((0.9 + 0.5 + 0.2) / 3)
    assert m["fixed"]["accuracy"] == pytest.approx((1 + 0.5 + 0) / 3)  # uniform over 2 goals: a coin
    assert m["fixed"]["recognised_share"] == pytest.approx(1 / 3)  # only a
    assert m["fixed"]["n"] == 3 and m["remaining"]["n"] == 2
    assert m["remaining"]["true_goal_prob"] == pytest.approx((0.9 + 0.2) / 2)  # the old protocol: easier
    same = score_level(fixed_set(base, base), base, base, ["ogrit"])["ogrit"]
    assert same["fixed"]["true_goal_prob"] == same["remaining"]["true_goal_prob"]  # nothing hidden: one set
    assert same["fixed"]["recognised_share"] == same["fixed"]["accuracy"] == pytest.approx(2 / 3)


def test_a_level_with_queries_the_unperturbed_run_lacks_is_refused():
    base = _run(BASE_Q[:2], BASE_P[:4])
    with pytest.raises(ScoringError, match="changed the traffic"):
        fixed_set(base, _run(BASE_Q, BASE_P))


def test_traffic_is_matched_by_ego_target_and_time():
    base = _run(BASE_Q, BASE_P)
    level = _run([BASE_Q[0], ("d", [(0, True, {}), (1, False, {})])], [0.7, 0.3, 0.5, 0.5])
    fs = fixed_set(base, level, same_traffic=False)
    assert (fs.n, fs.matched, fs.unmatched_base, fs.unmatched_level) == (1, 1, 2, 1)
    m = score_level(fs, base, level, ["ogrit"])["ogrit"]
    assert m["fixed"]["true_goal_prob"] == pytest.approx(0.7) and m["remaining"]["n"] == 2


def test_the_indicator_effect_is_paired_on_the_queries_whose_indicator_turns_true():
    base = _run(BASE_Q, BASE_P)
    occluded = [BASE_Q[0], ("b", [(0, True, {"oncoming_vehicle_missing": 1.0}), (1, False, {})]), BASE_Q[2]]
    level = _run(occluded, [0.9, 0.1, 0.3, 0.7, 0.2, 0.8])  # b: 0.6 -> 0.3 once its indicator is true
    m = score_level(fixed_set(base, level), base, level, ["ogrit", "grit_unaware"])
    assert m["ogrit"]["indicator_effect"] == {"diff": pytest.approx(-0.3), "se": None, "n": 1}
    assert m["grit_unaware"]["vs_ogrit"]["diff"] == pytest.approx(0.0) and m["grit_unaware"]["vs_ogrit"]["n"] == 3


def test_auroc_on_hand_made_cases():
    assert auroc([0.1, 0.4, 0.35, 0.8], [0, 0, 1, 1]) == pytest.approx(0.75)
    assert auroc([0.2, 0.3, 0.9], [0, 0, 1]) == 1.0 and auroc([0.9, 0.3, 0.2], [0, 0, 1]) == 0.0
    assert auroc([0.5, 0.5, 0.5, 0.5], [1, 0, 1, 0]) == 0.5  # ties count half
    assert auroc([0.1, 0.2], [1, 1]) is None


def test_false_go_and_false_yield_at_the_threshold():
    d = decision_scores(np.array([0.1, 0.5, 0.4, 0.9, 0.2]), np.array([1, 1, 1, 0, 0], bool), threshold=0.4)
    assert d["false_go_rate"] == pytest.approx(2 / 3)  # 0.1 and 0.4 (not > T): the ego goes into a conflict
    assert d["false_yield_rate"] == pytest.approx(1 / 2) and (d["decisions"], d["conflicts"]) == (5, 3)


def test_decisions_sum_the_conflicting_goals_and_skip_the_other_queries():
    # a: its true goal 0 conflicts; b: no decision query; c: only its goal 1 (not the true one) conflicts
    flags = [1, 0, -1, -1, 0, 1]
    bad = _run(BASE_Q, [0.3, 0.7, 0.6, 0.4, 0.1, 0.9], flags)  # P(conflict): a 0.3, c 0.9: backwards
    m = score_level(fixed_set(bad, bad), bad, bad, ["ogrit"])["ogrit"]
    assert (m["decisions"], m["conflicts"]) == (2, 1)
    assert (m["conflict_auroc"], m["false_go_rate"], m["false_yield_rate"]) == (0.0, 1.0, 1.0)
    assert m["ambiguous"] == 2 and m["conflict_auroc_ambiguous"] == 0.0
    from experiments.stress.scoring import uniform_decisions

    ref = uniform_decisions(fixed_set(bad, bad))
    assert ref["conflict_auroc"] == 0.5 and ref["false_go_rate"] == 0.0  # 0.5 each: ties; 0.5 > 0.4: yield
    good = _run(BASE_Q, [0.8, 0.2, 0.6, 0.4, 0.9, 0.1], flags)  # a 0.8, c 0.1
    m = score_level(fixed_set(good, good), good, good, ["ogrit"])["ogrit"]
    assert (m["conflict_auroc"], m["false_go_rate"], m["false_yield_rate"]) == (1.0, 0.0, 0.0)
    hidden = score_level(fixed_set(good, _run(BASE_Q[1:], [0.6, 0.4, 0.9, 0.1], flags[2:])), good,
                         _run(BASE_Q[1:], [0.6, 0.4, 0.9, 0.1], flags[2:]), ["ogrit"])["ogrit"]
    assert hidden["false_go_rate"] == 0.0  # a hidden: uniform, P(conflict) 0.5 > 0.4, the ego yields


def test_next_passage_is_the_one_not_yet_begun():
    ps = [Passage("j0", 10.0, 12.0, (":a",)), Passage("j1", 20.0, 22.0, (":b",))]
    assert next_passage(ps, 5.0).junction == "j0"
    assert next_passage(ps, 11.0) is None  # inside j0: past its decision
    assert next_passage(ps, 15.0).junction == "j1" and next_passage(ps, 30.0) is None


def test_conflict_flags_on_bendplatz():
    from recognizer.goals import generate_goals
    from recognizer.map import RoadMap
    from recognizer.scenario import load_scenario

    sc = load_scenario("bendplatz")
    rm = RoadMap.from_scenario(sc)
    left = (":j0_11_0", ":j0_13_0")  # the ego turns left from e0
    flags = ConflictFlags(rm, {"ego": [Passage("j0", 50.0, 55.0, left)]})
    opp = rm.lane("e2_0").shape  # the opposite approach
    x, y = opp[len(opp) // 2]
    h = float(np.arctan2(*(opp[-1] - opp[0])[::-1]))
    goals = generate_goals(rm, float(x), float(y), h, scenario=sc)
    f = flags.query_flags("ego", goals, 40.0)
    by_via = {tuple(g.lane_path): int(v) for g, v in zip(goals, f)}
    straight = [v for p, v in by_via.items() if ":j0_4_0" in p]
    assert straight == [1]  # the oncoming straight crosses the left turn
    assert flags.query_flags("ego", goals, 52.0).tolist() == [-1] * len(goals)  # the ego is in the junction
    behind = rm.lane("e0_0").shape
    bx, by = behind[len(behind) // 2]
    hb = float(np.arctan2(*(behind[-1] - behind[0])[::-1]))
    same_road = flags.query_flags("ego", generate_goals(rm, float(bx), float(by), hb, scenario=sc), 40.0)
    assert set(same_road.tolist()) == {0}  # a vehicle from the ego's own road never conflicts


def test_hidden_information_pairs_the_unaware_trees_on_true_and_seen_values_where_they_differ():
    from experiments.stress.scoring import TRUE_TWIN
    from recognizer.schema import NO_VEHICLE_DIST

    def seen_rows(dist_seen):  # one query of two goals; its vehicle in front is 8 m ahead, seen as dist_seen
        return [(0, True, {"vehicle_in_front_dist": 8.0, "seen_vehicle_in_front_dist": dist_seen}),
                (1, False, {"vehicle_in_front_dist": 8.0, "seen_vehicle_in_front_dist": dist_seen})]
    queries = [("a", seen_rows(8.0)), ("b", seen_rows(NO_VEHICLE_DIST)), ("c", seen_rows(NO_VEHICLE_DIST))]
    rows = []
    for sid, (target, goals) in enumerate(queries):
        for gi, label, extra in goals:
            rows.append({"sample_id": sid, "recording": "15", "ego_id": "e", "target_id": target, "time": 1.0,
                         "goal_index": gi, "label": label, **extra})
    s = make_samples(rows, seen=True)
    seen_p, true_p = [0.7, 0.3, 0.4, 0.6, 0.5, 0.5], [0.7, 0.3, 0.8, 0.2, 0.4, 0.6]
    run = Run(s, np.full(len(s), -1, np.int8), {"ogrit": np.asarray(seen_p), "grit_unaware": np.asarray(seen_p),
                                                TRUE_TWIN: np.asarray(true_p)})
    m = score_level(fixed_set(run, run), run, run, ["ogrit", "grit_unaware"])
    info = m["grit_unaware"]["hidden_information"]
    assert info["n"] == 2 and info["diff"] == pytest.approx(((0.8 - 0.4) + (0.4 - 0.5)) / 2)  # b and c only
    assert "hidden_information" not in m["ogrit"]
    no_twin = Run(s, run.flags, {k: v for k, v in run.probs.items() if k != TRUE_TWIN})
    assert "hidden_information" not in score_level(fixed_set(no_twin, no_twin), no_twin, no_twin,
                                                   ["grit_unaware"])["grit_unaware"]


def _doc_with_unaware_gaps(diffs, se):
    """A stress document whose buildings levels have OGRIT - GRIT-unaware = ``diffs`` (each +- ``se``)."""
    levels = []
    for i, d in enumerate(diffs):
        pair = {"diff": d, "se": se, "n": 100}
        fixed = {"true_goal_prob": 0.6, "sem": 0.01, "accuracy": 0.7, "recognised_share": 0.7, "n": 100}
        models = {"ogrit": {"fixed": fixed, "indicator_effect": {"diff": None, "se": None, "n": 0}},
                  "grit_unaware": {"fixed": fixed, "vs_ogrit": pair, "vs_ogrit_visible": pair,
                                   "indicator_effect": {"diff": None, "se": None, "n": 0},
                                   "hidden_information": {"diff": -0.009, "se": 0.004, "n": 80}}}
        levels.append({"level": float(i), "occlusion": {"target_hidden": 0.3 + 0.05 * i}, "models": models})
    return {"kinds": {"buildings": levels}}


def test_the_unaware_check_passes_only_on_a_growth_beyond_its_noise():
    from experiments.stress.figure import stress_checks

    def line(doc):
        return next(x for x in stress_checks(doc) if "GRIT-unaware" in x and "buildings" in x)
    assert line(_doc_with_unaware_gaps([-0.010, -0.008, -0.006], se=0.004)).startswith("FAIL")  # +0.004 < 2 se
    assert line(_doc_with_unaware_gaps([0.0, 0.02, 0.05], se=0.004)).startswith("PASS")
    assert line(_doc_with_unaware_gaps([0.0, -0.02, -0.05], se=0.004)).startswith("FAIL")  # it shrinks
    assert "worth to GRIT-unaware's trees" in line(_doc_with_unaware_gaps([0.0, 0.05], se=0.004))
