"""Fidelity of the project's networks against the reference OpenDRIVE maps.

For every scenario, imports the reference map (netconvert, its own frame, to a
temporary folder) and prints, for the car lanes within 60 m of the goals' centroid:
the median and 95th percentile distance [m] from reference lanes to ours and from
ours to the reference, the goal distances to the nearest lane (ours and reference),
whether the lanes per arm agree and whether every ``reachable_pairs`` entry (or, in
the roundabouts, every entry-exit pair) is routable. Needs ``../shared/reference``.

    python benchmarks/network_fidelity.py [NAME ...]

Target: median <= 0.5 m, p95 <= 1.5 m both ways; goals within 2 m of a lane (or
no farther than the reference map's own lanes + 0.5 m).
"""

from __future__ import annotations

import math
import sys
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np


def main(argv: list[str]) -> int:
    import sumolib

    from ogrit_sim.netbuild import (fidelity, goal_lane_distances, import_opendrive, lane_crossings,
                                    route_exists, unmatched_crossings)
    from recognizer.paths import shared_reference_dir
    from recognizer.scenario import PAPER_SCENARIOS, load_scenario

    ref_dir = shared_reference_dir()
    if ref_dir is None:
        print("../shared/reference is not present: nothing to compare against")
        return 1
    names = argv or list(PAPER_SCENARIOS)
    head = (f"{'scenario':<12} {'ref->ours med/p95':>18} {'ours->ref med/p95':>18} {'goal max (ref)':>15} "
            f"{'arms':>5} {'routes':>7} {'ok':>3} {'s':>5}")
    print(head)
    print("-" * len(head))
    all_ok = True
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            t0 = time.perf_counter()
            sc = load_scenario(name)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                ref = import_opendrive(ref_dir / "ogrit_maps" / f"{name}.xodr", Path(tmp) / f"{name}.net.xml").path
            centre = sc.goal_points.mean(0)
            f = fidelity(ref, sc.network_path, centre)
            g_ours = goal_lane_distances(sc.network_path, sc.goal_points)
            g_ref = goal_lane_distances(ref, sc.goal_points)
            goals_ok = bool(np.all((g_ours <= 2.0) | (g_ours <= g_ref + 0.5)))
            radius = float(np.hypot(*(sc.goal_points - centre).T).max())
            missing = unmatched_crossings(lane_crossings(ref, centre, radius), centre, radius, sc.network_path)
            extra = unmatched_crossings(lane_crossings(sc.network_path, centre, radius), centre, radius, ref,
                                        max_gap=math.inf)
            arms_ok = not missing.size and not extra.size
            net = sumolib.net.readNet(str(sc.network_path), withInternal=True)
            pairs = [(p.start, p.goal) for p in sc.reachable_pairs] or _entry_exit_pairs(net)
            routed = sum(route_exists(net, s, g) for s, g in pairs)
            ok = f.within() and goals_ok and arms_ok and routed == len(pairs)
            all_ok &= ok
            print(f"{name:<12} {f.ref_to_ours_median:>8.2f} / {f.ref_to_ours_p95:>5.2f}   "
                  f"{f.ours_to_ref_median:>8.2f} / {f.ours_to_ref_p95:>5.2f}   "
                  f"{g_ours.max():>6.2f} ({g_ref.max():>5.2f}) {'yes' if arms_ok else 'NO':>5} "
                  f"{routed:>3}/{len(pairs):<3} {'yes' if ok else 'NO':>3} {time.perf_counter() - t0:>5.1f}")
            if not arms_ok:
                print(f"{'':<12} lane crossings at r={radius:.0f} m [deg, in]: missing {_deg(missing)}, "
                      f"extra {_deg(extra)}")
    print("all within target" if all_ok else "some scenarios are outside the target (see NO)")
    return 0 if all_ok else 1


def _deg(rows: np.ndarray) -> list[tuple[int, int]]:
    return [(int(round(np.degrees(a))), int(i)) for a, i in rows]


def _entry_exit_pairs(net) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    """Roundabouts: (point on each entry edge's end, point on each exit edge's start)."""
    from ogrit_sim.netbuild import roundabout_arms

    entries, exits = roundabout_arms(net)
    return [(a, b) for a in entries for b in exits]


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
