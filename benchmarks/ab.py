"""Run a benchmark alternately on this checkout and on another git revision.

On a shared machine the load drifts by tens of percent within minutes, so only runs made side
by side compare. This script checks ``--rev`` out into a temporary git worktree, then runs the
command ``--rounds`` times on each tree in turn (this checkout first), each time with that tree
as the working directory and first on ``PYTHONPATH`` (and its ``benchmarks/``), and prints the
outputs labelled by revision. The worktree is removed at the end. The first run on the other
revision compiles its numba kernels (cached in its own ``recognizer/__pycache__``); the
benchmarks load the kernels before they time anything.

    python benchmarks/ab.py --rev 43ae48a [--rounds 2] -- benchmarks/bench_scaling.py --counts 30 --cpu
    python benchmarks/ab.py --rev HEAD~3 -- benchmarks/bench_extract.py --duration 300 --repeat 3 --cpu
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path


def _git(repo: Path, *args: str) -> str:
    out = subprocess.run(["git", "-C", str(repo), *args], capture_output=True, text=True)
    if out.returncode:
        raise SystemExit(f"git {' '.join(args)}: {out.stderr.strip()}")
    return out.stdout.strip()


def _run(tree: Path, label: str, command: list[str]) -> int:
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tree), str(tree / "benchmarks"),
                                                       os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep))
    print(f"=== {label} ({tree})", flush=True)
    return subprocess.run([sys.executable, *command], cwd=tree, env=env).returncode


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rev", required=True, help="the git revision to compare with (e.g. a commit or HEAD~2)")
    ap.add_argument("--rounds", type=int, default=2, help="runs on each tree, alternating")
    ap.add_argument("command", nargs=argparse.REMAINDER, help="-- then the benchmark script and its options")
    args = ap.parse_args(argv)
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        ap.error("give the benchmark after --, e.g. -- benchmarks/bench_scaling.py --cpu")
    if args.rounds < 1:
        ap.error("--rounds must be positive")
    here = Path(_git(Path(__file__).resolve().parent, "rev-parse", "--show-toplevel"))
    rev = _git(here, "rev-parse", "--verify", f"{args.rev}^{{commit}}")
    head = _git(here, "rev-parse", "--short", "HEAD")
    dirty = " + uncommitted changes" if _git(here, "status", "--porcelain", "--untracked-files=no") else ""
    with tempfile.TemporaryDirectory(prefix="ogrit-ab-") as tmp:
        other = Path(tmp) / "tree"
        _git(here, "worktree", "add", "--detach", str(other), rev)
        try:
            failed = 0
            for k in range(args.rounds):
                failed |= _run(here, f"round {k + 1}: this checkout {head}{dirty}", command)
                failed |= _run(other, f"round {k + 1}: {args.rev} ({rev[:7]})", command)
        finally:
            _git(here, "worktree", "remove", "--force", str(other))
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
