"""``ogrit-sim replay SCENARIO RECORDING``: drive a recording through SUMO and report fidelity (registered by
:mod:`ogrit_sim.commands.simulate`)."""

from __future__ import annotations

import argparse

from ogrit_sim.commands.args import add_json_options, emit_json, finite_positive_float, seed_int


def register_replay(sub) -> argparse.ArgumentParser:
    """Add the ``replay`` subcommand to ``sub`` (an argparse subparsers object)."""
    p = sub.add_parser("replay", help="drive a recorded inD/rounD/openDD recording through SUMO",
                       description="Replay every recorded road user through SUMO (moveToXY each frame) "
                                   "and report the fidelity: position error, lane mismatches, vehicles "
                                   "SUMO could not place.")
    p.add_argument("scenario", metavar="SCENARIO", help="scenario name (heckstrasse, rdb1, ...) or .toml path")
    p.add_argument("recording", metavar="RECORDING", help="folder with NN_*.csv, an NN_tracks.csv file, or an openDD .sqlite")
    p.add_argument("--take", default=None, metavar="ID",
                   help="recording id in a folder, or the openDD table (take) name (default: the only one)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--drop-vru", dest="vru", action="store_const", const="drop",
                   help="leave pedestrians and bicycles out")
    g.add_argument("--vru-as-obstacles", dest="vru", action="store_const", const="obstacles",
                   help="replay pedestrians and bicycles as obstacles (default)")
    p.set_defaults(vru="obstacles")
    p.add_argument("--duration", type=finite_positive_float, default=None, metavar="S",
                   help="replay at most S seconds (default: the whole recording)")
    p.add_argument("--keep-route", type=int, choices=(1, 2), default=2,
                   help="moveToXY keepRoute: 2 exact position (default), 1 mapped onto the track's route")
    p.add_argument("--sumo-driven", type=int, action="append", default=[], metavar="TRACK_ID",
                   help="let SUMO drive this recorded track after inserting it (repeatable)")
    p.add_argument("--ego", type=float, nargs=4, metavar=("X0", "Y0", "X1", "Y1"), default=None,
                   help="add an extra SUMO-driven vehicle 'ego' from (X0, Y0) to (X1, Y1) [m]")
    p.add_argument("--ego-depart", type=float, default=0.0, metavar="S", help="ego insertion time [s] (default 0)")
    p.add_argument("--seed", type=seed_int, default=0, metavar="N", help="SUMO seed (0 <= N < 2**31; default 0)")
    p.add_argument("--gui", action="store_true", help="show sumo-gui (TraCI)")
    p.add_argument("--no-lane-check", action="store_true", help="skip the lane comparison (faster)")
    add_json_options(p, "the report")
    p.set_defaults(handler=_replay)
    return p


def _replay(args) -> int:
    from ogrit_sim.recordings import read_recording
    from ogrit_sim.replay import EgoSpec, replay
    from recognizer.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    rec = read_recording(args.recording, scenario, recording_id=args.take)
    ego = None
    if args.ego is not None:
        x0, y0, x1, y1 = args.ego
        ego = EgoSpec((x0, y0), (x1, y1), depart=args.ego_depart)
    report = replay(scenario, rec, vru=args.vru, keep_route=args.keep_route, duration=args.duration,
                    sumo_driven=args.sumo_driven, ego=ego, seed=args.seed, gui=args.gui,
                    check_lanes=not args.no_lane_check)
    if not args.json:  # --json: stdout is the JSON report alone
        print(report.format())
    emit_json(args, None, report.to_json())
    return 0
