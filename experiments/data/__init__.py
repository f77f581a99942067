"""Datasets of the experiments: recordings, extraction, labels, the resumable cache.

* :mod:`~experiments.data.extract`: :class:`DatasetExtractor`, a Frame stream in, a samples table out.
* :mod:`~experiments.data.labels`: true goals and the fraction of each trajectory completed.
* :mod:`~experiments.data.sources`: where the frames of one recording come from (recorded, simulated, replayed).
* :mod:`~experiments.data.cache`: the resumable per-recording cache and the job runner.
* :mod:`~experiments.data.results`: the same for results that are a JSON document and arrays (realism).
* :mod:`~experiments.data.dataset`: the jobs of a split, built and cached (:class:`Traffic`).
* :mod:`~experiments.data.contexts`: query contexts for the models that need more than rows.
"""

from __future__ import annotations

from experiments.data.cache import (code_version, extraction_cost, file_digest, file_fingerprint, RecordingCache,
    run_jobs, sources_digest)
from experiments.data.contexts import context_for_jobs
from experiments.data.dataset import (build, generate_recordings, job_inputs, jobs_for, part_samples, recording_ids,
    Traffic)
from experiments.data.extract import (DatasetExtractor, extract_samples, ExtractionConfig, ExtractionError,
    sample_frame_indices)
from experiments.data.labels import true_goal
from experiments.data.results import ResultCache, run_result_jobs
from experiments.data.sources import simulated_frames, SimulatedSource

__all__ = ["RecordingCache", "run_jobs", "context_for_jobs", "build", "generate_recordings", "job_inputs", "jobs_for",
           "part_samples", "recording_ids", "Traffic", "DatasetExtractor", "extract_samples",
           "ExtractionConfig", "ExtractionError", "sample_frame_indices", "simulated_frames",
           "SimulatedSource", "true_goal", "ResultCache", "run_result_jobs", "code_version", "file_digest",
           "file_fingerprint", "sources_digest", "extraction_cost"]
