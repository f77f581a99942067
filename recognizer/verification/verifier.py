"""Formal verification of trained tree models with z3 (the paper's Verification section).

A model and a :class:`Proposition` are encoded as one z3 problem (see
:mod:`recognizer.verification.encoding`) and the proposition is proved by showing that its
negation is unsatisfiable. The result has one of four statuses:

* ``"vacuous"``: no decision node reachable under the premises tests a feature that
  differs between the two situations (or the premises are contradictory), so both
  situations get the same likelihoods and the claim holds whatever the model learned
  (:mod:`recognizer.verification.scope`); ``reason`` names what the trees test instead. Not
  a proof about the model, and never to be read as one;
* ``"verified"``: the negated claim is unsatisfiable and the trees do test the varied
  features under the premises;
* ``"counterexample"``: z3 found situations that violate the claim: every feature
  value, likelihood and probability (as floats). Each counterexample is replayed
  through ``model.predict_proba``; if the model's own numbers do not violate the
  claim (or its values break the premises), the encoding is wrong and
  :class:`CounterexampleError` is raised;
* ``"unknown"``: z3 timed out (``reason`` gives z3's reason).

``features_used`` lists the features the trees that the claim reads test at nodes the
premises let some situation reach.

With ``domain=True`` (default) feature values are kept physical: speeds, distances
and path lengths >= 0, exit numbers >= 0, angles in [-pi, pi] (the authors' encoding
has no range constraints: ``domain=False``).

>>> from recognizer.models import load_model                      # doctest: +SKIP
>>> for prop in PAPER_PROPOSITIONS:                             # doctest: +SKIP
...     print(verify(load_model("ogrit.json"), prop).status)
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass
from typing import Any, Mapping

import numpy as np
import z3

from recognizer.verification.propositions import (CLAIMS, PAPER_PROPOSITIONS, PAPER_VERDICTS, SITUATIONS,  # noqa: F401
                                     GoalSpec, Proposition, PropositionError, load_propositions,
                                     proposition_by_name)
from recognizer.schema import ALL_FEATURES
from recognizer.verification.encoding import SHARED_FEATURES, Encoding, threshold_tests, leaves, tree_term  # noqa: F401
from recognizer.verification.scope import scope

STATUSES = ("verified", "counterexample", "vacuous", "unknown")
_SLACK = 1e-12  # float64 rounding allowed when a counterexample is replayed through the model


class CounterexampleError(RuntimeError):
    """A counterexample that the model itself does not confirm: an encoding bug."""


# --------------------------------------------------------------------- results
@dataclass(frozen=True)
class VerificationResult:
    """``status``: one of :data:`STATUSES` (see the module docstring).

    ``counterexample``: situation -> goal label ("G1 enter-right") -> feature values,
    ``likelihood`` and ``probability`` (floats; binary features as bool).
    ``reason``: why a result is vacuous, what the trees test (verified), the model's
    replayed numbers (counterexample) or z3's reason (unknown).
    ``varied_features``: the features that may differ between t1 and t2.
    """

    name: str
    status: str
    counterexample: dict[str, dict[str, dict[str, Any]]]
    seconds: float
    claim: str = ""
    reason: str = ""
    features_used: tuple[str, ...] = ()  # features the trees test at nodes the premises reach
    varied_features: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["features_used"] = list(self.features_used)
        d["varied_features"] = list(self.varied_features)
        return d

    def summary(self) -> str:
        """A few lines for humans: the status and its reason and, for a counterexample,
        the values of the features that matter (``features_used``, the varied ones),
        likelihoods and probabilities."""
        lines = [f"{self.name}: {self.status} ({self.seconds:.2f} s)"]
        if self.reason:
            lines.append(f"  {self.reason}")
        if self.status == "counterexample":
            keep = set(self.features_used) | set(self.varied_features) | {"likelihood", "probability"}
            for sit, goals in self.counterexample.items():
                for label, vals in goals.items():
                    feats = ", ".join(f"{k}={_fmt(v)}" for k, v in vals.items() if k in keep)
                    lines.append(f"  {sit} {label}: {feats}")
        return "\n".join(lines)


def _fmt(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


# --------------------------------------------------------------------- verify
def verify(model, proposition: Proposition | Mapping[str, Any], *, timeout_s: float = 60.0) -> VerificationResult:
    """Prove ``proposition`` on a fitted tree model (see the module docstring)."""
    prop = proposition if isinstance(proposition, Proposition) else Proposition.from_dict(proposition)
    start = time.perf_counter()
    enc = Encoding(model, prop)

    def remaining_ms() -> int:
        return max(1, int((timeout_s - (time.perf_counter() - start)) * 1000))

    sc = scope(enc, timeout_ms=remaining_ms())

    def result(status: str, reason: str, counterexample=None) -> VerificationResult:
        return VerificationResult(prop.name, status, counterexample or {}, time.perf_counter() - start,
                                  prop.claim, reason, sc.features_used, sc.varied)

    if sc.vacuous:
        return result("vacuous", sc.reason)

    def solve(*constraints: z3.BoolRef) -> tuple[z3.CheckSatResult, z3.Solver]:
        solver = z3.Solver()
        solver.set("timeout", remaining_ms())
        solver.add(*enc.constraints, *constraints)
        return solver.check(), solver

    # first the linear relaxation (a quick proof when the proposition holds), then the
    # exact encoding with the posteriors (the verdict and the counterexample)
    relaxed = enc.relaxed_negation()
    if relaxed is not None and solve(*relaxed)[0] == z3.unsat:
        return result("verified", sc.reason)
    res, solver = solve(*enc.posterior_constraints, enc.negated_claim())
    if res == z3.unsat:
        return result("verified", sc.reason)
    if res == z3.sat:
        found = result("counterexample", "", enc.counterexample(solver.model()))
        return result("counterexample", check_counterexample(model, prop, found), found.counterexample)
    return result("unknown", solver.reason_unknown())


# --------------------------------------------------------------------- counterexamples
def counterexample_samples(result: VerificationResult, proposition: Proposition):
    """The counterexample as a :class:`Samples` table (sample 0 = t1, 1 = t2) to replay
    through ``model.predict_proba`` / ``model.explain``."""
    from recognizer.samples import COLUMNS, Samples

    if result.status != "counterexample":
        raise PropositionError(f"{result.name}: status is {result.status}, there is no counterexample")
    cols: dict[str, list] = {c: [] for c in COLUMNS}
    for sid, sit in enumerate(SITUATIONS):
        for i, (g, vals) in enumerate(zip(proposition.goals, result.counterexample[sit].values())):
            row = {"sample_id": sid, "scenario": g.scenario or "verify", "recording": "verify",
                   "ego_id": "ego", "target_id": "target", "time": float(sid), "fraction": 0.0,
                   "goal_index": i if g.goal_index is None else g.goal_index, "goal_type": g.type,
                   "goal_x": 0.0, "goal_y": 0.0, "label": i == proposition.goal,
                   **{f: float(vals[f]) for f in ALL_FEATURES}}
            for c in COLUMNS:
                cols[c].append(row[c])
    return Samples(cols, source=f"counterexample of {result.name}")


def _priors(samples, proposition: Proposition) -> dict[str, tuple[float, ...]] | None:
    """The proposition's goal priors as ``predict_proba``'s scenario -> per-goal-index
    priors, or None when two goals of one scenario and index have different priors."""
    n = len(proposition.goals)
    by_scenario: dict[str, dict[int, float]] = {}
    for sc, gi, g in zip(samples["scenario"][:n], samples["goal_index"][:n], proposition.goals):
        seen = by_scenario.setdefault(str(sc), {})
        if gi < 0 or seen.setdefault(int(gi), float(g.prior)) != float(g.prior):
            return None
    return {sc: tuple(d.get(k, 1.0) for k in range(max(d) + 1)) for sc, d in by_scenario.items()}


def replay(model, proposition: Proposition, result: VerificationResult) -> tuple[dict, dict]:
    """(likelihoods, probabilities) of a counterexample, situation -> array per goal,
    computed by the model itself (``likelihood`` and ``predict_proba``)."""
    s = counterexample_samples(result, proposition)
    n = len(proposition.goals)
    lik = np.asarray(model.likelihood(s), dtype=float)
    priors = _priors(s, proposition)
    if priors is not None:
        prob = np.asarray(model.predict_proba(s, priors=priors), dtype=float)
    else:  # the same normalisation by hand
        w = lik * np.tile([g.prior for g in proposition.goals], 2)
        prob = np.concatenate([w[:n] / w[:n].sum(), w[n:] / w[n:].sum()])
    return ({"t1": lik[:n], "t2": lik[n:]}, {"t1": prob[:n], "t2": prob[n:]})


def claim_violation(proposition: Proposition, lik: Mapping[str, np.ndarray],
                    prob: Mapping[str, np.ndarray]) -> str | None:
    """How the numbers violate the proposition's claim (a short text), or None when they
    satisfy it (the claim fails only by more than its tolerance; float64 rounding of
    ``_SLACK`` is allowed)."""
    p = proposition
    a, b = p.order
    g, tol = p.goal, p.tolerance
    if p.claim in ("likelihood_geq", "probability_geq"):
        v, sym = (lik, "L") if p.claim == "likelihood_geq" else (prob, "P")
        if v[a][g] < v[b][g] - tol + _SLACK:
            return f"{sym}(G{g + 1}|{a}) = {v[a][g]:.6g} < {sym}(G{g + 1}|{b}) = {v[b][g]:.6g}"
        return None
    for i, pa in enumerate(prob[a]):  # entropy_not_lower: the leader at a loses probability at b
        leads = all(pa > q - _SLACK for j, q in enumerate(prob[a]) if j != i)
        if leads and prob[b][i] < pa - tol + _SLACK:
            return (f"G{i + 1} leads at {a} with P = {pa:.6g} and has P = {prob[b][i]:.6g} at {b}: "
                    "the goal distribution is surer at " + a)
    return None


def _premise_errors(proposition: Proposition, result: VerificationResult) -> list[str]:
    """The premises (given values, t1 = t2 equalities) the counterexample's values break."""
    p, ce = proposition, result.counterexample
    bad = []
    for sit in SITUATIONS:
        for label, vals in ce[sit].items():
            bad += [f"{sit} {label}: {f} = {vals[f]} but given {v}" for f, v in p.given.get(sit, {}).items()
                    if float(vals[f]) != float(v)]
    if p.equal_except is not None:
        for (label, v1), v2 in zip(ce["t1"].items(), ce["t2"].values()):
            bad += [f"{label}: {f} differs ({v1[f]} at t1, {v2[f]} at t2)" for f in ALL_FEATURES
                    if f not in p.equal_except and float(v1[f]) != float(v2[f])]
    return bad


def check_counterexample(model, proposition: Proposition, result: VerificationResult) -> str:
    """Replay ``result``'s counterexample through ``model``: returns how the model's own
    numbers violate the claim; raises :class:`CounterexampleError` when its values break
    the premises or the model's numbers satisfy the claim (an encoding bug)."""
    broken = _premise_errors(proposition, result)
    if broken:
        raise CounterexampleError(f"{result.name}: the counterexample breaks the premises ({'; '.join(broken[:3])})"
                                  " - an encoding bug")
    lik, prob = replay(model, proposition, result)
    violation = claim_violation(proposition, lik, prob)
    if violation is None:
        raise CounterexampleError(
            f"{result.name}: the counterexample does not violate the claim when replayed through the model "
            f"(likelihoods t1 {lik['t1'].tolist()}, t2 {lik['t2'].tolist()}; probabilities t1 "
            f"{prob['t1'].tolist()}, t2 {prob['t2'].tolist()}) - an encoding bug")
    return f"replayed through the model: {violation}"
