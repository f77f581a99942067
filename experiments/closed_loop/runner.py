"""``experiment closed-loop``: does a recognizer make an ego safer and faster through traffic it may not see?

In :class:`ogrit_sim.env.environment.GoalRecognitionEnv`, each policy of :mod:`ogrit_sim.env.policies`
drives the ego through the closed-loop cases of each scenario (:class:`recognizer.scenario.ClosedLoopCase`,
:mod:`ogrit_sim.env.cases`: the ego's fixed route and one scripted vehicle timed to meet it, whose
goal is drawn 50/50 between a conflicting and a non-conflicting one) at each occlusion level, among
``reactive``, ``yielding`` or ``replay`` agents (:mod:`ogrit_sim.env.agents`). Episode ``k`` uses
``reset(seed=seed + k)`` for every policy and level: the same traffic, ego route and scripted
vehicle, so the policies are compared on paired episodes (:mod:`experiments.closed_loop.stats`).

Safety is measured by SUMO's own instruments (:mod:`ogrit_sim.env.safety`): an episode is *unsafe*
on a collision (SUMO's check on junctions too, the bent bodies' overlap as a cross-check), or against a vehicle
whose true path conflicts with the ego's when SUMO's SSM device on the ego measures TTC < 1.5 s,
PET < 1.0 s or DRAC > 3.4 m/s^2; collisions are classified by fault as nuPlan does. Efficiency is
the time to clear the junction [s] from the ego's entry (an episode that never clears counts with its
full length).

Every episode is one job (:mod:`experiments.closed_loop.jobs`) mapped over
:func:`experiments.executors.make_executor` (``--executor local`` or ``ray``, the same files either
way), its result one JSON file under ``OUT/episodes``: a rerun only runs the missing or stale ones.
Output: ``OUT/closed_loop.json`` (DESIGN.md's format ``ogrit-sim/closed_loop/2``: ``rows`` per
(scenario, case, level, agents, conflict, policy), ``tests`` between every two policies, ``checks``,
``provenance``) and one safety-vs-efficiency figure per case (:mod:`experiments.closed_loop.figure`).
Models of ``recognizer:MODEL`` policies: :mod:`experiments.closed_loop.models`.

    ogrit-sim experiment closed-loop --out runs/cl                      # bendplatz, the default sweep
    ogrit-sim experiment closed-loop --out runs/cl --scenarios heckstrasse --agents replay
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path
from typing import Any, Callable, Sequence

from experiments.registry import register_experiment

FORMAT = "ogrit-sim/closed_loop/2"
DEFAULT_POLICIES = ("blind", "naive", "cautious", "recognizer:ogrit@0.4", "oracle_visible", "oracle")
DEFAULT_LEVELS = ("none", "full")
DEFAULT_EPISODES = 100  # per scenario, case, level and policy
MAX_EPISODES = 100_000
DEFAULT_AGENTS = "reactive"
MAX_EPISODE_SECONDS = 40.0  # [s] of ego driving
WARMUP = 20.0  # [s] of traffic before the ego enters
SEED_LIMIT = 2 ** 31


def _split(text) -> list[str]:
    if text is None:
        return []
    items = text if isinstance(text, (list, tuple)) else str(text).split(",")
    return [x.strip() for x in items if x.strip()]


def _unique(items: Sequence[str]) -> list[str]:
    return list(dict.fromkeys(items))


# --------------------------------------------------------------------------- checking the settings

def check_settings(scenarios, cases, levels, policies, agents, episodes, seed, models_dir, recordings):
    """Every setting checked before anything runs or is written; ClosedLoopError (one line) else.
    Returns (scenario objects, {scenario: case names}, parsed policies)."""
    from experiments.closed_loop.models import ClosedLoopError, resolve
    from ogrit_sim.env import AGENTS, OCCLUSION_LEVELS, CaseError, CasePlan, PolicyError, parse_policy
    from recognizer.scenario import ScenarioError, load_scenario

    if not scenarios:
        raise ClosedLoopError("no scenario given (--scenarios A,B)")
    if not levels:
        raise ClosedLoopError(f"no occlusion level given (--levels: {', '.join(OCCLUSION_LEVELS)})")
    bad = [lv for lv in levels if lv not in OCCLUSION_LEVELS]
    if bad:
        raise ClosedLoopError(f"unknown occlusion level(s) {', '.join(map(repr, bad))} ({', '.join(OCCLUSION_LEVELS)})")
    if not policies:
        raise ClosedLoopError("no policy given (--policies: blind, naive, cautious, recognizer:MODEL@T, "
                              "oracle_visible, oracle)")
    if agents not in AGENTS:
        raise ClosedLoopError(f"unknown agents {agents!r} ({', '.join(AGENTS)})")
    if isinstance(episodes, bool) or not isinstance(episodes, int) or not 1 <= episodes <= MAX_EPISODES:
        raise ClosedLoopError(f"episodes must be an integer in [1, {MAX_EPISODES}], got {episodes!r}")
    if not 0 <= seed or seed + episodes > SEED_LIMIT:
        raise ClosedLoopError(f"seeds {seed}..{seed + episodes - 1} must lie in [0, 2**31)")
    if models_dir is not None and not Path(models_dir).is_dir():
        raise ClosedLoopError(f"--models-dir {models_dir}: not a folder (of MODEL.json files)")
    if recordings is not None and agents != "replay":
        raise ClosedLoopError("--recordings is for --agents replay")
    if recordings is not None and not Path(recordings).is_dir():
        raise ClosedLoopError(f"--recordings {recordings}: not a folder")
    try:
        parsed = [parse_policy(p) for p in policies]
    except PolicyError as e:
        raise ClosedLoopError(str(e)) from None
    scs, by_sc = [], {}
    for name in scenarios:
        try:
            sc = load_scenario(name)
        except ScenarioError as e:
            raise ClosedLoopError(str(e)) from None
        if not sc.cases:
            raise ClosedLoopError(f"scenario {sc.name!r} has no closed-loop cases (scenarios with cases: "
                                  f"bendplatz, heckstrasse, frankenburg, neuweiler)")
        names = cases or [c.name for c in sc.cases]
        try:
            for c in names:
                CasePlan(sc, c)
        except (CaseError, ScenarioError) as e:
            raise ClosedLoopError(str(e)) from None
        for p in parsed:
            if p.model:
                resolve(p.model, sc.name, models_dir)
        scs.append(sc)
        by_sc[sc.name] = list(names)
    return scs, by_sc, parsed


def _check_seconds(**seconds) -> None:
    """``warmup`` in [0, 3600] s and ``max_episode_seconds`` in (0, 600] s (the CLI's bounds), before the
    output folder is made (the environment would refuse them only inside the first episode)."""
    from experiments.closed_loop.models import ClosedLoopError

    for name, v in seconds.items():
        lo_ok = (lambda x: x >= 0) if name == "warmup" else (lambda x: x > 0)
        hi = 3600.0 if name == "warmup" else 600.0
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v) and lo_ok(v) and v <= hi):
            raise ClosedLoopError(f"{name} must be a finite number of seconds {'in [0' if name == 'warmup' else 'in (0'}"
                                  f", {hi:g}], got {v!r}")


# --------------------------------------------------------------------------- the sweep

def run_closed_loop(out, *, scenarios: Sequence[str] = ("bendplatz",), cases: Sequence[str] = (),
                    levels: Sequence[str] = DEFAULT_LEVELS, policies: Sequence[str] = DEFAULT_POLICIES,
                    agents: str = DEFAULT_AGENTS, episodes: int = DEFAULT_EPISODES, seed: int = 0,
                    models_dir=None, recordings=None, jobs: int = 1, executor: str = "local",
                    ray_address: str | None = None, warmup: float = WARMUP,
                    max_episode_seconds: float = MAX_EPISODE_SECONDS, progress: bool = False,
                    command: str | None = None, log: Callable[[str], Any] = print) -> dict[str, Any]:
    """Run (or resume) the sweep; writes and returns the ``closed_loop.json`` document."""
    from experiments.closed_loop.jobs import EpisodeJob, Settings, close_environments, file_sha, is_done
    from experiments.closed_loop.models import resolve, train_quick_models
    from experiments.closed_loop.report import document, save_document
    from experiments.executors import TaskError, make_executor

    t0 = time.perf_counter()
    levels, policies, cases = _unique(levels), _unique(policies), _unique(cases)
    _check_seconds(warmup=warmup, max_episode_seconds=max_episode_seconds)
    scs, by_sc, parsed = check_settings(list(scenarios), cases, levels, policies, agents, episodes, seed,
                                        models_dir, recordings)
    ex = make_executor(executor, workers=jobs, ray_address=ray_address)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    settings = Settings(warmup=float(warmup), max_episode_seconds=float(max_episode_seconds),
                        recordings=None if recordings is None else str(Path(recordings).resolve()))
    if agents == "replay":
        from experiments.closed_loop.replay import prepare_recordings

        settings = Settings(warmup=settings.warmup, max_episode_seconds=settings.max_episode_seconds,
                            recordings=str(prepare_recordings([s.name for s in scs], out, recordings, seed=seed,
                                                              jobs=jobs, progress=progress, log=log)))
    models: dict[tuple[str, str], Path] = {}
    for sc in scs:
        names = _unique([p.model for p in parsed if p.model])
        files = {m: resolve(m, sc.name, models_dir) for m in names}
        trained = train_quick_models([m for m, f in files.items() if f is None], sc.name, out, seed=seed,
                                     jobs=jobs, progress=progress, log=log)
        models.update({(sc.name, m): (f if f is not None else trained[m]) for m, f in files.items()})
    shas = {k: file_sha(v) for k, v in models.items()}
    all_jobs = [EpisodeJob(str(out), sc.name, case, agents, lv, p.name, seed + k, settings,
                           str(models[(sc.name, p.model)]) if p.model else None,
                           shas[(sc.name, p.model)] if p.model else None)
                for sc in scs for case in by_sc[sc.name] for lv in levels for p in parsed for k in range(episodes)]
    todo = [j for j in all_jobs if not is_done(j)]
    log(f"closed loop: {len(all_jobs)} episodes ({sum(len(c) for c in by_sc.values())} case(s) x {len(levels)} "
        f"level(s) x {len(parsed)} policies x {episodes}), {len(all_jobs) - len(todo)} already done; "
        f"{agents} agents; {ex.kind} executor, {jobs} worker(s); output in {out}")
    _run(ex, todo, progress)
    close_environments()
    doc = document(all_jobs, command=command, seed=seed)
    figures = save_document(doc, out)
    log(f"closed loop: {time.perf_counter() - t0:.0f} s; wrote {out / 'closed_loop.json'} and {len(figures)} figure(s)")
    return doc


def _run(ex, todo, progress: bool) -> None:
    from tqdm import tqdm

    from experiments.closed_loop.jobs import run_episode_job
    from experiments.executors import TaskError

    bar = tqdm(total=len(todo), desc="episodes", unit="ep", disable=not progress, leave=True)
    try:
        for _ in ex.map_unordered(run_episode_job, todo):
            bar.update(1)
    except TaskError as e:
        job = todo[e.index]
        raise type(e.error)(f"{job.scenario} case {job.case} {job.level} {job.policy} seed {job.seed}: "
                            f"{e.error}") if isinstance(e.error, ValueError) else e.error from e
    finally:
        bar.close()


# --------------------------------------------------------------------------- CLI

def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The experiment's own flags (the shared ones: ``ogrit-sim experiment closed-loop --help``)."""
    from ogrit_sim.commands import bounded_int, finite_positive_float

    episodes = bounded_int(1, MAX_EPISODES, f"an integer in [1, {MAX_EPISODES}]", "episodes")

    def seconds(text: str) -> float:
        x = finite_positive_float(text)
        if x > 600:
            raise argparse.ArgumentTypeError(f"expected at most 600 s, got {text!r}")
        return x

    parser.add_argument("--episodes", type=episodes, default=DEFAULT_EPISODES, metavar="N",
                        help=f"paired episodes per scenario, case, level and policy (default {DEFAULT_EPISODES})")
    parser.add_argument("--policies", default=",".join(DEFAULT_POLICIES), metavar="P,Q",
                        help="blind, naive, cautious, recognizer:MODEL[@T], oracle_visible, oracle "
                             f"(comma-separated; default {','.join(DEFAULT_POLICIES)})")
    parser.add_argument("--levels", default=",".join(DEFAULT_LEVELS), metavar="L,M",
                        help=f"occlusion levels: none, buildings, full (default {','.join(DEFAULT_LEVELS)})")
    parser.add_argument("--cases", default=None, metavar="A,B",
                        help="closed-loop cases of the scenario file (default: all of each scenario)")
    parser.add_argument("--agents", default=DEFAULT_AGENTS, metavar="KIND",
                        help="who drives the others: reactive (SUMO drivers that do not give way to the ego), "
                             "yielding (SUMO's drivers as they are) or replay (recorded trajectories; "
                             f"--recordings DIR, else the project's own) (default {DEFAULT_AGENTS})")
    parser.add_argument("--max-seconds", type=seconds, default=MAX_EPISODE_SECONDS, metavar="S",
                        help=f"[s] of ego driving per episode (default {MAX_EPISODE_SECONDS:g})")
    parser.add_argument("--models-dir", type=Path, default=None, metavar="DIR",
                        help="folder of MODEL.json files for recognizer:MODEL (default: a registered MODEL is "
                             "trained quickly on the scenario's simulated traffic)")


@register_experiment("closed-loop", help="policies driving an ego through occluded junctions: safety against "
                                         "efficiency, paired tests",
                     flags=("out", "jobs", "seed", "executor", "ray_address", "quiet", "scenarios", "recordings",
                            "warmup"), defaults={"scenarios": "bendplatz"})
def run(args: argparse.Namespace) -> dict[str, Any]:
    """Run from parsed arguments; returns the summary (``table``, ``checks``)."""
    from experiments.closed_loop.report import checks, table
    from experiments.config import command_line

    if args.cases is not None and not _split(args.cases):
        from experiments.closed_loop.models import ClosedLoopError

        raise ClosedLoopError("no case given (--cases A,B; leave it out for every case of each scenario)")
    doc = run_closed_loop(args.out, scenarios=_split(args.scenarios or "bendplatz"), cases=_split(args.cases),
                          levels=_split(args.levels), policies=_split(args.policies), agents=args.agents,
                          episodes=args.episodes, seed=args.seed, models_dir=args.models_dir,
                          recordings=args.recordings, jobs=args.jobs, executor=args.executor,
                          ray_address=args.ray_address, warmup=args.warmup, max_episode_seconds=args.max_seconds,
                          progress=not args.quiet, command=command_line(),
                          log=(lambda *a: None) if args.quiet else print)
    return {"table": table(doc), "checks": checks(doc), "footer": f"results in {args.out}/closed_loop.json"}
