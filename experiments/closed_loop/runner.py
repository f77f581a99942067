"""``experiment closed-loop``: a recognizer-driven ego crossing a junction through traffic it may not see.

In :class:`ogrit_sim.env.environment.GoalRecognitionEnv` (``ego_route="minor"``: the ego comes
from a road that must yield; ``"any"`` in a scenario without such a road) each policy of :mod:`ogrit_sim.env.policies` drives many
seeded episodes per scenario and occlusion level (``none``, ``buildings``, ``full``).
Episode ``k`` uses ``reset(seed=seed + k)`` for every policy and level: the same
traffic and ego route, so the policies are compared on paired episodes. An episode
ends when the ego has cleared its junction, collided, or after
``MAX_EPISODE_SECONDS``.

Per episode: **time to clear** [s] from the ego's entry until it leaves the junction
(averaged over the episodes without a collision; one that never clears counts with its
full length, i.e. censored; ``cleared`` counts the episodes that cleared);
**collision** (the ego's box overlapped another's); **near miss** (no collision, and
the time to collision of :mod:`ogrit_sim.env.safety` fell under ``NEAR_MISS_TTC`` while
the ego moved faster than 1 m/s); **hard brake** (the ego decelerated harder than
``HARD_BRAKE``). Rates come with binomial standard errors, times with the standard
error of the mean.

Output under ``out``: ``closed_loop.json`` (atomic) in the format of DESIGN.md,
``{"scenarios": {SCENARIO: {"policies": {POLICY: {"episodes", "collisions", "near_misses",
"hard_brakes", "time_to_clear_s", "time_to_clear_sem", ...rates and sems}}, "occlusion":
{LEVEL: {"policies": {...}}}}}, "settings": {...}}`` (``policies`` pools the levels),
``closed_loop.png`` (safety against efficiency, one point per policy), and one small
JSON per finished episode under ``out/episodes`` (a rerun only runs the missing ones).

Models for ``recognizer:MODEL`` policies: ``MODEL`` is a model JSON file, or the name
of ``MODEL.json`` in ``models_dir``. When no such file exists and MODEL is ``ogrit``,
a quick OGRIT is trained on ``QUICK_TRAIN_SECONDS`` of the scenario's simulated
traffic (seeded, extraction of :mod:`experiments.data.extract`) and saved as
``out/models/ogrit_quick_SCENARIO.json`` (reused by reruns); another missing model
is an error.

    python -m ogrit_sim.cli experiment closed-loop --out runs/cl     # when registered
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from experiments.registry import register_experiment
from recognizer.atomic import atomic_path, write_json
from recognizer.models import load_model  # the one place models are loaded

DEFAULT_POLICIES = ("cautious", "naive", "recognizer:ogrit@0.2", "recognizer:ogrit@0.4", "recognizer:ogrit@0.6",
                    "oracle")
DEFAULT_LEVELS = ("none", "buildings", "full")
DEFAULT_EPISODES = 20  # per scenario, level and policy
MAX_EPISODE_SECONDS = 40.0  # [s]
WARMUP = 30.0  # [s] of traffic before the ego enters
NEAR_MISS_TTC = 1.5  # [s]
HARD_BRAKE = -4.0  # [m/s^2]
MOVING = 1.0  # [m/s] the ego's speed above which a short time to collision is a near miss
QUICK_TRAIN_SECONDS = 300.0  # [s] of simulated traffic for the quick OGRIT
QUICK_TRAIN_SEED = 10_000  # added to the run's seed: training traffic differs from every episode's


class ClosedLoopError(ValueError):
    """Bad settings of the closed-loop experiment (unknown policy, model not found, ...)."""


# --------------------------------------------------------------------------- models
def quick_model_path(out: Path, scenario: str) -> Path:
    return Path(out) / "models" / f"ogrit_quick_{scenario}.json"


def train_quick_model(scenario: str, path: Path, seed: int = 0) -> Path:
    """Fit OGRIT on ``QUICK_TRAIN_SECONDS`` of simulated traffic of ``scenario`` and save it to ``path``."""
    from experiments.data import ExtractionConfig, extract_samples
    from experiments.data import SimulatedSource
    from recognizer.models import make_model

    src = SimulatedSource(scenario, "quick", QUICK_TRAIN_SEED + seed, duration=QUICK_TRAIN_SECONDS, warmup=20.0)
    samples = extract_samples(scenario, src.frames(), recording="quick",
                              config=ExtractionConfig(max_egos_per_step=5, seed=seed))
    path.parent.mkdir(parents=True, exist_ok=True)
    make_model("ogrit").fit(samples).save(path)
    return path


def model_file(name: str, scenario: str, out: Path, models_dir: Path | None, seed: int = 0) -> Path:
    """The model file for ``recognizer:NAME`` (see the module docstring), training the quick one if needed."""
    for cand in ([Path(name)] if name.endswith(".json") else []) + \
            ([Path(models_dir) / f"{name}.json"] if models_dir is not None else []):
        if cand.is_file():
            return cand
    if name == "ogrit":
        path = quick_model_path(out, scenario)
        return path if path.is_file() else train_quick_model(scenario, path, seed)
    where = f" or {Path(models_dir) / (name + '.json')}" if models_dir is not None else ""
    raise ClosedLoopError(f"recognizer model {name!r}: no file {name}{where}")


# --------------------------------------------------------------------------- episodes
def run_episode(env, policy, seed: int) -> dict[str, Any]:
    """One episode of ``policy`` in ``env`` (a GoalRecognitionEnv) from ``reset(seed=seed)``."""
    obs, info = env.reset(seed=seed)
    min_ttc, min_acc, crashed, n = math.inf, math.inf, False, 0
    terminated = truncated = False
    while not (terminated or truncated or info["cleared"]):
        scene = env.scene(privileged=policy.privileged)
        obs, _, terminated, truncated, info = env.step(policy.act(scene))
        n += 1
        crashed |= bool(info["crashed"])
        min_acc = min(min_acc, info["ego_acceleration"])
        if scene.ego_speed > MOVING:
            min_ttc = min(min_ttc, info["ttc"])
    cleared = env.cleared_after
    return {"policy": policy.name, "seed": int(seed), "occlusion": env.occlusion, "scenario": env.scenario.name,
            "route": list(env.route.edges), "decisions": n, "cleared": cleared is not None,
            "time_to_clear_s": float(cleared if cleared is not None else env.time_since_start),
            "collision": crashed, "min_ttc_s": None if math.isinf(min_ttc) else float(min_ttc),
            "near_miss": (not crashed) and min_ttc < NEAR_MISS_TTC,
            "min_acceleration": float(min_acc), "hard_brake": min_acc < HARD_BRAKE}


def episode_path(out: Path, scenario: str, level: str, policy: str, seed: int) -> Path:
    slug = policy.replace(":", "_").replace("@", "_at_").replace("/", "_")
    return Path(out) / "episodes" / scenario / level / slug / f"{seed}.json"


def episode_key(model_path: str | None) -> dict[str, Any]:
    """What an episode's result depends on besides scenario, level, policy and seed (stored with it)."""
    import hashlib

    digest = hashlib.sha256(Path(model_path).read_bytes()).hexdigest()[:16] if model_path else None
    return {"format": 1, "warmup": WARMUP, "max_episode_seconds": MAX_EPISODE_SECONDS, "model_sha256": digest}


