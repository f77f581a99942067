"""Experiments: dataset extraction, caching, training, metrics, plots, reports and runners.

>>> from experiments import extract_samples, evaluate            # doctest: +SKIP
>>> samples = extract_samples("heckstrasse", frames, recording="30")  # doctest: +SKIP
>>> evaluate(samples, model.predict_proba(samples))["true_goal_prob"]  # doctest: +SKIP

Modules: :mod:`~experiments.data.labels` (true goals, fractions), :mod:`~experiments.data.extract`
(samples from a Frame stream), :mod:`~experiments.data.sources` (recorded / simulated frame
sources), :mod:`~experiments.data.cache` (resumable per-recording cache and process pool),
:mod:`~experiments.data.dataset` (jobs per split), :mod:`~experiments.evaluation.training` (grid
searches), :mod:`~experiments.evaluation.metrics`, :mod:`~experiments.evaluation.plots`,
:mod:`~experiments.evaluation.report`, :mod:`~experiments.runners.common`; the experiments, one module each,
registered in :mod:`~experiments.registry`: :mod:`~experiments.runners.within`,
:mod:`~experiments.runners.cross_dataset`, :mod:`~experiments.runners.speed`, :mod:`~experiments.runners.verify`,
:mod:`~experiments.runners.demo`.
"""

from recognizer import moved as _moved

_moved.install()  # the 0.1 module paths (ogrit_sim.sim, ...) import for one more release, with a DeprecationWarning

from experiments.data import DatasetExtractor, ExtractionConfig, ExtractionError, extract_samples
from experiments.evaluation import evaluate, query_metrics, scenario_metrics

__all__ = ["DatasetExtractor", "ExtractionConfig", "ExtractionError", "extract_samples", "evaluate",
           "query_metrics", "scenario_metrics"]
