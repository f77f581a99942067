"""The z3 encoding of a tree model and a :class:`~recognizer.verification.propositions.Proposition`
(used by :func:`recognizer.verification.verifier.verify`).

* two situations ``t1`` and ``t2`` of one query, each with one copy of every feature
  per goal: ``Real`` for scalar features, ``Bool`` for binary features and indicators,
  ``Int`` for ``exit_number``. Features that describe the target, not a goal
  (:data:`SHARED_FEATURES`), are one variable per situation. The vehicle in front
  (``vehicle_in_front_dist`` / ``_speed`` / ``_missing``) is per goal: the extractor
  measures it along each goal's path, so two goals may see different vehicles in front;
* each goal's tree as implications, one per leaf: path condition => L == leaf value
  (leaf values as exact rationals of their float64 values; a scalar test at the
  float64 rounding midpoint, see :func:`threshold_tests`, so counterexamples replay exactly;
  tests on a feature the premises fix decided before encoding), plus the same tree
  as one nested ``If`` term, ``L == If(test, right, left)`` (redundant, but it makes
  z3 10-30x faster);
* posteriors in real arithmetic: ``P_i * sum_j L_j prior_j == L_i prior_i`` (uniform
  when the sum can be 0, as the model does), for the goals the claim reads (the
  counterexample's other probabilities are computed from its exact likelihoods);
* the proposition's premises (given values, all other features equal between t1 and
  t2, with ``domain`` physical ranges) and the negation of its claim.

A probability claim can also be decided in a linear relaxation (cross-multiplied, see
``Encoding.relaxed_negation``) whose unsatisfiability already proves it.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any, Mapping

import numpy as np
import z3

from recognizer.verification.propositions import SITUATIONS, Proposition, PropositionError
from recognizer.schema import ALL_FEATURES, FEATURE_KIND, FEATURE_UNIT

# Features that describe the target, not a goal: equal across a query's goals.
# target_1s_occluded depends only on the target's visibility, so it is shared too.
# The vehicle in front is not shared: it is found along each goal's path.
SHARED_FEATURES = ("speed", "acceleration", "angle_in_lane", "heading_change_1s", "target_1s_occluded")
_NONNEGATIVE = ("speed", "vehicle_in_front_speed", "oncoming_vehicle_speed", "path_to_goal_length",
                "vehicle_in_front_dist", "oncoming_vehicle_dist", "exit_number")


def _exact(x: float) -> z3.ArithRef:
    """The exact rational of a float64 (so z3 compares exactly as numpy does)."""
    f = Fraction(float(x))
    return z3.RatVal(f.numerator, f.denominator)


def _variable(name: str, feature: str) -> z3.ExprRef:
    kind = FEATURE_KIND[feature]
    return z3.Bool(name) if kind == "binary" else z3.Int(name) if kind == "integer" else z3.Real(name)


def _literal(feature: str, value: float | bool | int) -> z3.ExprRef:
    kind = FEATURE_KIND[feature]
    if kind == "binary":
        return z3.BoolVal(bool(value))
    return z3.IntVal(int(value)) if kind == "integer" else _exact(value)


def threshold_tests(var: z3.ExprRef, feature: str, threshold: float) -> tuple[z3.BoolRef, z3.BoolRef]:
    """z3 forms of the tree test ``x > threshold`` (right, "true" child) and of its
    negation (left). The model only sees float64 values, so a scalar's test is placed
    at the exact midpoint between the threshold and the next float64, on the side that
    round-to-nearest gives the midpoint: every real value z3 picks then takes the
    branch its float64 takes, and counterexamples replay exactly through the model."""
    kind = FEATURE_KIND[feature]
    if kind == "binary":
        right = z3.BoolVal(True) if threshold < 0 else var if threshold < 1 else z3.BoolVal(False)
    elif kind == "integer":
        right = var >= int(math.floor(threshold)) + 1
    else:
        mid = (Fraction(threshold) + Fraction(float(np.nextafter(threshold, np.inf)))) / 2
        bound = z3.RatVal(mid.numerator, mid.denominator)
        right = var > bound if float(mid) == threshold else var >= bound
    return right, z3.Not(right)


def _domain(var: z3.ExprRef, feature: str) -> list[z3.BoolRef]:
    out = []
    if feature in _NONNEGATIVE:
        out.append(var >= 0)
    if FEATURE_UNIT.get(feature) == "rad":
        out += [var >= _exact(-math.pi), var <= _exact(math.pi)]
    return out


def leaves(tree, features: Mapping[str, z3.ExprRef],
           known: Mapping[str, float | bool | int] | None = None) -> list[tuple[z3.BoolRef, float]]:
    """(path condition, leaf value) of every leaf of a fitted ``OcclusionAwareTree``;
    ``features`` maps the tree's feature names to z3 variables.

    A test on a feature of ``known`` value (one the premises fix) is decided here, so
    only the leaves that value can reach are listed (the same constraints, smaller).
    """
    t = tree.tree_
    names = tree.feature_names_in_
    known = known or {}
    out = []
    stack: list[tuple[int, list[z3.BoolRef]]] = [(0, [])]
    while stack:
        node, conds = stack.pop()
        f = int(t.feature[node])
        if f < 0:
            out.append((z3.And(*conds) if conds else z3.BoolVal(True), float(t.value[node])))
            continue
        name, thr = names[f], float(t.threshold[node])
        right, left = int(t.children_right[node]), int(t.children_left[node])
        if name in known:
            stack.append((right if float(known[name]) > thr else left, conds))
            continue
        go_right, go_left = threshold_tests(features[name], name, thr)
        stack.append((right, conds + [go_right]))
        stack.append((left, conds + [go_left]))
    return out


def tree_term(tree, features: Mapping[str, z3.ExprRef],
              known: Mapping[str, float | bool | int] | None = None) -> z3.ArithRef:
    """The tree as one nested ``If`` term (one ``If`` per decision node, following the
    tree): equivalent to the leaf implications, and what lets z3 propagate fast."""
    t = tree.tree_
    names = tree.feature_names_in_
    known = known or {}

    def term(node: int) -> z3.ArithRef:
        f = int(t.feature[node])
        if f < 0:
            return _exact(t.value[node])
        name, thr = names[f], float(t.threshold[node])
        right, left = int(t.children_right[node]), int(t.children_left[node])
        if name in known:
            return term(right if float(known[name]) > thr else left)
        return z3.If(threshold_tests(features[name], name, thr)[0], term(right), term(left))

    return term(0)


class Encoding:
    """The z3 variables and constraints of one (model, proposition) pair."""

    def __init__(self, model, prop: Proposition):
        from recognizer.models import UNSEEN_LIKELIHOOD
        from recognizer.models import TreeModel

        if not isinstance(model, TreeModel):
            raise PropositionError(f"verification needs a tree model, got {type(model).__name__}")
        self.prop = prop
        self.constraints: list[z3.BoolRef] = []
        self.x: dict[str, list[dict[str, z3.ExprRef]]] = {}
        self.L: dict[str, list[z3.ArithRef]] = {}
        self.P: dict[str, list[z3.ArithRef]] = {}
        self.posterior_constraints: list[z3.BoolRef] = []
        self.leaves: dict[str, list[list[tuple[z3.BoolRef, float]]]] = {s: [] for s in SITUATIONS}
        self.premises: list[z3.BoolRef] = []  # given values, domains, t1 = t2 (also in constraints)
        self.trees = trees = [model.tree_for(model.key_for(g.type, g.scenario, g.goal_index)) for g in prop.goals]
        self.known = {sit: self._known(sit) for sit in SITUATIONS}
        self.positive = all(t is None or bool(np.all(t.tree_.value[t.tree_.feature < 0] > 0)) for t in trees)
        for sit in SITUATIONS:
            shared = {f: _variable(f"{sit}.{f}", f) for f in SHARED_FEATURES}
            self.x[sit] = [{f: shared.get(f) if f in shared else _variable(f"{sit}.G{i + 1}.{f}", f)
                            for f in ALL_FEATURES} for i in range(len(prop.goals))]
            self.L[sit] = [z3.Real(f"{sit}.G{i + 1}.L") for i in range(len(prop.goals))]
            self.P[sit] = [z3.Real(f"{sit}.G{i + 1}.P") for i in range(len(prop.goals))]
            known = self.known[sit]
            for i, tree in enumerate(trees):
                found = ([(z3.BoolVal(True), UNSEEN_LIKELIHOOD)] if tree is None
                         else leaves(tree, self.x[sit][i], known))
                self.leaves[sit].append(found)
                self.constraints += [z3.Implies(c, self.L[sit][i] == _exact(v)) for c, v in found]
                if tree is not None:  # the same function as one term: redundant, 10-30x faster
                    self.constraints.append(self.L[sit][i] == tree_term(tree, self.x[sit][i], known))
            self._posterior(sit)
        self._premises()
        self.constraints += self.premises

    def _known(self, sit: str) -> dict[str, float | bool | int]:
        """Feature values the premises fix in ``sit``: its given values and, through the
        t1 = t2 equalities, the other situation's."""
        p = self.prop
        other = "t2" if sit == "t1" else "t1"
        known = {} if p.equal_except is None else {
            f: v for f, v in p.given.get(other, {}).items() if f not in p.equal_except}
        return {**known, **p.given.get(sit, {})}

    def _posterior(self, sit: str) -> None:
        priors = [_exact(g.prior) for g in self.prop.goals]
        total = z3.Sum([lik * p for lik, p in zip(self.L[sit], priors)])
        n = len(self.prop.goals)
        for i in self._claimed_goals():
            lik, p, post = self.L[sit][i], priors[i], self.P[sit][i]
            if self.positive:  # every leaf value > 0: the sum is never 0
                self.posterior_constraints.append(post * total == lik * p)
            else:
                self.posterior_constraints.append(
                    z3.If(total == 0, post == z3.RatVal(1, n), post * total == lik * p))

    def _claimed_goals(self) -> list[int]:
        """Goals whose posterior the claim reads (only those get the nonlinear P equation)."""
        claim = self.prop.claim
        return (list(range(len(self.prop.goals))) if claim == "entropy_not_lower"
                else [self.prop.goal] if claim == "probability_geq" else [])

    def _premises(self) -> None:
        p = self.prop
        for sit in SITUATIONS:
            for xs in self.x[sit]:
                for f, v in p.given.get(sit, {}).items():
                    self.premises.append(xs[f] == _literal(f, v))
                if p.domain:
                    for f, var in xs.items():
                        self.premises += _domain(var, f)
        if p.equal_except is not None:
            for a, b in zip(self.x["t1"], self.x["t2"]):
                self.premises += [a[f] == b[f] for f in ALL_FEATURES if f not in p.equal_except]

    def negated_claim(self) -> z3.BoolRef:
        p = self.prop
        a, b = p.order
        g = p.goal
        tol = _exact(p.tolerance)
        if p.claim == "likelihood_geq":
            return self.L[a][g] < self.L[b][g] - tol
        if p.claim == "probability_geq":
            return self.P[a][g] < self.P[b][g] - tol
        # entropy_not_lower: the goal most probable at a must not be less probable at b
        cases = []
        for i, pa in enumerate(self.P[a]):
            leads = [pa > q for j, q in enumerate(self.P[a]) if j != i]
            cases.append(z3.And(*leads, self.P[b][i] < pa - tol))
        return z3.Or(*cases)

    def _times_total(self, i: int, sit: str, other: str, out: list[z3.BoolRef]) -> z3.ArithRef:
        """A variable equal to L_i(sit) * sum_j L_j(other) prior_j, defined leaf by leaf
        (linear: on each leaf L_i is a constant)."""
        term = z3.Real(f"{sit}.G{i + 1}.L*S_{other}")
        total = z3.Sum([lik * _exact(g.prior) for lik, g in zip(self.L[other], self.prop.goals)])
        out += [z3.Implies(c, term == _exact(v) * total) for c, v in self.leaves[sit][i]]
        return term

    def relaxed_negation(self) -> list[z3.BoolRef] | None:
        """The negated claim without P variables: cross-multiplied (P_a < P_b <=> L_a S_b <
        L_b S_a, as the sums are > 0) and linear leaf by leaf. The negated claim implies
        it (the tolerance dropped), so its unsatisfiability proves the proposition, and
        linear arithmetic is often much faster. None when it does not apply (a
        likelihood claim is linear already; a leaf value 0 could make a sum 0)."""
        p = self.prop
        if p.claim == "likelihood_geq" or not self.positive:
            return None
        a, b = p.order
        out: list[z3.BoolRef] = []
        if p.claim == "probability_geq":
            out.append(self._times_total(p.goal, a, b, out) < self._times_total(p.goal, b, a, out))
            return out
        cases = []
        for i, gi in enumerate(p.goals):
            leads = [self.L[a][i] * _exact(gi.prior) > self.L[a][j] * _exact(gj.prior)
                     for j, gj in enumerate(p.goals) if j != i]
            cases.append(z3.And(*leads, self._times_total(i, b, a, out) < self._times_total(i, a, b, out)))
        out.append(z3.Or(*cases))
        return out

    def counterexample(self, m: z3.ModelRef) -> dict[str, dict[str, dict[str, Any]]]:
        out: dict[str, dict[str, dict[str, Any]]] = {}
        for sit in SITUATIONS:
            out[sit] = {}
            for i, g in enumerate(self.prop.goals):
                vals = {f: _value(m.eval(v, model_completion=True)) for f, v in self.x[sit][i].items()}
                vals["likelihood"] = _value(m.eval(self.L[sit][i], model_completion=True))
                out[sit][f"G{i + 1} {g.label}"] = vals
            self._probabilities(m, sit, list(out[sit].values()))
        return out

    def _probabilities(self, m: z3.ModelRef, sit: str, goals: list[dict[str, Any]]) -> None:
        """Posterior of every goal from the model's exact likelihoods (as the model computes it)."""
        lik = [_fraction(m.eval(v, model_completion=True)) for v in self.L[sit]]
        w = [x * Fraction(g.prior) for x, g in zip(lik, self.prop.goals)]
        total = sum(w)
        for vals, wi in zip(goals, w):
            vals["probability"] = float(wi / total) if total > 0 else 1.0 / len(goals)


def _fraction(v: z3.ExprRef) -> Fraction:
    if z3.is_rational_value(v):
        return v.as_fraction()
    return Fraction(_value(v))


def _value(v: z3.ExprRef) -> float | bool | int:
    if z3.is_true(v) or z3.is_false(v):
        return z3.is_true(v)
    if z3.is_int_value(v):
        return v.as_long()
    if z3.is_rational_value(v):
        return float(v.as_fraction())
    if z3.is_algebraic_value(v):
        return float(v.approx(20).as_fraction())
    raise PropositionError(f"z3 returned a non-numeric value {v}")

