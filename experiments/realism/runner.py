"""``ogrit-sim realism SCENARIO [SCENARIO ...] --out DIR [--recordings DIR] [--duration S] [--seed N]``.

For each scenario: simulates ``--duration`` seconds of its traffic from an empty network (seed
``--seed``, as ``ogrit-sim simulate`` does), computes every statistic of
:mod:`ogrit_sim.traffic.realism` from the tracks, counts SUMO's teleports and the tracks' gaps, and
holds each statistic against its human reference band. With ``--recordings DIR`` the same statistics
come from the user's own inD / rounD / openDD recordings of the place (:mod:`experiments.realism.recorded`)
and are drawn beside the simulated ones. Writes ``OUT/realism.json``::

    {"scenarios": {SCENARIO: {"source": "simulated", "duration_s": ..., "teleports": k, "track_gaps": k,
                              "stats": {NAME: {"median": ..., "p5": ..., "p95": ..., "p99": ..., "n": ...}},
                              "bands": {NAME: [low, high]}, "shares": {"hard_braking": ..., "stopped": ...}},
                   "SCENARIO:recorded": {"source": "recorded", ...}},
     "provenance": {"command": ..., "seed": ..., "version": ..., "commit": ..., "machine": {...}}}

(the recorded entry of a scenario is keyed ``SCENARIO:recorded``; with ``--overlay`` the scenario is
simulated with the overlay (``SCENARIO``) and without it (``SCENARIO:default``, source ``default``),
before and after; ``shares`` holds the shares of
samples the bands of ``hard_braking`` hold) and ``OUT/realism_SCENARIO.png``. Which quantile each
band is held against is :data:`ogrit_sim.traffic.BANDS`; ``docs/guide/traffic.md`` cites the sources.

Each scenario is one job (:class:`RealismJob`) on the project's executor (``--executor local|ray``,
``--jobs``, ``--ray-address``), cached in ``OUT/cache/realism`` (:mod:`experiments.data.results`):
a rerun or a run with more scenarios computes only what is new, and every executor writes the same
bytes.
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

# what a job computes beyond the simulation (experiments.data.cache.code_version covers that)
_REALISM_SOURCES = ("ogrit_sim/traffic", "experiments/realism/runner.py", "experiments/realism/recorded.py")

from experiments.registry import register_experiment


def add_arguments(parser) -> None:
    parser.add_argument("scenario", nargs="+", metavar="SCENARIO",
                        help="scenario names (heckstrasse, rdb1, ...) or .toml files")


class _Progress:
    """``progress(fraction)`` of one scenario's run, a line on stderr at most every ``every`` s (wall),
    only for runs that take longer than that."""

    def __init__(self, what: str, quiet: bool, every: float = 5.0) -> None:
        self.what, self.quiet, self.every = what, quiet, every
        self.start = self.last = time.perf_counter()

    def __call__(self, fraction: float) -> None:
        now = time.perf_counter()
        if self.quiet or now - self.last < self.every:
            return
        self.last = now
        eta = (now - self.start) * (1.0 - fraction) / max(fraction, 1e-9)
        print(f"  {self.what}: {100 * fraction:3.0f} %  ({now - self.start:.0f} s, about {eta:.0f} s left)",
              file=sys.stderr, flush=True)


def _entry(source: str, measured, teleports: int, duration: float) -> dict[str, Any]:
    from ogrit_sim.traffic import STAT_NAMES, bands_json

    return {"source": source, "duration_s": round(float(duration), 3), "teleports": int(teleports),
            "track_gaps": int(measured.track_gaps), "stats": measured.stats(), "bands": bands_json(STAT_NAMES),
            "shares": dict(measured.shares)}


def measure_scenario(scenario, *, duration: float, seed: int, recordings: Path | None = None,
                     max_recordings: int | None = None, quiet: bool = True):
    """``({source: realism.json entry}, {source: samples})`` of one scenario (see the module docstring)."""
    from experiments.realism.recorded import recordings as find_recordings
    from ogrit_sim.traffic import NetworkZones, combine, measure, simulate_recording

    from recognizer.scenario import load_scenario

    zones = NetworkZones.from_net(scenario.network_path)
    entries, samples = {}, {}
    runs = [("simulated", scenario)]
    if scenario.overlays:  # before and after: the scenario's own drivers beside the overlay's
        runs.append(("default", load_scenario(scenario.source, overlays=False)))
    for source, sc in runs:
        run = simulate_recording(sc, duration=duration, seed=seed, progress=_Progress(f"{sc.name} {source}", quiet))
        rec = run.recording
        sim = measure(rec.tracks, rec.frame_rate, zones.in_junction, zones.lane_offset)
        entries[source], samples[source] = _entry(source, sim, run.teleports, run.duration_s), sim.values
    if recordings is not None:
        recs = list(find_recordings(recordings, scenario, max_recordings))
        real = combine([measure(r.tracks, r.frame_rate, zones.in_junction, zones.lane_offset) for r in recs])
        entries["recorded"] = _entry("recorded", real, 0, sum(r.duration for r in recs))
        samples["recorded"] = real.values
    return entries, samples


@dataclass(frozen=True)
class RealismJob:
    """One scenario's measurement (the unit of work and caching): ``spec`` is the scenario's name or
    its ``.toml`` file (absolute), ``recordings`` the user's folder or None."""

    spec: str
    name: str
    duration: float
    seed: int
    recordings: str | None = None
    max_recordings: int | None = None

    @property
    def key(self) -> str:
        return self.name

    def inputs(self) -> dict[str, Any]:
        from experiments.data import code_version, file_digest, file_fingerprint, sources_digest
        from recognizer.scenario import load_scenario, scenario_path

        sc = load_scenario(self.spec)
        return {"scenario": self.name, "scenario_file": file_digest(scenario_path(self.spec)),
                "network": file_fingerprint(sc.network_path), "duration": float(self.duration), "seed": int(self.seed),
                "recordings": _folder_fingerprint(self.recordings), "max_recordings": self.max_recordings,
                "code": code_version(), "realism": sources_digest(_REALISM_SOURCES)}


