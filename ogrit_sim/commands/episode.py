"""``ogrit-sim render-episode SCENARIO --policy P --seed N --out episode.gif``.

Runs one closed-loop episode of :class:`ogrit_sim.env.environment.GoalRecognitionEnv` (the ego on a
road that must yield, as in ``experiment closed-loop``) driven by policy ``P`` (see
:mod:`ogrit_sim.env.policies`) and writes a top-down animation (matplotlib's pillow writer,
one frame per decision): lanes, buildings, vehicles (ego orange, visible blue, hidden
red), the ego's occluded region shaded, and each visible target labelled with its most
likely goal and probability. The labels need a model: ``--model FILE`` (the policy's
model for ``recognizer:MODEL`` when MODEL is a file); without one no labels are drawn.

``--format html`` (or an ``--out`` ending in ``.html``) writes the episode as the interactive page of
``ogrit-sim view`` instead (:mod:`ogrit_sim.viewer`): every decision's frame, the ego's occluded
region, the recognizer's posteriors of the vehicle clicked, the ego's action and the policy's reason.
:func:`view_episode_file` is ``ogrit-sim view --episode FILE``: an episode file of
``experiment closed-loop`` run again from its seed and settings.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ogrit_sim.commands.args import finite_positive_float, seed_int


def register(sub) -> None:
    p = sub.add_parser("render-episode", help="animate one closed-loop episode as a GIF",
                       description="Run one closed-loop episode with a policy and write a top-down GIF.")
    p.add_argument("scenario", metavar="SCENARIO", help="scenario name (bendplatz, ...)")
    p.add_argument("--policy", default="cautious", metavar="P",
                   help="cautious, naive, oracle or recognizer:MODEL[@THRESHOLD] (default cautious)")
    p.add_argument("--seed", type=seed_int, default=0, metavar="N", help="seed of the episode (default 0)")
    p.add_argument("--out", type=Path, required=True, metavar="FILE", help="output GIF (or .html page)")
    p.add_argument("--format", choices=("gif", "html"), default=None,
                   help="gif (a top-down animation) or html (the interactive page of ogrit-sim view); "
                        "default: from the --out suffix, else gif")
    p.add_argument("--model", type=Path, default=None, metavar="FILE",
                   help="a model file whose posteriors label the targets (default: the policy's model file, if any)")
    p.add_argument("--occlusion", default="full", choices=("none", "buildings", "full"),
                   help="what occludes the ego's view: nothing, the buildings, or buildings and vehicles (default full)")
    p.add_argument("--max-seconds", type=finite_positive_float, default=30.0, metavar="S",
                   help="episode length limit [s] (default 30)")
    p.set_defaults(handler=_render_episode)


def _episode_env(scenario: str, policy: str, model_path: Path | None, occlusion: str, max_seconds: float):
    """(environment, policy, model file) of one render-episode episode; bad arguments raise first."""
    from ogrit_sim.env import GoalRecognitionEnv, parse_policy
    from recognizer.models import load_model

    pol = parse_policy(policy)
    if model_path is None and pol.model and pol.model.endswith(".json"):
        model_path = Path(pol.model)
    if pol.model and model_path is None:
        raise FileNotFoundError(f"policy {policy!r} needs a model: pass --model FILE")
    model = load_model(model_path) if model_path is not None else None
    env = GoalRecognitionEnv(scenario, occlusion=occlusion, ego_route="minor", max_episode_seconds=max_seconds,
                             model=model, warmup=30.0)
    return env, pol, model_path


def _episode_done(env):
    return lambda term, trunc, info: term or trunc or (info["cleared"] and env.time_since_start >
                                                        (env.cleared_after or 0) + 2.0)


def render_episode_html(scenario: str, policy: str, seed: int, out: Path, *, model_path: Path | None = None,
                        occlusion: str = "full", max_seconds: float = 30.0) -> tuple[Path, int]:
    """Write the interactive page of one episode (:mod:`ogrit_sim.viewer`); returns (path, frames)."""
    from ogrit_sim.viewer import episode_source, episode_title, record_episode, write_view

    env, pol, model_path = _episode_env(scenario, policy, model_path, occlusion, max_seconds)
    try:
        name = None if model_path is None else Path(model_path).stem
        trace = record_episode(env, pol, seed, model_name=name, done=_episode_done(env))
        src = episode_source(env, pol, seed, {"model": str(model_path) if model_path else "none"})
        write_view(out, trace, env.road_map, title=episode_title(env.scenario.name, pol.name, seed, occlusion),
                   source=src)
    finally:
        env.close()
    return Path(out), len(trace)


def render_episode(scenario: str, policy: str, seed: int, out: Path, *, model_path: Path | None = None,
                   occlusion: str = "full", max_seconds: float = 30.0) -> tuple[Path, int]:
    """Write the GIF of one episode; returns (path, number of frames)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter

    from ogrit_sim.env import background, draw_scene
    from recognizer.atomic import atomic_path

    env, pol, _ = _episode_env(scenario, policy, model_path, occlusion, max_seconds)
    fig, ax = background(env)
    base = [a for a in ax.get_children()]
    try:
        obs, info = env.reset(seed=seed)
        done, frames = False, []
        snapshot = lambda: (env._frame, env._occlusion, dict(env._posteriors))  # noqa: E731
        frames.append(snapshot())
        while not done:
            obs, _, term, trunc, info = env.step(pol.act(env.scene(privileged=pol.privileged)))
            done = term or trunc or info["cleared"] and env.time_since_start > (env.cleared_after or 0) + 2.0
            if "hidden_ids" in info:
                frames.append(snapshot())

        def draw(k: int):
            for a in ax.get_children():
                if a not in base and hasattr(a, "remove") and a is not ax.title:
                    try:
                        a.remove()
                    except (NotImplementedError, ValueError):
                        pass
            env._frame, env._occlusion, env._posteriors = frames[k]
            draw_scene(env, ax)
            return []

        anim = FuncAnimation(fig, draw, frames=len(frames), blit=False)
        out = Path(out)
        with atomic_path(out, suffix=".gif") as tmp:
            anim.save(str(tmp), writer=PillowWriter(fps=env.metadata["render_fps"]))
    finally:
        plt.close(fig)
        env.close()
    return out, len(frames)


