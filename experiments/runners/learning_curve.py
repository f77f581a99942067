"""``ogrit-sim experiment learning-curve``: recognition against the amount of training traffic.

For each amount of training traffic per scenario (``--minutes``, simulated minutes spread evenly over
the scenario's split training recordings: at Bendplatz, 45 minutes are 5 minutes of each of its nine
training recordings), the models of ``--models`` (the paper's five) are trained, their
hyper-parameters selected on the validation recordings, and scored on the test recordings. The
validation and test recordings are fixed (the base ``--seed``, ``--duration`` seconds each); only the
training traffic changes with the amount and the seed.

* **Nested training sets.** Each training recording is simulated once, as long as the largest amount
  needs, and an amount takes the first ``minutes * 60 / n_train`` seconds of each (every query whose
  time is at most that; a vehicle still driving at the cut keeps the true goal it reaches later), so
  the 15-minute set is part of the 45-minute one and nothing is simulated twice.
  ``--simulate-minutes M`` simulates for ``M`` minutes whatever the amounts, so that runs with
  different amounts up to ``M`` share the recordings (and the models of the amounts they share).
* **Seeds.** ``--seeds N`` repeats the curve with the training traffic of seeds ``seed, seed+1, ...``
  (the recordings' SUMO seeds, :func:`experiments.data.sources.simulation_seed`); the test queries
  stay the same. A point is the mean over seeds of the mean true-goal probability, ``sem`` its
  standard error over the test queries (root mean square over seeds), ``seed_sd`` the standard
  deviation of the per-seed means (0 for one seed), ``per_seed`` the per-seed means (seed ``seed``
  first: models are paired by seed, having trained on the same traffic), and the means over seeds of
  the accuracy and the cross-entropy [nats] (:data:`EXTRA_METRICS`).
* **Sharing.** OGRIT's trees (and the LSTM) are shared across scenarios; the set of scenarios they see is
  ``--scenarios`` at every amount. ``--per-scenario`` trains every model on each scenario alone instead
  (GRIT's trees are per scenario anyway), so that the effect of sharing is measured against a run
  without the switch.

Everything is cached under ``--out`` and resumable: the extractions (``cache/SCENARIO/RECORDING``,
training recordings named ``RECORDING-seedK``), the models (``models/MINUTESmin/seedK/[SCENARIO/]``,
reused when their samples have not changed) and each model's test scores (``cache/scores``, keyed by
the model file and the test samples: IGP2, which learns nothing, is planned once). Writes
``learning_curve.json`` (format in DESIGN.md, plus the run's settings and provenance) and
``learning_curve.png/.svg`` (score against training minutes, log x, one line per model, bands over seeds).
"""

from __future__ import annotations

import argparse
from typing import Any, Sequence

from experiments.registry import register_experiment

DEFAULT_MINUTES = (5.0, 15.0, 45.0, 135.0)
MAX_MINUTES = 1440.0  # [min] of training traffic per scenario, at most (a day)
MAX_AMOUNTS = 12
MAX_SEEDS = 20
CONTEXT_QUERIES = 500  # IGP2 on a seeded subset of at most this many test queries per scenario (as the demo)
FORMAT = "ogrit-sim/learning_curve/1"
EXTRA_METRICS = ("accuracy", "cross_entropy")
"""Beside DESIGN.md's keys, each point holds these means over seeds (:mod:`experiments.evaluation.metrics`):
the mean true-goal probability is a linear score, which a sharper posterior of the same accuracy raises,
while the cross-entropy (log loss) is a proper one, lowest for calibrated posteriors; both are needed to
tell a model that learns from one that grows more confident."""


def minutes_list(text: str) -> tuple[float, ...]:
    """``"5,15,45"`` -> ``(5.0, 15.0, 45.0)``: distinct finite amounts ``0 < M <= MAX_MINUTES``, sorted."""
    import math

    what = f"comma-separated minutes 0 < M <= {MAX_MINUTES:g}, at most {MAX_AMOUNTS}, e.g. 5,15,45,135"
    vals = []
    for part in text.split(","):
        try:
            v = float(part)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
        if not (math.isfinite(v) and 0 < v <= MAX_MINUTES):
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
        vals.append(v)
    if len(set(vals)) != len(vals) or len(vals) > MAX_AMOUNTS:
        raise argparse.ArgumentTypeError(f"expected {what} (each once), got {text!r}")
    return tuple(sorted(vals))