def _is_done(path: Path, key: dict[str, Any]) -> bool:
    try:
        return json.loads(path.read_text()).get("key") == key
    except (OSError, ValueError):  # missing or torn: run it again
        return False


def ego_route_for(scenario) -> str:
    """``"minor"`` when some demand route of ``scenario`` has to yield at its junction, else ``"any"``."""
    from ogrit_sim.env import GoalRecognitionEnv

    try:
        GoalRecognitionEnv(scenario, ego_route="minor")  # reads the map and routes, starts no SUMO
    except ValueError as e:
        if "route for the ego" not in str(e):
            raise
        return "any"
    return "minor"


def _run_group(task: tuple) -> int:
    """Run the missing (or stale) episodes of one (scenario, level, policy); returns how many ran."""
    from ogrit_sim.env import GoalRecognitionEnv
    from ogrit_sim.env import parse_policy

    out, scenario, level, spec, seeds, model_path, ego_route = task
    policy = parse_policy(spec)
    key = episode_key(model_path)
    todo = [s for s in seeds if not _is_done(episode_path(out, scenario, level, spec, s), key)]
    if not todo:
        return 0
    model = load_model(model_path) if model_path else None
    env = GoalRecognitionEnv(scenario, occlusion=level, ego_route=ego_route, warmup=WARMUP,
                             max_episode_seconds=MAX_EPISODE_SECONDS, model=model, recognize="junction")
    try:
        for s in todo:
            rec = {**run_episode(env, policy, s), "key": key}
            path = episode_path(out, scenario, level, spec, s)
            path.parent.mkdir(parents=True, exist_ok=True)
            write_json(path, rec)
    finally:
        env.close()
    return len(todo)


def _run_tasks(tasks: list[tuple], jobs: int) -> None:
    if jobs <= 1 or len(tasks) <= 1:
        for t in tasks:
            _run_group(t)
        return
    ctx = multiprocessing.get_context("spawn")  # one SUMO (libsumo) per process
    with ctx.Pool(min(jobs, len(tasks))) as pool:
        list(pool.imap_unordered(_run_group, tasks))


