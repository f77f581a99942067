"""``ogrit-sim experiment stress``: what occlusion does to goal recognition, on a fixed query set.

Models are trained ONCE on the unperturbed training / validation recordings of one scenario
(the ``within`` protocol's search), while the test recordings are extracted, and kept in ``OUT/models``
(:func:`experiments.evaluation.fit_or_reuse`: a rerun with the same samples and code reuses them). For every occluder
kind of :mod:`experiments.stress.occluders` and every level from none to heavy, each test
recording is simulated with the perturbed scenario and extracted with the perturbed detector:
one independent job per (recording, perturbation) (:class:`StressJob`), mapped over the
project's executor (:mod:`experiments.executors`: the local process pool or Ray) and cached per
job in ``OUT/cache`` (the perturbation is part of the cache key), so a rerun or an extended sweep
computes only what is new and gives the same file. Level 0 of every kind is the one unperturbed run.

Each level is scored on the **fixed query set** (the unperturbed run's queries; a target hidden
at the level gets the uniform posterior and is not recognised) and on the **remaining** queries
(the old protocol), see :mod:`experiments.stress.scoring`; the **decisions** (does
P(conflicting goals) > 0.4 say the true conflict with the ego's route?) are in
:mod:`experiments.stress.decisions`. The x-axis is measured, not nominal: the share of hidden
targets (hidden (ego, target) pairs / all candidate pairs, from the extractor's stats).

Writes ``OUT/stress.json`` (the format of DESIGN.md, with additions)::

    {"scenario": ..., "threshold": 0.4, "kinds": {KIND: [{"level": L,
      "occlusion": {"target_hidden": share, "vehicle_in_front_missing": share, ...,
                    "fixed_hidden": share, "seen_differs": share, "pairs": n, "queries": n},
      "matching": {"matched": n, "unperturbed_only": n, "perturbed_only": n},      (traffic only)
      "uniform_decisions": {"conflict_auroc", ...},    (the uniform posterior's: the model-free reference)
      "models": {MODEL: {"fixed": {"true_goal_prob", "sem", "accuracy", "recognised_share", "n"},
                         "remaining": {"true_goal_prob", "sem", "accuracy", "n"},
                         "conflict_auroc", "false_go_rate", "false_yield_rate", "conflict_auroc_ambiguous",
                         "decisions", "ambiguous", "conflicts",
                         "indicator_effect": {"diff", "se", "n"}, "vs_ogrit": {"diff", "se", "n"},
                         "vs_ogrit_visible": {...}, "vs_ogrit_seen_differs": {...},
                         "hidden_information": {"diff", "se", "n"}   (grit_unaware only)}}}, ...]},
     "provenance": {"command", "seed", "version", "commit", "machine"}}  (levels increasing)

(floats rounded to 6 decimals) and ``OUT/stress.png|svg`` (:mod:`experiments.stress.figure`).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Sequence

from experiments.registry import register_experiment
from experiments.stress.figure import save_stress_figure, stress_checks, stress_table  # noqa: F401  (re-exported)

if TYPE_CHECKING:  # pragma: no cover  (annotations only: the heavy imports stay inside the functions)
    from experiments.data import ExtractionConfig, RecordingCache, SimulatedSource, Traffic
    from experiments.stress.occluders import Perturbation
    from recognizer.samples import Samples

# light top-level imports (the experiment registry imports this module to build the CLI); the
# heavy ones (numpy, shapely, SUMO, the extraction) are inside the functions
KINDS = ("parked", "boxes", "buildings", "range", "dropout", "traffic")  # == experiments.stress.occluders.ALL_KINDS
INDICATORS = ("vehicle_in_front_missing", "oncoming_vehicle_missing", "exit_number_missing", "target_1s_occluded")
STRESS_MODELS = ("ogrit", "ogrit_oracle", "grit", "grit_unaware")
"""The sweep's default models. ``lstm`` runs when asked (``--models ...,lstm``): training it takes
about 8 CPU minutes on Neuweiler's 46 000 training queries, most of the default run's 10-minute
budget; IGP2 needs query contexts the sweep does not build."""
DEFAULT_LEVELS = 4
MAX_LEVELS = 12  # levels per kind
MAX_DURATION = 3600.0  # [s] per simulated recording
MAX_WARMUP = 600.0  # [s]
MAX_JOBS = 256  # parallel processes


def default_models() -> tuple[str, ...]:
    """:data:`STRESS_MODELS`."""
    return STRESS_MODELS


def check_models(models: Sequence[str]) -> tuple[str, ...]:
    """``models`` if the sweep can evaluate them all (OccluderError naming those that need query contexts)."""
    from experiments.stress.occluders import OccluderError
    from recognizer.models import model_class

    need = [m for m in models if model_class(m).needs_context]
    if need:
        raise OccluderError(f"experiment stress evaluates on the extracted rows and builds no query contexts: "
                            f"{', '.join(need)} cannot run here (use experiment within)")
    return tuple(models)


def check_bounds(*, levels: int, duration: float, warmup: float, jobs: int) -> None:
    """OccluderError (one line, exit code 2) for a flag out of its bounds, before anything runs."""
    from experiments.stress.occluders import OccluderError

    for name, v in (("levels", levels), ("jobs", jobs)):
        if isinstance(v, bool) or not isinstance(v, int):
            raise OccluderError(f"--{name} must be an integer, got {v!r}")
    for name, v, ok, bounds in (("levels", levels, 2 <= levels <= MAX_LEVELS, f"from 2 to {MAX_LEVELS}"),
                                ("duration", duration, 0 < duration <= MAX_DURATION, f"in (0, {MAX_DURATION:g}] s"),
                                ("warmup", warmup, 0 <= warmup <= MAX_WARMUP, f"in [0, {MAX_WARMUP:g}] s"),
                                ("jobs", jobs, 1 <= jobs <= MAX_JOBS, f"from 1 to {MAX_JOBS}")):
        if not ok:
            raise OccluderError(f"--{name} must be {bounds}, got {v:g}")


# --------------------------------------------------------------------------- jobs

def _occluders_digest() -> str:
    h = hashlib.sha256()
    for name in ("occluders.py", "decisions.py"):  # what the job computes beyond the extraction
        h.update(Path(__file__).with_name(name).read_bytes())
    return h.hexdigest()[:12]


@dataclass(frozen=True)
class StressJob:
    """Simulate and extract one test recording under one perturbation (unit of caching and work)."""

    scenario: str
    rid: str  # the recording id (the samples' ``recording``)
    source: SimulatedSource
    perturbation: Perturbation
    config: ExtractionConfig

    @property
    def recording(self) -> str:
        """The cache entry's name: ``RID.TAG``."""
        return f"{self.rid}.{self.perturbation.tag}"

    def inputs(self) -> dict[str, Any]:
        from experiments.data import job_inputs

        return {**job_inputs(self.scenario, self.source, self.config),
                "perturbation": self.perturbation.to_dict(), "occluders": _occluders_digest()}