def seeds_int(text: str) -> int:
    """A number of seeds ``1 <= N <= MAX_SEEDS``."""
    from ogrit_sim.commands import bounded_int

    return bounded_int(1, MAX_SEEDS, f"an integer 1 <= N <= {MAX_SEEDS}")(text)


def queries_int(text: str) -> int:
    """A number of test queries ``0 <= N <= 10**7`` (0: all of them)."""
    from ogrit_sim.commands import bounded_int

    return bounded_int(0, 10 ** 7, "an integer 0 <= N <= 10000000 (0: all)")(text)


def add_arguments(parser) -> None:
    parser.add_argument("--minutes", type=minutes_list, default=DEFAULT_MINUTES, metavar="M,M,...",
                        help="training traffic per scenario [simulated minutes], spread over the split's "
                             "training recordings (default 5,15,45,135)")
    parser.add_argument("--seeds", type=seeds_int, default=3, metavar="N",
                        help="training traffic drawn with N seeds (seed, seed+1, ...); test set fixed (default 3)")
    parser.add_argument("--simulate-minutes", type=minutes_list, default=None, metavar="M",
                        help="simulate M minutes of training traffic per scenario (at least the largest "
                             "--minutes; default that): a later run with amounts up to M reuses the recordings")
    parser.add_argument("--per-scenario", action="store_true",
                        help="train every model on each scenario alone (default: OGRIT's trees and the LSTM "
                             "shared across --scenarios)")
    parser.add_argument("--context-queries", type=queries_int, default=CONTEXT_QUERIES, metavar="N",
                        help=f"IGP2 on a seeded subset of at most N test queries per scenario, 0 = all "
                             f"(default {CONTEXT_QUERIES})")


@register_experiment("learning-curve", help="true-goal probability against minutes of training traffic",
                     description="Train the models of --models on increasing amounts of simulated training traffic "
                                 "per scenario (--minutes, spread over the split's training recordings, nested), "
                                 "over --seeds draws of it, and score them on the fixed test recordings; writes "
                                 "learning_curve.json and learning_curve.png/.svg. Cached and resumable.",
                     flags=("out", "jobs", "seed", "executor", "ray_address", "quiet", "duration", "warmup", "rate",
                            "max_egos", "models", "scenarios"),
                     arguments=add_arguments)
def run(args) -> dict[str, Any]:
    from experiments.config import run_config
    from recognizer.errors import UserError

    cfg = run_config(args, max_context_queries=args.context_queries or None)
    simulate = args.simulate_minutes
    if simulate is not None and len(simulate) != 1:
        raise UserError("--simulate-minutes: give one amount")
    return run_learning_curve(cfg, minutes=args.minutes, seeds=args.seeds, per_scenario=args.per_scenario,
                              simulate_minutes=simulate[0] if simulate else None)


# --------------------------------------------------------------------------- data

def train_seed(base: int, k: int) -> int:
    """The traffic seed of the ``k``-th draw of training traffic (``base + k``)."""
    return base + k


def recording_seconds(scenario, minutes: float) -> float:
    """[s] of each of the scenario's training recordings that ``minutes`` of training traffic take."""
    return 60.0 * minutes / len(scenario.split.of("train"))


def training_jobs(cfg, scenarios: Sequence, max_minutes: float, seeds: int) -> dict[tuple[str, str], list]:
    """Extraction jobs of the training recordings per (scenario, ``"seedK"``): each recording simulated
    as long as ``max_minutes`` needs, with the seed's traffic, named ``RECORDING-seedK`` in the cache.
    Longest recordings first (they bound the run's time)."""
    from dataclasses import replace

    from experiments.data import jobs_for

    out: dict[tuple[str, str], list] = {}
    for sc in sorted(scenarios, key=lambda s: -recording_seconds(s, max_minutes)):
        for k in range(seeds):
            traffic = replace(cfg.traffic, seed=train_seed(cfg.traffic.seed, k),
                              duration=recording_seconds(sc, max_minutes))
            jobs = jobs_for([sc], traffic, cfg.out, cfg.extraction, parts=("train",))[(sc.name, "train")]
            out[(sc.name, f"seed{k}")] = [replace(j, recording=f"{j.recording}-seed{k}") for j in jobs]
    return out


