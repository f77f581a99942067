"""The experiment runners: ``within``, ``cross-dataset``, ``speed`` and ``verify``.

Each takes a :class:`RunConfig`, writes its result files under ``cfg.out`` and returns
a summary dict (and the console table in ``summary["table"]``).

* ``within``: train on the training recordings of heckstrasse, bendplatz, frankenburg
  and neuweiler, select hyper-parameters on the validation recordings, evaluate on the
  test recordings; OGRIT (one set of trees), OGRIT-Oracle, GRIT (per scenario), the LSTM
  and IGP2. A rerun reuses the models trained on the same samples
  (:mod:`experiments.evaluation.model_cache`).
  Writes ``SCENARIO/metrics.json``, ``true_goal_prob.png/.svg``, ``report.md``,
  ``selection.json`` and ``models/NAME.json``.
* ``cross-dataset``: train on rdb1..rdb7, evaluate on neuweiler; OGRIT on
  ``angle_to_goal`` only, as in the paper.
* ``speed``: inference time per target vehicle (:mod:`experiments.runners.speed`).
* ``verify``: the paper's three propositions on the ``within`` OGRIT model (a vacuous
  result is reported as such, never as a reproduction).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

from recognizer.atomic import write_json
from experiments.config import CROSS_TEST, CROSS_TRAIN, WITHIN_SCENARIOS, RunConfig, command_line, default_models
from experiments.data import build, generate_recordings, jobs_for, part_samples
from experiments.executors import make_executor
from experiments.evaluation import save_figure
from experiments.evaluation import check_cross_findings, check_findings, findings_markdown, overall_text, write_report
from experiments.evaluation import evaluate_models, fit_or_reuse
from experiments.provenance import provenance
from recognizer.samples import Samples

def contexts_for_test(cfg: "RunConfig", names: Sequence[str], models: dict):
    """The query contexts of the test recordings of ``names``, when a model needs them (IGP2), else None:
    the same deterministic extraction run again (:mod:`experiments.data.contexts`)."""
    if not any(getattr(m, "needs_context", False) for m in models.values()):
        return None
    from experiments.data import context_for_jobs
    from recognizer.scenario import load_scenario

    jobs = jobs_for([load_scenario(n) for n in names], cfg.traffic, cfg.out, cfg.extraction, parts=("test",),
                    limit=cfg.max_recordings)
    flat = [j for v in jobs.values() for j in v]
    cfg.log(f"query contexts of {len(flat)} test recording(s) for {', '.join(n for n, m in models.items() if getattr(m, 'needs_context', False))} ...")
    return context_for_jobs(flat, progress=cfg.progress)


def load_data(cfg: RunConfig, names: Sequence[str], parts: Sequence[str] = ("train", "valid", "test"), *,
              extra_jobs: dict | None = None) -> dict[tuple[str, str], Samples]:
    """Samples per (scenario, part), simulating / reading / extracting what is not cached.

    ``extra_jobs``: more extraction jobs by key (e.g. the learning curve's longer training recordings of
    each seed), extracted in the same pass (one executor, one queue) and returned under their keys."""
    from recognizer.scenario import load_scenario

    from recognizer.occlusion import warm_kernels

    scs = [load_scenario(n) for n in names]
    ex = make_executor(cfg.executor, workers=cfg.n_jobs, ray_address=cfg.ray_address)  # a bad address: now
    warm_kernels(announce=cfg.log if cfg.progress else None)  # compiled here once, before the workers load them
    if cfg.traffic.kind == "recorded" and not cfg.traffic.recordings:
        cfg.log(f"recorded traffic: using the project's recordings in {cfg.out / 'recordings'} "
                "(simulated episodes written as dataset files; made where missing)")
        generate_recordings(scs, cfg.traffic, cfg.out, n_jobs=cfg.n_jobs, limit=cfg.max_recordings,
                            progress=cfg.progress, executor=ex)
    jobs = jobs_for(scs, cfg.traffic, cfg.out, cfg.extraction, parts=parts, limit=cfg.max_recordings)
    jobs = {**(extra_jobs or {}), **jobs}  # the extra ones first: the learning curve's are the long ones
    n = sum(len(v) for v in jobs.values())
    where = (f"{cfg.n_jobs} jobs" if cfg.executor == "local" else
             f"Ray cluster {cfg.ray_address}" if cfg.ray_address else f"local Ray instance, {cfg.n_jobs} CPUs")
    cfg.log(f"extracting {n} recordings of {', '.join(names)} ({cfg.traffic.kind} traffic, {where}, "
            f"cache {cfg.out / 'cache'})")
    return build(jobs, cfg.out, n_jobs=cfg.n_jobs, progress=cfg.progress, executor=ex)


def dataset_table(data: dict[tuple[str, str], Samples]) -> str:
    """Markdown table: queries and rows per scenario and split part."""
    lines = ["| scenario | part | queries | rows | share of queries whose true goal was generated |",
             "|---|---|---|---|---|"]
    for (sc, part), s in sorted(data.items()):
        nq = len(np.unique(s["sample_id"])) if len(s) else 0
        if len(s):
            ids, inv = np.unique(s["sample_id"], return_inverse=True)
            found = np.bincount(inv, weights=s["label"].astype(float), minlength=len(ids)) > 0
            share = f"{found.mean():.3f}"
        else:
            share = "-"
        lines.append(f"| {sc} | {part} | {nq} | {len(s)} | {share} |")
    return "\n".join(lines)


def expectations(docs: Sequence[dict]) -> list[str]:
    """The paper's qualitative findings checked one by one on ``docs`` (one PASS/FAIL line each, see
    :mod:`experiments.evaluation.findings`): OGRIT above GRIT; OGRIT within 0.05 of OGRIT-Oracle; OGRIT
    above IGP2 (the paper: except possibly Heckstrasse); and, over all scenarios, the LSTM highest."""
    return [c.line for c in check_findings(docs)]


def run_provenance(cfg: RunConfig) -> dict[str, Any]:
    """The ``provenance`` object of the run's result files (its command, base seed, version, commit)."""
    return provenance(cfg.traffic.seed, cfg.command or command_line())