def run_stress_job(job: StressJob) -> tuple[Samples, dict[str, Any]]:
    """Compute one job (module level: runs in spawned pool processes or Ray workers);
    (samples, {"stats", "perturbation", "decisions": one flag per row})."""
    from experiments.data import DatasetExtractor, simulated_frames
    from experiments.stress.decisions import ConflictFlags
    from recognizer.map import RoadMap
    from recognizer.scenario import load_scenario

    base = load_scenario(job.scenario)
    road_map = RoadMap.from_scenario(base)
    sc = job.perturbation.apply(base, road_map)
    det = job.perturbation.detector(sc, job.perturbation.radius(job.config.occlusion_radius))
    ex = DatasetExtractor(sc, road_map=road_map, config=job.config, detector=det)
    frames = list(simulated_frames(job.source, sc))
    flags = ConflictFlags.from_frames(road_map, frames)
    samples = ex.extract(frames, job.rid, on_sample=flags)
    decisions = flags.array()
    if len(decisions) != len(samples):  # the hook sees the kept queries in row order
        raise RuntimeError(f"{job.recording}: {len(decisions)} decision flags for {len(samples)} rows")
    return samples, {"stats": ex.stats.to_dict(), "perturbation": job.perturbation.to_dict(),
                     "decisions": decisions.tolist()}