# --------------------------------------------------------------------------- metrics
def _rate(flags: np.ndarray) -> tuple[float, float]:
    n = len(flags)
    p = float(flags.mean()) if n else float("nan")
    return p, float(math.sqrt(p * (1 - p) / n)) if n else float("nan")


def summarize(records: Sequence[dict]) -> dict[str, Any]:
    """The metrics of one policy over ``records`` (episodes)."""
    t = np.array([r["time_to_clear_s"] for r in records if not r["collision"]], float)
    col, near, hard = (np.array([bool(r[k]) for r in records]) for k in ("collision", "near_miss", "hard_brake"))
    out: dict[str, Any] = {"episodes": len(records), "collisions": int(col.sum()), "near_misses": int(near.sum()),
                           "hard_brakes": int(hard.sum()), "time_to_clear_s": float(t.mean()) if len(t) else None,
                           "time_to_clear_sem": float(t.std(ddof=1) / math.sqrt(len(t))) if len(t) > 1 else None,
                           "cleared": int(sum(r["cleared"] for r in records))}
    for name, flags in (("collision", col), ("near_miss", near), ("hard_brake", hard),
                        ("unsafe", col | near)):
        out[f"{name}_rate"], out[f"{name}_sem"] = _rate(flags)
    return out


def collect(out: Path, scenarios, levels, policies, seeds) -> dict[str, Any]:
    """``closed_loop.json``'s ``scenarios`` part from the episode files."""
    doc: dict[str, Any] = {}
    for sc in scenarios:
        by_level = {lv: {p: [json.loads(episode_path(out, sc, lv, p, s).read_text()) for s in seeds]
                         for p in policies} for lv in levels}
        doc[sc] = {"policies": {p: summarize([r for lv in levels for r in by_level[lv][p]]) for p in policies},
                   "occlusion": {lv: {"policies": {p: summarize(by_level[lv][p]) for p in policies}} for lv in levels}}
    return doc


