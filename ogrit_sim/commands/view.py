"""``ogrit-sim view``: one self-contained HTML page to scrub through what an ego saw and inferred.

Sources (exactly one):

* ``view SCENARIO RECORDING --model M.json [--model M2.json] [--ego ID] [--start S] [--duration S]``:
  a window of an inD/rounD/openDD recording (``--take`` names an openDD take or a recording in a
  folder); with ``--replay`` the recording is driven through SUMO first (``ogrit-sim replay``);
* ``view SCENARIO --simulate --seed N [--rate VEH_H] ...``: the scenario's simulated traffic;
* ``view --episode FILE``: a closed-loop episode of ``experiment closed-loop`` (its episode file,
  or the folder holding it), run again from its seed with the policy's recognizer
  (:mod:`ogrit_sim.viewer.episode`); ``render-episode --format html`` writes the same page.

Every car and truck/bus is an ego (``--ego ID``, repeatable, keeps only those): the page shows the
chosen ego's occluded region and its posteriors of the vehicle clicked, for every model, inferred
``--posterior-hz`` times a second. Everything is checked before anything runs: a missing file, a
model that does not match the scenario, an ego not in the window, a bad window is one line and exit
code 2, and nothing is written.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from ogrit_sim.commands.args import finite_nonnegative_float, finite_positive_float, out_file, seed_int

DEFAULT_POSTERIOR_HZ = 5.0  # [1/s]


def _html(text: str) -> Path:
    p = out_file(text)
    if p.suffix.lower() not in (".html", ".htm"):
        raise argparse.ArgumentTypeError(f"{p}: the view is an HTML page: give a .html file name")
    return p


def register(sub) -> None:
    p = sub.add_parser("view", help="an interactive view of a recording, simulation, replay or episode (HTML)",
                       description="Write one self-contained HTML page (open it from disk in any browser) "
                                   "showing the map, every road user, the ego's occluded region and the goal "
                                   "posteriors of each model, with a timeline to scrub.")
    p.add_argument("scenario", nargs="?", metavar="SCENARIO", help="scenario name (heckstrasse, ...) or .toml path")
    p.add_argument("recording", nargs="?", metavar="RECORDING",
                   help="recording folder, NN_tracks.csv file or openDD .sqlite")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--simulate", action="store_true", help="simulate the scenario's traffic (seeded by --seed)")
    src.add_argument("--replay", action="store_true", help="drive RECORDING through SUMO first")
    src.add_argument("--episode", type=Path, metavar="FILE", default=None,
                     help="a closed-loop episode file of experiment closed-loop (or its folder)")
    p.add_argument("--model", type=Path, action="append", default=[], metavar="M.json",
                   help="recognizer model file (repeatable: one posterior chart per model)")
    p.add_argument("--ego", action="append", default=None, metavar="ID",
                   help="the vehicle(s) whose view is computed (repeatable; default: every car and truck/bus)")
    p.add_argument("--start", type=finite_nonnegative_float, default=None, metavar="S",
                   help="start of the window [s] (default: the recording's start; 30 s into a simulation)")
    p.add_argument("--duration", type=finite_positive_float, default=None, metavar="S",
                   help="length of the window [s] (default 60, at most 600)")
    p.add_argument("--take", default=None, metavar="ID", help="recording id in a folder, or the openDD take")
    p.add_argument("--seed", type=seed_int, default=0, metavar="N", help="SUMO seed (0 <= N < 2**31; default 0)")
    p.add_argument("--rate", type=finite_positive_float, default=None, metavar="VEH_H",
                   help="--simulate: insertion rate [veh/h] (default: the scenario's)")
    p.add_argument("--posterior-hz", type=finite_positive_float, default=DEFAULT_POSTERIOR_HZ, metavar="HZ",
                   help=f"posteriors inferred this often [1/s] (default {DEFAULT_POSTERIOR_HZ:g})")
    p.add_argument("--out", type=_html, required=True, metavar="FILE.html", help="the page to write")
    p.set_defaults(handler=_view)


def _view(args: argparse.Namespace) -> int:
    from recognizer.errors import UserError

    if args.episode is not None:
        if args.scenario or args.recording:
            raise UserError("--episode takes the scenario and traffic from the episode file: give no SCENARIO "
                            "or RECORDING")
        given = [f for f, v in (("--ego", args.ego), ("--start", args.start), ("--duration", args.duration),
                                ("--take", args.take), ("--rate", args.rate)) if v is not None]
        if given:
            raise UserError(f"--episode: the episode file sets the ego and its time: {', '.join(given)} cannot "
                            "be given with it")
        from ogrit_sim.commands.episode import view_episode_file

        path, n = view_episode_file(args.episode, args.out, models=args.model)
        print(f"{args.episode}: {n} frames; wrote {path}")
        return 0
    if not args.scenario:
        raise UserError("name a SCENARIO (and a RECORDING, or --simulate), or give --episode FILE")
    if args.simulate and args.recording:
        raise UserError("--simulate makes its own traffic: give no RECORDING")
    if not args.simulate and not args.recording:
        raise UserError("give a RECORDING (folder, NN_tracks.csv or .sqlite), or --simulate")
    if args.rate is not None and not args.simulate:
        raise UserError("--rate is the insertion rate of --simulate: a recording has its own traffic")
    if args.simulate and args.take is not None:
        raise UserError("--take names a recording in RECORDING: --simulate has none")
    path, n, egos = write_recording_view(args)
    print(f"{args.scenario}: {n} frames, {egos} ego(s), models {', '.join(p.stem for p in args.model) or 'none'}; "
          f"wrote {path}")
    return 0


def replayed_frames(scenario, path: str | Path, *, take: str | None = None, start: float | None = None,
                    duration: float | None = None, seed: int = 0) -> tuple[list, dict[str, Any]]:
    """The window of the recording replayed through SUMO (from the recording's start: SUMO has to
    place every road user from its first frame)."""
    import importlib

    from ogrit_sim.viewer import read as read_recording_of, recording_window

    # as commands.simulate registers `replay`: ogrit_sim.replay imports these commands' argument types
    # for its own CLI, so a plain import here would close a cycle between the two packages
    Replayer = importlib.import_module("ogrit_sim.replay").Replayer

    rec = read_recording_of(scenario, path, take)
    first, stop = recording_window(rec, start, duration)
    replayer = Replayer(scenario, rec, vru="obstacles", duration=(stop - rec.first_frame) / rec.frame_rate,
                        seed=seed)
    frames = [f for f in replayer.frames() if f.frame >= first]
    return frames, {"source": "replay through SUMO", "recording": f"{Path(path).name} ({rec.dataset} "
                    f"{rec.recording_id})", "window": f"{first / rec.frame_rate:g} to {stop / rec.frame_rate:g} s",
                    "replay": replayer.report.format().splitlines()[0] if replayer.report else ""}


def write_recording_view(args: argparse.Namespace) -> tuple[Path, int, int]:
    """The page of a recording, replay or simulation (``args`` as parsed); (path, frames, egos)."""
    from ogrit_sim.viewer import (check_egos, check_window, load_models, recognize, recorded_frames,
                                  simulated_frames, write_view)
    from recognizer.map import RoadMap
    from recognizer.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    check_window(args.start, args.duration)
    models = load_models(args.model, scenario)  # every model checked before the traffic is read or run
    road_map = RoadMap.from_scenario(scenario)
    if args.simulate:
        frames, source = simulated_frames(scenario, seed=args.seed, start=args.start, duration=args.duration,
                                          rate=args.rate)
        where = f"the simulation (seed {args.seed}) in {source['window']}"
    elif args.replay:
        frames, source = replayed_frames(scenario, args.recording, take=args.take, start=args.start,
                                         duration=args.duration, seed=args.seed)
        where = f"the replayed recording in {source['window']}"
    else:
        frames, source = recorded_frames(scenario, args.recording, take=args.take, start=args.start,
                                         duration=args.duration)
        where = f"the recording in {source['window']}"
    check_egos(frames, args.ego, where)
    dt = (frames[-1].time - frames[0].time) / max(len(frames) - 1, 1) if len(frames) > 1 else 0.04
    period = max(1, int(round(1.0 / (args.posterior_hz * dt)))) if dt > 0 else 1
    trace = recognize(frames, scenario, road_map, models, egos=args.ego, period=period,
                      progress=sys.stderr.isatty(), total=len(frames))
    source = {**source, "models": ", ".join(f"{n} ({m.name})" for n, m in models.items()) or "none"}
    title = f"{scenario.name}: {source['source']}, {source['window']}"
    write_view(args.out, trace, road_map, title=title, source=source)
    return Path(args.out), len(frames), len(trace.egos())


__all__ = ["register", "write_recording_view", "replayed_frames", "DEFAULT_POSTERIOR_HZ"]
