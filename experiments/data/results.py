"""Resumable cache of per-job results that are not samples tables: a JSON document plus named arrays.

The experiments whose unit of work is one SUMO run but whose result is not a samples table
(``realism``: one scenario's statistics and the samples behind them; the same mechanism suits
any sweep of independent runs) map their jobs over the project's executor
(:mod:`experiments.executors`: the local pool or Ray) with :func:`run_result_jobs`, with the
guarantees extraction has (:mod:`experiments.data.cache`):

* every worker stores its job's entry itself, atomically, arrays first and the manifest last, so
  nothing finished is lost when a task, a worker or the parent dies, and a rerun computes only
  the jobs whose entry is missing or whose inputs changed (the manifest keeps their hash);
* a Ray task whose worker died is re-run by Ray (``max_retries``); a re-run whose entry is
  already on disk returns at once;
* the parent reads every result back from the entries, so the same seeds give the same bytes on
  every executor.

Layout under ``root``::

    KEY.npz    the job's arrays (``numpy.savez``, read with ``allow_pickle=False``)
    KEY.json   manifest: {"key", "hash", "inputs", "arrays": [names], "seconds", "result": {...}}
"""

from __future__ import annotations

import functools
import time
from pathlib import Path
from typing import Any, Callable, Mapping, Protocol, Sequence

import numpy as np

from experiments.data.cache import CacheError, _reraise_named, inputs_hash, matching_manifest
from experiments.executors import Executor, TaskError, make_executor
from recognizer.atomic import atomic_path, write_json

Result = tuple[dict[str, Any], dict[str, np.ndarray]]  # (JSON document, named arrays)


class ResultJob(Protocol):
    """What :func:`run_result_jobs` needs from a job: a file-safe ``key`` unique in the run and the
    ``inputs()`` its result depends on (JSON-serialisable; recomputed in the worker, which refuses a
    job whose inputs it sees differently, e.g. other code or another scenario file on that node)."""

    key: str

    def inputs(self) -> dict[str, Any]: ...


class ResultCache:
    """Entries ``KEY.json`` + ``KEY.npz`` under ``root``."""

    def __init__(self, root: str | Path):
        self.root = Path(root)

    def paths(self, key: str) -> tuple[Path, Path]:
        """(arrays, manifest) paths of one entry."""
        safe = str(key).replace("/", "_").replace("\\", "_")
        return self.root / f"{safe}.npz", self.root / f"{safe}.json"

    def manifest(self, key: str, inputs: Mapping[str, Any]) -> dict | None:
        """The entry's manifest when both files exist and its hash is that of ``inputs``, else None."""
        return matching_manifest(*self.paths(key), lambda: inputs)

    def load(self, key: str, inputs: Mapping[str, Any]) -> Result | None:
        """(document, arrays) of a matching entry, else None (also when the arrays are unreadable)."""
        meta = self.manifest(key, inputs)
        if meta is None:
            return None
        try:
            with np.load(self.paths(key)[0], allow_pickle=False) as z:
                arrays = {name: z[name] for name in meta.get("arrays", [])}
        except (OSError, ValueError, KeyError):
            return None
        return meta.get("result", {}), arrays

    def is_done(self, key: str, inputs: Mapping[str, Any]) -> bool:
        return self.load(key, inputs) is not None

    def store(self, key: str, inputs: Mapping[str, Any], result: Result, seconds: float) -> None:
        """Write the arrays, then the manifest (both atomically)."""
        doc, arrays = result
        names = sorted(arrays)
        npz, manifest = self.paths(key)
        with atomic_path(npz) as tmp:
            with open(tmp, "wb") as f:
                np.savez(f, **{n: np.asarray(arrays[n]) for n in names})
        write_json(manifest, {"key": key, "hash": inputs_hash(inputs), "inputs": dict(inputs), "arrays": names,
                              "seconds": round(seconds, 3), "result": doc})

    def sweep_temporaries(self) -> int:
        """Remove what a run killed while writing left (``.NAME.XXXX.tmp*``); returns how many."""
        n = 0
        if self.root.is_dir():
            for tmp in self.root.glob(".*.tmp*"):
                tmp.unlink(missing_ok=True)
                n += 1
        return n


def _run_one(compute: Callable[[Any], Result], root: str, task: tuple[Any, Mapping[str, Any]]) -> str:
    """Worker: compute one job and store its entry (a pool process, a Ray worker or inline)."""
    job, inputs = task
    cache = ResultCache(root)
    if cache.is_done(job.key, inputs):  # a retry of a task whose worker died after storing
        return job.key
    here = job.inputs()
    if inputs_hash(here) != inputs_hash(inputs):
        differ = sorted(k for k in set(here) | set(inputs) if here.get(k) != inputs.get(k))
        raise CacheError(f"{job.key}: this worker sees other inputs than the run's ({', '.join(differ)}): "
                         "install the same ogrit-sim and data on every node")
    t0 = time.perf_counter()
    result = compute(job)
    cache.store(job.key, inputs, result, time.perf_counter() - t0)
    return job.key


def run_result_jobs(jobs: Sequence[ResultJob], root: str | Path, compute: Callable[[Any], Result], *,
                    executor: Executor | None = None, on_done: Callable[[int], Any] | None = None) -> list[Result]:
    """Results ``(document, arrays)`` of every job, in order: cached ones are read, the rest
    computed by ``compute(job)`` (module level unless everything runs inline) on ``executor``
    (default: inline) and stored by the worker. A failing job raises :class:`CacheError` naming
    it (or its own error when that is a user error); jobs finished before are kept.
    ``on_done(index)``: once a job's entry is on disk (cached ones first, in order).
    """
    keys = [j.key for j in jobs]
    if len(set(keys)) != len(keys):
        raise CacheError("two jobs of one run have the same key")
    executor = executor or make_executor("local", workers=1)
    cache = ResultCache(root)
    cache.sweep_temporaries()
    inputs = [j.inputs() for j in jobs]  # once: inputs must not drift during the run
    todo_idx = [i for i, j in enumerate(jobs) if not cache.is_done(j.key, inputs[i])]
    if on_done is not None:
        for i in sorted(set(range(len(jobs))) - set(todo_idx)):
            on_done(i)
    todo = [(jobs[i], inputs[i]) for i in todo_idx]
    try:
        for k, _ in executor.map_unordered(functools.partial(_run_one, compute, str(cache.root)), todo):
            if on_done is not None:
                on_done(todo_idx[k])
    except TaskError as e:
        _reraise_named(e.error, jobs[todo_idx[e.index]].key)
    out = []
    for j, inp in zip(jobs, inputs):
        got = cache.load(j.key, inp)
        if got is None:
            raise CacheError(f"{j.key}: finished but its entry in {cache.root} cannot be read"
                             + (" (with Ray on several machines the output folder must be on a filesystem "
                                "every node shares, at the same path)" if executor.kind == "ray" else ""))
        out.append(got)
    return out