def save_figure(doc: dict[str, Any], path: Path) -> Path:
    """Safety (collision + near-miss rate) against efficiency (mean time to clear), one point per policy."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scenarios = list(doc["scenarios"])
    fig, axes = plt.subplots(1, len(scenarios), figsize=(5.5 * len(scenarios), 4.5), squeeze=False)
    for ax, sc in zip(axes[0], scenarios):
        for k, (name, m) in enumerate(doc["scenarios"][sc]["policies"].items()):
            ax.errorbar(m["time_to_clear_s"], m["unsafe_rate"], xerr=m["time_to_clear_sem"] or 0,
                        yerr=m["unsafe_sem"], fmt="o", color=f"C{k}", capsize=3, label=name)
        ax.set_xlabel("time to clear the junction [s]")
        ax.set_ylabel("collision + near-miss rate")
        ax.set_title(f"{sc} (all occlusion levels)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    try:
        with atomic_path(path) as tmp:
            fig.savefig(str(tmp), format="png", dpi=120)
    finally:
        plt.close(fig)
    return path


# --------------------------------------------------------------------------- entry points
def run_closed_loop(out, *, scenarios: Sequence[str] = ("bendplatz",), episodes: int = DEFAULT_EPISODES,
                    seed: int = 0, policies: Sequence[str] = DEFAULT_POLICIES, models_dir=None, jobs: int = 1,
                    levels: Sequence[str] = DEFAULT_LEVELS, log=print) -> dict[str, Any]:
    """Run (or resume) the experiment; writes and returns the ``closed_loop.json`` document."""
    from ogrit_sim.env import OCCLUSION_LEVELS
    from ogrit_sim.env import PolicyError, parse_policy

    out = Path(out)
    if episodes < 1:
        raise ClosedLoopError(f"episodes must be >= 1, got {episodes}")
    bad = [lv for lv in levels if lv not in OCCLUSION_LEVELS]
    if bad:
        raise ClosedLoopError(f"unknown occlusion level(s) {bad} ({', '.join(OCCLUSION_LEVELS)})")
    try:
        parsed = [parse_policy(p) for p in policies]
    except PolicyError as e:
        raise ClosedLoopError(str(e)) from None
    policies = [p.name for p in parsed]
    from recognizer.scenario import load_scenario

    routes = {}
    for sc in scenarios:  # unknown names fail here, in one line, not inside a worker
        routes[sc] = ego_route_for(load_scenario(sc))
        if routes[sc] != "minor":
            log(f"{sc}: no entry has to yield at its junction: the ego takes any of the demand's routes")
    out.mkdir(parents=True, exist_ok=True)
    seeds = [seed + k for k in range(episodes)]
    tasks = []
    for sc in scenarios:
        models = {p.model: str(model_file(p.model, sc, out, models_dir, seed)) for p in parsed if p.model}
        for lv in levels:
            for p in parsed:
                for chunk in np.array_split(np.array(seeds), max(1, min(jobs, len(seeds)))):
                    if len(chunk):
                        tasks.append((out, sc, lv, p.name, [int(s) for s in chunk], models.get(p.model),
                                      routes[sc]))
    log(f"closed loop: {len(scenarios)} scenario(s) x {len(levels)} occlusion levels x {len(policies)} policies "
        f"x {episodes} episodes, {jobs} job(s); output in {out}")
    _run_tasks(tasks, jobs)
    doc = {"scenarios": collect(out, scenarios, levels, policies, seeds),
           "settings": {"episodes": episodes, "seed": seed, "levels": list(levels), "policies": policies,
                        "max_episode_seconds": MAX_EPISODE_SECONDS, "warmup": WARMUP,
                        "near_miss_ttc_s": NEAR_MISS_TTC, "hard_brake_mps2": HARD_BRAKE}}
    write_json(out / "closed_loop.json", doc)
    save_figure(doc, out / "closed_loop.png")
    return doc


def add_arguments(parser: argparse.ArgumentParser, *, standalone: bool = False) -> None:
    """The experiment's own command-line arguments (``standalone``: also --out, --scenarios, --seed,
    --jobs, which the registry's shared flags give ``ogrit-sim experiment closed-loop``)."""
    from ogrit_sim.commands import positive_int

    if standalone:
        parser.add_argument("--out", type=Path, required=True, metavar="DIR", help="output folder")
        parser.add_argument("--scenarios", default="bendplatz", metavar="A,B", help="scenarios (default bendplatz)")
        parser.add_argument("--seed", type=int, default=0, metavar="N", help="seed of the first episode")
        parser.add_argument("--jobs", type=int, default=1, metavar="N", help="worker processes")
    parser.add_argument("--episodes", type=positive_int, default=DEFAULT_EPISODES, metavar="N",
                        help=f"episodes per scenario, occlusion level and policy (default {DEFAULT_EPISODES})")
    parser.add_argument("--policies", default=",".join(DEFAULT_POLICIES), metavar="P,Q",
                        help="cautious, naive, oracle, recognizer:MODEL[@THRESHOLD] (comma-separated; default "
                             f"{','.join(DEFAULT_POLICIES)})")
    parser.add_argument("--levels", default=",".join(DEFAULT_LEVELS), metavar="L,M",
                        help=f"occlusion levels (default {','.join(DEFAULT_LEVELS)})")
    parser.add_argument("--models-dir", type=Path, default=None, metavar="DIR",
                        help="folder of MODEL.json files for recognizer:MODEL (default: train a quick OGRIT)")


def _table(doc: dict[str, Any]) -> str:
    lines = []
    for sc, d in doc["scenarios"].items():
        for name, m in d["policies"].items():
            lines.append(f"{sc:12s} {name:24s} n={m['episodes']:4d} collisions={m['collisions']:3d} "
                         f"near misses={m['near_misses']:3d} hard brakes={m['hard_brakes']:3d} "
                         f"time to clear={m['time_to_clear_s']:.2f} +- {m['time_to_clear_sem'] or 0:.2f} s")
    return "\n".join(lines)


@register_experiment("closed-loop", help="a recognizer-driven ego at the junction: safety against efficiency",
                     flags=("out", "jobs", "seed", "quiet", "scenarios"), defaults={"scenarios": "bendplatz"})
def run(args: argparse.Namespace) -> dict[str, Any]:
    """Run from parsed arguments; returns the summary (``table``) and the document (``document``)."""
    split = lambda s: [x for x in (s if isinstance(s, str) else ",".join(s)).split(",") if x]  # noqa: E731
    doc = run_closed_loop(args.out, scenarios=split(args.scenarios or "bendplatz"), episodes=args.episodes,
                          seed=args.seed, policies=split(args.policies), models_dir=args.models_dir,
                          jobs=args.jobs, levels=split(args.levels))
    return {"table": _table(doc), "document": doc,
            "footer": f"results in {args.out}/closed_loop.json and closed_loop.png"}


if __name__ == "__main__":  # python -m experiments.closed_loop.runner --out DIR (until the experiments registry has it)
    _parser = argparse.ArgumentParser(prog="python -m experiments.closed_loop.runner", description=__doc__.splitlines()[0])
    add_arguments(_parser, standalone=True)
    from recognizer.scenario import ScenarioError

    try:
        print(run(_parser.parse_args())["table"])
    except (ClosedLoopError, ScenarioError, FileNotFoundError) as _e:
        _parser.exit(2, f"closed-loop: error: {_e}\n")