def _folder_fingerprint(folder: str | None) -> list | None:
    """[(relative path, size [bytes], mtime [ns])] of every file below ``folder`` (None: None)."""
    if folder is None:
        return None
    root = Path(folder).resolve()
    return [[p.relative_to(root).as_posix(), p.stat().st_size, p.stat().st_mtime_ns]
            for p in sorted(root.rglob("*")) if p.is_file()]


def run_realism_job(job: RealismJob, quiet: bool = True):
    """Compute one job (module level: a pool process or a Ray worker): ``({"entries": {source:
    entry}}, {"SOURCE/STAT": samples})``."""
    from recognizer.scenario import load_scenario

    entries, samples = measure_scenario(load_scenario(job.spec), duration=job.duration, seed=job.seed,
                                        recordings=Path(job.recordings) if job.recordings else None,
                                        max_recordings=job.max_recordings, quiet=quiet)
    arrays = {f"{source}/{stat}": v for source, values in samples.items() for stat, v in values.items()}
    return {"entries": entries}, arrays


def _samples(arrays: dict) -> dict[str, dict[str, Any]]:
    """``{source: {stat: samples}}`` back from a job's arrays."""
    out: dict[str, dict[str, Any]] = {}
    for name in sorted(arrays):
        source, stat = name.split("/", 1)
        out.setdefault(source, {})[stat] = arrays[name]
    return out


def _spec(text: str, sc) -> str:
    """The scenario as a worker loads it: a ``.toml`` file by its absolute path, else the name."""
    p = Path(text)
    return str(p.resolve()) if p.suffix == ".toml" and p.exists() else sc.name


@register_experiment("realism", help="how humanly the simulated traffic drives: statistics against human bands",
                     description="Simulate each scenario's traffic, compute the kinematic statistics the features "
                                 "read (lateral acceleration in turns, jerk, braking, headways, ...) and hold each "
                                 "against its human reference band; with --recordings, the same statistics of your "
                                 "own inD/rounD/openDD recordings beside them. Writes realism.json and one figure a "
                                 "scenario.",
                     flags=("out", "jobs", "seed", "executor", "ray_address", "duration", "recordings",
                            "max_recordings", "quiet"),
                     defaults={"duration": 600.0}, command=True)
