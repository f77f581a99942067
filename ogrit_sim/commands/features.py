"""``ogrit-sim features SCENARIO --vehicle X,Y,HEADING_DEG,SPEED [--vehicle ...] [--ego N] [--json]``.

The first vehicle is the target, the others traffic. All stand still at their poses for
1 s of history (25 Hz, so heading_change_1s is 0 and target_1s_occluded false when seen)
with the given speed [m/s]. One entry per generated goal of the target::

    {"goal": {"x", "y", "type"}, "features": {name: value}, "indicators": {name: bool}}

Indicators are those of vehicle N's view with ``--ego N`` (the scenario's buildings and
the other vehicles occlude; N counts the vehicles from 0, the target); without ``--ego``
they are those of a view that misses nothing (all false). The frames go through the
online recognizer (:class:`recognizer.pipeline.Recognizer`), the same path as inference.

The vehicles are checked as a recording's tracks are (:mod:`ogrit_sim.recordings`), each failure one
line before anything runs: positions within ``MAX_COORD`` [m], ``0 <= speed <= MAX_SPEED`` [m/s] (a
vehicle drives along its heading: give a reversing one the opposite heading), ``|heading| <= 720`` deg;
at most :data:`MAX_VEHICLES`; every vehicle on a driving lane that runs its way (as the target's goals
need: within 3 m and 45 deg); no two boxes (4.5 x 1.8 m) overlapping.
"""

from __future__ import annotations

import argparse
import json
import math

import numpy as np

RATE = 25.0      # [Hz]
HISTORY = 1.0    # [s]
CAR = (4.5, 1.8)  # [m] length, width of every vehicle
MAX_VEHICLES = 100
"""Most ``--vehicle`` options (a recorded scene holds a few dozen vehicles; the time grows with the square)."""
MAX_HEADING_DEG = 720.0  # [deg] as the recordings' heading column
MIN_OVERLAP = 1e-4  # [m^2] boxes that share more area than this overlap (touching bumpers do not)


def register(sub) -> None:
    p = sub.add_parser("features", help="print the OGRIT features of a vehicle at a pose, per generated goal")
    p.add_argument("scenario", metavar="SCENARIO", help="scenario name or .toml file")
    p.add_argument("--vehicle", action=_AppendVehicle, type=_vehicle, required=True, metavar="X,Y,HEADING_DEG,SPEED",
                   help="a vehicle: position [m] (scenario frame), heading [deg] counter-clockwise from +x and "
                        "speed [m/s]; the first is the target, the others traffic (repeat the option)")
    p.add_argument("--ego", type=int, default=None, metavar="N",
                   help="indicators from the view of vehicle N (0 is the target, 1 the next --vehicle, ...)")
    p.add_argument("--json", action="store_true", help="print a JSON list (the default prints a table)")
    p.set_defaults(handler=_features)


class _AppendVehicle(argparse._AppendAction):
    """``append``, refusing the option's ``MAX_VEHICLES + 1``-th use at once (argparse's parse is
    quadratic in the number of options: 10,000 of them took 9 s before any check)."""

    def __call__(self, parser, namespace, values, option_string=None):
        if len(getattr(namespace, self.dest, None) or ()) >= MAX_VEHICLES:
            raise argparse.ArgumentError(self, f"given more than {MAX_VEHICLES} times: at most {MAX_VEHICLES} vehicles")
        super().__call__(parser, namespace, values, option_string)


