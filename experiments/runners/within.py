"""``ogrit-sim experiment within``: goal recognition within datasets (the paper's main table).

Train on the training recordings of ``--scenarios`` (default heckstrasse, bendplatz,
frankenburg, neuweiler), select hyper-parameters on the validation recordings and
evaluate on the test recordings (:func:`experiments.runners.common.run_within`). Writes
``SCENARIO/metrics.json``, ``true_goal_prob.png/.svg``, ``report.md``,
``selection.json`` and ``models/NAME.json`` under ``--out``.
"""

from __future__ import annotations

from typing import Any

from experiments.registry import register_experiment


@register_experiment("within", help="the paper's within-dataset experiment (train, select, test per scenario)",
                     description="Train the models of --models (the paper's five: ogrit, ogrit_oracle, grit, "
                                 "lstm, igp2) on the scenarios' training recordings, select hyper-parameters on "
                                 "the validation recordings, evaluate on the test recordings; prints the table "
                                 "and writes metrics.json per scenario, the figure and report.md under --out.")
def run(args) -> dict[str, Any]:
    from experiments.config import run_config
    from experiments.runners.common import run_within

    return run_within(run_config(args))