def _render_episode(args: argparse.Namespace) -> int:
    from recognizer.errors import UserError
    from ogrit_sim.env import PolicyError

    if not args.out.parent.exists():
        raise FileNotFoundError(f"{args.out.parent}: output folder does not exist")
    fmt = args.format or ("html" if args.out.suffix.lower() in (".html", ".htm") else "gif")
    if fmt == "html" and args.out.suffix.lower() not in (".html", ".htm"):
        raise UserError(f"{args.out}: --format html writes an HTML page: give a .html file name")
    if fmt == "gif" and args.out.suffix.lower() != ".gif":
        raise UserError(f"{args.out}: --format gif writes a GIF animation: give a .gif file name")
    try:
        render = render_episode_html if fmt == "html" else render_episode
        path, n = render(args.scenario, args.policy, args.seed, args.out, model_path=args.model,
                         occlusion=args.occlusion, max_seconds=args.max_seconds)
    except PolicyError as e:
        raise UserError(str(e)) from None
    print(f"{args.scenario}: {n} frames of policy {args.policy} (seed {args.seed}); wrote {path}")
    return 0


# --------------------------------------------------------------------------- view --episode FILE

def find_episode_file(path: Path) -> Path:
    """The episode file at ``path``: the file itself, or the one episode file of a folder."""
    from ogrit_sim.viewer import ViewerError

    path = Path(path)
    if not path.exists():
        raise ViewerError(f"{path}: no such episode file or folder")
    if path.is_file():
        return path
    files = sorted(path.glob("*.json"))
    if not files:
        raise ViewerError(f"{path}: no episode file in this folder (experiment closed-loop writes one SEED.json "
                          f"per episode under OUT/episodes/)")
    if len(files) > 1:
        names = ", ".join(f.name for f in files[:5]) + (", ..." if len(files) > 5 else "")
        raise ViewerError(f"{path}: {len(files)} episode files ({names}): name one")
    return files[0]


def _read_episode(path: Path) -> dict:
    import json

    from ogrit_sim.viewer import ViewerError

    try:
        rec = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise ViewerError(f"{path}: not a readable episode file ({type(e).__name__}: {e})") from None
    missing = [k for k in ("scenario", "policy", "seed", "occlusion", "key") if not isinstance(rec, dict) or k not in rec]
    if missing:
        raise ViewerError(f"{path}: not an episode file of experiment closed-loop (no {', '.join(missing)})")
    return rec


def _run_folder(path: Path) -> Path | None:
    """OUT of OUT/episodes/.../SEED.json (None when the file is not under an ``episodes`` folder)."""
    for parent in Path(path).resolve().parents:
        if parent.name == "episodes":
            return parent.parent
    return None


