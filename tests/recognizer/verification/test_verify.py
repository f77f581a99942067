"""z3 verification: hand-built models where a proposition holds or fails (with the
right counterexample), the paper's three propositions, the declarative form, the CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest
from model_testdata import cells, make_samples

from ogrit_sim.cli import main
from recognizer.models import ModelError
from recognizer.models.grit import GRIT
from recognizer.models.ogrit import OGRIT
from recognizer.schema import ALL_FEATURES
from recognizer.trees.learner import OcclusionAwareTree
from recognizer.verification.verifier import (PAPER_PROPOSITIONS, CounterexampleError, GoalSpec, Proposition, PropositionError,
                               VerificationResult, check_counterexample, counterexample_samples,
                               load_propositions, proposition_by_name, verify)

ENTROPY, ENTER_RIGHT, EXIT_NUMBER = PAPER_PROPOSITIONS


# ----------------------------------------------------------------- models
def entropy_rows(seen_strong: bool) -> list[dict]:
    """straight-on / exit-left trees over angle_in_lane (shared) and oncoming_vehicle_missing.

    seen_strong: the angle is more telling when the oncoming lanes are visible (18/2)
    than when they are occluded (12/8) - occlusion makes the model less certain.
    """
    strong, weak = (18, 2), (12, 8)
    seen, hidden = (strong, weak) if seen_strong else (weak, strong)
    rows = []
    for goal_type, sign in (("straight-on", 1.0), ("exit-left", -1.0)):
        for onm, (hi, lo) in ((0.0, seen), (1.0, hidden)):
            rows += cells(goal_type, [({"angle_in_lane": 0.3 * sign, "oncoming_vehicle_missing": onm}, hi, lo),
                                      ({"angle_in_lane": -0.3 * sign, "oncoming_vehicle_missing": onm}, lo, hi)])
    return rows


def exit_rows(four_unlikely: bool) -> list[dict]:
    """exit-roundabout: exit number missing 20/20; exit 4 known 4/36 (or 36/4), exit 2 the opposite."""
    four, two = ((4, 36), (36, 4)) if four_unlikely else ((36, 4), (4, 36))
    return cells("exit-roundabout", [({"exit_number_missing": 1.0, "exit_number": 0.0}, 20, 20),
                                     ({"exit_number": 4.0}, *four), ({"exit_number": 2.0}, *two)])


def enter_right_rows() -> list[dict]:
    """enter-right while stopped: with the oncoming lanes visible, likely behind a close
    vehicle in front (18/2) and unlikely with the way free (2/18); with them occluded
    the vehicle in front says nothing (10/10)."""
    stopped = {"speed": 0.0}
    return cells("enter-right", [
        ({**stopped, "oncoming_vehicle_missing": 0.0, "vehicle_in_front_dist": 8.0}, 18, 2),
        ({**stopped, "oncoming_vehicle_missing": 0.0, "vehicle_in_front_dist": 100.0}, 2, 18),
        ({**stopped, "oncoming_vehicle_missing": 0.0, "vehicle_in_front_missing": 1.0}, 10, 10),
        ({**stopped, "oncoming_vehicle_missing": 1.0, "vehicle_in_front_dist": 8.0}, 10, 10),
        ({**stopped, "oncoming_vehicle_missing": 1.0, "vehicle_in_front_dist": 100.0}, 10, 10)])


def hand_tree(spec) -> OcclusionAwareTree:
    """A tree over every feature from a nested spec: a leaf is its likelihood, a
    decision node ``(feature, threshold, left, right)`` (left: x <= threshold)."""
    nodes: dict[str, list] = {k: [] for k in ("children_left", "children_right", "feature", "threshold", "value",
                                             "n_node_samples", "n_node_goal", "weighted_n_node_samples",
                                             "weighted_n_node_goal", "impurity", "depth")}

    def add(node, depth: int) -> tuple[int, int]:
        i = len(nodes["feature"])
        for k in nodes:
            nodes[k].append(0)
        nodes["depth"][i] = depth
        if isinstance(node, float):
            n = 1
            vals = {"children_left": -1, "children_right": -1, "feature": -1, "threshold": -2.0, "value": node}
        else:
            f, thr, left, right = node
            (li, ln), (ri, rn) = add(left, depth + 1), add(right, depth + 1)
            n = ln + rn
            vals = {"children_left": li, "children_right": ri, "feature": ALL_FEATURES.index(f),
                    "threshold": thr, "value": 0.5}
        for k, v in vals.items():
            nodes[k][i] = v
        nodes["n_node_samples"][i] = nodes["weighted_n_node_samples"][i] = n
        return i, n

    add(spec, 0)
    d = OGRIT().fit(make_samples(cells("straight-on", [({}, 10, 10)]))).trees_["straight-on"].to_dict()
    return OcclusionAwareTree.from_dict({**d, "nodes": nodes})


def hand_model(**trees) -> OGRIT:
    """An OGRIT model whose trees (goal type with "_" for "-") are hand-made."""
    model = OGRIT().fit(make_samples(cells("straight-on", [({}, 10, 10)])))
    model.trees_ = {k.replace("_", "-"): hand_tree(spec) for k, spec in trees.items()}
    return model


def fit(rows, **kw) -> OGRIT:
    return OGRIT(**kw).fit(make_samples(rows))


def replay(model, prop: Proposition, result: VerificationResult):
    """(likelihoods, probabilities) of the counterexample per situation, from the model itself."""
    s = counterexample_samples(result, prop)
    post = model.posterior(s, priors={})
    n = len(prop.goals)
    return ({"t1": post.likelihood[:n], "t2": post.likelihood[n:]},
            {"t1": post.probability[:n], "t2": post.probability[n:]})


def claim_holds(prop: Proposition, lik, prob) -> bool:
    a, b = prop.order
    g = prop.goal
    if prop.claim == "likelihood_geq":
        return lik[a][g] >= lik[b][g]
    if prop.claim == "probability_geq":
        return prob[a][g] >= prob[b][g]
    lead = int(np.argmax(prob[a]))
    strict = all(prob[a][lead] > q for j, q in enumerate(prob[a]) if j != lead)
    return not strict or prob[b][lead] >= prob[a][lead]


# ----------------------------------------------------------------- hand-built
def test_entropy_proposition_verified_when_occlusion_adds_uncertainty():
    r = verify(fit(entropy_rows(seen_strong=True)), ENTROPY)
    assert (r.name, r.status, r.counterexample) == ("entropy_oncoming_occluded", "verified", {})
    assert r.seconds > 0


def test_entropy_proposition_counterexample_when_occlusion_makes_it_surer():
    model = fit(entropy_rows(seen_strong=False))
    r = verify(model, ENTROPY)
    assert r.status == "counterexample"
    t1, t2 = r.counterexample["t1"], r.counterexample["t2"]
    assert set(t1) == {"G1 straight-on", "G2 exit-left"}
    for label in t1:
        assert t1[label]["oncoming_vehicle_missing"] is True and t2[label]["oncoming_vehicle_missing"] is False
        assert t1[label]["angle_in_lane"] == t2[label]["angle_in_lane"]
    # the leader at t1 has 19/22 vs 3/22 (P = 19/22), at t2 13/22 vs 9/22 (P = 13/22)
    lead = max(t1, key=lambda k: t1[k]["probability"])
    assert t1[lead]["probability"] == pytest.approx(19 / 22) and t2[lead]["probability"] == pytest.approx(13 / 22)
    lik, prob = replay(model, ENTROPY, r)
    assert not claim_holds(ENTROPY, lik, prob)
    np.testing.assert_allclose(prob["t1"], [t1[k]["probability"] for k in t1])


def test_exit_number_proposition_verified_and_counterexample():
    assert verify(fit(exit_rows(four_unlikely=True)), EXIT_NUMBER).status == "verified"
    model = fit(exit_rows(four_unlikely=False))
    r = verify(model, EXIT_NUMBER)
    assert r.status == "counterexample"
    t1, t2 = r.counterexample["t1"]["G1 exit-roundabout"], r.counterexample["t2"]["G1 exit-roundabout"]
    assert (t2["exit_number"], t2["exit_number_missing"], t1["exit_number_missing"]) == (4, False, True)
    assert t1["path_to_goal_length"] == t2["path_to_goal_length"] == 50.0 and t1["angle_in_lane"] == 0.0
    assert (t1["likelihood"], t2["likelihood"]) == (pytest.approx(0.5), pytest.approx(37 / 42))
    lik, prob = replay(model, EXIT_NUMBER, r)
    np.testing.assert_allclose([lik["t1"][0], lik["t2"][0]], [0.5, 37 / 42])


def test_enter_right_counterexample_is_a_close_vehicle_in_front():
    model = fit(enter_right_rows())
    r = verify(model, ENTER_RIGHT)
    assert r.status == "counterexample"
    g1 = r.counterexample["t2"]["G1 enter-right"]
    assert g1["speed"] == 0.0 and g1["oncoming_vehicle_dist"] == 100.0 and g1["oncoming_vehicle_missing"] is False
    # the paper's finding: a stopped vehicle close in front explains the stop without oncoming traffic
    assert g1["vehicle_in_front_missing"] is False and 0.0 <= g1["vehicle_in_front_dist"] <= 54.0
    lik, prob = replay(model, ENTER_RIGHT, r)
    assert prob["t2"][0] > prob["t1"][0]


def test_priors_and_unseen_goal_types_enter_the_encoding():
    model = fit(exit_rows(four_unlikely=True))
    # two exit-roundabout goals sharing one tree, uneven priors; straight-on has no tree (L = 0.5)
    prop = Proposition(name="p", goals=(GoalSpec("exit-roundabout", prior=3.0), GoalSpec("straight-on")),
                       claim="probability_geq", given={"t1": {"exit_number_missing": True},
                                                       "t2": {"exit_number_missing": False, "exit_number": 2}},
                       equal_except=("exit_number_missing",))
    r = verify(model, prop)
    # t1: 3 * 0.5 / (1.5 + 0.5) = 0.75 ; t2: 3 * 37/42 / (3 * 37/42 + 0.5) = 0.8409 > 0.75
    assert r.status == "counterexample"
    assert r.counterexample["t1"]["G1 exit-roundabout"]["probability"] == pytest.approx(0.75)
    assert r.counterexample["t2"]["G1 exit-roundabout"]["probability"] == pytest.approx(111 / 132)
    assert r.counterexample["t2"]["G2 straight-on"]["likelihood"] == 0.5


def test_paper_propositions_on_a_small_trained_model():
    rows = entropy_rows(True) + exit_rows(True) + enter_right_rows()
    model = fit(rows)
    results = [verify(model, prop, timeout_s=30) for prop in PAPER_PROPOSITIONS]
    assert [r.status for r in results] == ["verified", "counterexample", "verified"]
    assert not claim_holds(ENTER_RIGHT, *replay(model, ENTER_RIGHT, results[1]))
    # proved because the trees do look at the indicators, not vacuously
    assert results[0].reason == ("the trees test the varied features: G1 straight-on tests oncoming_vehicle_missing; "
                                 "G2 exit-left tests oncoming_vehicle_missing")
    assert results[2].features_used == ("exit_number", "exit_number_missing")


def test_grit_needs_scenario_goals():
    model = GRIT(ccp_alpha=0.0).fit(make_samples(exit_rows(True)))
    with pytest.raises(ModelError, match="needs a scenario"):
        verify(model, EXIT_NUMBER)
    prop = Proposition(name="grit", goals=(GoalSpec("exit-roundabout", scenario="testville", goal_index=0),),
                       claim="likelihood_geq", given={"t1": {"path_to_goal_length": 50.0}}, equal_except=None)
    r = verify(model, prop)  # GRIT's tree is constant: it sees no exit number
    assert (r.status, r.features_used) == ("vacuous", ())
    assert "G1 exit-roundabout@testville:0 tests nothing (a single leaf)" in r.reason


# ----------------------------------------------------------------- vacuous / non-trivial
def no_indicator_rows() -> list[dict]:
    """The rows of the models above with every indicator false and the exit number uninformative:
    no tree gains by splitting an indicator (an indicator split with an empty true side is allowed,
    so an informative possibly-missing feature beneath would be split on)."""
    rows = entropy_rows(True) + exit_rows(True) + enter_right_rows()
    return [{**r, "oncoming_vehicle_missing": 0.0, "exit_number_missing": 0.0, "vehicle_in_front_missing": 0.0,
             **({"exit_number": 2.0} if "exit_number" in r else {})} for r in rows]


def test_a_model_without_indicator_splits_proves_nothing():
    model = fit(no_indicator_rows())
    results = [verify(model, p) for p in PAPER_PROPOSITIONS]
    assert [r.status for r in results] == ["vacuous"] * 3
    entropy, enter_right, exit_number = results
    assert entropy.reason.startswith("no tree reachable under the premises tests oncoming_vehicle_missing "
                                     "(G1 straight-on tests angle_in_lane; G2 exit-left tests angle_in_lane)")
    assert "G2 enter-left has no tree (constant likelihood 0.5)" in enter_right.reason
    assert entropy.features_used == ("angle_in_lane",) and exit_number.features_used == ()
    assert exit_number.varied_features == ("exit_number_missing",) and entropy.counterexample == {}


# exit-roundabout: exit number missing -> 0.55; known: 0.2 at exit 4, 0.7 at 5+, 0.6 below 4
EXIT_TREE = ("exit_number_missing", 0.5, ("exit_number", 3.5, 0.6, ("exit_number", 4.5, 0.2, 0.7)), 0.55)


def test_hand_made_tree_where_the_claim_holds_is_verified():
    r = verify(hand_model(exit_roundabout=EXIT_TREE), EXIT_NUMBER)
    assert (r.status, r.counterexample) == ("verified", {})
    assert r.reason == "the trees test the varied features: G1 exit-roundabout tests exit_number_missing"
    assert r.features_used == ("exit_number", "exit_number_missing")
    # the same claim at exit 5 (L = 0.7 > 0.55) fails: the premises matter
    at5 = Proposition.from_dict({**EXIT_NUMBER.to_dict(), "given": {
        "t1": {**EXIT_NUMBER.given["t1"]}, "t2": {**EXIT_NUMBER.given["t2"], "exit_number": 5}}})
    assert verify(hand_model(exit_roundabout=EXIT_TREE), at5).status == "counterexample"


def test_hand_made_tree_where_the_claim_fails_gives_a_checked_counterexample():
    failing = ("exit_number_missing", 0.5, ("exit_number", 3.5, 0.6, ("exit_number", 4.5, 0.2, 0.7)), 0.1)
    model = hand_model(exit_roundabout=failing)
    r = verify(model, EXIT_NUMBER)
    assert r.status == "counterexample"
    assert r.reason == "replayed through the model: L(G1|t1) = 0.1 < L(G1|t2) = 0.2"
    t1, t2 = r.counterexample["t1"]["G1 exit-roundabout"], r.counterexample["t2"]["G1 exit-roundabout"]
    assert (t1["likelihood"], t2["likelihood"], t2["exit_number"]) == (0.1, 0.2, 4)
    lik = replay(model, EXIT_NUMBER, r)[0]
    assert (lik["t1"][0], lik["t2"][0]) == (0.1, 0.2)
    # the same counterexample replayed through a model where the claim holds is an encoding bug
    with pytest.raises(CounterexampleError, match="does not violate the claim"):
        check_counterexample(hand_model(exit_roundabout=EXIT_TREE), EXIT_NUMBER, r)
    # and so is one whose values break the premises
    bad = {**r.counterexample, "t2": {"G1 exit-roundabout": {**t2, "exit_number": 3}}}
    with pytest.raises(CounterexampleError, match="breaks the premises.*exit_number = 3 but given 4"):
        check_counterexample(model, EXIT_NUMBER, VerificationResult(r.name, r.status, bad, 0.0))


def test_a_test_of_the_varied_feature_that_the_premises_cannot_reach_is_vacuous():
    # pth is fixed at 50 m: the exit_number_missing node below pth > 60 is never reached
    r = verify(hand_model(exit_roundabout=("path_to_goal_length", 60.0, 0.3, EXIT_TREE)), EXIT_NUMBER)
    assert (r.status, r.features_used) == ("vacuous", ("path_to_goal_length",))
    # speed > 5 and speed <= 3 together: the oncoming_vehicle_missing node is unreachable (z3 path condition)
    onm = ("oncoming_vehicle_missing", 0.5, 0.9, 0.3)
    r = verify(hand_model(straight_on=("speed", 5.0, 0.4, ("speed", 3.0, onm, 0.6))), ENTROPY)
    assert (r.status, r.features_used) == ("vacuous", ("speed",))
    assert "G2 exit-left has no tree" in r.reason
    # angle_in_lane > 3.5 rad is outside [-pi, pi]: unreachable with the physical domain only
    model = hand_model(straight_on=("angle_in_lane", 3.5, 0.4, onm))
    assert verify(model, ENTROPY).status == "vacuous"
    anywhere = Proposition.from_dict({**ENTROPY.to_dict(), "domain": False})
    r = verify(model, anywhere)
    # t1 (occluded): straight-on 0.3 vs 0.5 -> exit-left leads with 0.625; t2: 0.9 vs 0.5 -> exit-left 5/14
    assert r.status == "counterexample" and r.counterexample["t1"]["G1 straight-on"]["angle_in_lane"] > 3.5
    assert r.reason == ("replayed through the model: G2 leads at t1 with P = 0.625 and has P = 0.357143 at t2: "
                        "the goal distribution is surer at t1")


def test_the_vehicle_in_front_is_per_goal_and_the_target_is_shared():
    from recognizer.verification.verifier import Encoding

    enc = Encoding(fit(enter_right_rows()), ENTER_RIGHT)
    g1, g2 = enc.x["t1"][0], enc.x["t1"][1]
    for f in ("vehicle_in_front_dist", "vehicle_in_front_speed", "vehicle_in_front_missing"):
        assert not g1[f].eq(g2[f]), f  # measured along each goal's path
    for f in ("speed", "acceleration", "angle_in_lane", "heading_change_1s", "target_1s_occluded"):
        assert g1[f].eq(g2[f]), f


# ----------------------------------------------------------------- declarative form
def test_declarative_form_and_errors(tmp_path):
    d = {"name": "mine", "goals": ["straight-on", "exit-left"],
         "given": {"t1": {"oncoming_vehicle_missing": True}, "t2": {"oncoming_vehicle_missing": False}},
         "equal_except": ["oncoming_vehicle_missing"], "claim": "entropy_not_lower"}
    p = Proposition.from_dict(d)
    assert p.goals == (GoalSpec("straight-on"), GoalSpec("exit-left")) and p.order == ("t1", "t2")
    assert Proposition.from_dict(p.to_dict()) == p
    (tmp_path / "p.json").write_text(json.dumps([d, {**d, "name": "two"}]))
    assert [q.name for q in load_propositions(tmp_path / "p.json")] == ["mine", "two"]
    (tmp_path / "p.toml").write_text('[[proposition]]\nname = "t"\ngoals = ["exit-roundabout"]\n'
                                     'claim = "likelihood_geq"\n[proposition.given.t2]\nexit_number = 4\n')
    assert load_propositions(tmp_path / "p.toml")[0].given == {"t2": {"exit_number": 4}}
    bad = {"typo": ({**d, "claims": "x"}, "unknown key"),
           "claim": ({**d, "claim": "better"}, "claim 'better'"),
           "feature": ({**d, "given": {"t1": {"speeed": 1}}}, "unknown feature 'speeed'"),
           "binary": ({**d, "given": {"t1": {"in_correct_lane": 0.5}}}, "binary feature"),
           "integer": ({**d, "given": {"t1": {"exit_number": 2.5}}}, "integer feature"),
           "goal": ({**d, "goals": ["left-ish"]}, "unknown goal type"),
           "contradiction": ({**d, "given": {"t1": {"speed": 1.0}, "t2": {"speed": 2.0}}}, "contradictory"),
           "situation": ({**d, "given": {"t3": {}}}, "'t1'/'t2'")}
    for case, (dd, msg) in bad.items():
        with pytest.raises(PropositionError, match=msg):
            Proposition.from_dict(dd)
    with pytest.raises(PropositionError, match="unknown proposition"):
        proposition_by_name("nope")
    (tmp_path / "broken.json").write_text("{")
    with pytest.raises(PropositionError, match="cannot parse"):
        load_propositions(tmp_path / "broken.json")


def test_cli_verify(tmp_path, capsys):
    model_path = fit(exit_rows(four_unlikely=False)).save(tmp_path / "m.json")
    out = tmp_path / "verify.json"
    assert main(["verify", str(model_path), "--proposition", "exit_number_occluded", "--json", str(out)]) == 0
    text = capsys.readouterr().out
    assert "exit_number_occluded: counterexample" in text and "exit_number=4" in text
    doc = json.loads(out.read_text())
    assert doc["propositions"][0]["status"] == "counterexample"
    assert doc["propositions"][0]["counterexample"]["t2"]["G1 exit-roundabout"]["exit_number"] == 4
    assert main(["verify", str(model_path), "--proposition", "nope"]) == 2


def test_cli_verify_reports_vacuous_results(tmp_path, capsys):
    model_path = fit(no_indicator_rows()).save(tmp_path / "m.json")
    out = tmp_path / "verify.json"
    assert main(["verify", str(model_path), "--json-out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "entropy_oncoming_occluded: vacuous (" in text and "no tree reachable under the premises" in text
    assert ("vacuous (holds whatever the model learned, not a proof about it): entropy_oncoming_occluded, "
            "enter_right_oncoming_occluded, exit_number_occluded") in text
    doc = json.loads(out.read_text())
    entropy = doc["propositions"][0]
    assert (entropy["status"], entropy["features_used"], entropy["varied_features"]) == (
        "vacuous", ["angle_in_lane"], ["oncoming_vehicle_missing"])
    assert entropy["reason"].startswith("no tree reachable under the premises tests oncoming_vehicle_missing")


# ----------------------------------------------------------------- exactness
def test_scalar_tests_follow_float64_rounding():
    import z3

    from recognizer.verification.verifier import threshold_tests

    x = z3.Real("x")
    for thr in (0.1, 84.73, -0.61, 1e-300):
        nxt = float(np.nextafter(thr, np.inf))
        right, left = threshold_tests(x, "path_to_goal_length", thr)
        for cond, between in ((right, x < z3.RealVal(repr(nxt))), (left, x > z3.RealVal(repr(thr)))):
            s = z3.Solver()
            s.add(cond, between)
            if s.check() == z3.sat:  # a real strictly between thr and the next float
                v = float(s.model()[x].as_fraction())
                assert (v > thr) == (cond is right)


def test_counterexamples_replay_exactly_on_a_random_model():
    rng = np.random.default_rng(11)
    rows = []
    for q in range(150):
        shared = {"speed": float(rng.uniform(0, 10)), "angle_in_lane": float(rng.normal(0, 0.2)),
                  "vehicle_in_front_dist": float(rng.uniform(5, 100)),
                  "vehicle_in_front_missing": float(rng.random() < .3)}
        true = int(rng.integers(0, 3))
        for g, gtype in enumerate(("straight-on", "exit-left", "enter-right")):
            rows.append({"sample_id": q, "goal_index": g, "goal_type": gtype, "label": g == true, **shared,
                         "path_to_goal_length": float(rng.uniform(5, 80)) * (0.6 if g == true else 1.0),
                         "oncoming_vehicle_missing": float(rng.random() < .4),
                         "oncoming_vehicle_dist": float(rng.uniform(5, 100))})
        rows.append({"sample_id": 1000 + q, "goal_type": "exit-roundabout", "label": bool(rng.random() < .5),
                     "exit_number": float(rng.integers(1, 5)), "exit_number_missing": float(rng.random() < .3),
                     "path_to_goal_length": float(rng.uniform(5, 80)), "angle_in_lane": float(rng.normal(0, .2))})
    model = fit(rows, min_samples_leaf=5, ccp_alpha=0.0)
    found = 0
    for prop in PAPER_PROPOSITIONS:
        r = verify(model, prop)
        if r.status == "counterexample":
            found += 1
            lik, prob = replay(model, prop, r)
            z3_lik = [v["likelihood"] for sit in ("t1", "t2") for v in r.counterexample[sit].values()]
            assert np.r_[lik["t1"], lik["t2"]].tolist() == z3_lik  # exactly the model's floats
            assert not claim_holds(prop, lik, prob)
    assert found >= 1


def test_tolerance_and_summary():
    model = fit(exit_rows(four_unlikely=False))  # L(t1) = 0.5, L(t2) = 37/42
    lenient = Proposition.from_dict({**EXIT_NUMBER.to_dict(), "tolerance": 0.4})
    assert verify(model, lenient).status == "verified"
    r = verify(model, EXIT_NUMBER)
    text = r.summary()
    assert text.startswith("exit_number_occluded: counterexample (")
    assert "exit_number=4" in text and "exit_number_missing=true" in text and "likelihood=0.880952" in text
    assert "replayed through the model: L(G1|t1) = 0.5 < L(G1|t2) = 0.880952" in text
    assert "speed=" not in text and "angle_in_lane=" not in text  # not tested by the tree
    assert r.features_used == ("exit_number", "exit_number_missing")  # only what the tree tests
    with pytest.raises(PropositionError, match="no counterexample"):
        counterexample_samples(verify(fit(exit_rows(True)), EXIT_NUMBER), EXIT_NUMBER)


def test_linear_relaxation_agrees_with_the_exact_encoding():
    import z3

    from recognizer.verification.verifier import Encoding

    models = [fit(entropy_rows(True)), fit(entropy_rows(False)), fit(enter_right_rows())]
    for model in models:
        for prop in (ENTROPY, ENTER_RIGHT):
            enc = Encoding(model, prop)
            verdicts = []
            for extra in (enc.relaxed_negation(), [*enc.posterior_constraints, enc.negated_claim()]):
                s = z3.Solver()
                s.add(*enc.constraints, *extra)
                verdicts.append(s.check())
            assert verdicts[0] == verdicts[1]  # tolerance 1e-9 never matters on these leaves


@pytest.mark.parametrize("patch, words", [
    ({"equal_except": "speed"}, "'equal_except' must be a list of names"),
    ({"equal_except": 5}, "'equal_except' must be a list of names"),
    ({"order": 5}, "'order' must be a list of names"),
    ({"goal": True}, "'goal' must be an integer"),
    ({"goals": [{"type": "straight-on", "goal_index": "1"}, "exit-left"]}, "goal_index must be an integer"),
])
def test_malformed_propositions_get_clear_errors(patch, words):
    from recognizer.verification.propositions import Proposition, PropositionError

    d = {"name": "mine", "goals": ["straight-on", "exit-left"], "claim": "entropy_not_lower",
         "given": {"t1": {"oncoming_vehicle_missing": True}, "t2": {"oncoming_vehicle_missing": False}},
         "equal_except": ["oncoming_vehicle_missing"]}
    d.update(patch)
    with pytest.raises(PropositionError, match=words):
        Proposition.from_dict(d, "mine.json")