def stress_jobs(scenario, traffic: Traffic, config: ExtractionConfig, kinds: Sequence[str], levels: int, *,
                seed: int = 0, limit: int | None = None) -> dict[tuple[str, float], list[StressJob]]:
    """Jobs per (kind, level) on the scenario's test recordings (level 0 of every kind: the same jobs)."""
    from experiments.data import recording_ids
    from experiments.stress.occluders import levels_for, perturbation

    rids = recording_ids(scenario, ("test",), limit)["test"]
    out = {}
    for kind in kinds:
        for lv in levels_for(kind, levels, scenario):
            p = perturbation(kind, lv, seed, scenario)
            out[(kind, lv)] = [StressJob(scenario.name, rid, traffic.simulated(scenario.name, rid), p, config)
                               for rid in rids]
    return out


# --------------------------------------------------------------------------- measures

def occlusion_shares(samples: Samples, stats: Sequence[dict]) -> dict[str, Any]:
    """Measured occlusion of one level: hidden-target share and the share of queries with each indicator."""
    import numpy as np

    hidden = sum(int(s["hidden"]) for s in stats)
    pairs = hidden + sum(int(s["queries"]) + int(s["no_goal"]) + int(s["off_map"]) for s in stats)
    out: dict[str, Any] = {"target_hidden": hidden / pairs if pairs else None}
    if len(samples):
        ids, inv = np.unique(samples["sample_id"], return_inverse=True)
        for name in INDICATORS:
            any_true = np.bincount(inv, weights=(np.asarray(samples[name], float) > 0.5), minlength=len(ids)) > 0
            out[name] = float(any_true.mean())
    else:
        out.update(dict.fromkeys(INDICATORS))
    out["pairs"], out["queries"] = pairs, int(len(np.unique(samples["sample_id"]))) if len(samples) else 0
    return out


def _manifest(cache: RecordingCache, job: StressJob) -> dict:
    return json.loads(cache.paths(job.scenario, job.recording)[1].read_text(encoding="utf-8"))


def level_run(cache: RecordingCache, jobs: Sequence[StressJob], results: dict, fitted: dict, models: Sequence[str],
              memo: dict):
    """(:class:`~experiments.stress.scoring.Run`, extractor stats) of one level's jobs; predictions
    are made once per set of recordings (``memo``: the unperturbed run is shared by every kind)."""
    import numpy as np

    from experiments.stress.scoring import TRUE_TWIN, UNAWARE, Run
    from recognizer.samples import Samples

    key = tuple(j.recording for j in jobs)
    hit = memo.get(key)
    if hit is None:
        manifests = [_manifest(cache, j) for j in jobs]
        samples = Samples.concat(results[j.recording] for j in jobs)
        flags = np.concatenate([np.asarray(m.get("decisions", []), np.int8) for m in manifests]) if jobs \
            else np.zeros(0, np.int8)
        probs = {m: np.asarray(fitted[m].predict_proba(samples), float) if len(samples) else np.zeros(0)
                 for m in models}
        if UNAWARE in fitted and samples.has_seen:  # the same trees on the true values (hidden_information)
            probs[TRUE_TWIN] = np.asarray(fitted[UNAWARE].reading_true_values().predict_proba(samples), float) \
                if len(samples) else np.zeros(0)
        hit = memo[key] = (Run(samples, flags, probs), [m["stats"] for m in manifests])
    return hit


def level_entry(kind: str, level: float, base, run, stats: Sequence[dict], models: Sequence[str]) -> dict[str, Any]:
    """One level of ``stress.json`` (see the module docstring)."""
    from experiments.stress.scoring import (ScoringError, fixed_set, match_counts, score_level, seen_differs,
                                            uniform_decisions)
    from recognizer.models import model_class

    try:
        fs = fixed_set(base, run, same_traffic=kind != "traffic")
    except ScoringError as e:
        raise ScoringError(f"{kind} level {level:g}: {e}") from None
    occ = occlusion_shares(run.samples, stats)
    occ["fixed_hidden"] = float(1.0 - fs.visible.mean()) if fs.n else None
    entry: dict[str, Any] = {"level": level, "occlusion": occ}
    if kind == "traffic":
        entry["matching"] = match_counts(fs)
    occ["seen_differs"] = float(seen_differs(fs, run.samples).sum() / max(int(fs.visible.sum()), 1))
    upper = [m for m in models if model_class(m).all_visible]
    entry["models"] = score_level(fs, base, run, models, all_visible=upper)
    entry["uniform_decisions"] = uniform_decisions(fs)
    return entry


