"""Experiments: dataset extraction, caching, training, metrics, plots, reports and runners.

>>> from experiments import extract_samples, evaluate            # doctest: +SKIP
>>> samples = extract_samples("heckstrasse", frames, recording="30")  # doctest: +SKIP
>>> evaluate(samples, model.predict_proba(samples))["true_goal_prob"]  # doctest: +SKIP

Modules: :mod:`~experiments.labels` (true goals, fractions), :mod:`~experiments.extract`
(samples from a Frame stream), :mod:`~experiments.sources` (recorded / simulated frame
sources), :mod:`~experiments.cache` (resumable per-recording cache and process pool),
:mod:`~experiments.dataset` (jobs per split), :mod:`~experiments.training` (grid
searches), :mod:`~experiments.metrics`, :mod:`~experiments.plots`,
:mod:`~experiments.report`, :mod:`~experiments.runners`; the experiments, one module each,
registered in :mod:`~experiments.registry`: :mod:`~experiments.within`,
:mod:`~experiments.cross_dataset`, :mod:`~experiments.speed`, :mod:`~experiments.verify`,
:mod:`~experiments.demo`.
"""

from experiments.extract import DatasetExtractor, ExtractionConfig, ExtractionError, extract_samples
from experiments.metrics import evaluate, query_metrics, scenario_metrics

__all__ = ["DatasetExtractor", "ExtractionConfig", "ExtractionError", "extract_samples", "evaluate",
           "query_metrics", "scenario_metrics"]
