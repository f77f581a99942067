"""``ogrit-sim experiment stress``: how goal recognition degrades under synthetic occlusion.

Models are trained ONCE on the unperturbed training / validation recordings of one scenario
(:func:`experiments.evaluation.training.fit_models`, the ``within`` protocol); then, for every occluder
kind of :mod:`experiments.stress.occluders` and every level from none to heavy, the test recordings are
simulated with the perturbed scenario, extracted with the perturbed detector and scored by the
same models. The x-axis is measured, not nominal: per level, the share of hidden targets
(hidden (ego, target) pairs / all candidate pairs, from the extractor's stats) and the share of
queries with each indicator true (for at least one of the query's goals).

Writes ``OUT/stress.json`` (the format of DESIGN.md)::

    {"kinds": {KIND: [{"level": L, "occlusion": {"target_hidden": share, "vehicle_in_front_missing":
      share, ..., "pairs": n, "queries": n}, "models": {MODEL: {"true_goal_prob", "sem", "accuracy",
      "n", "cross_entropy", "cross_entropy_sem"}}}, ...]}}   (levels increasing)

and ``OUT/stress.png|svg`` (a panel per kind: true-goal probability against the hidden-target
share, one line per model, standard-error bands). Extraction results are cached per (recording,
perturbation) in ``OUT/cache`` (the perturbation is part of the cache key), so a rerun or an
extended sweep computes only what is new. Level 0 of every kind is the same unperturbed run.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Sequence

from experiments.config import model_names
from experiments.registry import register_experiment
from experiments.stress.figure import draw_stress_figure, save_stress_figure, stress_table  # noqa: F401  (re-exported)

if TYPE_CHECKING:  # pragma: no cover  (annotations only: the heavy imports stay inside the functions)
    import numpy as np

    from experiments.data import RecordingCache
    from experiments.data import Traffic
    from experiments.data import ExtractionConfig
    from experiments.stress.occluders import Perturbation
    from experiments.data import SimulatedSource
    from recognizer.samples import Samples

# light top-level imports (the experiment registry imports this module to build the CLI); the
# heavy ones (numpy, shapely, SUMO, the extraction) are inside the functions
KINDS = ("parked", "boxes", "buildings", "range", "dropout", "traffic")  # == experiments.stress.occluders.KINDS
INDICATORS = ("vehicle_in_front_missing", "oncoming_vehicle_missing", "exit_number_missing", "target_1s_occluded")


def default_models() -> tuple[str, ...]:
    """The experiments' default models (:func:`experiments.runners.common.default_models`) but those that need
    query contexts (IGP2): the sweep evaluates on the extracted rows only."""
    from experiments.config import default_models as all_defaults
    from recognizer.models import model_class

    return tuple(m for m in all_defaults() if not model_class(m).needs_context)


def check_models(models: Sequence[str]) -> tuple[str, ...]:
    """``models`` if the sweep can evaluate them all (OccluderError naming those that need query contexts)."""
    from experiments.stress.occluders import OccluderError
    from recognizer.models import model_class

    need = [m for m in models if model_class(m).needs_context]
    if need:
        raise OccluderError(f"experiment stress evaluates on the extracted rows and builds no query contexts: "
                            f"{', '.join(need)} cannot run here (use experiment within)")
    return tuple(models)


# --------------------------------------------------------------------------- jobs

def _occluders_digest() -> str:
    return hashlib.sha256(Path(__file__).with_name("occluders.py").read_bytes()).hexdigest()[:12]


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
    """Compute one job (module level: runs in spawned pool processes); (samples, {"stats": ...})."""
    from experiments.data import DatasetExtractor
    from experiments.data import simulated_frames
    from recognizer.map import RoadMap
    from recognizer.scenario import load_scenario

    base = load_scenario(job.scenario)
    road_map = RoadMap.from_scenario(base)
    sc = job.perturbation.apply(base, road_map)
    det = job.perturbation.detector(sc, job.perturbation.radius(job.config.occlusion_radius))
    ex = DatasetExtractor(sc, road_map=road_map, config=job.config, detector=det)
    samples = ex.extract(simulated_frames(job.source, sc), job.rid)
    return samples, {"stats": ex.stats.to_dict(), "perturbation": job.perturbation.to_dict()}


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


def model_scores(samples: Samples, probs: np.ndarray, model: str) -> dict[str, Any]:
    """true_goal_prob, sem, accuracy, n, cross_entropy, cross_entropy_sem of one model at one level."""
    import numpy as np

    from experiments.evaluation import query_metrics

    if not len(samples):
        return {"true_goal_prob": None, "sem": None, "accuracy": None, "n": 0, "cross_entropy": None,
                "cross_entropy_sem": None}
    q = query_metrics(samples, probs, model=model)
    n = len(q)

    def mean_sem(v):
        return float(v.mean()), (float(v.std(ddof=1) / np.sqrt(n)) if n > 1 else None)

    p, p_sem = mean_sem(q.true_goal_prob)
    ce, ce_sem = mean_sem(q.cross_entropy)
    return {"true_goal_prob": p, "sem": p_sem, "accuracy": float(q.accuracy.mean()), "n": n,
            "cross_entropy": ce, "cross_entropy_sem": ce_sem}


def _stats(cache: RecordingCache, job: StressJob) -> dict:
    manifest = cache.paths(job.scenario, job.recording)[1]
    return json.loads(manifest.read_text(encoding="utf-8"))["stats"]


# --------------------------------------------------------------------------- the run

def train_models(out: Path, scenario, traffic: Traffic, config: ExtractionConfig, models: Sequence[str], *,
                 n_jobs: int, limit: int | None, progress: bool, log: Callable[[str], Any]):
    """Models fitted on the unperturbed train / valid recordings (the within experiment's data path)."""
    from experiments.data import build, jobs_for, part_samples
    from experiments.evaluation import fit_models

    jobs = jobs_for([scenario], traffic, out, config, parts=("train", "valid"), limit=limit)
    log(f"extracting {sum(len(v) for v in jobs.values())} unperturbed train/valid recordings of {scenario.name}")
    data = build(jobs, out, n_jobs=n_jobs, progress=progress)
    fitted, _ = fit_models(models, part_samples(data, "train"), part_samples(data, "valid"), log=log)
    return fitted


def run_stress(out: str | Path, *, scenario: str = "bendplatz", kinds: Sequence[str] = KINDS, levels: int = 3,
               models: Sequence[str] | None = None, seed: int = 0, duration: float = 300.0, warmup: float = 20.0,
               jobs: int = 2, max_recordings: int | None = None, max_egos: int | None = None,
               progress: bool = True, log: Callable[[str], Any] = print) -> dict[str, Any]:
    """Run the sweep (see the module docstring); returns the ``stress.json`` document."""
    import numpy as np

    from experiments.data import RecordingCache, run_jobs
    from experiments.data import Traffic
    from experiments.data import ExtractionConfig
    from experiments.stress.occluders import OccluderError
    from recognizer.atomic import write_json
    from recognizer.samples import Samples
    from recognizer.scenario import load_scenario

    t0 = time.perf_counter()
    out = Path(out)
    sc = load_scenario(scenario)
    unknown = [k for k in kinds if k not in KINDS]
    if unknown:
        raise OccluderError(f"unknown occluder kind(s) {', '.join(unknown)} (known: {', '.join(KINDS)})")
    models = check_models(models) if models else default_models()
    traffic = Traffic(duration=duration, warmup=warmup, seed=seed)
    config = ExtractionConfig(max_egos_per_step=max_egos, seed=seed)
    fitted = train_models(out, sc, traffic, config, models, n_jobs=jobs, limit=max_recordings,
                          progress=progress, log=log)
    by_level = stress_jobs(sc, traffic, config, kinds, levels, seed=seed, limit=max_recordings)
    flat = list({j.recording: j for lst in by_level.values() for j in lst}.values())
    log(f"stress: {len(flat)} perturbed test extractions ({len(kinds)} kinds x {levels} levels)")
    cache = RecordingCache(out / "cache")
    results = dict(zip([j.recording for j in flat],
                       run_jobs(flat, cache, run_stress_job, n_jobs=jobs, progress=progress, desc="stress")))
    doc: dict[str, Any] = {"kinds": {}}
    for (kind, lv), lst in by_level.items():
        samples = Samples.concat(results[j.recording] for j in lst)
        entry = {"level": lv, "occlusion": occlusion_shares(samples, [_stats(cache, j) for j in lst]),
                 "models": {m: model_scores(samples, np.asarray(fitted[m].predict_proba(samples)) if len(samples)
                                            else np.zeros(0), m) for m in models}}
        doc["kinds"].setdefault(kind, []).append(entry)
    write_json(out / "stress.json", doc)
    save_stress_figure(doc, out / "stress")
    log(f"stress: {time.perf_counter() - t0:.0f} s; results in {out / 'stress.json'}")
    return doc


# --------------------------------------------------------------------------- CLI

def _kinds(text: str) -> tuple[str, ...]:
    names = tuple(k.strip() for k in text.split(",") if k.strip())
    bad = [k for k in names if k not in KINDS]
    if bad or not names:
        raise argparse.ArgumentTypeError(f"unknown occluder kind(s) {', '.join(bad) or '(none)'}; "
                                         f"known: {', '.join(KINDS)}")
    return names


def _levels(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 2:
        raise argparse.ArgumentTypeError(f"expected at least 2 levels (none and heavy), got {text!r}")
    return n


def _positive(kind):
    def parse(text: str):
        try:
            v = kind(text)
        except ValueError:
            v = 0
        if not v > 0:
            raise argparse.ArgumentTypeError(f"expected a positive {kind.__name__}, got {text!r}")
        return v
    return parse


def add_arguments(parser: argparse.ArgumentParser, *, common: bool = True) -> None:
    """The stress flags; ``common=False`` adds only those the ``experiment`` parser lacks."""
    parser.add_argument("--scenario", default="bendplatz", help="scenario of the sweep (default bendplatz)")
    parser.add_argument("--kinds", type=_kinds, default=KINDS,
                        help=f"comma-separated occluder kinds (default all: {','.join(KINDS)})")
    parser.add_argument("--levels", type=_levels, default=3, help="levels per kind from none to heavy (default 3)")
    if not common:
        return
    parser.add_argument("--out", type=Path, required=True, help="output folder (stress.json, figure, cache)")
    parser.add_argument("--jobs", type=_positive(int), default=2, help="parallel processes (default 2)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the simulations and the occluders")
    parser.add_argument("--duration", type=_positive(float), default=300.0, help="[s] per simulated recording")
    parser.add_argument("--warmup", type=float, default=20.0, help="[s] simulated before recording starts")
    parser.add_argument("--max-recordings", type=_positive(int), default=None,
                        help="at most N recordings per split part (default the whole split)")
    parser.add_argument("--max-egos", type=_positive(int), default=None, help="at most N random egos per sample time")
    parser.add_argument("--models", default=None, help="comma-separated models (default: ogrit,ogrit_oracle,grit, "
                                                       "lstm when torch imports, igp2 when registered)")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")


@register_experiment("stress", help="goal recognition under synthetic occluders",
                     flags=("out", "jobs", "seed", "quiet", "duration", "warmup", "max_recordings", "max_egos",
                            "models"),
                     defaults={"models": None}, arguments=lambda p: add_arguments(p, common=False))
def run(args) -> dict[str, Any]:
    """Run from parsed arguments (``add_arguments`` or the ``experiment`` parser); the summary dict
    (``table``: the console table, ``footer``, ``document``: the stress.json document)."""
    models = model_names(args.models) if args.models else None
    doc = run_stress(args.out, scenario=args.scenario, kinds=args.kinds, levels=args.levels, models=models,
                     seed=args.seed, duration=args.duration, warmup=args.warmup, jobs=args.jobs,
                     max_recordings=args.max_recordings, max_egos=args.max_egos, progress=not args.quiet)
    return {"table": stress_table(doc), "footer": f"results in {Path(args.out) / 'stress.json'}", "document": doc}
