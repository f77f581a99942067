"""Resumable per-recording cache of extracted samples, and the parallel job runner.

Layout under the cache root (normally ``OUT/cache``)::

    SCENARIO/RECORDING.parquet   the recording's samples (recognizer.samples.Samples)
    SCENARIO/RECORDING.json      manifest: the inputs' hash and the inputs themselves

A cached entry is used only when its manifest's hash equals the hash of the job's
inputs (scenario file contents, recording file size/mtime or simulation seed and
duration, extraction settings and the code version), so a changed input is redone
and an interrupted run resumes where it stopped. Both files are written atomically
and the manifest last, so a crash never leaves an entry that looks finished.

Jobs run on an executor (:mod:`experiments.executors`: the local spawn process pool,
libsumo allowing one simulation per process, or Ray tasks), with a tqdm progress bar.
Each worker writes its job's entry itself, so a killed or retried task never loses
finished work and the same seeds give the same files on every executor.
"""

from __future__ import annotations

import functools
import hashlib
import json
import time
from pathlib import Path
from typing import Any, Callable, Mapping, Protocol, Sequence

from experiments.executors import Executor, TaskError, make_executor
from recognizer.atomic import write_json
from recognizer.samples import Samples, SamplesError
from recognizer.errors import OgritSimError

# Source files and packages (every ``.py`` below, recursively) whose contents define the extracted
# samples; their hash is part of every cache key (missing paths are skipped, so the key also changes
# when they land). Whole packages, so that no module of the query path can change unnoticed.
_CODE_FILES = (
    "experiments/data/extract.py", "experiments/data/labels.py", "experiments/data/sources.py",
    "recognizer/frame.py", "recognizer/samples.py", "recognizer/schema.py", "recognizer/scenario.py",
    "recognizer/map", "recognizer/goals", "recognizer/occlusion", "recognizer/features",
    "ogrit_sim/bridge", "ogrit_sim/demand", "ogrit_sim/recordings",
)


class CacheError(OgritSimError, RuntimeError):
    """A cache entry cannot be written or a job failed (names the scenario/recording)."""


class Job(Protocol):
    """What the runner needs from a job: where its result goes and what it depends on."""

    scenario: str
    recording: str

    def inputs(self) -> dict[str, Any]: ...


def code_version() -> str:
    """Package version plus a short hash of the sources that shape the samples."""
    import ogrit_sim

    return f"{ogrit_sim.__version__}+{sources_digest(_CODE_FILES)}"


def sources_digest(rels: Sequence[str]) -> str:
    """Short sha256 of the source files ``rels`` (paths from the checkout root; packages: every
    ``.py`` below), e.g. what an experiment's job computes beyond :func:`code_version`."""
    import ogrit_sim

    root = Path(ogrit_sim.__file__).resolve().parent.parent
    h = hashlib.sha256()
    for p in code_files(root, rels):
        h.update(p.relative_to(root).as_posix().encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:12]


def code_files(root: Path, rels: Sequence[str] = _CODE_FILES) -> list[Path]:
    """The source files of ``rels`` (default :data:`_CODE_FILES`) under the checkout ``root``
    (packages expanded to their ``.py`` files, sorted)."""
    out: list[Path] = []
    for rel in rels:
        p = root / rel
        if p.is_dir():
            out += sorted(q for q in p.rglob("*.py") if "__pycache__" not in q.parts)
        elif p.exists():
            out.append(p)
    return out


def file_fingerprint(path: str | Path) -> dict[str, Any]:
    """Identity of an input file without reading it: resolved path, size [bytes], mtime [ns]."""
    p = Path(path)
    st = p.stat()
    return {"path": str(p.resolve()), "size": st.st_size, "mtime_ns": st.st_mtime_ns}