def training_set(full, scenario, minutes: float):
    """The queries of ``minutes`` of training traffic: those of ``full`` (a scenario's samples of the long
    training recordings) at times up to :func:`recording_seconds` (a prefix of each recording)."""
    return full.select(full["time"] <= recording_seconds(scenario, minutes) + 1e-9)


def _n_queries(samples) -> int:
    import numpy as np

    return int(len(np.unique(samples["sample_id"]))) if len(samples) else 0


# --------------------------------------------------------------------------- scoring (cached)

def _score_key(model_file, test, cfg) -> str:
    import hashlib
    import json

    from experiments.data import code_version
    from experiments.evaluation import samples_digest

    blob = {"model": hashlib.sha256(model_file.read_bytes()).hexdigest(), "test": samples_digest(test),
            "max_context_queries": cfg.max_context_queries, "seed": cfg.traffic.seed, "code": code_version()}
    return hashlib.sha256(json.dumps(blob, sort_keys=True).encode()).hexdigest()


def scores(cfg, models: dict, folder, test, names: Sequence[str], contexts: dict) -> dict[str, dict[str, dict]]:
    """scenario -> model -> ``metrics.json`` model entry on ``test``; each model's entries are cached under
    ``OUT/cache/scores`` by its file's and the test samples' digests (a rerun, or IGP2 at another amount,
    scores nothing again). ``contexts``: the test query contexts, made on first need and kept."""
    import json

    from experiments.evaluation import evaluate_models
    from experiments.runners.common import contexts_for_test
    from recognizer.atomic import write_json

    out: dict[str, dict[str, dict]] = {sc: {} for sc in names}
    for name, model in models.items():
        path = cfg.out / "cache" / "scores" / f"{_score_key(folder / f'{name}.json', test, cfg)}.json"
        try:
            got = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            got = None
        if not isinstance(got, dict) or set(got) != set(names):
            ctx = None
            if getattr(model, "needs_context", False):
                key = tuple(names)
                if key not in contexts:
                    contexts[key] = contexts_for_test(cfg, names, {name: model})
                ctx = contexts[key]
            docs = evaluate_models({name: model}, test, names, context=ctx,
                                   max_context_queries=cfg.max_context_queries, seed=cfg.traffic.seed,
                                   progress=cfg.progress)
            got = {d["scenario"]: d["models"].get(name) for d in docs}
            write_json(path, got)
        for sc in names:
            if got.get(sc):
                out[sc][name] = got[sc]
    return out


# --------------------------------------------------------------------------- the curve

