"""Speed of the one query path on simulated traffic: ms per target of ``QueryBuilder.queries(ego)``.

Simulates ``--duration`` s of each scenario's traffic (``Simulation(sc, seed=1, demand=200)``),
feeds every frame to a :class:`~recognizer.features.queries.QueryBuilder` and, once per second, times
``queries(ego)`` for ``--egos`` seeded random egos (the ego's occlusion included; the first
ego at a time also pays for the targets' goals and base features). Prints the median and
p95 ms per target and the queries per second. ``--dump FILE.npz`` stores every query's
features (keyed by scenario, time, ego, target) and ``--compare FILE.npz`` checks them
against such a file (rtol 1e-9): the optimised path must give identical features.

    python benchmarks/bench_queries.py [--scenarios heckstrasse bendplatz neuweiler] [--duration 120]
                                       [--egos 3] [--cpu] [--dump F.npz | --compare F.npz] [--profile]
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import time
import warnings
from pathlib import Path

import numpy as np

from recognizer.atomic import atomic_path
from recognizer.frame import Frame
from recognizer.map.road_map import RoadMap
from recognizer.features.queries import QueryBuilder
from recognizer.paths import user_cache_dir
from recognizer.scenario import load_scenario

CACHE_VERSION = 1
_NUMERIC = ("x", "y", "heading", "speed", "acceleration", "length", "width", "lat_acceleration")
_TEXT = ("ids", "cls", "lane")


def cache_file(name: str, duration: float, seed: int) -> Path:
    """The traffic's cache file in this user's cache folder (never a fixed folder of the shared temp dir)."""
    return user_cache_dir("bench_queries") / f"{name}_{duration:g}_{seed}.v{CACHE_VERSION}.npz"


def save_frames(path: Path, frames: list) -> None:
    """Frames as one ``.npz`` of flat arrays (numbers and fixed-width strings: loading runs no code), atomically."""
    counts = np.array([len(f) for f in frames], dtype=np.int64)
    cols = {c: np.concatenate([getattr(f, c) for f in frames]).astype(float) for c in _NUMERIC}
    cols |= {c: np.concatenate([getattr(f, c) for f in frames]).astype(str) for c in _TEXT}
    with atomic_path(path, suffix=".tmp.npz") as tmp:
        np.savez(tmp, time=np.array([f.time for f in frames], dtype=float), frame=np.array([f.frame for f in frames]),
                 counts=counts, **cols)


def load_frames(path: Path) -> list:
    """The frames :func:`save_frames` wrote (``allow_pickle=False``: a planted file cannot run code)."""
    with np.load(path, allow_pickle=False) as z:
        d = {k: z[k] for k in z.files}
    ends = np.cumsum(d["counts"])
    out = []
    for k, (t, fr) in enumerate(zip(d["time"].tolist(), d["frame"].tolist())):
        sl = slice(int(ends[k] - d["counts"][k]), int(ends[k]))
        text = {c: d[c][sl].astype(object) for c in _TEXT}
        num = {c: d[c][sl] for c in _NUMERIC}
        out.append(Frame(t, text["ids"], num["x"], num["y"], num["heading"], num["speed"], num["acceleration"],
                         num["length"], num["width"], text["cls"], text["lane"], int(fr), num["lat_acceleration"]))
    return out


def traffic(name: str, duration: float, seed: int = 1) -> list:
    """Frames of ``duration`` [s] of the scenario's simulated traffic (cached in this user's cache folder, npz)."""
    f = cache_file(name, duration, seed)
    if f.exists():
        return load_frames(f)
    from ogrit_sim.bridge.simulation import Simulation

    sc = load_scenario(name)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        with Simulation(sc, seed=seed, demand=200.0) as sim:
            frames = list(sim.frames(duration))
    save_frames(f, frames)
    return frames


def run(name: str, frames: list, *, egos: int, seed: int, clock, feats: dict) -> np.ndarray:
    sc = load_scenario(name)
    qb = QueryBuilder(RoadMap.from_scenario(sc), sc, clock=clock)
    rng = np.random.default_rng(seed)
    per = []
    step = max(1, int(round(1.0 / (frames[1].time - frames[0].time))))
    for i, frame in enumerate(frames):
        qb.observe(frame)
        if i % step or i < step:
            continue
        ids = [v for v, c in zip(frame.ids.tolist(), frame.cls.tolist()) if c in ("car", "truck_bus")]
        if len(ids) < 2:
            continue
        for e in rng.choice(len(ids), size=min(egos, len(ids)), replace=False):
            ego = ids[int(e)]
            t0 = clock()
            out, _ = qb.queries(ego)
            dt = (clock() - t0) * 1e3
            if out:
                per.append(dt / len(out))
            for q in out:
                feats[f"{name}|{q.time:.3f}|{q.ego}|{q.target}"] = q.features
    return np.array(per)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", nargs="+", default=["heckstrasse", "bendplatz", "neuweiler"])
    ap.add_argument("--duration", type=float, default=120.0)
    ap.add_argument("--egos", type=int, default=3)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--cpu", action="store_true", help="CPU time instead of wall time")
    ap.add_argument("--dump", help="store every query's features in this .npz")
    ap.add_argument("--compare", help="compare every query's features with this .npz (rtol 1e-9)")
    ap.add_argument("--profile", action="store_true", help="print the top of a cProfile of the timed part")
    a = ap.parse_args(argv)
    clock = time.process_time if a.cpu else time.perf_counter
    feats: dict[str, np.ndarray] = {}
    every = []
    prof = cProfile.Profile() if a.profile else None
    for name in a.scenarios:
        frames = traffic(name, a.duration)
        if prof:
            prof.enable()
        t0 = clock()
        per = run(name, frames, egos=a.egos, seed=a.seed, clock=clock, feats=feats)
        total = clock() - t0
        if prof:
            prof.disable()
        every.append(per)
        print(f"{name:12s} median {np.median(per):.3f} ms/target, p95 {np.percentile(per, 95):.3f} "
              f"({len(per)} calls; whole run incl. observe {total:.2f} s)")
    a_all = np.concatenate(every)
    print(f"overall: median {np.median(a_all):.3f} ms per target, p95 {np.percentile(a_all, 95):.3f} ms, "
          f"{len(feats)} queries")
    if prof:
        pstats.Stats(prof).sort_stats("cumulative").print_stats(40)
    if a.dump:
        np.savez_compressed(a.dump, **feats)
    if a.compare:
        ref = np.load(a.compare, allow_pickle=False)
        missing = sorted(set(ref.files) ^ set(feats))
        bad = [k for k in ref.files if k in feats and not np.allclose(feats[k], ref[k], rtol=1e-9, atol=1e-9)]
        print(f"compare: {len(ref.files)} reference queries, {len(missing)} missing/extra, {len(bad)} differ")
        for k in (missing + bad)[:10]:
            print("  ", k, ref[k] if k in ref.files else None, feats.get(k))
        return 1 if missing or bad else 0
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
