"""Formal verification of trained models with z3.

* :mod:`~recognizer.verification.verifier`: :func:`verify` (a proposition is proved by showing its
  negation unsatisfiable; counterexamples are replayed through the model).
* :mod:`~recognizer.verification.propositions`: propositions (the paper's three, and JSON/TOML files).
* :mod:`~recognizer.verification.encoding`: trees, likelihoods and posteriors in z3.
* :mod:`~recognizer.verification.scope`: which tree nodes a proposition can reach (vacuity).
"""

from __future__ import annotations

from recognizer.verification.propositions import (PAPER_PROPOSITIONS, PAPER_VERDICTS, load_propositions, Proposition,
    proposition_by_name, PropositionError)
from recognizer.verification.verifier import CounterexampleError, VerificationResult, verify

__all__ = ["PAPER_PROPOSITIONS", "PAPER_VERDICTS", "load_propositions", "Proposition", "proposition_by_name",
           "PropositionError", "CounterexampleError", "VerificationResult", "verify"]