def run_learning_curve(cfg, *, minutes: Sequence[float] = DEFAULT_MINUTES, seeds: int = 3,
                       per_scenario: bool = False, simulate_minutes: float | None = None) -> dict[str, Any]:
    """The learning curve (see the module docstring); the summary dict (``document``, ``table``).
    ``simulate_minutes``: the training recordings are simulated for this many minutes per scenario
    (default: the largest amount), so that a run with fewer minutes reuses a larger run's recordings."""
    from experiments.data import part_samples
    from experiments.runners.common import load_data
    from recognizer.errors import UserError
    from recognizer.scenario import load_scenario

    import os
    import time

    t0 = time.perf_counter()
    started_empty = not (cfg.out / "cache").exists() and not (cfg.out / "models").exists()
    load_at_start = round(os.getloadavg()[0], 2) if hasattr(os, "getloadavg") else None
    if cfg.traffic.kind != "simulated":
        raise UserError("the learning curve draws its training traffic: it needs simulated traffic")
    minutes = tuple(sorted(minutes))
    longest = minutes[-1] if simulate_minutes is None else simulate_minutes
    if longest < minutes[-1]:
        raise UserError(f"--simulate-minutes {longest:g} is less than the largest --minutes {minutes[-1]:g}")
    names = tuple(cfg.scenarios)
    scs = [load_scenario(n) for n in names]
    too_long = [f"{sc.name} ({recording_seconds(sc, longest):.0f} s)" for sc in scs
                if recording_seconds(sc, longest) > 86_400.0]
    if too_long:
        raise UserError(f"{longest:g} minutes: training recordings longer than a day: {', '.join(too_long)}")
    cfg.log(f"learning curve: {', '.join(names)}; {', '.join(f'{m:g}' for m in minutes)} training minutes per "
            f"scenario, {seeds} seed(s), models {', '.join(cfg.models)}"
            + (", each scenario alone" if per_scenario else ", shared across the scenarios"))
    data = load_data(cfg, names, ("valid", "test"), extra_jobs=training_jobs(cfg, scs, longest, seeds))
    valid, test = part_samples(data, "valid"), part_samples(data, "test")
    groups = [(sc,) for sc in names] if per_scenario else [names]
    by_name = {sc.name: sc for sc in scs}
    per_seed: dict[tuple[str, str, float], list[dict]] = {}
    train_queries: dict[str, dict[float, list[int]]] = {sc: {m: [] for m in minutes} for sc in names}
    contexts: dict = {}
    points = [(m, k, group) for m in minutes for k in range(seeds) for group in groups]
    if cfg.n_jobs > 1 and len(points) > 1:
        train_points(cfg, scs, points, longest, seeds, per_scenario)
    for m, k, group in points:
        sets = {sc: training_set(data[(sc, f"seed{k}")], by_name[sc], m) for sc in names}
        if group == groups[0]:
            for sc in names:
                train_queries[sc][m].append(_n_queries(sets[sc]))
        models, folder, pick = fit_point(cfg, sets, valid, m, k, group, per_scenario)
        for sc, entries in scores(cfg, models, folder, pick(test), group, contexts).items():
            for name, e in entries.items():
                per_seed.setdefault((sc, name, m), []).append(e)
    doc = curve_document(cfg, names, minutes, seeds, per_seed, train_queries, per_scenario, scs, longest)
    from experiments.data import extraction_cost

    doc["timing"] = {"scenarios": extraction_cost(cfg.out / "cache", names), "jobs": cfg.n_jobs,
                     "training_cpu_s": training_cost(cfg.out / "cache" / "models", points, per_scenario),
                     "wall_s_this_invocation": round(time.perf_counter() - t0, 1),
                     "cpu_s_this_invocation": _cpu_seconds(), "started_empty": started_empty,
                     "load_average_at_start": load_at_start}
    from experiments.evaluation import save_learning_curve
    from recognizer.atomic import write_json

    write_json(cfg.out / "learning_curve.json", doc)
    save_learning_curve(doc, cfg.out / "learning_curve")
    return {"document": doc, "table": curve_table(doc), "checks": leaders(doc)}


def _cpu_seconds() -> float | None:
    """CPU time [s] (user + system) of this process and of its finished child processes (the extraction
    and training workers, waited for when their pools closed); None where the OS does not say."""
    try:
        import resource
    except ImportError:  # not a POSIX system
        return None
    me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return round(me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime, 1)


def fit_point(cfg, sets: dict, valid, m: float, k: int, group: tuple[str, ...], per_scenario: bool):
    """The models of one point (``m`` minutes, seed ``k``, scenario ``group``), trained on ``sets``
    (scenario -> training samples) or reused from ``OUT/models``; (models, their folder, the function
    that picks the group's rows of a samples table)."""
    from experiments.evaluation import fit_or_reuse

    folder = cfg.out / "models" / point_folder(m, k, group, per_scenario)
    pick = (lambda s: s.select(_in(s, group))) if per_scenario else (lambda s: s)
    train = _concat([sets[sc] for sc in group])
    cfg.log(f"{m:g} min, seed {k}{' (' + group[0] + ')' if per_scenario else ''}: "
            f"{_n_queries(train)} training queries")
    models, _ = fit_or_reuse(cfg.models, train, pick(valid), folder=folder,
                             cache=cfg.out / "cache" / "models" / point_folder(m, k, group, per_scenario),
                             log=cfg.log, progress=cfg.progress)
    return models, folder, pick