def write_results(cfg: RunConfig, title: str, docs: list[dict], *, selections: dict | None = None,
                  sections: Sequence[tuple[str, str]] = (), notes: Sequence[str] = (),
                  figure_stem: str = "true_goal_prob") -> str:
    """metrics.json per scenario, the figure, selection.json and report.md; returns the console table."""
    out = cfg.out
    prov = run_provenance(cfg)
    for d in docs:
        write_json(out / d["scenario"] / "metrics.json", {**d, "provenance": prov})
    plotted = [d for d in docs if d.get("models")]
    figure = None
    if plotted:
        save_figure(plotted, out / figure_stem, title=None)
        figure = f"{figure_stem}.png"
    if selections is not None:
        write_json(out / "selection.json", {k: v.to_dict() for k, v in selections.items()})
        sel_text = "\n".join(f"- {k}: `{v.params}` ({v.note})" for k, v in selections.items())
        sections = [("Hyper-parameters", sel_text), *sections]
    write_report(out / "report.md", title, docs, command=prov["command"], seeds=cfg.seeds,
                 figure=figure, notes=notes, sections=sections, provenance=prov)
    return overall_text(docs)


def _traffic_notes(cfg: RunConfig) -> list[str]:
    t, e = cfg.traffic, cfg.extraction
    notes = [f"traffic: {t.kind}" + (f" from {t.recordings}" if t.recordings else
                                     f", {t.duration:g} s per recording after {t.warmup:g} s warm-up")
             + (f", insertion rate {t.rate:g} veh/h" if t.rate and not t.recordings else "")]
    if cfg.max_recordings:
        notes.append(f"at most {cfg.max_recordings} recording(s) per split part (the full split is the default)")
    notes.append("every vehicle is the ego (the paper's protocol)" if e.max_egos_per_step is None else
                 f"egos subsampled: at most {e.max_egos_per_step} random egos per sample time (seed {e.seed})")
    if cfg.max_context_queries is not None and "igp2" in cfg.models:
        notes.append(f"IGP2 is evaluated on a seeded subset of at most {cfg.max_context_queries} test queries per "
                     f"scenario (seed {cfg.traffic.seed}; its metrics say which), the other models on all of them")
    notes.append("cross-entropy is -ln p(true goal), not divided by the number of goals (the authors divide)")
    return notes


class PhaseClock:
    """Wall time [s] of a runner's phases: each :meth:`mark` ends the running phase and starts the named one
    (the first, ``extraction``, starts at construction)."""

    def __init__(self, first: str = "extraction") -> None:
        self._marks = [(first, time.perf_counter())]

    def mark(self, phase: str) -> None:
        self._marks.append((phase, time.perf_counter()))

    def phases(self) -> dict[str, float]:
        """Phase -> its wall time so far [s], the last one running until now."""
        ends = [t for _, t in self._marks[1:]] + [time.perf_counter()]
        return {name: round(end - t, 2) for (name, t), end in zip(self._marks, ends)}


def paired_section(docs: list[dict]) -> str:
    """The report's table of the findings as paired differences (``paired`` of each metrics document)."""
    from experiments.evaluation import paired_table

    text = paired_table(docs)
    if not text:
        return "-"
    return ("Two models on the same test queries (IGP2: on its subset); 95 % intervals that count each target "
            "vehicle once (its queries are not independent).\n\n" + text)


# --------------------------------------------------------------------------- within

