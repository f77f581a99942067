"""Training, metrics, figures and reports.

* :mod:`~experiments.evaluation.training`: the hyper-parameter searches and evaluation per scenario.
* :mod:`~experiments.evaluation.metrics`: true-goal probability, accuracy and their standard errors.
* :mod:`~experiments.evaluation.plots`: the paper's figure (true-goal probability against the fraction completed)
  and the learning curve's (against the minutes of training traffic).
* :mod:`~experiments.evaluation.report`: tables and ``report.md``, rendered from ``metrics.json``.
* :mod:`~experiments.evaluation.findings`: the paper's findings checked one by one (PASS/FAIL and why).
* :mod:`~experiments.evaluation.model_cache`: trained models reused on a rerun, keyed by their inputs.
"""

from __future__ import annotations

from experiments.evaluation.metrics import evaluate, per_query, query_metrics, scenario_metrics
from experiments.evaluation.plots import draw_learning_curve, model_style, save_figure, save_learning_curve, save_png_svg
from experiments.evaluation.report import overall_text, text_table, verify_text, write_report
from experiments.evaluation.training import Selection, evaluate_models, fit_models
from experiments.evaluation.findings import (CROSS_FINDINGS, FINDINGS, Check, check_cross_findings, check_findings,
                                             findings_markdown, paired_table)
from experiments.evaluation.model_cache import cpu_with_children, fit_or_reuse, samples_digest, training_cpu

__all__ = ["CROSS_FINDINGS", "Check", "FINDINGS", "Selection", "check_cross_findings", "check_findings", "paired_table", "cpu_with_children", "findings_markdown", "fit_or_reuse", "training_cpu", "evaluate", "per_query", "query_metrics", "scenario_metrics", "model_style", "save_figure", "save_png_svg",
           "draw_learning_curve", "save_learning_curve", "samples_digest",
           "overall_text", "text_table", "verify_text", "write_report", "evaluate_models", "fit_models"]
