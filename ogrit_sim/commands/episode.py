"""``ogrit-sim render-episode SCENARIO --policy P --seed N --out episode.gif``.

Runs one closed-loop episode of :class:`ogrit_sim.env.environment.GoalRecognitionEnv` driven by
policy ``P`` (see :mod:`ogrit_sim.env.policies`) and writes a top-down animation (matplotlib's
pillow writer, one frame per decision): lanes, buildings, vehicles (ego orange, visible blue,
hidden red), the ego's occluded region shaded, and each visible target labelled with its most
likely goal and probability. With ``--case`` (a closed-loop case of the scenario file) the ego
drives the case's route with its scripted vehicle, among ``--agents``; without one, the ego comes
from a road that must yield. The labels need a model: ``--model FILE`` (the policy's model for
``recognizer:MODEL`` when MODEL is a file); without one no labels are drawn.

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


def _gif(text: str) -> Path:
    p = out_file(text)
    if p.suffix.lower() != ".gif":
        raise argparse.ArgumentTypeError(f"{p}: render-episode writes a GIF animation: give a .gif file name")
    return p


def register(sub) -> None:
    p = sub.add_parser("render-episode", help="animate one closed-loop episode as a GIF",
                       description="Run one closed-loop episode with a policy and write a top-down GIF.")
    p.add_argument("scenario", metavar="SCENARIO", help="scenario name (bendplatz, ...)")
    p.add_argument("--policy", default="cautious", metavar="P",
                   help="blind, naive, cautious, recognizer:MODEL[@T], oracle_visible or oracle (default cautious)")
    p.add_argument("--seed", type=seed_int, default=0, metavar="N",
                   help="seed of the episode, 0 <= N < 2**31 (default 0)")
    p.add_argument("--out", type=_gif, required=True, metavar="FILE.gif", help="output GIF")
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


def render_episode(scenario: str, policy: str, seed: int, out: Path, *, model_path: Path | None = None,
                   occlusion: str = "full", max_seconds: float = 30.0, case: str | None = None,
                   agents: str = "reactive") -> tuple[Path, int]:
    """Write the GIF of one episode; returns (path, number of frames). Bad arguments raise a
    :class:`recognizer.errors.OgritSimError` before anything runs."""
    from recognizer.errors import UserError

    from ogrit_sim.env import GoalRecognitionEnv, parse_policy

    pol = parse_policy(policy)
    if model_path is None and pol.model and pol.model.endswith(".json"):
        model_path = Path(pol.model)
    if pol.model and model_path is None:
        raise UserError(f"policy {policy!r} needs a model: pass --model FILE (or recognizer:FILE.json)")
    if model_path is not None and not Path(model_path).is_file():
        raise UserError(f"{model_path}: model file does not exist")
    from recognizer.models import load_model

    model = load_model(model_path) if model_path is not None else None
    env = GoalRecognitionEnv(scenario, occlusion=occlusion, ego_route="minor" if case is None else "any",
                             max_episode_seconds=max_seconds, model=model, warmup=20.0, case=case,
                             agents=agents if case is not None else "yielding", end_after_clearing=2.0)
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
    path, n = render_episode(args.scenario, args.policy, args.seed, args.out, model_path=args.model,
                             occlusion=args.occlusion, max_seconds=args.max_seconds, case=args.case,
                             agents=args.agents)
    print(f"{args.scenario}: {n} frames of policy {args.policy} (seed {args.seed}); wrote {path}")
    return 0
