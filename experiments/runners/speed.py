"""``experiment speed``: inference time per target vehicle of each model.

GRIT's time leaves out occlusion detection and the indicators (it reads neither), as in the
paper; IGP2's breakdown adds its own stages (goals, planning, smoothing, likelihood).

The recognizer computes only the costly indicators a model reads
(:meth:`~recognizer.models.base.GoalRecognitionModel.features_read`); tree models whose trees
skip some are also timed with every feature computed (``"all_features"``: what offline
extraction pays per query).

The online pipeline (:class:`recognizer.pipeline.Recognizer`) observes every frame of
one test recording per scenario; once per second, for up to ``SPEED_EGOS`` egos (a
seeded random subset, each kept while it lives), ``infer(ego)`` computes the posterior over goals of every
target the ego sees. The time of one call divided by its number of targets is one
measurement [ms per target]; its breakdown (goals, occlusions, features, trees)
comes from the recognizer's own timing. Written to ``speed.json``::

    {"models": {"ogrit": {"median_ms": ..., "p95_ms": ..., "mean_ms": ..., "n": ...,
                          "breakdown_ms": {"goals": ..., ...}}, ...},
     "all_features": {"ogrit": {...}, ...}, "machine": {...}, "provenance": {...}}
"""

from __future__ import annotations

import platform
import time
from typing import Any, Mapping

import numpy as np

from recognizer.atomic import write_json
from experiments.data import sample_frame_indices
from experiments.registry import register_experiment
from experiments.evaluation import text_table

SPEED_EGOS = 3  # egos per second whose inference is timed
SPEED_DURATION = 60.0  # [s] of each test recording used at most


def _stage_times(rec, result) -> dict[str, float]:
    """Breakdown [s] of the last ``infer`` call, whatever form the recognizer gives it."""
    for obj, names in ((result, ("timing", "timings")), (rec, ("last_timing", "timing", "timings"))):
        for n in names:
            t = getattr(obj, n, None)
            if isinstance(t, Mapping):
                return {str(k): float(v) for k, v in t.items()}
    return {}


def _n_targets(result) -> int:
    try:
        return len(result)
    except TypeError:
        return 0


def time_model(model, scenario, frames, *, seed: int = 0, egos: int = SPEED_EGOS,
               all_features: bool = False, clock=time.perf_counter) -> tuple[list[float], list[dict]]:
    """Per-target inference times [s] and their per-stage breakdowns [s] over ``frames``
    (``all_features``: every feature of every query computed, not only those the model reads;
    ``clock``: wall time by default, ``time.process_time`` for CPU time)."""
    from recognizer.map import RoadMap
    from recognizer.pipeline import Recognizer

    frames = list(frames)
    rec = Recognizer(model, RoadMap.from_scenario(scenario), scenario, all_features=all_features, clock=clock)
    occlusion_aware = uses_occlusion(model)
    rng = np.random.default_rng(seed)
    at = set(sample_frame_indices(np.array([f.time for f in frames]), 1.0).tolist())
    per_target, stages = [], []
    chosen: list[str] = []
    for i, f in enumerate(frames):
        rec.observe(f)
        if i not in at or len(f) < 2:  # an ego alone in the frame has no target
            continue
        cand = [str(v) for v, c in zip(f.ids, f.cls) if c in ("car", "truck_bus")]
        # keep the egos of the last second while they live (their sightings give target_1s_occluded)
        chosen = [e for e in chosen if e in cand]
        rest = [v for v in cand if v not in chosen]
        if rest and len(chosen) < egos:
            chosen += rng.choice(rest, size=min(egos - len(chosen), len(rest)), replace=False).tolist()
        for ego in chosen:
            t0 = clock()
            res = rec.infer(str(ego))
            dt = clock() - t0
            n = _n_targets(res)
            if n:
                st = _stage_times(rec, res)
                skip = 0.0 if occlusion_aware else st.get("occlusions", 0.0) + st.get("indicators", 0.0)
                st = {k: v for k, v in st.items() if occlusion_aware or k not in ("occlusions", "indicators")}
                if not occlusion_aware and "base" in st:
                    st["features"] = st["base"]  # GRIT computes the base features only
                st.update({k: v * 1e-3 for k, v in (getattr(model, "last_timing_ms", None) or {}).items()
                           if k != "total"})  # the model's own stages (IGP2: goals, planning, smoothing, ...)
                if "total" in st:
                    st["total"] -= skip
                per_target.append((dt - skip) / n)
                stages.append({k: v / n for k, v in st.items()})
    return per_target, stages


def uses_occlusion(model) -> bool:
    """Whether a model reads the indicators (or a query context): False for GRIT, whose time leaves out
    occlusion detection and the indicators, as in the paper."""
    from recognizer.schema import ALL_FEATURES, INDICATOR_FEATURES

    if getattr(model, "needs_context", False):
        return True
    feats = getattr(model, "feature_list", ALL_FEATURES)
    return any(f in INDICATOR_FEATURES for f in feats)