def _episode_model(rec: dict, path: Path, given: Path | None) -> Path | None:
    """The model file of a ``recognizer:`` episode (``given``, else the policy's file, else the run
    folder's ``models/``), checked against the hash the episode file keeps."""
    import hashlib

    from ogrit_sim.env import parse_policy
    from ogrit_sim.viewer import ViewerError

    pol = parse_policy(rec["policy"])
    if not pol.model:
        return None
    out = _run_folder(path)
    cands = [Path(given)] if given is not None else []
    cands += [Path(pol.model)] if pol.model.endswith(".json") else []
    if out is not None:
        cands += [out / "models" / f"{pol.model}.json", out / "models" / f"{pol.model}_quick_{rec['scenario']}.json"]
    found = next((c for c in cands if c.is_file()), None)
    if found is None:
        raise ViewerError(f"{path}: the episode's model {pol.model!r} is missing (looked for "
                          f"{', '.join(str(c) for c in cands) or 'a model file'}; give it with --model FILE)")
    want = rec["key"].get("model_sha256")
    if want and hashlib.sha256(found.read_bytes()).hexdigest()[:16] != want:
        raise ViewerError(f"{found}: not the model the episode ran with (its hash differs from the episode file's)")
    return found


def _ego_route(scenario) -> str:
    """``"minor"`` when some demand route of the scenario yields at its junction, else ``"any"`` (as the
    closed-loop experiment chooses the ego's route)."""
    from ogrit_sim.env import GoalRecognitionEnv

    try:
        GoalRecognitionEnv(scenario, ego_route="minor")  # reads the map and routes, starts no SUMO
    except ValueError as e:
        if "route for the ego" not in str(e):
            raise
        return "any"
    return "minor"


def view_episode_file(path: Path, out: Path, *, models=()) -> tuple[Path, int]:
    """``ogrit-sim view --episode PATH``: the episode run again from its file (scenario, occlusion level,
    policy, seed, warm-up and length) with the policy's own model, written as the page ``out``.
    Everything is checked before SUMO starts; a re-run that differs from the file (the testbed changed
    since) is said on stderr and in the page."""
    import sys

    from ogrit_sim.env import GoalRecognitionEnv, parse_policy
    from ogrit_sim.viewer import ViewerError, write_view
    from ogrit_sim.viewer import episode_source, episode_title, record_episode
    from recognizer.models import load_model
    from recognizer.scenario import load_scenario

    path = find_episode_file(path)
    rec = _read_episode(path)
    scenario = load_scenario(rec["scenario"])
    pol = parse_policy(rec["policy"])
    if len(models) > 1:
        raise ViewerError("--episode takes one --model: the policy's (or, for a policy without one, the model "
                          "whose posteriors to show)")
    given = Path(models[0]) if models else None
    if given is not None and not given.is_file():
        raise ViewerError(f"{given}: model file does not exist")
    model_path = _episode_model(rec, path, given) or given
    model = load_model(model_path) if model_path is not None else None
    key = rec["key"]
    env = GoalRecognitionEnv(scenario, occlusion=rec["occlusion"], ego_route=_ego_route(scenario),
                             warmup=float(key.get("warmup", 30.0)),
                             max_episode_seconds=float(key.get("max_episode_seconds", 40.0)), model=model,
                             recognize="junction")
    try:
        trace = record_episode(env, pol, int(rec["seed"]), model_name=None if model_path is None else model_path.stem,
                               done=lambda term, trunc, info: term or trunc or info["cleared"])
    finally:
        env.close()
    differs = [k for k in ("collision", "cleared") if k in rec and k in trace.summary and
               bool(rec[k]) != bool(trace.summary[k])]
    if "time_to_clear_s" in rec and not abs(float(rec["time_to_clear_s"]) - float(trace.summary.get(
            "time_to_clear_s", float("nan")))) <= 1e-6:
        differs.append("time_to_clear_s")
    extra = {"episode file": str(path), "model": str(model_path) if model_path else "none"}
    if differs:
        note = f"the re-run differs from the episode file in {', '.join(differs)} (the testbed changed since it ran)"
        print(f"warning: {path}: {note}", file=sys.stderr)
        extra["warning"] = note
    write_view(out, trace, env.road_map, title=episode_title(scenario.name, pol.name, int(rec["seed"]),
                                                             rec["occlusion"]),
               source=episode_source(env, pol, int(rec["seed"]), extra))
    return Path(out), len(trace)