def file_digest(path: str | Path) -> str:
    """sha256 of a (small) file's contents, e.g. a scenario file."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def inputs_hash(inputs: Mapping[str, Any]) -> str:
    """Stable sha256 of a JSON-serialisable mapping (keys sorted)."""
    blob = json.dumps(inputs, sort_keys=True, default=str, separators=(",", ":"))
    return hashlib.sha256(blob.encode()).hexdigest()


def matching_manifest(data: Path, manifest: Path, inputs: Callable[[], Mapping[str, Any]]) -> dict | None:
    """The manifest of an entry (its ``data`` file and ``manifest``) when both exist and the manifest
    is a JSON object whose hash is that of ``inputs()`` (called only then), else None (redone)."""
    if not (data.exists() and manifest.exists()):
        return None
    try:
        meta = json.loads(manifest.read_text(encoding="utf-8"))
    except (OSError, ValueError, RecursionError):  # unreadable, not UTF-8, not JSON: redone
        return None
    if not isinstance(meta, dict) or meta.get("hash") != inputs_hash(inputs()):
        return None
    return meta


class RecordingCache:
    """Samples of finished recordings, keyed by scenario and recording id."""

    def __init__(self, root: str | Path):
        self.root = Path(root)

    def sweep_temporaries(self) -> int:
        """Remove the hidden temporary files (``.NAME.XXXX.tmp*``, see :mod:`recognizer.atomic`) that a
        run killed while writing (SIGKILL leaves no chance to clean up) left in the cache; returns how
        many. Readers never see them (they are not entries); a new run of the same folder starts clean."""
        n = 0
        if self.root.is_dir():
            for tmp in self.root.glob("*/.*.tmp*"):
                tmp.unlink(missing_ok=True)
                n += 1
        return n

    def paths(self, scenario: str, recording: str) -> tuple[Path, Path]:
        """(parquet, manifest) paths of one entry."""
        safe = str(recording).replace("/", "_").replace("\\", "_")
        d = self.root / scenario
        return d / f"{safe}.parquet", d / f"{safe}.json"

    def _matching(self, scenario: str, recording: str,
                  inputs: Callable[[], Mapping[str, Any]]) -> tuple[Path, dict] | None:
        """(Parquet path, manifest) of the entry when both files exist and the manifest's hash is that
        of ``inputs()`` (called only then), else None."""
        parquet, manifest = self.paths(scenario, recording)
        meta = matching_manifest(parquet, manifest, inputs)
        return None if meta is None else (parquet, meta)

    def load(self, scenario: str, recording: str, inputs: Mapping[str, Any]) -> Samples | None:
        """The cached samples when the entry exists and matches ``inputs``, else None."""
        hit = self._matching(scenario, recording, lambda: inputs)
        if hit is None:
            return None
        try:
            return Samples.read_parquet(hit[0])
        except SamplesError:
            return None

    def is_done(self, job: Job, inputs: Mapping[str, Any] | None = None) -> bool:
        """True when the job's entry exists, matches its inputs and its Parquet footer is readable."""
        hit = self._matching(job.scenario, job.recording, job.inputs if inputs is None else lambda: inputs)
        if hit is None:
            return False
        parquet, meta = hit
        try:  # cheap footer read: a truncated/corrupt file is redone
            import pyarrow.parquet as pq

            return pq.read_metadata(parquet).num_rows == meta.get("n_rows")
        except Exception:
            return False

    def store(self, scenario: str, recording: str, inputs: Mapping[str, Any], samples: Samples,
              extra: Mapping[str, Any] | None = None) -> Path:
        """Write the samples, then the manifest (both atomically); return the parquet path."""
        parquet, manifest = self.paths(scenario, recording)
        samples.write_parquet(parquet)
        write_json(manifest, {"scenario": scenario, "recording": recording, "hash": inputs_hash(inputs),
                              "n_rows": len(samples), "inputs": dict(inputs), **(extra or {})})
        return parquet


def _run_one(compute: Callable[[Any], Samples], root: str, task: tuple[Job, Mapping[str, Any]]
             ) -> tuple[str, str, float]:
    """Worker: compute one job and store it under its inputs (runs in a pool process, a Ray
    worker or inline). The entry is on disk before this returns: results never travel
    only in memory."""
    job, inputs = task
    code = inputs.get("code")
    if code is not None and code != code_version():
        raise CacheError(f"{job.scenario}/{job.recording}: this worker runs code {code_version()}, the run's "
                         f"jobs were made by {code}: install the same ogrit-sim on every node")
    t0 = time.perf_counter()
    result = compute(job)
    seconds = time.perf_counter() - t0
    samples, extra = result if isinstance(result, tuple) else (result, {})
    RecordingCache(root).store(job.scenario, job.recording, inputs, samples,
                               {"seconds": round(seconds, 3), **extra})
    return job.scenario, job.recording, seconds