def _timed(model, scs, frames_of, seed: int, all_features: bool = False, clock=time.perf_counter) -> dict[str, Any]:
    times, stages = [], []
    for sc in scs:
        t, s = time_model(model, sc, frames_of[sc.name], seed=seed, all_features=all_features, clock=clock)
        times += t
        stages += s
    return summarize_times(times, stages)


def reads_some(model) -> bool:
    """Whether the online recognizer leaves some of this model's indicators uncomputed (its
    ``features_read`` skips an optional indicator for some goal type), so that its time with
    every feature computed differs; such models are timed both ways."""
    from recognizer.schema import OPTIONAL_FEATURES

    read = getattr(model, "features_read", None)
    trees = getattr(model, "trees_", None)
    if read is None or not isinstance(trees, dict) or not uses_occlusion(model):
        return False
    return any(not set(OPTIONAL_FEATURES) <= read(k) for k in trees)


def summarize_times(per_target: list[float], stages: list[dict]) -> dict[str, Any]:
    """median / p95 / mean [ms] per target and the median breakdown [ms] per stage."""
    a = np.asarray(per_target) * 1e3
    if not len(a):
        return {"median_ms": None, "p95_ms": None, "mean_ms": None, "n": 0, "breakdown_ms": {}}
    keys = sorted({k for s in stages for k in s})
    return {"median_ms": float(np.median(a)), "p95_ms": float(np.percentile(a, 95)), "mean_ms": float(a.mean()),
            "n": int(len(a)),
            "breakdown_ms": {k: float(np.median([s.get(k, 0.0) for s in stages]) * 1e3) for k in keys}}


def run_speed(cfg, *, cpu: bool = False) -> dict[str, Any]:
    """Time every model of ``cfg.models`` (trained by ``within``, trained first if missing);
    ``cpu``: CPU time of this process instead of wall time (steadier on a shared machine)."""
    from experiments.data import jobs_for
    from experiments.runners.common import run_provenance, within_model
    from recognizer.scenario import load_scenario

    models = {name: within_model(cfg, name) for name in cfg.models}
    scs = [load_scenario(n) for n in cfg.scenarios]
    jobs = jobs_for(scs, cfg.traffic, cfg.out, cfg.extraction, parts=("test",), limit=1)
    frames_of = {}
    for sc in scs:
        src = jobs[(sc.name, "test")][0].source
        frames_of[sc.name] = [f for f in src.frames() if f.time <= SPEED_DURATION]
    doc: dict[str, Any] = {"models": {}, "scenarios": list(cfg.scenarios),
                           "machine": {"python": platform.python_version(), "processor": platform.processor(),
                                       "platform": platform.platform()},
                           "protocol": f"{SPEED_EGOS} random egos per second, first {SPEED_DURATION:g} s of one "
                                       "test recording per scenario; time per target = infer() time / targets"}
    clock = time.process_time if cpu else time.perf_counter
    doc["clock"] = "cpu" if cpu else "wall"
    for name, model in models.items():
        cfg.log(f"timing {name} ...")
        doc["models"][name] = _timed(model, scs, frames_of, cfg.traffic.seed, clock=clock)
        if reads_some(model):  # what the full rows cost (offline extraction computes them all)
            doc.setdefault("all_features", {})[name] = _timed(model, scs, frames_of, cfg.traffic.seed,
                                                              all_features=True, clock=clock)
    doc["provenance"] = run_provenance(cfg)
    write_json(cfg.out / "speed.json", doc)
    def row(label: str, m: dict) -> list[str]:
        return [label, _ms(m["median_ms"]), _ms(m["p95_ms"]), str(m["n"]),
                ", ".join(f"{k} {v:.2f}" for k, v in m["breakdown_ms"].items())]

    rows = [row(n, m) for n, m in doc["models"].items()]
    rows += [row(f"{n} (all features)", m) for n, m in doc.get("all_features", {}).items()]
    return {"document": doc, "table": text_table(["model", "median ms", "p95 ms", "targets", "breakdown (median ms)"],
                                                 rows)}


@register_experiment("speed", help="inference time per target vehicle of each model (speed.json)",
                     description="Time the online recognizer per target vehicle for every model of --models "
                                 "(trained by within, trained first if missing); writes speed.json.",
                     arguments=lambda p: _arguments(p))
def run(args) -> dict[str, Any]:
    from experiments.config import run_config

    return run_speed(run_config(args), cpu=bool(getattr(args, "cpu", False)))


def _arguments(p) -> None:
    p.add_argument("--cpu", action="store_true",
                   help="CPU time of this process instead of wall time (steadier on a shared machine)")


def _ms(v) -> str:
    return "-" if v is None else f"{v:.2f}"
