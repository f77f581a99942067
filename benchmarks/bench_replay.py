"""Replay and reader speed.

1. Reader: a generated 10-minute inD recording (25 Hz, ``--vehicles`` road users present at
   every frame) written as CSV, read back by :func:`read_recording` (pyarrow.csv) and by a
   plain ``csv`` module loop (the alternative), and the same take as openDD SQLite; rows/s.
2. Replay: a SUMO-simulated heckstrasse recording replayed with keepRoute 2 and 1; wall time
   per placed vehicle per step [us] (SUMO's step included) and the position error.

    python benchmarks/bench_replay.py [--minutes 10] [--vehicles 50] [--sim-seconds 60] [--json-out FILE]
"""

from __future__ import annotations

import argparse
import csv
import tempfile
import time
from pathlib import Path

import numpy as np
from benchjson import Figures, add_json_out

from ogrit_sim.recordings import Recording, Track, read_recording, write_recording
from ogrit_sim.recordings.model import simulated_meta
from recognizer.scenario import load_scenario


def synthetic(scenario, minutes: float, vehicles: int, seed: int = 0) -> Recording:
    """``vehicles`` cars on straight lines, each alive for the whole recording [25 Hz]."""
    rng = np.random.default_rng(seed)
    n = int(minutes * 60 * 25)
    f = np.arange(n)
    tracks = []
    for i in range(vehicles):
        h = rng.uniform(-np.pi, np.pi)
        v = rng.uniform(2, 12)
        x0, y0 = rng.uniform(0, 80), rng.uniform(-60, 0)
        t = f / 25.0
        tracks.append(Track(i, "car", 1.8, 4.5, f, x0 + np.cos(h) * v * t % 50, y0 + np.sin(h) * v * t % 50,
                            np.full(n, h), np.full(n, v * np.cos(h)), np.full(n, v * np.sin(h)), np.zeros(n),
                            np.zeros(n), np.full(n, v), np.zeros(n), np.zeros(n), np.zeros(n)))
    meta = simulated_meta(scenario, "01", tracks, 25.0, None, "monday", 0, 0.1)
    return Recording("ind", "01", 25.0, tracks, meta, scenario.name)


def csv_module_read(path: Path) -> int:
    """The alternative reader: csv.reader + float() per cell."""
    rows = 0
    with open(path, newline="") as fh:
        r = csv.reader(fh)
        next(r)
        cols = [[] for _ in range(17)]
        for rec in r:
            for c, v in zip(cols, rec):
                c.append(float(v))
            rows += 1
    np.array(cols)
    return rows


def bench_readers(minutes: float, vehicles: int, figs: Figures) -> None:
    heck, rdb1 = load_scenario("heckstrasse"), load_scenario("rdb1")
    rec = synthetic(heck, minutes, vehicles)
    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        write_recording(rec, d)
        t_write = time.perf_counter() - t0
        t0 = time.perf_counter()
        back = read_recording(d, heck)
        t_read = time.perf_counter() - t0
        t0 = time.perf_counter()
        n = csv_module_read(Path(d) / "01_tracks.csv")
        t_csv = time.perf_counter() - t0
        t0 = time.perf_counter()
        n_frames = sum(1 for _ in back.frames())
        t_frames = time.perf_counter() - t0
        print(f"inD CSV, {rec.n_rows} rows ({minutes:g} min, {vehicles} vehicles):")
        print(f"  write_recording        {rec.n_rows / t_write:12,.0f} rows/s  ({t_write:.2f} s)")
        print(f"  read_recording pyarrow {rec.n_rows / t_read:12,.0f} rows/s  ({t_read:.2f} s, validated)")
        print(f"  csv module + float()   {n / t_csv:12,.0f} rows/s  ({t_csv:.2f} s, no validation)")
        print(f"  frames() stream        {rec.n_rows / t_frames:12,.0f} rows/s  ({n_frames} frames, {t_frames:.2f} s)")
        od = Recording("opendd", "take", 1 / 0.033366, rec.tracks, {"table": "take", "xUtmOrigin": 619301.201,
                                                                     "yUtmOrigin": 5809149.76}, "rdb1")
        for t in od.tracks:  # move the synthetic traffic next to rdb1's goals
            t.x, t.y = t.x - 40, t.y + 20
        t0 = time.perf_counter()
        path = write_recording(od, d)[0]
        t_w = time.perf_counter() - t0
        t0 = time.perf_counter()
        read_recording(path, rdb1)
        t_r = time.perf_counter() - t0
        print(f"openDD SQLite: write {od.n_rows / t_w:,.0f} rows/s ({t_w:.2f} s), "
              f"read {od.n_rows / t_r:,.0f} rows/s ({t_r:.2f} s)")
        figs.add(f"inD CSV read (pyarrow.csv, validated), {rec.n_rows:,} rows", round(rec.n_rows / t_read), "rows/s")
        figs.add("inD CSV write", round(rec.n_rows / t_write), "rows/s")
        figs.add("openDD SQLite read", round(od.n_rows / t_r), "rows/s")


def bench_replay(sim_seconds: float, rate: float, figs: Figures) -> None:
    from ogrit_sim.replay import replay
    from ogrit_sim.bridge.simulation import Simulation

    heck = load_scenario("heckstrasse")
    with Simulation(heck, seed=1, demand=sim_seconds + 30, rate=rate) as sim:
        rec = Recording.from_frames(sim.frames(sim_seconds), heck, 1)
    per_frame = rec.n_rows / max(1, rec.last_frame - rec.first_frame + 1)
    print(f"replay: heckstrasse, {len(rec.tracks)} tracks, {rec.n_rows} rows, {per_frame:.1f} vehicles per frame")
    from recognizer.map.road_map import RoadMap

    RoadMap.from_scenario(heck)  # load the map once, outside the timings
    for kr in (2, 1):
        rep = replay(heck, rec, keep_route=kr, check_lanes=False)
        print(f"  keepRoute {kr}: {rep.us_per_vehicle_step:7.1f} us per vehicle per step (add/move/setSpeed "
              f"{rep.us_per_move:.1f} us, SUMO step + state read {rep.step_seconds * 1e3 / rep.steps:.2f} ms per step), "
              f"position error "
              f"median {rep.position_error_median:.4f} m, max {rep.position_error_max:.3f} m, "
              f"unplaced {len(rep.unplaced)}, switched to keepRoute 2: {len(rep.route_fallbacks)}")
        figs.add(f"replay through SUMO, keepRoute {kr} (SUMO's step included)", round(rep.us_per_vehicle_step, 1),
                 "µs per vehicle and step")
        figs.add(f"replay position error, keepRoute {kr}, median", round(rep.position_error_median, 4), "m")
    rep = replay(heck, rec, keep_route=2, check_lanes=True)
    print(f"  keepRoute 2 + lane check: {rep.us_per_vehicle_step:7.1f} us per vehicle per step, lanes differing "
          f"from the map's nearest {100 * rep.lane_mismatch_rate:.2f} %, not near the point {rep.lane_not_candidate}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--minutes", type=float, default=10.0)
    ap.add_argument("--vehicles", type=int, default=50)
    ap.add_argument("--sim-seconds", type=float, default=60.0)
    ap.add_argument("--rate", type=float, default=3600.0, help="simulated demand [veh/h]")
    add_json_out(ap)
    args = ap.parse_args()
    figs = Figures("bench_replay", "recording readers and writers, and replay through SUMO", clock="wall", seed=1)
    bench_readers(args.minutes, args.vehicles, figs)
    bench_replay(args.sim_seconds, args.rate, figs)
    figs.write(args.json_out)


if __name__ == "__main__":
    main()
