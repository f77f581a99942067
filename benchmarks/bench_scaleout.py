"""Speed-up of dataset extraction from 1 to N workers, on the local pool and on Ray.

Usage: python benchmarks/bench_scaleout.py [--scenario heckstrasse] [--recordings 8] [--duration 300]
                                            [--workers 1 2] [--max-egos N] [--executors local ray] [--repeat N]
                                            [--json-out FILE]

Extracts ``--recordings`` simulated recordings of ``--duration`` seconds (after 20 s
warm-up; simulation and extraction both run in the workers) into a fresh cache for
every executor and worker count, and prints the wall time and the speed-up over one
worker of the same executor (one local worker = inline, in this process, after a
warm-up extraction). Wall times include starting the workers (spawned pool
processes, Ray worker processes) but not starting the local Ray instance (printed
apart). Checks that every run wrote the same Parquet bytes.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import tempfile
import time
from pathlib import Path


def _jobs(a):
    from experiments.data.dataset import ExtractionJob, Traffic
    from experiments.data.extract import ExtractionConfig

    traffic = Traffic("simulated", None, a.duration, 20.0, a.seed)
    cfg = ExtractionConfig(max_egos_per_step=a.max_egos, seed=a.seed)
    rids = [f"bench{i}" for i in range(a.recordings)]
    return {(a.scenario, "train"): [ExtractionJob(a.scenario, r, traffic.simulated(a.scenario, r), cfg) for r in rids]}


def _digest(out: Path) -> str:
    h = hashlib.sha256()
    for p in sorted((out / "cache").rglob("*.parquet")):
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:16]


def _run(a, kind: str, workers: int, root: Path) -> tuple[float, str, int]:
    """Best wall time [s] of ``a.repeat`` runs, each into a fresh cache; Parquet digest; rows."""
    from experiments.data.dataset import build
    from experiments.executors import make_executor

    best = float("inf")
    for r in range(a.repeat):
        out = root / f"{kind}-{workers}-{r}"
        t0 = time.perf_counter()
        data = build(_jobs(a), out, progress=False, executor=make_executor(kind, workers=workers))
        best = min(best, time.perf_counter() - t0)
    return best, _digest(out), sum(len(s) for s in data.values())


def _warm_up(a, root: Path) -> None:
    from experiments.data.dataset import build

    (job,) = _jobs(argparse.Namespace(**{**vars(a), "recordings": 1, "duration": 5.0}))[(a.scenario, "train")]
    build({(a.scenario, "train"): [job]}, root / "warm-up", progress=False)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="heckstrasse")
    ap.add_argument("--recordings", type=int, default=8)
    ap.add_argument("--duration", type=float, default=300.0)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--max-egos", type=int, default=None)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=1, help="runs per configuration; the best wall time is shown")
    ap.add_argument("--executors", nargs="+", default=["local", "ray"], choices=["local", "ray"])
    from benchexec import executor_session
    from benchjson import Figures, add_json_out

    add_json_out(ap)
    a = ap.parse_args()
    figs = Figures("bench_scaleout", f"extraction of {a.recordings} simulated {a.scenario} recordings of "
                   f"{a.duration:g} s, best wall time of {a.repeat}, workers' start-up included", clock="wall",
                   seed=a.seed)
    print(f"{a.recordings} recordings of {a.duration:g} s {a.scenario}, "
          f"{'every vehicle' if a.max_egos is None else f'<= {a.max_egos} egos'} as ego")
    digests = set()
    with tempfile.TemporaryDirectory(prefix="bench_scaleout_") as tmp:
        _warm_up(a, Path(tmp))  # imports and map caches of this process: the 1-worker local run is inline
        print(f"load average before: {os.getloadavg()[0]:.2f} (the speed-up needs idle cores)")
        print(f"{'executor':<8} {'workers':>7} {'wall s':>8} {'speed-up':>8} {'rows':>7}  parquet sha256")
        for kind in a.executors:
            base = None
            for w in a.workers:
                with executor_session(kind, w):
                    secs, digest, rows = _run(a, kind, w, Path(tmp))
                base = base or secs
                digests.add(digest)
                print(f"{kind:<8} {w:>7} {secs:>8.2f} {base / secs:>7.2f}x {rows:>7}  {digest}")
                figs.add(f"{kind} executor, {w} worker(s): wall time (speed-up {base / secs:.2f}x)", round(secs, 2), "s")
    print("same Parquet bytes in every run" if len(digests) == 1 else f"DIFFERENT Parquet bytes: {sorted(digests)}")
    figs.add("the same Parquet bytes in every run", "yes" if len(digests) == 1 else "NO", "")
    figs.write(a.json_out)


if __name__ == "__main__":
    main()