# --------------------------------------------------------------------------- the run

class _Background:
    """``fn()`` in a daemon thread (the test extraction while the models train); :meth:`result`
    joins it and raises its error. A daemon, so that Ctrl-C in the main thread ends the run (the
    pool's workers die with this process; finished jobs are on disk)."""

    def __init__(self, fn: Callable[[], Any]):
        import threading

        self._value: Any = None
        self._error: BaseException | None = None
        self._thread = threading.Thread(target=self._run, args=(fn,), name="stress-jobs", daemon=True)
        self._thread.start()

    def _run(self, fn) -> None:
        try:
            self._value = fn()
        except BaseException as e:  # re-raised in the caller's thread
            self._error = e

    def result(self) -> Any:
        self._thread.join()
        if self._error is not None:
            raise self._error
        return self._value


class _LevelProgress:
    """Logs a line when every job of a level is done (cached or computed)."""

    def __init__(self, by_level: dict, flat: Sequence[StressJob], log: Callable[[str], Any], enabled: bool):
        self.left = {lv: {j.recording for j in lst} for lv, lst in by_level.items()}
        self.flat, self.log, self.enabled, self.done = flat, log, enabled, 0

    def __call__(self, index: int) -> None:
        rec = self.flat[index].recording
        for (kind, lv), left in self.left.items():
            if rec in left:
                left.discard(rec)
                if not left:
                    self.done += 1
                    if self.enabled:
                        self.log(f"stress: {kind} level {lv:g} extracted ({self.done}/{len(self.left)} levels)")


def run_stress(out: str | Path, *, scenario: str = "bendplatz", kinds: Sequence[str] = KINDS,
               levels: int = DEFAULT_LEVELS, models: Sequence[str] | None = None, seed: int = 0,
               duration: float = 300.0, warmup: float = 20.0, jobs: int = 2, max_recordings: int | None = None,
               max_egos: int | None = None, executor: str = "local", ray_address: str | None = None,
               progress: bool = True, command: str | None = None,
               log: Callable[[str], Any] = print) -> dict[str, Any]:
    """Run the sweep (see the module docstring); returns the ``stress.json`` document."""
    from experiments.data import ExtractionConfig, RecordingCache, Traffic, build, jobs_for, part_samples, run_jobs
    from experiments.evaluation import fit_or_reuse
    from experiments.executors import make_executor
    from experiments.provenance import provenance
    from experiments.stress.occluders import OccluderError
    from recognizer.atomic import write_json
    from recognizer.scenario import load_scenario

    t0 = time.perf_counter()
    out = Path(out)
    unknown = [k for k in kinds if k not in KINDS]
    if unknown:
        raise OccluderError(f"unknown occluder kind(s) {', '.join(unknown)} (known: {', '.join(KINDS)})")
    check_bounds(levels=levels, duration=duration, warmup=warmup, jobs=jobs)
    sc = load_scenario(scenario)
    models = check_models(models) if models else default_models()
    ex = make_executor(executor, workers=jobs, ray_address=ray_address)
    traffic = Traffic(duration=duration, warmup=warmup, seed=seed)
    config = ExtractionConfig(max_egos_per_step=max_egos, seed=seed)
    # models: trained once on the unperturbed train / valid recordings, while the test recordings are
    # extracted; kept in OUT/models and reused by a rerun (experiments.evaluation.fit_or_reuse)
    train_jobs = jobs_for([sc], traffic, out, config, parts=("train", "valid"), limit=max_recordings)
    log(f"extracting {sum(len(v) for v in train_jobs.values())} unperturbed train/valid recordings of {sc.name}")
    data = build(train_jobs, out, n_jobs=jobs, progress=progress, executor=ex)
    by_level = stress_jobs(sc, traffic, config, kinds, levels, seed=seed, limit=max_recordings)
    flat = list({j.recording: j for lst in by_level.values() for j in lst}.values())
    log(f"stress: {len(flat)} test extractions ({len(kinds)} kinds x {levels} levels, "
        f"{len(next(iter(by_level.values())))} recordings)")
    cache = RecordingCache(out / "cache")
    done = _LevelProgress(by_level, flat, log, progress)
    test = _Background(lambda: run_jobs(flat, cache, run_stress_job, n_jobs=jobs, progress=progress,
                                        desc="stress", executor=ex, on_done=done))
    fitted, _ = fit_or_reuse(models, part_samples(data, "train"), part_samples(data, "valid"),
                             folder=out / "models", cache=out / "cache" / "models", log=log)
    results = dict(zip([j.recording for j in flat], test.result()))
    memo: dict = {}
    none = [lst for (k, lv), lst in by_level.items() if lst[0].perturbation.is_none][0]
    base, _ = level_run(cache, none, results, fitted, models, memo)
    doc: dict[str, Any] = {"scenario": sc.name, "threshold": _threshold(), "kinds": {}}
    for (kind, lv), lst in by_level.items():
        run, stats = level_run(cache, lst, results, fitted, models, memo)
        doc["kinds"].setdefault(kind, []).append(level_entry(kind, lv, base, run, stats, models))
    doc = rounded(doc)
    doc["provenance"] = provenance(seed, command)
    write_json(out / "stress.json", doc)
    save_stress_figure(doc, out / "stress")
    log(f"stress: {time.perf_counter() - t0:.0f} s; results in {out / 'stress.json'}")
    return doc


