"""``ogrit-sim map NAME --out PNG`` and ``ogrit-sim goals SCENARIO --x X --y Y --heading-deg H [--json]``.

``--json`` prints the goals as one JSON list on stdout; ``--json-out PATH`` writes it to a file.
"""

from __future__ import annotations

import math

from ogrit_sim.commands.args import MAX_DPI, add_json_options, dpi_int, emit_json, finite_float, out_file, positive_int


def register(sub) -> None:
    p = sub.add_parser("map", help="draw a scenario's network, goals and buildings to a PNG")
    p.add_argument("name", metavar="NAME", help="scenario name or .toml file, or a .net.xml network")
    p.add_argument("--out", required=True, type=out_file, metavar="PNG", help="output PNG file")
    p.add_argument("--dpi", type=dpi_int, default=150, metavar="N",
                   help=f"resolution [dots per inch], 10 to {MAX_DPI} (default 150)")
    p.set_defaults(handler=_map)

    g = sub.add_parser("goals", help="print the goals generated for a vehicle at a pose")
    g.add_argument("scenario", metavar="SCENARIO", help="scenario name or .toml file")
    g.add_argument("--x", type=finite_float, required=True, help="position x [m] (scenario frame)")
    g.add_argument("--y", type=finite_float, required=True, help="position y [m] (scenario frame)")
    g.add_argument("--heading-deg", type=finite_float, required=True,
                   help="heading [deg], counter-clockwise from +x")
    g.add_argument("--max-depth", type=positive_int, default=None, metavar="N",
                   help="search depth in lanes (default 40)")
    add_json_options(g, "the goals (a list of {x, y, type, lane_path, scenario_goal, path_length, exit_number})")
    g.set_defaults(handler=_goals)


def _map(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    from recognizer.scenario import load_scenario
    from recognizer.map import RoadMap
    from recognizer.plotting import save_map

    if str(args.name).endswith(".net.xml"):
        scenario, road_map = None, RoadMap.from_net(args.name)
    else:
        scenario = load_scenario(args.name)
        road_map = RoadMap.from_scenario(scenario)
    out = save_map(road_map, args.out, scenario=scenario, dpi=args.dpi)
    print(f"wrote {out}")
    return 0


def goals_as_dicts(goals) -> list[dict]:
    """The JSON form of goals: x, y, type, lane_path, scenario_goal, path_length, exit_number."""
    return [{"x": round(g.x, 3), "y": round(g.y, 3), "type": g.type, "lane_path": list(g.lane_path),
             "scenario_goal": g.scenario_goal, "path_length": round(g.path_length, 3),
             "exit_number": g.exit_number} for g in goals]


def _goals(args) -> int:
    from recognizer.scenario import load_scenario
    from recognizer.goals import DEFAULT_MAX_DEPTH, generate_goals
    from recognizer.map import RoadMap

    scenario = load_scenario(args.scenario)
    road_map = RoadMap.from_scenario(scenario)
    goals = generate_goals(road_map, args.x, args.y, math.radians(args.heading_deg), scenario=scenario,
                           max_depth=args.max_depth or DEFAULT_MAX_DEPTH)
    rows = goals_as_dicts(goals)
    import json

    emit_json(args, rows, json.dumps(rows))
    if args.json:
        return 0
    print(f"{'#':>2} {'x':>9} {'y':>9} {'type':<16} {'scenario':>8} {'path [m]':>9}  lanes")
    for i, r in enumerate(rows):
        sg = "-" if r["scenario_goal"] is None else str(r["scenario_goal"])
        print(f"{i:>2} {r['x']:>9.2f} {r['y']:>9.2f} {r['type']:<16} {sg:>8} {r['path_length']:>9.1f}  "
              f"{' '.join(r['lane_path'])}")
    return 0
