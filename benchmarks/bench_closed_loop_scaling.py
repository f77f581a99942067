"""Speed-up of a closed-loop sweep from 1 to N workers, on the local pool and on Ray.

Usage: python benchmarks/bench_closed_loop_scaling.py [--scenario bendplatz] [--cases a] [--levels full]
           [--policies blind,cautious,recognizer:synth@0.4,oracle] [--episodes 8] [--workers 1 2]
           [--executors local ray] [--seed 0] [--json-out FILE]

Runs the same sweep of ``experiment closed-loop`` (``run_closed_loop``: one job per episode, default
warm-up and episode length) into a fresh output folder for every executor and worker count, and prints
the wall time and the speed-up over one worker of the same executor. The ``recognizer:synth`` policy
uses an OGRIT model trained on synthetic samples (seeded), written to a models folder, so every worker
loads it from its file as a sweep does. One local worker runs inline, in this process, after a warm-up
episode (imports, compiled kernels, the road map); more workers, and every Ray worker, pay their own
start-up (spawn, imports, the road map, SUMO's start and warm-up of their first environment), which is
counted. Starting the local Ray instance (loopback only) is not counted (printed apart). Checks that
every run wrote the same ``closed_loop.json`` (apart from ``provenance.command``).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import tempfile
import time
from pathlib import Path

from benchexec import executor_session
from benchjson import Figures, add_json_out


def _digest(out: Path) -> str:
    doc = json.loads((out / "closed_loop.json").read_text(encoding="utf-8"))
    doc["provenance"].pop("command")
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()[:16]


def _sweep(a, models: Path) -> dict:
    return dict(scenarios=(a.scenario,), cases=tuple(a.cases.split(",")), levels=tuple(a.levels.split(",")),
                policies=tuple(a.policies.split(",")), episodes=a.episodes, seed=a.seed, models_dir=models,
                log=lambda *x: None)


def _cpu_per_episode(out: Path) -> float:
    """Mean CPU time [s] of an episode's own run (``cpu_s`` of the episode files: reset and decisions)."""
    cpu = [json.loads(p.read_text())["cpu_s"] for p in (out / "episodes").rglob("*.json")]
    return sum(cpu) / len(cpu)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="bendplatz")
    ap.add_argument("--cases", default="a", metavar="A,B")
    ap.add_argument("--levels", default="full", metavar="L,M")
    ap.add_argument("--policies", default="blind,cautious,recognizer:synth@0.4,oracle", metavar="P,Q")
    ap.add_argument("--episodes", type=int, default=8, help="paired episodes per case, level and policy")
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--executors", nargs="+", default=["local", "ray"], choices=["local", "ray"])
    ap.add_argument("--seed", type=int, default=0)
    add_json_out(ap)
    a = ap.parse_args()

    from experiments.closed_loop import run_closed_loop
    from recognizer.synthetic.samples import synthetic_model

    n = len(a.cases.split(",")) * len(a.levels.split(",")) * len(a.policies.split(",")) * a.episodes
    what = (f"a closed-loop sweep of {n} episodes ({a.scenario}, case(s) {a.cases}, level(s) {a.levels}, "
            f"policies {a.policies}, {a.episodes} paired episodes each)")
    figs = Figures("bench_closed_loop_scaling", f"{what}: wall time over workers, workers' start-up included",
                   clock="wall", seed=a.seed)
    print(what)
    digests, cpu = set(), []
    with tempfile.TemporaryDirectory(prefix="bench_cl_scaling_") as tmp:
        root = Path(tmp)
        models = root / "models"
        models.mkdir()
        synthetic_model(n_queries=600, seed=0).save(models / "synth.json")
        warm = {**_sweep(a, models), "episodes": 1, "policies": (a.policies.split(",")[-1],)}
        run_closed_loop(root / "warm-up", **warm)  # this process's imports, kernels and map: inline = 1 worker
        print(f"load average before: {os.getloadavg()[0]:.2f} (the speed-up needs idle cores)")
        print(f"{'executor':<8} {'workers':>7} {'wall s':>8} {'speed-up':>8} {'episodes/s':>10}  closed_loop.json sha256")
        for kind in a.executors:
            base = None
            for w in a.workers:
                out = root / f"{kind}-{w}"
                with executor_session(kind, w):
                    t0 = time.perf_counter()
                    run_closed_loop(out, executor=kind, jobs=w, **_sweep(a, models))
                    secs = time.perf_counter() - t0
                base = base or secs
                digest = _digest(out)
                digests.add(digest)
                cpu.append(_cpu_per_episode(out))
                print(f"{kind:<8} {w:>7} {secs:>8.2f} {base / secs:>7.2f}x {n / secs:>10.2f}  {digest}")
                figs.add(f"{kind} executor, {w} worker(s): wall time (speed-up {base / secs:.2f}x)", round(secs, 2), "s")
    same = len(digests) == 1
    print(f"CPU time of an episode's own run (reset and decisions): {min(cpu):.2f}-{max(cpu):.2f} s")
    print("same closed_loop.json in every run" if same else f"DIFFERENT closed_loop.json: {sorted(digests)}")
    figs.add("CPU time of one episode (reset and decisions; the lowest of the runs' means)", round(min(cpu), 2), "s")
    figs.add("the same closed_loop.json in every run (apart from its command)", "yes" if same else "NO", "")
    figs.write(a.json_out)


if __name__ == "__main__":
    main()
