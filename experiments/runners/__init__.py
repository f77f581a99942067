"""The paper's experiments, one module each, and what they share.

* :mod:`~experiments.runners.common`: the train / evaluate / report steps they share (their
  :class:`~experiments.config.RunConfig` is in :mod:`experiments.config`).
* :mod:`~experiments.runners.within`, :mod:`~experiments.runners.cross_dataset`,
  :mod:`~experiments.runners.speed`, :mod:`~experiments.runners.verify`,
  :mod:`~experiments.runners.demo`, :mod:`~experiments.runners.learning_curve` (true-goal probability against
  minutes of training traffic), :mod:`~experiments.runners.paper` (the paper's scale): registered in :mod:`experiments.registry` (each module is
  found by its ``@register_experiment``; this package does not import them).
"""

from __future__ import annotations

from experiments.runners.common import (contexts_for_test, dataset_table, expectations, load_data, run_cross_dataset,
                                        run_verify, run_within, within_model, write_results)

__all__ = ["contexts_for_test", "dataset_table", "expectations", "load_data", "run_cross_dataset", "run_verify",
           "run_within", "within_model", "write_results"]