def point_folder(m: float, k: int, group: tuple[str, ...], per_scenario: bool) -> str:
    """A point's folder below ``OUT/models`` and ``OUT/cache/models``: ``MINUTESmin/seedK[/SCENARIO]``."""
    return f"{m:g}min/seed{k}" + (f"/{'/'.join(group)}" if per_scenario else "")


def _quiet(_message: str) -> None:
    """A worker's log (its lines would interleave with the main process's)."""


def _train_point(item) -> float:
    """Worker: train one point's models from the cached samples (:func:`train_points`); its CPU time [s]."""
    import time

    from experiments.data import build, part_samples
    from recognizer.scenario import load_scenario

    cfg, jobs, (m, k, group), per_scenario = item
    t0 = time.process_time()
    data = build(jobs, cfg.out, n_jobs=1, progress=False)  # every job is cached: this reads the samples
    sets = {sc: training_set(data[(sc, f"seed{k}")], load_scenario(sc), m) for sc in group}
    fit_point(cfg, sets, part_samples(data, "valid"), m, k, group, per_scenario)  # cfg: quiet (train_points)
    return time.process_time() - t0


def train_points(cfg, scs: Sequence, points: list, longest: float, seeds: int, per_scenario: bool) -> None:
    """Train the points' models side by side on ``cfg.n_jobs`` local processes, the largest amounts
    first, each worker reading its seed's samples from the cache; the curve's loop then reuses them
    (:func:`~experiments.evaluation.fit_or_reuse` finds every model trained on the same samples).
    Local processes whatever ``--executor`` says: the workers read ``OUT/cache`` and write
    ``OUT/models``, which only this machine holds. A point trained before costs one read of its
    samples."""
    from dataclasses import replace

    from experiments.data import jobs_for
    from experiments.executors import LocalExecutor

    valid_jobs = jobs_for(scs, cfg.traffic, cfg.out, cfg.extraction, parts=("valid",), limit=cfg.max_recordings)
    train_jobs = training_jobs(cfg, scs, longest, seeds)
    order = sorted(points, key=lambda p: -p[0])
    worker_cfg = replace(cfg, log=_quiet, progress=False)
    items = [(worker_cfg, {**{key: train_jobs[key] for key in train_jobs if key[1] == f"seed{k}" and key[0] in group},
                           **valid_jobs}, (m, k, group), per_scenario) for m, k, group in order]
    cfg.log(f"training {len(items)} points' models on {cfg.n_jobs} local processes, the largest amounts first")
    for i, cpu in LocalExecutor(cfg.n_jobs).map_unordered(_train_point, items):
        m, k, group = order[i]
        cfg.log(f"trained {m:g} min, seed {k}{' (' + group[0] + ')' if per_scenario else ''}: {cpu:.0f} s CPU")


def training_cost(cache, points: list, per_scenario: bool) -> dict[str, dict[str, float]]:
    """Per amount (``"45"``) and model: the CPU seconds its training took, summed over the seeds (and
    scenarios, ``--per-scenario``), from the model manifests under ``cache`` (``OUT/cache/models``), so a
    resumed or repeated run still reports what its models cost. An amount some of whose models were
    trained by a version that kept no time is left out."""
    from experiments.evaluation import training_cpu

    out: dict[str, dict[str, float]] = {}
    incomplete: set[str] = set()
    for m, k, group in points:
        key = f"{m:g}"
        got = training_cpu(cache / point_folder(m, k, group, per_scenario))
        if not got:
            incomplete.add(key)
        for name, secs in got.items():
            out.setdefault(key, {})[name] = round(out.get(key, {}).get(name, 0.0) + secs, 3)
    return {k: v for k, v in out.items() if k not in incomplete}


def _in(samples, group):
    import numpy as np

    return np.isin(samples["scenario"], list(group))


def _concat(parts):
    from recognizer.samples import Samples

    return Samples.concat(parts)