def run(args) -> dict[str, Any]:
    import functools

    from experiments.data import run_result_jobs
    from experiments.executors import make_executor
    from experiments.provenance import provenance
    from recognizer.atomic import write_json
    from recognizer.errors import UserError
    from recognizer.scenario import load_scenario
    from experiments.realism.figure import write as write_figure

    scenarios = [load_scenario(s) for s in args.scenario]  # unknown name: ScenarioError, before anything runs
    if len({s.name for s in scenarios}) != len(scenarios):
        raise UserError("realism: a scenario is named twice")
    if args.recordings is not None and not Path(args.recordings).is_dir():
        raise UserError(f"--recordings {args.recordings}: no such folder")
    out = Path(args.out)
    ex = make_executor(args.executor, workers=min(args.jobs, len(scenarios)), ray_address=args.ray_address)
    jobs = [RealismJob(_spec(text, sc), sc.name, float(args.duration), int(args.seed),
                       str(Path(args.recordings).resolve()) if args.recordings is not None else None,
                       args.max_recordings) for text, sc in zip(args.scenario, scenarios)]
    t0 = time.perf_counter()

    def done(i: int) -> None:
        if not args.quiet:
            print(f"  {jobs[i].name}: done ({time.perf_counter() - t0:.0f} s)", file=sys.stderr, flush=True)

    # quiet workers in a pool or on Ray (their progress lines would interleave); inline, as asked
    compute = functools.partial(run_realism_job, quiet=args.quiet or ex.workers > 1 or ex.kind == "ray")
    results = run_result_jobs(jobs, out / "cache" / "realism", compute, executor=ex, on_done=done)
    doc: dict[str, Any] = {"scenarios": {}}
    rows, checks = [], []
    for sc, (result, arrays) in zip(scenarios, results):
        entries = result["entries"]
        for source, entry in entries.items():
            doc["scenarios"][sc.name if source == "simulated" else f"{sc.name}:{source}"] = entry
        write_figure(out, sc.name, _samples(arrays), {k: e["stats"] for k, e in entries.items()})
        rows += _rows(sc.name, entries)
        checks += _checks(sc.name, entries["simulated"])
    doc["provenance"] = provenance(seed=args.seed)
    write_json(out / "realism.json", doc)
    return {"table": _table(rows), "checks": checks,
            "footer": f"results in {out} (realism.json, realism_SCENARIO.png)"}


def _value(entry: dict, b) -> float | None:
    if b.quantity == "share":
        return entry["shares"].get(b.stat)
    return entry["stats"].get(b.stat, {}).get(b.quantity)


def _rows(name: str, entries: dict) -> list[tuple]:
    from ogrit_sim.traffic import BANDS

    rows = [(name, "teleports / track gaps", "", f"{entries['simulated']['teleports']} / "
             f"{entries['simulated']['track_gaps']}", "", "0 / 0")]
    for b in BANDS:
        sim = _value(entries["simulated"], b)
        rec = _value(entries["recorded"], b) if "recorded" in entries else None
        rows.append((name, b.stat, b.quantity, _fmt(sim), _fmt(rec) if "recorded" in entries else "",
                     f"[{b.low:g}, {b.high:g}] {b.unit}"))
    return rows


def _checks(name: str, entry: dict) -> list[str]:
    from ogrit_sim.traffic import BANDS

    out = []
    for b in BANDS:
        v = _value(entry, b)
        ok = b.holds(v)
        word = "PASS" if ok else ("----" if ok is None else "FAIL")
        out.append(f"{word} {name} {b.stat} {b.quantity} {_fmt(v)} in [{b.low:g}, {b.high:g}] {b.unit}")
    word = "PASS" if entry["teleports"] == 0 and entry["track_gaps"] == 0 else "FAIL"
    out.append(f"{word} {name} teleports {entry['teleports']}, track gaps {entry['track_gaps']}")
    return out


def _fmt(v) -> str:
    return "-" if v is None else f"{v:.3g}"


def _table(rows: list[tuple]) -> str:
    head = ("scenario", "statistic", "quantity", "simulated", "recorded", "human band")
    widths = [max(len(str(r[i])) for r in [head, *rows]) for i in range(len(head))]
    line = lambda r: "  ".join(str(c).ljust(w) for c, w in zip(r, widths)).rstrip()  # noqa: E731
    return "\n".join([line(head), "  ".join("-" * w for w in widths), *(line(r) for r in rows)])
