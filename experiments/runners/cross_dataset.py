"""``ogrit-sim experiment cross-dataset``: train on openDD rdb1..rdb7, evaluate on neuweiler.

OGRIT on ``angle_to_goal`` only, as in the paper; GRIT is left out (its trees are per
scenario). See :func:`experiments.runners.common.run_cross_dataset`.
"""

from __future__ import annotations

from typing import Any

from experiments.registry import SHARED_FLAGS, register_experiment


@register_experiment("cross-dataset", help="train on rdb1..rdb7 (openDD), test on neuweiler (rounD)",
                     description="Cross-dataset generalisation: train on rdb1..rdb7, evaluate on neuweiler; "
                                 "OGRIT uses angle_to_goal only, as in the paper.",
                     flags=tuple(f for f in SHARED_FLAGS if f != "scenarios"))
def run(args) -> dict[str, Any]:
    from experiments.config import run_config
    from experiments.runners.common import run_cross_dataset

    return run_cross_dataset(run_config(args))
