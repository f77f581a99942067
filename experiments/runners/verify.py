"""``ogrit-sim experiment verify``: the paper's three propositions on the ``within`` OGRIT model.

Loads ``OUT/models/ogrit.json`` (running ``within`` first when it is missing), proves
each proposition with z3 and writes ``OUT/verify.json``
(:func:`experiments.runners.common.run_verify`).
"""

from __future__ import annotations

from typing import Any

from experiments.registry import register_experiment
from ogrit_sim.commands import finite_positive_float


def add_arguments(parser) -> None:
    parser.add_argument("--timeout", type=finite_positive_float, default=60.0, metavar="S",
                        help="z3 time limit per proposition [s] (default 60)")


@register_experiment("verify", help="prove the paper's propositions on the within OGRIT model (z3)",
                     description="Prove the paper's three propositions about the trained within OGRIT model "
                                 "(trained first if OUT/models/ogrit.json is missing); writes verify.json.",
                     arguments=add_arguments)
def run(args) -> dict[str, Any]:
    from experiments.config import run_config
    from experiments.runners.common import run_verify

    return run_verify(run_config(args), timeout_s=args.timeout)