def _vehicle(text: str) -> tuple[float, float, float, float]:
    parts = text.split(",")
    try:
        if len(parts) != 4:
            raise ValueError
        x, y, h, v = (float(p) for p in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: expected X,Y,HEADING_DEG,SPEED (four numbers)") from None
    if not all(math.isfinite(a) for a in (x, y, h, v)):
        raise argparse.ArgumentTypeError(f"{text!r}: numbers must be finite")
    from ogrit_sim.recordings import MAX_COORD, MAX_SPEED

    if max(abs(x), abs(y)) > MAX_COORD:
        raise argparse.ArgumentTypeError(f"{text!r}: position must be within {MAX_COORD:g} m of the origin")
    if abs(h) > MAX_HEADING_DEG:
        raise argparse.ArgumentTypeError(f"{text!r}: heading must be in [-{MAX_HEADING_DEG:g}, {MAX_HEADING_DEG:g}] deg")
    if not 0.0 <= v <= MAX_SPEED:
        raise argparse.ArgumentTypeError(f"{text!r}: speed must be in [0, {MAX_SPEED:g}] m/s (a vehicle drives along "
                                         "its heading; a reversing one: give the opposite heading)")
    return x, y, math.radians(h), v


def check_vehicles(road_map, vehicles) -> None:
    """UserError (one line naming the vehicle) unless there are at most :data:`MAX_VEHICLES`, each on a
    driving lane that runs its way (within 3 m and 45 deg, as for the target's goals) and no two boxes
    overlap; ``vehicles`` [(x [m], y [m], heading [rad], speed [m/s])] as parsed."""
    import shapely

    from recognizer.errors import UserError
    from recognizer.map import MapError

    if len(vehicles) > MAX_VEHICLES:
        raise UserError(f"--vehicle given {len(vehicles)} times: at most {MAX_VEHICLES} vehicles")
    x, y, h, _ = (np.array(c, dtype=float) for c in zip(*vehicles))
    lanes = road_map.nearest_lanes(np.column_stack([x, y]), h)
    for i in (i for i, found in enumerate(lanes) if not found):
        try:
            road_map.locate(x[i], y[i], h[i])
        except MapError as e:
            raise UserError(f"vehicle {i} ({_role(i)}): {e}") from None
    frame = static_frames(vehicles)[0]
    boxes = shapely.polygons(np.asarray(frame.corners()))
    pairs = shapely.STRtree(boxes).query(boxes, predicate="intersects")
    pairs = pairs[:, pairs[0] < pairs[1]]
    if pairs.shape[1]:
        shared = shapely.area(shapely.intersection(boxes[pairs[0]], boxes[pairs[1]]))
        hit = np.flatnonzero(shared > MIN_OVERLAP)
        if len(hit):
            i, j = (int(k) for k in pairs[:, hit[0]])
            raise UserError(f"vehicle {i} ({_role(i)}) at ({x[i]:.2f}, {y[i]:.2f}) and vehicle {j} ({_role(j)}) at "
                            f"({x[j]:.2f}, {y[j]:.2f}) overlap ({shared[hit[0]]:.2f} m^2 of their {CAR[0]:g} x "
                            f"{CAR[1]:g} m boxes)")


def _role(i: int) -> str:
    return "the target" if i == 0 else "traffic"


def static_frames(vehicles) -> list:
    """1 s of frames at ``RATE`` with every vehicle (x, y, heading [rad], speed) standing still;
    ids "0", "1", ... in order."""
    from recognizer.frame import Frame

    n = len(vehicles)
    x, y, h, v = (np.array(c, dtype=float) for c in zip(*vehicles))
    ids = np.array([str(i) for i in range(n)], dtype=object)
    cls = np.full(n, "car", dtype=object)
    lane = np.full(n, "", dtype=object)
    return [Frame(k / RATE, ids, x, y, h, v, np.zeros(n), np.full(n, CAR[0]), np.full(n, CAR[1]), cls, lane)
            for k in range(int(round(HISTORY * RATE)) + 1)]


def _clear_view():
    """A detector whose view misses nothing: no occluded region, nobody hidden, unlimited range
    (defined here, not at import, so that ``ogrit-sim --help`` does not load shapely)."""
    from recognizer.occlusion import OcclusionDetector, OcclusionResult

    class ClearView(OcclusionDetector):
        def for_frame(self, frame, ego_id: str, *, skip: bool = True) -> OcclusionResult:
            e = frame.index(ego_id)
            clear = self.occluded((frame.x[e], frame.y[e]), np.zeros((0, 4, 2)))
            return OcclusionResult(clear.ego_xy, clear.radius, np.zeros(len(frame), bool), clear.shadows)

    return ClearView([], radius=1e9)


class _Capture:
    """A stand-in model that keeps the query table the recognizer builds (uniform posterior)."""

    samples = None

    def predict_proba(self, samples):
        self.samples = samples
        return np.full(len(samples), 1.0 / max(len(samples), 1))


def feature_rows(scenario, road_map, vehicles, ego: int | None) -> list[dict]:
    """The JSON rows (see the module docstring) for ``vehicles`` [(x, y, heading [rad], speed)]."""
    from recognizer.errors import UserError
    from recognizer.goals import generate_goals
    from recognizer.occlusion import OcclusionDetector
    from recognizer.pipeline import Recognizer
    from recognizer.schema import BASE_FEATURES, INDICATOR_FEATURES

    if ego is not None and not 1 <= ego < len(vehicles):
        raise UserError(f"--ego {ego}: expected a vehicle number 1..{len(vehicles) - 1} (0 is the target)"
                        if len(vehicles) > 1 else f"--ego {ego}: give the ego as a second --vehicle")
    check_vehicles(road_map, vehicles)
    x, y, h, _ = vehicles[0]
    generate_goals(road_map, x, y, h, scenario=scenario)  # MapError (off the network) as for `goals`
    frames = static_frames(vehicles)
    if ego is None:  # an observer that sees everything
        frames = [_with_observer(f, x, y) for f in frames]
        detector, ego_id = _clear_view(), "observer"
    else:
        detector, ego_id = OcclusionDetector.from_scenario(scenario), str(ego)
    model = _Capture()
    rec = Recognizer(model, road_map, scenario, detector=detector, scenario_goals_only=False, all_features=True)
    for f in frames:
        rec.observe(f, egos=[ego_id])
    out = rec.infer(ego_id, targets=["0"])
    if "0" not in out:
        why = rec.skipped.get("0", "no goal ahead")
        raise UserError(f"target (vehicle 0) at ({x:.2f}, {y:.2f}): {why}")
    s = model.samples
    rows = []
    for i, (goal, _) in enumerate(out["0"]):
        rows.append({"goal": {"x": round(goal.x, 3), "y": round(goal.y, 3), "type": goal.type},
                     "features": {f: float(s[f][i]) for f in BASE_FEATURES},
                     "indicators": {f: bool(s[f][i] > 0.5) for f in INDICATOR_FEATURES}})
    return rows


def _with_observer(frame, x: float, y: float):
    """``frame`` plus a zero-size "observer" at (x, y), a pedestrian: neither a target, nor
    traffic for the base features, nor an obstacle."""
    from recognizer.frame import Frame

    def add(a, v):
        return np.append(a, np.array([v], dtype=a.dtype))

    return Frame(frame.time, add(frame.ids, "observer"), add(frame.x, x), add(frame.y, y),
                 add(frame.heading, 0.0), add(frame.speed, 0.0), add(frame.acceleration, 0.0),
                 add(frame.length, 0.0), add(frame.width, 0.0), add(frame.cls, "pedestrian"), add(frame.lane, ""))


def _features(args) -> int:
    from recognizer.map import RoadMap
    from recognizer.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    road_map = RoadMap.from_scenario(scenario)
    rows = feature_rows(scenario, road_map, args.vehicle, args.ego)
    if args.json:
        print(json.dumps(rows))
        return 0
    for i, r in enumerate(rows):
        g = r["goal"]
        print(f"goal {i}: {g['type']} at ({g['x']:.2f}, {g['y']:.2f})")
        for name, value in r["features"].items():
            print(f"  {name:<26} {value:10.3f}")
        missing = [n for n, b in r["indicators"].items() if b]
        print(f"  missing: {', '.join(missing) if missing else '-'}")
    return 0