def run_within(cfg: RunConfig) -> dict[str, Any]:
    """The within-dataset experiment (see the module docstring)."""
    names = tuple(cfg.scenarios)
    clock = PhaseClock()
    data = load_data(cfg, names)
    train, valid, test = (part_samples(data, p) for p in ("train", "valid", "test"))
    datasets = dataset_table(data)
    del data  # the per-recording tables, a second copy of the parts (gigabytes at the paper's scale)
    clock.mark("training")
    models, sel = fit_or_reuse(cfg.models, train, valid, folder=cfg.out / "models",
                               cache=cfg.out / "cache" / "models", log=cfg.log, progress=cfg.progress,
                               jobs=cfg.n_jobs)
    clock.mark("evaluation")
    docs = evaluate_models(models, test, names, context=contexts_for_test(cfg, names, models),
                           max_context_queries=cfg.max_context_queries, seed=cfg.traffic.seed, progress=cfg.progress)
    checks = check_findings(docs)
    table = write_results(cfg, "Goal recognition within datasets", docs, selections=sel,
                          sections=[("Dataset", datasets),
                                    ("The paper's findings, checked", findings_markdown(checks, docs)),
                                    ("The findings as paired differences", paired_section(docs))],
                          notes=_traffic_notes(cfg))
    return {"documents": docs, "selection": {k: v.to_dict() for k, v in sel.items()},
            "checks": [c.line for c in checks], "table": table, "wall_s": clock.phases()}


# --------------------------------------------------------------------------- cross-dataset

def run_cross_dataset(cfg: RunConfig) -> dict[str, Any]:
    """Train on rdb1..rdb7, evaluate on neuweiler; OGRIT uses angle_to_goal only."""
    clock = PhaseClock()
    train_data = load_data(cfg, CROSS_TRAIN, ("train", "valid"))
    test_data = load_data(cfg, (CROSS_TEST,), ("test",))
    train, valid = part_samples(train_data, "train"), part_samples(train_data, "valid")
    test = part_samples(test_data, "test")
    datasets = dataset_table({**train_data, **test_data})
    del train_data, test_data  # the per-recording tables, a second copy of the parts (gigabytes at this scale)
    names = [m for m in cfg.models if m != "grit"]  # GRIT's per-scenario trees cannot transfer
    clock.mark("training")
    models, sel = fit_or_reuse(names, train, valid, params={"ogrit": {"features": ("angle_to_goal",)}},
                               folder=cfg.out / "models", cache=cfg.out / "cache" / "models", log=cfg.log,
                               progress=cfg.progress, jobs=cfg.n_jobs)
    clock.mark("evaluation")
    docs = evaluate_models(models, test, (CROSS_TEST,), context=contexts_for_test(cfg, (CROSS_TEST,), models),
                           max_context_queries=cfg.max_context_queries, seed=cfg.traffic.seed, progress=cfg.progress)
    notes = _traffic_notes(cfg) + ["OGRIT trained on angle_to_goal only (as in the paper); OGRIT-Oracle on every "
                                   "feature; GRIT is left out: its trees are per scenario and do not transfer"]
    checks = check_cross_findings(docs)
    table = write_results(cfg, "Cross-dataset generalisation (openDD -> neuweiler)", docs, selections=sel,
                          sections=[("Dataset", datasets),
                                    ("The paper's findings, checked", findings_markdown(checks, docs)),
                                    ("The findings as paired differences", paired_section(docs))], notes=notes)
    return {"documents": docs, "selection": {k: v.to_dict() for k, v in sel.items()}, "table": table,
            "checks": [c.line for c in checks], "wall_s": clock.phases()}


# --------------------------------------------------------------------------- verify

def within_model(cfg: RunConfig, name: str = "ogrit"):
    """The trained ``within`` model ``OUT/models/NAME.json``, training it first if missing."""
    from recognizer.models import load_model

    path = cfg.out / "models" / f"{name}.json"
    if not path.exists():
        cfg.log(f"{path} not found: running the within experiment first")
        run_within(replace(cfg, models=tuple(dict.fromkeys((name, *cfg.models)))))
    return load_model(path)


def run_verify(cfg: RunConfig, *, timeout_s: float = 60.0) -> dict[str, Any]:
    """The paper's three propositions on the trained within OGRIT model; writes verify.json
    (each result with the paper's verdict and whether it reproduces it: a vacuous result never does)."""
    from experiments.evaluation import verify_text
    from recognizer.verification import PAPER_PROPOSITIONS, PAPER_VERDICTS, verify

    model = within_model(cfg, "ogrit")
    results = []
    for prop in PAPER_PROPOSITIONS:
        cfg.log(f"verifying {prop.name} ...")
        results.append(verify(model, prop, timeout_s=timeout_s))
    props = []
    for r in results:
        paper = PAPER_VERDICTS.get(r.name)
        props.append({**r.to_dict(), "paper_status": paper,
                      "reproduces": r.status == paper and r.status not in ("vacuous", "unknown")})
    doc = {"model": str(cfg.out / "models" / "ogrit.json"), "propositions": props, "provenance": run_provenance(cfg)}
    write_json(cfg.out / "verify.json", doc)
    details = "\n".join(r.summary() for r in results if r.status in ("counterexample", "vacuous", "unknown"))
    return {"document": doc, "table": verify_text(props) + ("\n\n" + details if details else "")}
