"""Speed of the road map and goal generation (prints numbers; not a test).

    python benchmarks/bench_map.py [--repeat N] [--json-out FILE] [SCENARIO ...]

Per scenario: RoadMap build time (uncached: sumolib parse + index), nearest_lanes for 30
points with headings, one projection, generate_goals per vehicle with a cold and a warm
per-lane search cache. Vehicles are placed at random on driving lanes (seed 0).
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from benchjson import Figures, add_json_out

from recognizer.scenario import PAPER_SCENARIOS, load_scenario
from recognizer.goals.generation import generate_goals
from recognizer.map.road_map import RoadMap, read_map_net


def _best(fn, repeat: int) -> float:
    """Best-of-``repeat`` wall time [s] of ``fn()``."""
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def _poses(m: RoadMap, n: int, seed: int = 0) -> list[tuple[float, float, float]]:
    rng = np.random.default_rng(seed)
    lanes = [i for i in m.lane_ids if m.lane(i).allows_cars]
    out = []
    for lid in rng.choice(lanes, n):
        s = rng.uniform(0.0, m.lane(lid).length)
        x, y = m.point_at(lid, s)
        out.append((x, y, m.heading_at(lid, s)))
    return out


def bench(name: str, repeat: int) -> dict[str, float]:
    sc = load_scenario(name)
    path = sc.network_path
    build = _best(lambda: RoadMap(read_map_net(path), str(path)), repeat)
    m = RoadMap(read_map_net(path), str(path))
    poses = _poses(m, 30)
    xy = np.array([p[:2] for p in poses])
    hd = np.array([p[2] for p in poses])
    near = _best(lambda: m.nearest_lanes(xy, hd), repeat * 20)
    lane = m.nearest_lanes(xy[:1], hd[:1])[0][0]
    proj = _best(lambda: m.project(lane, xy[0]), repeat * 20)
    t = time.perf_counter()
    for p in poses:
        generate_goals(m, *p, scenario=sc)
    cold = (time.perf_counter() - t) / len(poses)
    warm = _best(lambda: [generate_goals(m, *p, scenario=sc) for p in poses], repeat * 5) / len(poses)
    return {"build_ms": build * 1e3, "nearest30_ms": near * 1e3, "project_us": proj * 1e6,
            "goals_cold_ms": cold * 1e3, "goals_warm_ms": warm * 1e3, "lanes": len(m.lane_ids)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenarios", nargs="*", default=list(PAPER_SCENARIOS))
    ap.add_argument("--repeat", type=int, default=3)
    add_json_out(ap)
    args = ap.parse_args()
    figs = Figures("bench_map", "road map: build, nearest lanes, projection and goal generation (best of --repeat)",
                   clock="wall", seed=0)
    rows = []
    print(f"{'scenario':<12} {'lanes':>5} {'build ms':>9} {'near30 ms':>10} {'proj us':>8} "
          f"{'goals cold ms':>14} {'goals warm ms':>14}")
    for name in args.scenarios:
        r = bench(name, args.repeat)
        print(f"{name:<12} {r['lanes']:>5} {r['build_ms']:>9.2f} {r['nearest30_ms']:>10.3f} {r['project_us']:>8.1f} "
              f"{r['goals_cold_ms']:>14.3f} {r['goals_warm_ms']:>14.3f}")
        rows.append(r)
    for key, what, unit in (("build_ms", "build a road map (uncached)", "ms"),
                            ("nearest30_ms", "nearest lanes of 30 points", "ms"),
                            ("project_us", "one projection onto a lane", "µs"),
                            ("goals_warm_ms", "goal generation per vehicle (warm cache)", "ms"),
                            ("goals_cold_ms", "goal generation per vehicle (cold cache)", "ms")):
        vals = [r[key] for r in rows]
        figs.add(f"{what}, median over {len(rows)} scenarios (min-max {min(vals):.3g}-{max(vals):.3g})",
                 round(float(np.median(vals)), 3), unit)
    figs.write(args.json_out)


if __name__ == "__main__":
    main()
