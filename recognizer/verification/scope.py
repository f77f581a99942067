"""What a verification is about: the features the trees test under a proposition's
premises, and whether the proposition would hold vacuously.

A proposition compares two situations that differ only in its *varied* features
(:func:`varied_features`). If no decision node that a path consistent with the
premises reaches tests a varied feature, every tree (and every goal without a tree,
constant likelihood 0.5) gives both situations the same likelihood, so the claim holds
whatever the model learned: its proof says nothing about the model. :func:`scope`
finds this by walking each tree that the claim reads, in each situation, keeping the
z3 path condition together with the premises (given values, physical domains,
t1 = t2 equalities) and descending only into satisfiable branches.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import z3

from recognizer.verification.propositions import SITUATIONS, Proposition
from recognizer.schema import ALL_FEATURES
from recognizer.verification.encoding import Encoding, threshold_tests


@dataclass(frozen=True)
class Scope:
    """``features_used``: features tested by a decision node that the premises let some
    situation reach, in the trees the claim reads; ``varied``: the features that may
    differ between t1 and t2; ``vacuous``: no reachable node tests a varied feature (or
    the premises are contradictory), ``reason`` says why; ``tested``: per goal label,
    the varied features its tree tests at reachable nodes."""

    features_used: tuple[str, ...]
    varied: tuple[str, ...]
    vacuous: bool
    reason: str
    tested: Mapping[str, tuple[str, ...]]


def varied_features(prop: Proposition) -> tuple[str, ...]:
    """Features that may differ between t1 and t2 under the premises: those of
    ``equal_except`` (all features when it is None), less those given one same value in
    both situations."""
    t1, t2 = prop.given.get("t1", {}), prop.given.get("t2", {})
    free = set(ALL_FEATURES if prop.equal_except is None else prop.equal_except)
    return tuple(f for f in ALL_FEATURES
                 if f in free and not (f in t1 and f in t2 and float(t1[f]) == float(t2[f])))


def claim_goals(prop: Proposition) -> list[int]:
    """The goals whose likelihood the claim reads: one for a likelihood claim, all for a
    posterior (probability, entropy) claim."""
    return [prop.goal] if prop.claim == "likelihood_geq" else list(range(len(prop.goals)))


def reachable_tests(tree, features: Mapping[str, z3.ExprRef], known: Mapping[str, float | bool | int],
                    solver: z3.Solver) -> set[str]:
    """Features tested by the decision nodes of ``tree`` that a path consistent with
    ``solver``'s constraints reaches (tests on a ``known`` feature are decided by its value;
    a branch z3 cannot decide in time counts as reachable)."""
    t = tree.tree_
    names = tree.feature_names_in_
    out: set[str] = set()

    def walk(node: int) -> None:
        f = int(t.feature[node])
        if f < 0:
            return
        name, thr = names[f], float(t.threshold[node])
        right, left = int(t.children_right[node]), int(t.children_left[node])
        out.add(name)
        if name in known:
            walk(right if float(known[name]) > thr else left)
            return
        for cond, child in zip(threshold_tests(features[name], name, thr), (right, left)):
            solver.push()
            solver.add(cond)
            if solver.check() != z3.unsat:
                walk(child)
            solver.pop()

    walk(0)
    return out


def scope(enc: Encoding, *, timeout_ms: int = 10_000) -> Scope:
    """The :class:`Scope` of an encoded (model, proposition) pair."""
    prop = enc.prop
    varied = varied_features(prop)
    solver = z3.Solver()
    solver.set("timeout", max(1, int(timeout_ms)))
    solver.add(*enc.premises)
    if solver.check() == z3.unsat:
        return Scope((), varied, True, "the premises are contradictory (no pair of situations "
                                       "satisfies them), so the claim holds trivially", {})
    used: set[str] = set()
    tested: dict[str, tuple[str, ...]] = {}
    notes = []
    for i in claim_goals(prop):
        label = f"G{i + 1} {prop.goals[i].label}"
        tree = enc.trees[i]
        if tree is None:
            tested[label] = ()
            notes.append(f"{label} has no tree (constant likelihood 0.5)")
            continue
        mine = set()
        for sit in SITUATIONS:
            mine |= reachable_tests(tree, enc.x[sit][i], enc.known[sit], solver)
        used |= mine
        tested[label] = tuple(f for f in varied if f in mine)
        if not tested[label]:
            shown = ", ".join(f for f in ALL_FEATURES if f in mine) or "nothing (a single leaf)"
            notes.append(f"{label} tests {shown}")
    features_used = tuple(f for f in ALL_FEATURES if f in used)
    if any(tested.values()):
        shown = "; ".join(f"{label} tests {', '.join(fs)}" for label, fs in tested.items() if fs)
        return Scope(features_used, varied, False, f"the trees test the varied features: {shown}", tested)
    reason = (f"no tree reachable under the premises tests {', '.join(varied) or 'a varied feature'} "
              f"({'; '.join(notes)}): both situations get the same likelihoods, so the claim holds "
              "whatever the model learned")
    return Scope(features_used, varied, True, reason, tested)