def point(entries: list[dict], minutes: float) -> dict[str, Any]:
    """One point of the curve from a model's per-seed ``metrics.json`` entries at one amount."""
    import numpy as np

    p = np.array([e["true_goal_prob"] for e in entries], dtype=float)
    sem = np.array([e.get("true_goal_prob_sem") or 0.0 for e in entries], dtype=float)
    out = {"train_minutes": minutes, "true_goal_prob": float(p.mean()), "sem": float(np.sqrt((sem ** 2).mean())),
           "seed_sd": float(p.std(ddof=1)) if len(p) > 1 else 0.0, "seeds": int(len(p)),
           "queries": int(entries[0]["n_samples"]), "per_seed": [float(v) for v in p]}
    for name in EXTRA_METRICS:  # the mean over seeds (entries of older score files may lack them)
        vals = [e[name] for e in entries if isinstance(e.get(name), (int, float))]
        if len(vals) == len(entries):
            out[name] = float(np.mean(vals))
    return out


def curve_document(cfg, names, minutes, seeds, per_seed, train_queries, per_scenario, scs,
                   simulated: float) -> dict[str, Any]:
    """The ``learning_curve.json`` document (DESIGN.md) plus the run's settings and provenance."""
    from experiments.runners.common import run_provenance

    curve: dict[str, dict[str, list]] = {}
    for sc in names:
        curve[sc] = {}
        for name in cfg.models:
            pts = [point(per_seed[(sc, name, m)], m) for m in minutes if per_seed.get((sc, name, m))]
            if pts:
                curve[sc][name] = pts
    t = cfg.traffic
    return {
        "format": FORMAT, "scenarios": curve,
        "training": "per-scenario" if per_scenario else "shared",
        "settings": {"minutes": list(minutes), "simulated_minutes": simulated, "seeds": seeds,
                     "train_seeds": [train_seed(t.seed, k) for k in range(seeds)],
                     "train_recordings": {sc.name: len(sc.split.of("train")) for sc in scs},
                     "test_recordings": {sc.name: len(sc.split.of("test")) for sc in scs},
                     "valid_test_duration_s": t.duration, "warmup_s": t.warmup, "rate_veh_h": t.rate,
                     "max_egos_per_step": cfg.extraction.max_egos_per_step,
                     "max_context_queries": cfg.max_context_queries},
        "train_queries": {sc: [{"train_minutes": m, "queries": q} for m, q in by_m.items()]
                          for sc, by_m in train_queries.items()},
        "provenance": run_provenance(cfg),
    }


def curve_table(doc: dict) -> str:
    """Console table: per scenario and amount, every model's mean ± seed sd."""
    from experiments.evaluation import text_table

    blocks = []
    for sc, models in doc["scenarios"].items():
        amounts = sorted({p["train_minutes"] for pts in models.values() for p in pts})
        rows = []
        for a in amounts:
            cells = []
            for pts in models.values():
                p = next((p for p in pts if p["train_minutes"] == a), None)
                cells.append("-" if p is None else f"{p['true_goal_prob']:.3f} ± {p['seed_sd']:.3f}")
            rows.append([f"{a:g}"] + cells)
        blocks.append(f"{sc} (true-goal probability, mean ± sd over seeds)\n"
                      + text_table(["train min"] + list(models), rows))
    return "\n\n".join(blocks)


def leaders(doc: dict) -> list[str]:
    """One line per amount: the model with the highest mean true-goal probability over the scenarios."""
    import numpy as np

    lines = []
    amounts = sorted({p["train_minutes"] for models in doc["scenarios"].values() for pts in models.values()
                      for p in pts})
    for a in amounts:
        mean = {}
        for models in doc["scenarios"].values():
            for name, pts in models.items():
                mean.setdefault(name, []).extend(p["true_goal_prob"] for p in pts if p["train_minutes"] == a)
        full = {n: float(np.mean(v)) for n, v in mean.items() if len(v) == len(doc["scenarios"])}
        if full:
            best = max(full, key=full.get)
            lines.append(f"{a:g} min: highest over the scenarios {best} ({full[best]:.3f}); "
                         + ", ".join(f"{n} {v:.3f}" for n, v in full.items() if n != best))
    return lines
