"""``ogrit-sim render-episode SCENARIO --policy P --seed N --out episode.gif``.

Runs one closed-loop episode of :class:`ogrit_sim.env.environment.GoalRecognitionEnv` (the ego on a
road that must yield, as in ``experiment closed-loop``) driven by policy ``P`` (see
:mod:`ogrit_sim.env.policies`) and writes a top-down animation (matplotlib's pillow writer,
one frame per decision): lanes, buildings, vehicles (ego orange, visible blue, hidden
red), the ego's occluded region shaded, and each visible target labelled with its most
likely goal and probability. The labels need a model: ``--model FILE`` (the policy's
model for ``recognizer:MODEL`` when MODEL is a file); without one no labels are drawn.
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
    p.add_argument("--out", type=Path, required=True, metavar="FILE", help="output GIF")
    p.add_argument("--model", type=Path, default=None, metavar="FILE",
                   help="a model file whose posteriors label the targets (default: the policy's model file, if any)")
    p.add_argument("--occlusion", default="full", choices=("none", "buildings", "full"),
                   help="what occludes the ego's view: nothing, the buildings, or buildings and vehicles (default full)")
    p.add_argument("--max-seconds", type=finite_positive_float, default=30.0, metavar="S",
                   help="episode length limit [s] (default 30)")
    p.set_defaults(handler=_render_episode)


def render_episode(scenario: str, policy: str, seed: int, out: Path, *, model_path: Path | None = None,
                   occlusion: str = "full", max_seconds: float = 30.0) -> tuple[Path, int]:
    """Write the GIF of one episode; returns (path, number of frames)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter

    from ogrit_sim.env import GoalRecognitionEnv
    from ogrit_sim.env import background, draw_scene
    from ogrit_sim.env import parse_policy
    from recognizer.atomic import atomic_path
    from recognizer.models import load_model

    pol = parse_policy(policy)
    if model_path is None and pol.model and pol.model.endswith(".json"):
        model_path = Path(pol.model)
    if pol.model and model_path is None:
        raise FileNotFoundError(f"policy {policy!r} needs a model: pass --model FILE")
    model = load_model(model_path) if model_path is not None else None
    env = GoalRecognitionEnv(scenario, occlusion=occlusion, ego_route="minor", max_episode_seconds=max_seconds,
                             model=model, warmup=30.0)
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
    try:
        path, n = render_episode(args.scenario, args.policy, args.seed, args.out, model_path=args.model,
                                 occlusion=args.occlusion, max_seconds=args.max_seconds)
    except PolicyError as e:
        raise UserError(str(e)) from None
    print(f"{args.scenario}: {n} frames of policy {args.policy} (seed {args.seed}); wrote {path}")
    return 0