def extraction_cost(cache: str | Path, names: Sequence[str]) -> dict[str, dict[str, float]]:
    """Per scenario of ``names``: ``extraction_s`` [s], what its extraction jobs under ``cache`` took when
    they ran (each entry's manifest keeps its job's time, so a resumed or repeated run still reports the
    work its data cost), ``simulated_min`` [min], the traffic they simulated, and ``recordings``, how many
    entries there are."""
    out = {}
    for sc in names:
        secs = mins = 0.0
        n = 0
        for manifest in sorted((Path(cache) / sc).glob("*.json")):
            try:
                meta = json.loads(manifest.read_text(encoding="utf-8"))
                secs += float(meta.get("seconds") or 0.0)
                mins += float(meta["inputs"]["source"]["duration"]) / 60.0
                n += 1
            except (OSError, ValueError, KeyError, TypeError, AttributeError):
                continue
        out[sc] = {"extraction_s": round(secs, 1), "simulated_min": round(mins, 2), "recordings": n}
    return out


def _progress(total: int, desc: str, enabled: bool):
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="rec", disable=not enabled, leave=True)


def run_jobs(jobs: Sequence[Job], cache: RecordingCache, compute: Callable[[Any], Samples], *,
             n_jobs: int = 1, progress: bool = True, desc: str = "extract",
             executor: Executor | None = None, on_done: Callable[[int], Any] | None = None) -> list[Samples]:
    """Results of every job, in order: cached ones are loaded, the rest computed and stored.

    ``compute(job) -> Samples`` (or ``(Samples, dict)``: the dict is kept in the manifest)
    must be a module-level function unless everything runs inline. The jobs run on
    ``executor`` (default: the local pool of ``n_jobs`` processes, see
    :mod:`experiments.executors`); each worker stores its job's entry itself. A failing
    job raises :class:`CacheError` naming it; jobs that finished before are kept.
    ``on_done(index)`` is called for each job (its index in ``jobs``) once its entry is on
    disk: first for the cached ones, in order, then as they finish.
    """
    executor = executor or make_executor("local", workers=n_jobs)
    cache.sweep_temporaries()  # what a killed run left half-written
    keys = [j.inputs() for j in jobs]  # once: inputs must not drift during the run
    todo_idx = [i for i, (j, k) in enumerate(zip(jobs, keys)) if not cache.is_done(j, k)]
    todo = [(jobs[i], keys[i]) for i in todo_idx]
    bar = _progress(len(jobs), desc, progress)
    bar.update(len(jobs) - len(todo))
    if on_done is not None:
        for i in sorted(set(range(len(jobs))) - set(todo_idx)):
            on_done(i)
    try:
        for k, _ in executor.map_unordered(functools.partial(_run_one, compute, str(cache.root)), todo):
            bar.update(1)
            if on_done is not None:
                on_done(todo_idx[k])
    except TaskError as e:
        _reraise(e.error, todo[e.index][0])
    finally:
        bar.close()
    out = []
    for j, k in zip(jobs, keys):
        s = cache.load(j.scenario, j.recording, k)
        if s is None:
            where = cache.paths(j.scenario, j.recording)[0]
            raise CacheError(f"{j.scenario}/{j.recording}: finished but the cache entry {where} cannot be read"
                             + (" (with Ray on several machines the output folder must be on a filesystem "
                                "every node shares, at the same path)" if executor.kind == "ray" else ""))
        out.append(s)
    return out


def _reraise(e: BaseException, job: Job) -> None:
    """Raise a job's error again, naming its scenario and recording."""
    _reraise_named(e, f"{job.scenario}/{job.recording}")


def _reraise_named(e: BaseException, name: str) -> None:
    """Raise a job's error again, prefixed with ``name``: a CacheError as it is, a user error
    (ValueError, FileNotFoundError: CLI exit code 2) with its own type, anything else as CacheError."""
    if isinstance(e, CacheError):
        raise e
    msg = f"{name}: {e}"
    if isinstance(e, (ValueError, FileNotFoundError)):  # user errors keep their type (CLI exit code 2)
        try:
            new = type(e)(msg)
        except Exception:
            new = None
        if new is not None:
            raise new from e
    raise CacheError(f"{name}: {type(e).__name__}: {e}") from e
