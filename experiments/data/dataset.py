"""Datasets of experiments: which recordings, from which traffic, extracted and cached.

:class:`Traffic` says where the recordings come from:

* ``simulated``: one SUMO episode per recording id of the scenario's split, seeded by
  :func:`experiments.data.sources.simulation_seed` (scenario, recording id, ``seed``);
* ``recorded``: inD / rounD / openDD files in ``recordings`` (the user's data
  folder). Without a folder, the project's default recorded traffic is used: the same
  simulated episodes written as dataset files into ``OUT/recordings/SCENARIO/`` (made
  once, by :func:`generate_recordings`) and read back through the readers.

:func:`build` extracts every recording on an executor (:mod:`experiments.executors`:
the local spawn process pool or Ray) with the resumable cache ``OUT/cache`` and
returns the samples per (scenario, split part).
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

from experiments.data.cache import RecordingCache, code_version, file_digest, run_jobs
from experiments.executors import Executor, TaskError, make_executor
from experiments.data.extract import DatasetExtractor, ExtractionConfig
from experiments.data.sources import RecordedSource, SimulatedSource, SourceError, find_recording, simulation_seed
from recognizer.samples import Samples

PARTS = ("train", "valid", "test")


@dataclass(frozen=True)
class Traffic:
    """Where recordings come from (see the module docstring).

    ``duration`` [s] and ``warmup`` [s] are per simulated recording; ``rate`` [veh/h]
    overrides the scenario's insertion rate.
    """

    kind: str = "simulated"
    recordings: str | None = None
    duration: float = 300.0
    warmup: float = 20.0
    seed: int = 0
    rate: float | None = None
    replay: bool = False  # recorded traffic driven through SUMO (see RecordedSource)

    def __post_init__(self):
        if self.kind not in ("simulated", "recorded"):
            raise SourceError(f"unknown traffic {self.kind!r} (simulated, recorded)")
        if self.replay and self.kind != "recorded":
            raise SourceError("replay needs recorded traffic")

    def simulated(self, scenario: str, recording: str) -> SimulatedSource:
        return SimulatedSource(scenario, recording, simulation_seed(scenario, recording, self.seed),
                               self.duration, self.warmup, self.rate)


@dataclass(frozen=True)
class ExtractionJob:
    """Extract one recording: the unit of caching and of parallel work."""

    scenario: str
    recording: str
    source: SimulatedSource | RecordedSource
    config: ExtractionConfig = field(default_factory=ExtractionConfig)

    def inputs(self) -> dict[str, Any]:
        return job_inputs(self.scenario, self.source, self.config)


def job_inputs(scenario: str, source: SimulatedSource | RecordedSource,
               config: ExtractionConfig) -> dict[str, Any]:
    """What an extraction's cache entry depends on: scenario and network files, source, config, code."""
    from recognizer.scenario import load_scenario

    sc = load_scenario(scenario)
    out = {"scenario_file": cached_digest(sc.source), "network": cached_digest(str(sc.network_path)),
           "source": source.key(), "config": config.to_dict(), "code": code_version()}
    if sc.overlays:  # only then: the keys of runs without an overlay stay what they were
        out["overlays"] = [cached_digest(p) for p in sc.overlays]
    return out


def cached_digest(path: str) -> str:
    """The file's content digest, computed again only when its mtime or size changes."""
    p = Path(path)
    st = p.stat()
    return _digest_cached(str(p.resolve()), st.st_mtime_ns, st.st_size)


@functools.lru_cache(maxsize=64)
def _digest_cached(path: str, mtime_ns: int, size: int) -> str:
    return file_digest(path)


def run_extraction(job: ExtractionJob) -> tuple[Samples, dict[str, Any]]:
    """Compute one job (module level: runs in spawned pool processes); (samples, {"stats": ...})."""
    from recognizer.scenario import load_scenario

    ex = DatasetExtractor(load_scenario(job.scenario), config=job.config)
    samples = ex.extract(job.source.frames(), job.recording)
    return samples, {"stats": ex.stats.to_dict()}


def recording_ids(scenario, parts: Sequence[str] = PARTS, limit: int | None = None) -> dict[str, tuple[str, ...]]:
    """Recording ids of each split part (at most ``limit`` per part, in file order)."""
    return {p: scenario.split.of(p)[:limit] if limit else scenario.split.of(p) for p in parts}


