"""``ogrit-sim simulate SCENARIO --duration S --seed N --out DIR`` (and ``replay``).

``simulate`` runs SUMO (libsumo, headless; ``--gui`` uses sumo-gui over TraCI) with the
scenario's traffic demand and writes one recording in the scenario's dataset format:
inD/rounD ``NN_tracks.csv``, ``NN_tracksMeta.csv``, ``NN_recordingMeta.csv``; openDD
``trajectories_<scenario>_v3.sqlite`` with one table (the take). Progress goes to stderr,
the summary line to stdout. ``replay`` comes from :mod:`ogrit_sim.replay` when present.
"""

from __future__ import annotations

import argparse
import sys
import time
import warnings
from typing import Iterable, Iterator

from ogrit_sim.commands.args import MAX_DURATION, MAX_RATE, OVERLAY_FLAG, duration_s, out_dir, rate_veh_h, seed_int


def register(sub) -> None:
    p = sub.add_parser("simulate", help="simulate a scenario's traffic and write a recording",
                       description="Simulate the scenario's traffic demand in SUMO and write one recording "
                                   "in the scenario's dataset format (inD/rounD CSV, openDD SQLite).")
    p.add_argument("scenario", metavar="SCENARIO", help="scenario name (heckstrasse, rdb1, ...) or .toml file")
    p.add_argument("--duration", type=duration_s, required=True, metavar="S",
                   help=f"simulated time [s] (0 < S <= {MAX_DURATION:g})")
    p.add_argument("--seed", type=seed_int, required=True, metavar="N",
                   help="seed of the demand and of SUMO (0 <= N < 2**31)")
    p.add_argument("--out", type=out_dir, required=True, metavar="DIR", help="output folder")
    p.add_argument("--rate", type=rate_veh_h, default=None, metavar="VEH_PER_H",
                   help=f"insertion rate [veh/h] summed over all entries, at most {MAX_RATE:g} (default: the scenario's)")
    p.add_argument("--recording-id", default=None, metavar="ID",
                   help="recording id: 1 to 64 of A-Z a-z 0-9 _ - (inD/rounD file prefix, openDD table "
                        "name; default 90 + seed %% 10, openDD 'sim_<seed>')")
    p.add_argument("--overlay", **OVERLAY_FLAG)
    p.add_argument("--gui", action="store_true", help="show sumo-gui (TraCI backend)")
    p.add_argument("--no-parked", action="store_true", help="leave the scenario's parked vehicles out")
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    p.set_defaults(handler=_simulate)
    _register_replay(sub)


def _register_replay(sub) -> None:
    from ogrit_sim.commands.replay import register_replay

    register_replay(sub)


def default_recording_id(dataset: str, seed: int) -> str:
    """``90``..``99`` for inD/rounD (two digits, clear of the real recordings), ``sim_<seed>`` for openDD."""
    return f"sim_{seed}" if dataset == "opendd" else str(90 + seed % 10)


class _Progress:
    """Pass frames through, printing steps/s and vehicle counts to stderr every ``every`` s (wall)."""

    def __init__(self, frames: Iterable, total_steps: int, *, quiet: bool, every: float = 5.0) -> None:
        self.frames, self.total, self.quiet, self.every = frames, total_steps, quiet, every
        self.seen: set[str] = set()
        self.steps = 0

    def __iter__(self) -> Iterator:
        start = last = time.perf_counter()
        for f in self.frames:
            self.steps += 1
            self.seen.update(f.ids.tolist())
            now = time.perf_counter()
            if not self.quiet and (now - last >= self.every or self.steps == self.total):
                last = now
                rate = self.steps / max(now - start, 1e-9)
                print(f"  t={f.time:8.1f} s  step {self.steps}/{self.total} "
                      f"({100 * self.steps / max(self.total, 1):3.0f} %)  {rate:6.0f} steps/s  "
                      f"{len(f):3d} now  {len(self.seen)} seen", file=sys.stderr, flush=True)
            yield f


def _simulate(args: argparse.Namespace) -> int:
    from recognizer.errors import UserError
    from ogrit_sim.recordings import OPENDD_FRAME_PERIOD, SAFE_RECORDING_ID, Recording, write_recording
    from recognizer.scenario import clip_to_recorded_area, load_scenario
    from ogrit_sim.bridge import Simulation

    sc = load_scenario(args.scenario)
    step = OPENDD_FRAME_PERIOD if sc.dataset == "opendd" else 1.0 / sc.frame.frame_rate
    rid = default_recording_id(sc.dataset, args.seed) if args.recording_id is None else args.recording_id
    if not SAFE_RECORDING_ID.fullmatch(rid):  # the id becomes a file name / table name inside --out
        raise UserError(f"--recording-id {rid!r} is not a safe name: use 1 to 64 of A-Z a-z 0-9 _ -")
    from ogrit_sim.demand import total_rate

    rate = total_rate(sc) if args.rate is None else args.rate
    if not args.quiet:
        print(f"simulating {sc.name} ({sc.dataset}) for {args.duration:g} s at {rate:g} veh/h, seed {args.seed}, "
              f"step {step:.4g} s", file=sys.stderr)
    t0 = time.perf_counter()
    with warnings.catch_warnings():  # e.g. "no route passes goal 2": one plain line, not a source dump
        warnings.showwarning = lambda msg, *a, **k: print(f"warning: {msg}", file=sys.stderr)
        with Simulation(sc, seed=args.seed, step_length=step, gui=args.gui, demand=args.duration,
                        rate=args.rate, parked=not args.no_parked) as sim:
            frames = _Progress(clip_to_recorded_area(sim.frames(args.duration), sc), sim.steps_in(args.duration),
                               quiet=args.quiet)
            rec = Recording.from_frames(frames, sc, rid)
    sim_s = time.perf_counter() - t0
    paths = write_recording(rec, args.out, scenario=sc)
    n_veh = sum(1 for t in rec.tracks if not t.parked)
    print(f"{sc.name}: {n_veh} vehicles ({len(rec.tracks)} tracks) in {args.duration:g} s simulated "
          f"({sim_s:.1f} s wall); wrote {', '.join(str(p) for p in paths)}")
    return 0