def rounded(obj: Any, digits: int = 6) -> Any:
    """``obj`` with every float rounded to ``digits`` decimals (shares and probabilities: the
    file stays small and diffs stay readable)."""
    if isinstance(obj, float):
        return round(obj, digits)
    if isinstance(obj, dict):
        return {k: rounded(v, digits) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [rounded(v, digits) for v in obj]
    return obj


def _threshold() -> float:
    from experiments.stress.decisions import THRESHOLD

    return THRESHOLD


# --------------------------------------------------------------------------- CLI

def _kinds(text: str) -> tuple[str, ...]:
    names = tuple(k.strip() for k in text.split(",") if k.strip())
    bad = [k for k in names if k not in KINDS]
    if bad or not names:
        raise argparse.ArgumentTypeError(f"unknown occluder kind(s) {', '.join(bad) or '(none)'}; "
                                         f"known: {', '.join(KINDS)}")
    return tuple(dict.fromkeys(names))


def _levels(text: str) -> int:
    from ogrit_sim.commands import bounded_int

    return bounded_int(2, MAX_LEVELS, f"an integer from 2 (none and heavy) to {MAX_LEVELS}")(text)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The stress experiment's own flags (the shared ones come from the ``experiment`` parser)."""
    parser.add_argument("--scenario", default="bendplatz", help="scenario of the sweep (default bendplatz)")
    parser.add_argument("--kinds", type=_kinds, default=KINDS,
                        help=f"comma-separated occluder kinds (default all: {','.join(KINDS)})")
    parser.add_argument("--levels", type=_levels, default=DEFAULT_LEVELS,
                        help=f"levels per kind from none to heavy, 2 to {MAX_LEVELS} (default {DEFAULT_LEVELS})")


@register_experiment("stress", help="goal recognition under synthetic occluders, on a fixed query set",
                     flags=("out", "jobs", "seed", "executor", "ray_address", "quiet", "duration", "warmup",
                            "max_recordings", "max_egos", "models"),
                     defaults={"models": ",".join(STRESS_MODELS)}, arguments=add_arguments)
def run(args) -> dict[str, Any]:
    """Run from the parsed ``experiment stress`` arguments; the summary dict (``table``: the console
    tables, ``checks``: the acceptance claims, ``footer``, ``document``: the stress.json document)."""
    from experiments.config import command_line, model_names

    models = model_names(args.models) if args.models else None
    doc = run_stress(args.out, scenario=args.scenario, kinds=args.kinds, levels=args.levels, models=models,
                     seed=args.seed, duration=args.duration, warmup=args.warmup, jobs=args.jobs,
                     max_recordings=args.max_recordings, max_egos=args.max_egos, executor=args.executor,
                     ray_address=args.ray_address, progress=not args.quiet, command=command_line())
    return {"table": stress_table(doc), "checks": stress_checks(doc),
            "footer": f"results in {Path(args.out) / 'stress.json'}", "document": doc}