def jobs_for(scenarios: Sequence, traffic: Traffic, out: Path, config: ExtractionConfig, *,
             parts: Sequence[str] = PARTS, limit: int | None = None) -> dict[tuple[str, str], list[ExtractionJob]]:
    """Extraction jobs per (scenario name, part); recorded traffic must exist on disk."""
    jobs: dict[tuple[str, str], list[ExtractionJob]] = {}
    for sc in scenarios:
        for part, rids in recording_ids(sc, parts, limit).items():
            lst = []
            for rid in rids:
                if traffic.kind == "simulated":
                    src: SimulatedSource | RecordedSource = traffic.simulated(sc.name, rid)
                else:
                    folder = Path(traffic.recordings) if traffic.recordings else default_recordings_dir(out)
                    found = find_recording(folder, sc, rid)
                    if found is None:
                        raise SourceError(f"{sc.name}: recording {rid} ({part}) not found under {folder} "
                                          f"(expected {folder}/{sc.name}/{rid.zfill(2)}_tracks.csv or the "
                                          f"openDD trajectories_{sc.name}_v3.sqlite)")
                    src = dataclasses.replace(found, replay=traffic.replay)
                lst.append(ExtractionJob(sc.name, rid, src, config))
            jobs[(sc.name, part)] = lst
    return jobs


def build(jobs: dict[tuple[str, str], list[ExtractionJob]], out: Path, *, n_jobs: int = 1,
          progress: bool = True, executor: Executor | None = None) -> dict[tuple[str, str], Samples]:
    """Samples per (scenario, part), extracting what is not cached under ``out/cache``
    on ``executor`` (default: the local pool of ``n_jobs`` processes)."""
    flat = [j for lst in jobs.values() for j in lst]
    results = run_jobs(flat, RecordingCache(Path(out) / "cache"), run_extraction, n_jobs=n_jobs,
                       progress=progress, desc="extract", executor=executor)
    by_job = dict(zip([(j.scenario, j.recording) for j in flat], results))
    return {key: Samples.concat(by_job[(j.scenario, j.recording)] for j in lst) for key, lst in jobs.items()}


def part_samples(data: dict[tuple[str, str], Samples], part: str, scenarios: Sequence[str] | None = None) -> Samples:
    """Concatenation of one part over scenarios (all when None)."""
    return Samples.concat(s for (name, p), s in sorted(data.items()) if p == part
                          and (scenarios is None or name in scenarios))


# --------------------------------------------------------------------------- recorded traffic

def default_recordings_dir(out: Path) -> Path:
    return Path(out) / "recordings"


def _write_simulated_recordings(task: tuple[str, Sequence[SimulatedSource], str]) -> list[str]:
    """Simulate and write the recordings of one task (scenario, sources, folder); sequential
    (openDD files hold every take). Each file is written atomically when it is done."""
    scenario, sources, folder = task
    from ogrit_sim.recordings import Recording, write_recording
    from recognizer.scenario import load_scenario

    sc = load_scenario(scenario)
    written = []
    for src in sources:
        rec = Recording.from_frames(src.frames(), sc, src.recording)
        write_recording(rec, Path(folder), scenario=sc)
        written.append(src.recording)
    return written


def generate_recordings(scenarios: Sequence, traffic: Traffic, out: Path, *, n_jobs: int = 1,
                        limit: int | None = None, progress: bool = True,
                        executor: Executor | None = None) -> Path:
    """Write the default recorded traffic (simulated episodes as dataset files) where missing.

    Returns the recordings folder. inD/rounD recordings are independent files, so they are
    made in parallel on ``executor`` (default: the local pool of ``n_jobs`` processes); the
    takes of one openDD scenario share one file and are made in order.
    """
    from tqdm import tqdm

    folder = default_recordings_dir(out)
    tasks: list[tuple[str, list[SimulatedSource], str]] = []
    for sc in scenarios:
        missing = [rid for rids in recording_ids(sc, PARTS, limit).values() for rid in rids
                   if find_recording(folder, sc, rid) is None]
        if not missing:
            continue
        srcs = [traffic.simulated(sc.name, rid) for rid in missing]
        dest = str(folder / sc.name)
        if sc.dataset == "opendd":
            tasks.append((sc.name, srcs, dest))
        else:
            tasks += [(sc.name, [s], dest) for s in srcs]
    if not tasks:
        return folder
    bar = tqdm(total=sum(len(t[1]) for t in tasks), desc="simulate recordings", unit="rec", disable=not progress)
    executor = executor or make_executor("local", workers=n_jobs)
    try:
        for _, written in executor.map_unordered(_write_simulated_recordings, tasks):
            bar.update(len(written))
    except TaskError as e:
        raise e.error  # the task's own exception (it names the scenario's files)
    finally:
        bar.close()
    return folder
