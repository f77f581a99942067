"""``ogrit-sim render-episode SCENARIO --policy P --seed N --out episode.gif``.

Runs one closed-loop episode of :class:`ogrit_sim.env.environment.GoalRecognitionEnv` driven by
policy ``P`` (see :mod:`ogrit_sim.env.policies`) and writes a top-down animation (matplotlib's
pillow writer, one frame per decision): lanes, buildings, vehicles (ego orange, visible blue,
hidden red), the ego's occluded region shaded, and each visible target labelled with its most
likely goal and probability. With ``--case`` (a closed-loop case of the scenario file) the ego
drives the case's route with its scripted vehicle, among ``--agents``; without one, the ego comes
from a road that must yield. The labels need a model: ``--model FILE`` (the policy's model for
``recognizer:MODEL`` when MODEL is a file); without one no labels are drawn.

``--format html`` (or an ``--out`` ending in ``.html``) writes the episode as the interactive page of
``ogrit-sim view`` instead (:mod:`ogrit_sim.viewer`): every decision's frame, the ego's occluded
region, the recognizer's posteriors of the vehicle clicked, the ego's action and the policy's reason.
:func:`view_episode_file` is ``ogrit-sim view --episode FILE``: an episode file of
``experiment closed-loop`` (format 2) run again in the sweep's own environment from its job.

Every argument is checked before the episode runs: a bad one is one line and exit code 2.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ogrit_sim.commands.args import finite_positive_float, out_file, seed_int

MAX_SECONDS = 600.0  # [s] the longest episode rendered


def _seconds(text: str) -> float:
    x = finite_positive_float(text)
    if x > MAX_SECONDS:
        raise argparse.ArgumentTypeError(f"expected at most {MAX_SECONDS:g} s, got {text!r}")
    return x


def register(sub) -> None:
    p = sub.add_parser("render-episode", help="animate one closed-loop episode as a GIF",
                       description="Run one closed-loop episode with a policy and write a top-down GIF.")
    p.add_argument("scenario", metavar="SCENARIO", help="scenario name (bendplatz, ...)")
    p.add_argument("--policy", default="cautious", metavar="P",
                   help="blind, naive, cautious, recognizer:MODEL[@T], oracle_visible or oracle (default cautious)")
    p.add_argument("--seed", type=seed_int, default=0, metavar="N",
                   help="seed of the episode, 0 <= N < 2**31 (default 0)")
    p.add_argument("--out", type=out_file, required=True, metavar="FILE", help="output GIF (or .html page)")
    p.add_argument("--format", choices=("gif", "html"), default=None,
                   help="gif (a top-down animation) or html (the interactive page of ogrit-sim view); "
                        "default: from the --out suffix, else gif")
    p.add_argument("--model", type=Path, default=None, metavar="FILE",
                   help="a model file whose posteriors label the targets (default: the policy's model file, if any)")
    p.add_argument("--occlusion", default="full", choices=("none", "buildings", "full"),
                   help="what occludes the ego's view: nothing, the buildings, or buildings and vehicles (default full)")
    p.add_argument("--case", default=None, metavar="NAME",
                   help="a closed-loop case of the scenario file (default: none, the ego on a road that must yield)")
    p.add_argument("--agents", default="reactive", choices=("reactive", "yielding"),
                   help="who drives the others (with --case; default reactive)")
    p.add_argument("--max-seconds", type=_seconds, default=30.0, metavar="S",
                   help=f"episode length limit [s] (0 < S <= {MAX_SECONDS:g}; default 30)")
    p.set_defaults(handler=_render_episode)


def _episode_env(scenario: str, policy: str, model_path: Path | None, occlusion: str, max_seconds: float,
                 case: str | None = None, agents: str = "reactive"):
    """(environment, policy, model file) of one render-episode episode. Bad arguments raise a
    :class:`recognizer.errors.OgritSimError` before anything runs."""
    from ogrit_sim.env import GoalRecognitionEnv, parse_policy
    from recognizer.errors import UserError
    from recognizer.models import load_model

    pol = parse_policy(policy)
    if model_path is None and pol.model and pol.model.endswith(".json"):
        model_path = Path(pol.model)
    if pol.model and model_path is None:
        raise UserError(f"policy {policy!r} needs a model: pass --model FILE (or recognizer:FILE.json)")
    if model_path is not None and not Path(model_path).is_file():
        raise UserError(f"{model_path}: model file does not exist")
    model = load_model(model_path) if model_path is not None else None
    env = GoalRecognitionEnv(scenario, occlusion=occlusion, ego_route="minor" if case is None else "any",
                             max_episode_seconds=max_seconds, model=model, warmup=20.0, case=case,
                             agents=agents if case is not None else "yielding", end_after_clearing=2.0)
    return env, pol, model_path


def render_episode_html(scenario: str, policy: str, seed: int, out: Path, *, model_path: Path | None = None,
                        occlusion: str = "full", max_seconds: float = 30.0, case: str | None = None,
                        agents: str = "reactive") -> tuple[Path, int]:
    """Write the interactive page of one episode (:mod:`ogrit_sim.viewer`); returns (path, frames)."""
    from ogrit_sim.viewer import episode_source, episode_title, record_episode, write_view

    env, pol, model_path = _episode_env(scenario, policy, model_path, occlusion, max_seconds, case, agents)
    try:
        name = None if model_path is None else Path(model_path).stem
        trace = record_episode(env, pol, seed, model_name=name, done=lambda term, trunc, info: term or trunc)
        src = episode_source(env, pol, seed, {"model": str(model_path) if model_path else "none",
                                              "case": case or "none"})
        write_view(out, trace, env.road_map, title=episode_title(env.scenario.name, pol.name, seed, occlusion),
                   source=src)
    finally:
        env.close()
    return Path(out), len(trace)


def render_episode(scenario: str, policy: str, seed: int, out: Path, *, model_path: Path | None = None,
                   occlusion: str = "full", max_seconds: float = 30.0, case: str | None = None,
                   agents: str = "reactive") -> tuple[Path, int]:
    """Write the GIF of one episode; returns (path, number of frames). Bad arguments raise a
    :class:`recognizer.errors.OgritSimError` before anything runs."""
    env, pol, _ = _episode_env(scenario, policy, model_path, occlusion, max_seconds, case, agents)
    return _animate(env, pol, seed, Path(out))


def _animate(env, pol, seed: int, out: Path) -> tuple[Path, int]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter

    from ogrit_sim.env import background, draw_scene
    from recognizer.atomic import atomic_path

    fig, ax = background(env)
    base = list(ax.get_children())
    try:
        env.reset(seed=seed)
        pol.reset()
        done, frames = False, []
        snapshot = lambda: (env._frame, env._occlusion, dict(env._posteriors))  # noqa: E731
        frames.append(snapshot())
        while not done:
            _, _, term, trunc, info = env.step(pol.act(env.scene(privileged=pol.privileged)))
            done = term or trunc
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
        out.parent.mkdir(parents=True, exist_ok=True)
        with atomic_path(out, suffix=".gif") as tmp:
            anim.save(str(tmp), writer=PillowWriter(fps=env.metadata["render_fps"]))
    finally:
        plt.close(fig)
        env.close()
    return out, len(frames)


def _render_episode(args: argparse.Namespace) -> int:
    from ogrit_sim.env import PolicyError
    from recognizer.errors import UserError

    fmt = args.format or ("html" if args.out.suffix.lower() in (".html", ".htm") else "gif")
    if fmt == "html" and args.out.suffix.lower() not in (".html", ".htm"):
        raise UserError(f"{args.out}: --format html writes an HTML page: give a .html file name")
    if fmt == "gif" and args.out.suffix.lower() != ".gif":
        raise UserError(f"{args.out}: render-episode writes a GIF animation: give a .gif file name")
    try:
        render = render_episode_html if fmt == "html" else render_episode
        path, n = render(args.scenario, args.policy, args.seed, args.out, model_path=args.model,
                         occlusion=args.occlusion, max_seconds=args.max_seconds, case=args.case,
                         agents=args.agents)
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
    if not path.is_dir():  # a device, a socket, a pipe
        raise ViewerError(f"{path}: not an episode file (JSON) or a folder holding one")
    files = sorted(path.glob("*.json"))
    if not files:
        raise ViewerError(f"{path}: no episode file in this folder (experiment closed-loop writes one SEED.json "
                          f"per episode under OUT/episodes/SCENARIO/CASE/AGENTS/LEVEL/POLICY/)")
    if len(files) > 1:
        names = ", ".join(f.name for f in files[:5]) + (", ..." if len(files) > 5 else "")
        raise ViewerError(f"{path}: {len(files)} episode files ({names}): name one")
    return files[0]


EPISODE_FIELDS = ("scenario", "case", "agents", "level", "policy", "seed", "key")  # of an episode file (format 2)


def _read_episode(path: Path) -> dict:
    """The record of an episode file of ``experiment closed-loop`` (format 2: one line naming any other)."""
    import json

    from experiments.closed_loop import FORMAT
    from ogrit_sim.viewer import ViewerError

    try:
        rec = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise ViewerError(f"{path}: not a readable episode file ({type(e).__name__}: {e})") from None
    key = rec.get("key") if isinstance(rec, dict) else None
    fmt = key.get("format") if isinstance(key, dict) else None
    if isinstance(key, dict) and fmt != FORMAT and not isinstance(fmt, int):
        raise ViewerError(f"{path}: not an episode file of experiment closed-loop (key.format {fmt!r} is not "
                          f"a format number)")
    if isinstance(key, dict) and fmt != FORMAT and isinstance(fmt, int):
        raise ViewerError(f"{path}: an episode file of format {fmt}; view --episode reads format {FORMAT} "
                          f"(run experiment closed-loop again to write it)")
    missing = [k for k in EPISODE_FIELDS if not isinstance(rec, dict) or k not in rec]
    missing += [f"key.{k}" for k in ("settings", "model_sha256", "testbed") if isinstance(key, dict) and k not in key]
    if missing:
        raise ViewerError(f"{path}: not an episode file of experiment closed-loop (no {', '.join(missing)})")
    return rec


def _run_folder(path: Path) -> Path | None:
    """OUT of OUT/episodes/SCENARIO/CASE/AGENTS/LEVEL/POLICY/SEED.json (None when the file is not under an
    ``episodes`` folder)."""
    for parent in Path(path).resolve().parents:
        if parent.name == "episodes":
            return parent.parent
    return None


def _episode_model(rec: dict, path: Path, given: Path | None) -> Path | None:
    """The model file of a ``recognizer:`` episode (``given``, else the policy's file, else the run
    folder's ``models/``), checked against the hash the episode file keeps."""
    from experiments.closed_loop import file_sha, quick_model_path
    from ogrit_sim.env import parse_policy
    from ogrit_sim.viewer import ViewerError

    pol = parse_policy(rec["policy"])
    if not pol.model:
        return None
    out = _run_folder(path)
    cands = [Path(given)] if given is not None else []
    cands += [Path(pol.model)] if pol.model.endswith(".json") else []
    if out is not None:
        cands += [quick_model_path(out, pol.model, rec["scenario"]), out / "models" / f"{pol.model}.json"]
    found = next((c for c in cands if c.is_file()), None)
    if found is None:
        raise ViewerError(f"{path}: the episode's model {pol.model!r} is missing (looked for "
                          f"{', '.join(str(c) for c in cands) or 'a model file'}; give it with --model FILE)")
    want = rec["key"].get("model_sha256")
    if want and file_sha(found) != want:
        raise ViewerError(f"{found}: not the model the episode ran with (its hash differs from the episode file's)")
    return found


def _episode_job(rec: dict, path: Path, model_path: Path | None):
    """The :class:`experiments.closed_loop.EpisodeJob` an episode file was written by."""
    from experiments.closed_loop import EpisodeJob, Settings
    from ogrit_sim.viewer import ViewerError

    texts = [k for k in ("scenario", "case", "agents", "level", "policy") if not isinstance(rec[k], str)]
    seed = rec["seed"]
    if texts or isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2 ** 31:
        why = f"{texts[0]} {rec[texts[0]]!r} is not a text" if texts else f"seed {seed!r} is not an integer in [0, 2**31)"
        raise ViewerError(f"{path}: not an episode file of experiment closed-loop ({why})")
    try:
        settings = Settings(**rec["key"]["settings"])
        return EpisodeJob(str(_run_folder(path) or path.parent), rec["scenario"], rec["case"], rec["agents"],
                          rec["level"], rec["policy"], seed, settings,
                          None if model_path is None else str(model_path), rec["key"]["model_sha256"])
    except (TypeError, ValueError) as e:
        raise ViewerError(f"{path}: not an episode file of experiment closed-loop ({e})") from None


def _differences(rec: dict, trace) -> list[str]:
    """What of the episode file's outcome the re-run does not reproduce."""
    def number(v) -> float:  # a value the file holds that is no number differs from every outcome
        return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else float("nan")

    out = [k for k in ("collision", "cleared") if k in rec and bool(rec[k]) != bool(trace.summary.get(k))]
    if "time_to_clear_s" in rec and not abs(number(rec["time_to_clear_s"]) - number(
            trace.summary.get("time_to_clear_s", float("nan")))) <= 1e-6:
        out.append("time_to_clear_s")
    decisions = rec.get("decisions")
    total = decisions.get("total") if isinstance(decisions, dict) else decisions
    if total is not None and number(total) != len(trace.decisions):
        out.append("decisions")
    return out


def view_episode_file(path: Path, out: Path, *, models=()) -> tuple[Path, int]:
    """``ogrit-sim view --episode PATH``: the episode of an ``experiment closed-loop`` file (format 2) run
    again in the sweep's own environment (:func:`experiments.closed_loop.episode_env` of the file's
    :class:`~experiments.closed_loop.EpisodeJob`: scenario, case, agents, level, settings) with the
    policy's own model, checked by its hash, written as the page ``out``. Everything is checked before
    SUMO starts; a testbed that changed since (its digest differs) and a re-run whose outcome differs from
    the file are said on stderr and in the page."""
    import sys

    from experiments.closed_loop import episode_env, slot_for
    from ogrit_sim.env import parse_policy
    from ogrit_sim.viewer import ViewerError, episode_source, episode_title, record_episode, write_view
    from recognizer.models import load_model

    path = find_episode_file(path)
    rec = _read_episode(path)
    pol = parse_policy(rec["policy"])
    if len(models) > 1:
        raise ViewerError("--episode takes one --model: the policy's (or, for a policy without one, the model "
                          "whose posteriors to show)")
    given = Path(models[0]) if models else None
    if given is not None and not given.is_file():
        raise ViewerError(f"{given}: model file does not exist")
    model_path = _episode_model(rec, path, given) or given
    job = _episode_job(rec, path, model_path if pol.model else None)
    notes = []
    if job.key()["testbed"] != rec["key"]["testbed"]:
        notes.append("the testbed (environment code, scenario or network) changed since the episode ran")
    recording = slot_for(job) if job.agents == "replay" else None
    env = episode_env(job, load_model(model_path) if model_path is not None else None, recording)
    try:
        trace = record_episode(env, pol, job.seed, model_name=None if model_path is None else model_path.stem)
    finally:
        env.close()
    differs = _differences(rec, trace)
    if differs:
        notes.append(f"the re-run differs from the episode file in {', '.join(differs)}")
    extra = {"episode file": str(path), "case": job.case, "agents": job.agents,
             "model": str(model_path) if model_path else "none"}
    if notes:
        note = "; ".join(notes)
        print(f"warning: {path}: {note}", file=sys.stderr)
        extra["warning"] = note
    write_view(out, trace, env.road_map, title=episode_title(job.scenario, pol.name, job.seed, job.level),
               source=episode_source(env, pol, job.seed, extra))
    return Path(out), len(trace)
