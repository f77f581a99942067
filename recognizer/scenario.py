"""Scenario files: typed, frozen configuration loaded from ``scenarios/NAME.toml``.

A scenario names its dataset kind (``ind``, ``round`` or ``opendd``), its coordinate
frame, its SUMO network, the goals with their possible goal types, the building
polygons (static occluders), the recording split, the traffic demand, the area the
drone recorded (``recorded_area``: datasets are clipped to it, the network may reach
beyond) and the closed-loop cases (``[[cases]]``: :class:`ClosedLoopCase`). Every
table rejects unknown keys; a bad file raises :class:`ScenarioError` naming the
file, the key and the problem.

>>> s = load_scenario("heckstrasse")
>>> s.dataset, len(s.goals), s.goals[0].types
('ind', 3, ('enter-right', 'straight-on'))
"""

from __future__ import annotations

import dataclasses
import math
import re
import sys
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any, Mapping, Sequence
from recognizer.errors import OgritSimError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

from recognizer.paths import networks_dir, scenarios_dir
from recognizer.schema import GOAL_TYPES  # noqa: F401  (re-exported: recognizer.scenario.GOAL_TYPES)

DATASET_KINDS = ("ind", "round", "opendd")
CASE_NAME = re.compile(r"[a-z0-9_-]{1,32}")
CASE_KINDS = ("crossing", "right_turn", "hidden_oncoming", "roundabout_entry")
"""Closed-loop case kinds: (a) a minor-road crossing with a major-road vehicle that may turn in or go
straight, (b) a right turn from the minor road with an oncoming vehicle that may turn left into the
same lane, (c) the paper's case: a vehicle waits at the junction for an oncoming vehicle the ego
cannot see, (d) a roundabout entry with a ring vehicle that may exit before it."""


class ScenarioError(OgritSimError, ValueError):
    """A scenario file is missing, unknown or malformed."""


@dataclass(frozen=True)
class CoordinateFrame:
    """Coordinate frame of the scenario's recordings and network.

    inD / rounD: local metres of the drone recording (y negative in the scene),
    with the geographic origin ``lat_origin``/``lon_origin`` [deg].
    openDD: UTM [m] minus ``map_center_utm``.
    """

    frame_rate: float  # [Hz]
    lat_origin: float | None = None  # [deg]
    lon_origin: float | None = None  # [deg]
    location_id: int | None = None
    map_center_utm: tuple[float, float] | None = None  # [m]


@dataclass(frozen=True)
class ScenarioGoal:
    """A goal location of the scenario: a point [m] and the goal types it can have."""

    x: float
    y: float
    types: tuple[str, ...]
    prior: float | None = None


@dataclass(frozen=True)
class Split:
    """Recording ids held out for training, validation and test."""

    train: tuple[str, ...] = ()
    valid: tuple[str, ...] = ()
    test: tuple[str, ...] = ()

    def of(self, part: str) -> tuple[str, ...]:
        if part not in ("train", "valid", "test"):
            raise ValueError(f"unknown split part {part!r} (train, valid, test)")
        return getattr(self, part)

    @property
    def all(self) -> tuple[str, ...]:
        return tuple(sorted(set(self.train) | set(self.valid) | set(self.test)))


@dataclass(frozen=True)
class ReachablePair:
    """A start point and a goal point [m] that the real place connects."""

    start: tuple[float, float]
    goal: tuple[float, float]


@dataclass(frozen=True)
class ParkedVehicle:
    """A static vehicle used as an occluder: box centre [m], heading [rad], size [m]."""

    x: float
    y: float
    heading: float
    length: float = 4.5
    width: float = 1.8


@dataclass(frozen=True)
class DemandConfig:
    """Traffic demand of a scenario (see :mod:`ogrit_sim.demand.generation`): how many vehicles
    arrive, of which classes, where. How they drive is :class:`DriverConfig`.

    Every field has a default so that an empty ``[demand]`` table is valid.
    """

    rate_veh_h: float = 900.0  # [veh/h] insertion rate summed over all entries
    truck_share: float = 0.05  # fraction of trucks/buses
    slip_road_share: float = 0.85  # of the drivers turning to a slip-road goal, those using the slip road
    speed_limit: float = 13.89  # [m/s]
    car_length: float = 4.5  # [m] mean length of a car (normal, clipped to +-5/3 deviations)
    car_length_dev: float = 0.3  # [m]
    car_width: float = 1.85  # [m] mean width of a car (normal, clipped to +-15/8 deviations)
    car_width_dev: float = 0.08  # [m]
    parked_vehicles: tuple[ParkedVehicle, ...] = ()


@dataclass(frozen=True)
class RecordedArea:
    """The area a drone recording of the scenario covers: ``x`` and ``y`` ranges [m]. Recordings
    written from simulations and the extraction's Frame stream keep only the vehicles whose centre
    lies inside (the network may extend beyond it, so that traffic arrives at realistic speeds)."""

    x: tuple[float, float]
    y: tuple[float, float]

    def contains(self, x, y):
        """(n,) bool: the points (x, y) [m] lie inside the area."""
        import numpy as np

        x, y = np.asarray(x, float), np.asarray(y, float)
        return (x >= self.x[0]) & (x <= self.x[1]) & (y >= self.y[0]) & (y <= self.y[1])

    def clip(self, frame):
        """The :class:`recognizer.frame.Frame` with only the rows whose centre lies inside the area."""
        keep = self.contains(frame.x, frame.y)
        return frame if bool(keep.all()) else frame.subset(keep)


def clip_to_recorded_area(frames, scenario):
    """``frames`` (an iterable of Frames) clipped to ``scenario.recorded_area`` (unchanged without one)."""
    area = scenario.recorded_area
    for f in frames:
        yield f if area is None else area.clip(f)


@dataclass(frozen=True)
class ScriptedVehicle:
    """The scripted vehicle of a closed-loop case: two routes (SUMO edges, through the case's junction)
    that share their approach, one whose junction path conflicts with the ego's and one whose path
    does not; each episode draws one of them (50/50, seeded)."""

    conflicting: tuple[str, ...]
    other: tuple[str, ...]


@dataclass(frozen=True)
class Companion:
    """A second scripted vehicle (case kind ``hidden_oncoming``): on ``route`` (SUMO edges), timed to
    reach its stop line ``lead`` [s] before the scripted vehicle reaches its conflict point, so that it
    waits there for it."""

    route: tuple[str, ...]
    lead: float = 3.0  # [s]


@dataclass(frozen=True)
class ClosedLoopCase:
    """One case of the closed-loop catalogue (see :data:`CASE_KINDS`): the ego's fixed route (SUMO
    edges; the first junction it crosses is the case's junction; routes are extended up and
    downstream while the road does not branch), the scripted vehicle and, for ``hidden_oncoming``,
    the companion."""

    name: str
    kind: str
    ego: tuple[str, ...]
    scripted: ScriptedVehicle
    companion: Companion | None = None
    description: str = ""


@dataclass(frozen=True)
class DriverConfig:
    """How the scenario's drivers drive (``[drivers]``; see :mod:`ogrit_sim.demand.generation`).

    Every vehicle gets its own SUMO vType with SUMO's Extended Intelligent Driver Model (EIDM,
    jerk-limited, no per-step noise): each ``X`` with an ``X_dev`` is drawn per driver from a normal
    distribution of that mean and standard deviation (clipped to 2.5 deviations and to physical
    limits). ``accel``, ``decel``, ``tau``, ``min_gap`` and ``reaction_time`` are the cars' (EIDM's a,
    b, T, s0 and treaction); trucks and buses use ``truck_accel`` / ``truck_decel`` and the offsets.
    ``turn_lat_acc`` is the lateral acceleration the turns are driven at: the networks' junction
    speeds are built for :data:`recognizer.map.turns.TURN_LAT_ACC`; another value rescales them
    when a simulation starts. ``gap_acceptance`` is the time gap [s] a driver on a minor road
    accepts in front of a foe (SUMO's ``jmTimegapMinor``). Sources of the defaults:
    ``docs/guide/traffic.md``. Every field has a default so that an empty table is valid.
    """

    speed_factor_mean: float = 1.0  # [-] desired speed / speed limit
    speed_factor_dev: float = 0.1
    accel: float = 2.0  # [m/s^2] maximum acceleration (EIDM a)
    accel_dev: float = 0.3
    decel: float = 2.5  # [m/s^2] comfortable deceleration (EIDM b)
    decel_dev: float = 0.3
    tau: float = 1.0  # [s] desired time headway (EIDM T)
    tau_dev: float = 0.2
    min_gap: float = 2.0  # [m] standstill gap (EIDM s0)
    min_gap_dev: float = 0.4
    reaction_time: float = 0.5  # [s] EIDM treaction
    reaction_time_dev: float = 0.1
    turn_lat_acc: float = 3.0  # [m/s^2]
    gap_acceptance: float = 1.0  # [s] jmTimegapMinor
    gap_acceptance_dev: float = 0.25
    impatience: float = 0.3  # [-] SUMO impatience (mean; 0.2 deviation)
    lat_variation: float = 0.3  # [m] std of the lateral offset in the lane (sublane model)
    late_lane_change_share: float = 0.2  # fraction of drivers that change lane late
    truck_accel: float = 1.1  # [m/s^2]
    truck_decel: float = 2.0  # [m/s^2]
    truck_speed_factor_offset: float = -0.1  # [-] added to a truck's speed factor
    truck_tau_offset: float = 0.2  # [s]
    truck_min_gap_offset: float = 0.5  # [m]


@dataclass(frozen=True)
class Scenario:
    """One of the paper's scenarios (or a user's own)."""

    name: str
    dataset: str
    network: str
    goal_threshold: float  # [m]
    frame: CoordinateFrame
    split: Split
    goals: tuple[ScenarioGoal, ...]
    buildings: tuple[tuple[tuple[float, float], ...], ...] = ()
    reachable_pairs: tuple[ReachablePair, ...] = ()
    slip_road_goals: tuple[int, ...] = ()  # indices of goals reached through a slip road
    demand: DemandConfig = field(default_factory=DemandConfig)
    recorded_area: RecordedArea | None = None
    cases: tuple[ClosedLoopCase, ...] = ()
    drivers: DriverConfig = field(default_factory=DriverConfig)
    # per entry edge id: arrival rate [veh/h] (replaces the even split of demand.rate_veh_h; ``[entry_rates]``)
    entry_rates: tuple[tuple[str, float], ...] = ()
    # per entry edge id: the share of its drivers heading to each goal, by goal index (``[turning."ENTRY"]``)
    turning: tuple[tuple[str, tuple[float, ...]], ...] = ()
    source: str = ""  # the file it was loaded from
    overlays: tuple[str, ...] = ()  # the overlay files applied to it, in order (see :func:`apply_overlay`)

    def case(self, name: str) -> ClosedLoopCase:
        """The closed-loop case ``name`` (ScenarioError naming the known ones)."""
        for c in self.cases:
            if c.name == name:
                return c
        known = ", ".join(c.name for c in self.cases) or "none"
        raise ScenarioError(f"scenario {self.name!r} has no closed-loop case {name!r} (cases: {known})")

    @property
    def network_path(self) -> Path:
        """Path of the scenario's ``.net.xml``."""
        p = Path(self.network)
        if p.is_absolute():
            return p
        if self.source:
            local = Path(self.source).parent / p
            if local.exists():
                return local
        return networks_dir() / p

    @property
    def goal_points(self):
        """Goal positions as an (n, 2) numpy array [m]."""
        import numpy as np

        return np.array([(g.x, g.y) for g in self.goals], dtype=float)

    @property
    def priors(self) -> tuple[float, ...] | None:
        """Per-goal prior probabilities, or None when the file gives none."""
        if all(g.prior is not None for g in self.goals):
            return tuple(float(g.prior) for g in self.goals)
        return None


# --------------------------------------------------------------------------- loading

def _err(src: str, key: str, problem: str) -> ScenarioError:
    return ScenarioError(f"{src}: key {key!r}: {problem}")


def _number(src: str, key: str, v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise _err(src, key, f"expected a number, got {type(v).__name__} {v!r}")
    if not math.isfinite(float(v)):
        raise _err(src, key, f"expected a finite number, got {v!r}")
    return float(v)


def _point(src: str, key: str, v: Any) -> tuple[float, float]:
    if not isinstance(v, (list, tuple)) or len(v) != 2:
        raise _err(src, key, f"expected a point [x, y], got {v!r}")
    return (_number(src, key, v[0]), _number(src, key, v[1]))


def _build(cls, src: str, prefix: str, table: Any, convert: Mapping[str, Any] | None = None):
    """Build frozen dataclass ``cls`` from a TOML table, rejecting unknown and missing keys."""
    if not isinstance(table, Mapping):
        raise _err(src, prefix, f"expected a table, got {type(table).__name__}")
    known = {f.name: f for f in fields(cls)}
    unknown = sorted(set(table) - set(known) - {"source"})
    if unknown:
        raise _err(src, f"{prefix}.{unknown[0]}" if prefix else unknown[0],
                   f"unknown key (allowed: {', '.join(sorted(known))})")
    kwargs = {}
    for name, f in known.items():
        key = f"{prefix}.{name}" if prefix else name
        if name not in table:
            if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
                raise _err(src, key, "missing required key")
            continue
        v = table[name]
        conv = (convert or {}).get(name)
        if conv is not None:
            v = conv(src, key, v)
        elif f.type in ("float", "float | None"):
            v = _number(src, key, v)
        elif f.type in ("int | None", "int"):
            if isinstance(v, bool) or not isinstance(v, int):
                raise _err(src, key, f"expected an integer, got {v!r}")
        elif f.type == "str":
            if not isinstance(v, str):
                raise _err(src, key, f"expected a string, got {v!r}")
        kwargs[name] = v
    return cls(**kwargs)


def _str_tuple(src, key, v):
    if not isinstance(v, (list, tuple)) or not all(isinstance(x, (str, int)) and not isinstance(x, bool) for x in v):
        raise _err(src, key, f"expected a list of recording ids, got {v!r}")
    return tuple(str(x) for x in v)


def _goal_types(src, key, v):
    if not isinstance(v, (list, tuple)) or not v:
        raise _err(src, key, f"expected a non-empty list of goal types, got {v!r}")
    for t in v:
        if t not in GOAL_TYPES:
            raise _err(src, key, f"unknown goal type {t!r} (known: {', '.join(GOAL_TYPES)})")
    return tuple(v)


def _polygon(src, key, v):
    if not isinstance(v, (list, tuple)) or len(v) < 3:
        raise _err(src, key, f"expected a polygon of at least 3 points, got {v!r}")
    return tuple(_point(src, key, p) for p in v)


def _list_of(cls, convert=None):
    def conv(src, key, v):
        if not isinstance(v, (list, tuple)):
            raise _err(src, key, f"expected an array of tables, got {type(v).__name__}")
        return tuple(_build(cls, src, f"{key}[{i}]", t, convert) for i, t in enumerate(v))
    return conv


def _utm(src, key, v):
    return _point(src, key, v)


def _array(src, key, v):
    if not isinstance(v, (list, tuple)):
        raise _err(src, key, f"expected an array, got {type(v).__name__} {v!r}")
    return v


def _edges(src, key, v):
    if not isinstance(v, (list, tuple)) or len(v) < 2 or not all(isinstance(e, str) and e for e in v):
        raise _err(src, key, f"expected a route: a list of at least 2 SUMO edge ids, got {v!r}")
    return tuple(v)


def _range(src, key, v):
    lo, hi = _point(src, key, v)
    if not lo < hi:
        raise _err(src, key, f"expected [low, high] with low < high, got {v!r}")
    return (lo, hi)


def _case(src, key, v):
    case = _build(ClosedLoopCase, src, key, v, {
        "ego": _edges,
        "scripted": lambda s, k, t: _build(ScriptedVehicle, s, k, t, {"conflicting": _edges, "other": _edges}),
        "companion": lambda s, k, t: _build(Companion, s, k, t, {"route": _edges})})
    if not CASE_NAME.fullmatch(case.name):
        raise _err(src, f"{key}.name", f"{case.name!r} is not a case name: 1 to 32 of a-z 0-9 _ -")
    if case.kind not in CASE_KINDS:
        raise _err(src, f"{key}.kind", f"unknown case kind {case.kind!r} (known: {', '.join(CASE_KINDS)})")
    if case.scripted.conflicting == case.scripted.other:
        raise _err(src, f"{key}.scripted", "the conflicting and the other route are the same")
    if case.companion is not None:
        _check_range(src, f"{key}.companion.lead", case.companion.lead, 0.0, False, 30.0)
    return case


def _cases(src, key, v):
    cases = tuple(_case(src, f"{key}[{i}]", t) for i, t in enumerate(_array(src, key, v)))
    names = [c.name for c in cases]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise _err(src, key, f"case name {dup[0]!r} is used twice")
    return cases


def _int_tuple(src, key, v):
    if not all(isinstance(x, int) and not isinstance(x, bool) for x in _array(src, key, v)):
        raise _err(src, key, f"expected a list of goal indices (integers), got {v!r}")
    return tuple(v)


# (key, lower bound, lower bound inclusive?, upper bound or None): the checked values of a scenario
_RANGES = (
    ("frame.frame_rate", 0.0, False, 1000.0), ("frame.lat_origin", -90.0, True, 90.0),
    ("frame.lon_origin", -180.0, True, 180.0), ("goal_threshold", 0.0, False, None),
    ("demand.rate_veh_h", 0.0, True, 1e5), ("demand.truck_share", 0.0, True, 1.0),
    ("demand.slip_road_share", 0.0, True, 1.0), ("demand.speed_limit", 0.0, False, 100.0),
    ("demand.car_length", 1.0, True, 20.0), ("demand.car_length_dev", 0.0, True, 5.0),
    ("demand.car_width", 0.5, True, 3.5), ("demand.car_width_dev", 0.0, True, 1.0),
    ("drivers.speed_factor_mean", 0.0, False, 3.0), ("drivers.speed_factor_dev", 0.0, True, 1.0),
    ("drivers.accel", 0.0, False, 10.0), ("drivers.accel_dev", 0.0, True, 5.0),
    ("drivers.decel", 0.0, False, 9.0), ("drivers.decel_dev", 0.0, True, 5.0),
    ("drivers.tau", 0.0, False, 10.0), ("drivers.tau_dev", 0.0, True, 5.0),
    ("drivers.min_gap", 0.0, True, 20.0), ("drivers.min_gap_dev", 0.0, True, 10.0),
    ("drivers.reaction_time", 0.0, True, 5.0), ("drivers.reaction_time_dev", 0.0, True, 5.0),
    ("drivers.turn_lat_acc", 0.0, False, 10.0), ("drivers.gap_acceptance", 0.0, True, 10.0),
    ("drivers.gap_acceptance_dev", 0.0, True, 5.0), ("drivers.impatience", 0.0, True, 1.0),
    ("drivers.lat_variation", 0.0, True, 10.0), ("drivers.late_lane_change_share", 0.0, True, 1.0),
    ("drivers.truck_accel", 0.0, False, 10.0), ("drivers.truck_decel", 0.0, False, 9.0),
    ("drivers.truck_speed_factor_offset", -1.0, True, 1.0), ("drivers.truck_tau_offset", -5.0, True, 5.0),
    ("drivers.truck_min_gap_offset", -5.0, True, 10.0),
)

# keys of scenario files written before the [drivers] table (their new place, or why they are gone)
MOVED_KEYS = {
    "demand.insertion_rate": "demand.rate_veh_h",
    "demand.speed_factor_mean": "drivers.speed_factor_mean", "demand.speed_factor_std": "drivers.speed_factor_dev",
    "demand.impatience": "drivers.impatience", "demand.lat_variation": "drivers.lat_variation",
    "demand.late_lane_change_share": "drivers.late_lane_change_share",
}
REMOVED_KEYS = {"demand.sigma": "the drivers use SUMO's EIDM, which has no Krauss sigma (see [drivers])"}


def _check_range(src: str, key: str, v: float | None, lo: float, lo_incl: bool, hi: float | None) -> None:
    if v is None:
        return
    if (v < lo if lo_incl else v <= lo) or (hi is not None and v > hi):
        rng = f"{'[' if lo_incl else '('}{lo:g}, {'inf)' if hi is None else f'{hi:g}]'}"
        raise _err(src, key, f"{v!r} is outside {rng}")


def _check_values(sc: "Scenario", src: str) -> None:
    """Ranges of the numbers a simulation divides by or samples from (see ``_RANGES``)."""
    for key, lo, lo_incl, hi in _RANGES:
        obj: Any = sc
        for part in key.split("."):
            obj = getattr(obj, part)
        _check_range(src, key, obj, lo, lo_incl, hi)
    for i, g in enumerate(sc.goals):
        _check_range(src, f"goals[{i}].prior", g.prior, 0.0, True, None)
    if sc.priors is not None and not sum(sc.priors) > 0:
        raise _err(src, "goals[].prior", "the goal priors sum to 0")
    for entry, rate in sc.entry_rates:
        _check_range(src, f"entry_rates.{entry}", rate, 0.0, True, 1e5)
    for entry, shares in sc.turning:
        if len(shares) != len(sc.goals):
            raise _err(src, f"turning.{entry}", f"{len(shares)} shares for {len(sc.goals)} goals")
        for i, v in enumerate(shares):
            _check_range(src, f"turning.{entry}.{i}", v, 0.0, True, 1.0)
        if not sum(shares) > 0:
            raise _err(src, f"turning.{entry}", "the shares sum to 0")
    for i, pv in enumerate(sc.demand.parked_vehicles):
        for attr in ("length", "width"):
            _check_range(src, f"demand.parked_vehicles[{i}].{attr}", getattr(pv, attr), 0.0, False, 50.0)


def parse_scenario(data: Mapping[str, Any], source: str = "<scenario>") -> Scenario:
    """Build a :class:`Scenario` from an already-parsed TOML/JSON mapping."""
    convert = {
        "frame": lambda s, k, v: _build(CoordinateFrame, s, k, v, {"map_center_utm": _utm}),
        "split": lambda s, k, v: _build(Split, s, k, v, {p: _str_tuple for p in ("train", "valid", "test")}),
        "goals": _list_of(ScenarioGoal, {"types": _goal_types}),
        "buildings": lambda s, k, v: tuple(
            _polygon(s, f"{k}[{i}].polygon", _build_polygon_table(s, f"{k}[{i}]", t))
            for i, t in enumerate(_array(s, k, v))
        ),
        "reachable_pairs": _list_of(ReachablePair, {"start": _point, "goal": _point}),
        "slip_road_goals": _int_tuple,
        "demand": lambda s, k, v: _build(DemandConfig, s, k, v, {"parked_vehicles": _list_of(ParkedVehicle)}),
        "recorded_area": lambda s, k, v: _build(RecordedArea, s, k, v, {"x": _range, "y": _range}),
        "cases": _cases,
        "drivers": lambda s, k, v: _build(DriverConfig, s, k, v),
        "entry_rates": _entry_rates,
        "turning": lambda s, k, v: _turning(s, k, v, _goal_count(data)),
        "overlays": lambda s, k, v: _err_raise(s, k, "not a key of a scenario file (overlays are applied with --overlay)"),
    }
    _check_moved(data, source)
    sc = _build(Scenario, source, "", data, convert)
    if sc.dataset not in DATASET_KINDS:
        raise _err(source, "dataset", f"unknown dataset kind {sc.dataset!r} (known: {', '.join(DATASET_KINDS)})")
    if not sc.goals:
        raise _err(source, "goals", "a scenario needs at least one goal")
    if len(sc.goals) > MAX_GOALS:
        raise _err(source, "goals", f"{len(sc.goals)} goals: a scenario has at most {MAX_GOALS}")
    if not sc.network.strip():
        raise _err(source, "network", "empty network path")
    _check_values(sc, source)
    if sc.dataset == "opendd" and sc.frame.map_center_utm is None:
        raise _err(source, "frame.map_center_utm", "required for openDD scenarios")
    for i in sc.slip_road_goals:
        if not 0 <= i < len(sc.goals):
            raise _err(source, "slip_road_goals", f"goal index {i} out of range")
    return dataclasses.replace(sc, source=source)


def _check_moved(data: Mapping[str, Any], src: str) -> None:
    """A key of an older scenario file gets an error naming its new place (``MOVED_KEYS``) or why it
    is gone (``REMOVED_KEYS``)."""
    for key, what in (*((k, f"moved: use {v}") for k, v in MOVED_KEYS.items()),
                      *((k, f"removed: {v}") for k, v in REMOVED_KEYS.items())):
        table, name = key.split(".")
        if isinstance(data.get(table), Mapping) and name in data[table]:
            raise _err(src, key, what)


def _err_raise(src, key, problem):
    raise _err(src, key, problem)


def _goal_count(data: Mapping[str, Any]) -> int | None:
    goals = data.get("goals")
    return len(goals) if isinstance(goals, (list, tuple)) else None


def _entry_rates(src, key, v) -> tuple[tuple[str, float], ...]:
    if not isinstance(v, Mapping):
        raise _err(src, key, f"expected a table ENTRY = veh/h, got {type(v).__name__}")
    return tuple(sorted((str(e), _number(src, f"{key}.{e}", r)) for e, r in v.items()))


def _turning(src, key, v, n_goals: int | None) -> tuple[tuple[str, tuple[float, ...]], ...]:
    """``[turning."ENTRY"]`` tables of goal index = share -> per entry, a share per goal (0 where unnamed)."""
    if not isinstance(v, Mapping):
        raise _err(src, key, f"expected tables [turning.\"ENTRY\"], got {type(v).__name__}")
    out = []
    for entry, table in sorted(v.items()):
        k = f"{key}.{entry}"
        if not isinstance(table, Mapping) or not table:
            raise _err(src, k, "expected a table of goal index = share")
        shares: dict[int, float] = {}
        limit = n_goals if n_goals is not None else MAX_GOALS
        for gi, share in table.items():
            text = str(gi)  # ASCII digits only ('²' is a digit to str.isdigit, not to int), and few of them
            if not (text.isascii() and text.isdigit() and len(text) <= 6) or int(text) >= limit:
                raise _err(src, f"{k}.{gi}", f"not a goal index (0..{limit - 1})")
            shares[int(gi)] = _number(src, f"{k}.{gi}", share)
        n = n_goals if n_goals is not None else max(shares) + 1
        out.append((str(entry), tuple(shares.get(i, 0.0) for i in range(n))))
    return tuple(out)


def _build_polygon_table(src, key, t):
    if not isinstance(t, Mapping) or set(t) != {"polygon"}:
        raise _err(src, key, "expected a table with exactly one key 'polygon'")
    return t["polygon"]


# --------------------------------------------------------------------------- overlays

OVERLAY_ENV = "OGRIT_SIM_OVERLAYS"
"""Environment variable naming the active overlay files (``os.pathsep``-separated, absolute paths): set
by :func:`activate_overlays` (the CLI's ``--overlay``), so that worker processes load the same scenarios."""
_OVERLAY_NUMBERS = {"demand": tuple(f.name for f in fields(DemandConfig) if f.name != "parked_vehicles"),
                    "drivers": tuple(f.name for f in fields(DriverConfig))}


@dataclass(frozen=True)
class Overlay:
    """A scenario overlay: TOML with the scenario's own tables, some values replaced.

    ``scenario = "NAME"`` names the scenario it applies to; ``[demand]`` and ``[drivers]`` replace
    single numbers; ``[entry_rates]`` (ENTRY = veh/h) and ``[turning."ENTRY"]`` (goal index = share)
    replace the scenario's own (see :class:`Scenario`). ``ogrit-sim calibrate`` writes them.
    """

    source: str
    scenario: str
    tables: Mapping[str, Any]


def _read_toml(path: Path) -> dict[str, Any]:
    """The parsed TOML file (ScenarioError naming the file when it is too large, not TOML or not UTF-8)."""
    if path.is_file() and path.stat().st_size > MAX_SCENARIO_BYTES:
        raise ScenarioError(f"{path}: {path.stat().st_size} bytes is larger than a scenario file can be "
                            f"({MAX_SCENARIO_BYTES} bytes)")
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError(f"{path}: not valid TOML: {e}") from None
    except UnicodeDecodeError as e:
        raise ScenarioError(f"{path}: not a UTF-8 text file ({e})") from None
    except RecursionError:
        raise ScenarioError(f"{path}: not valid TOML: nested too deeply to be a scenario file") from None


def read_overlay(path: str | Path) -> Overlay:
    """Read and check an overlay file (unknown table or key, or a value that is not a number: ScenarioError)."""
    p = Path(path)
    if p.is_dir():
        raise ScenarioError(f"{p}: is a folder, not an overlay file (TOML)")
    if not p.is_file():
        raise ScenarioError(f"{p}: overlay file does not exist")
    data = _read_toml(p)
    src = f"overlay {p}"
    allowed = ("scenario", *_OVERLAY_NUMBERS, "entry_rates", "turning")
    for key in data:
        if key not in allowed:
            raise _err(src, key, f"unknown key (allowed: {', '.join(allowed)})")
    name = data.get("scenario")
    if not isinstance(name, str) or not name:
        raise _err(src, "scenario", "missing: name the scenario the overlay applies to (scenario = \"NAME\")")
    _check_moved(data, src)
    for table, names in _OVERLAY_NUMBERS.items():
        t = data.get(table, {})
        if not isinstance(t, Mapping):
            raise _err(src, table, f"expected a table, got {type(t).__name__}")
        for key, v in t.items():
            if key not in names:
                raise _err(src, f"{table}.{key}", f"unknown key (allowed: {', '.join(names)})")
            _number(src, f"{table}.{key}", v)
    if "entry_rates" in data:
        _entry_rates(src, "entry_rates", data["entry_rates"])
    if "turning" in data:
        _turning(src, "turning", data["turning"], None)
    return Overlay(str(p), name, data)


def apply_overlay(sc: Scenario, overlay: Overlay | str | Path) -> Scenario:
    """``sc`` with the overlay's values (ScenarioError naming the overlay when one is out of range or names
    another scenario)."""
    ov = overlay if isinstance(overlay, Overlay) else read_overlay(overlay)
    src = f"overlay {ov.source}"
    if ov.scenario != sc.name:
        raise _err(src, "scenario", f"the overlay is for {ov.scenario!r}, not {sc.name!r}")
    t = ov.tables
    demand = dataclasses.replace(sc.demand, **{k: float(v) for k, v in t.get("demand", {}).items()})
    drivers = dataclasses.replace(sc.drivers, **{k: float(v) for k, v in t.get("drivers", {}).items()})
    rates = _entry_rates(src, "entry_rates", t["entry_rates"]) if "entry_rates" in t else sc.entry_rates
    turning = dict(sc.turning)
    turning.update(_turning(src, "turning", t.get("turning", {}), len(sc.goals)))
    out = dataclasses.replace(sc, demand=demand, drivers=drivers, entry_rates=rates,
                              turning=tuple(sorted(turning.items())), overlays=(*sc.overlays, ov.source))
    _check_values(out, src)
    return out


def activate_overlays(paths) -> tuple[Overlay, ...]:
    """Check the overlay files and make :func:`load_scenario` apply them in this process and in the worker
    processes it starts (through :data:`OVERLAY_ENV`); an empty list deactivates them."""
    import os

    found = tuple(read_overlay(p) for p in paths or ())
    if found:
        os.environ[OVERLAY_ENV] = os.pathsep.join(str(Path(o.source).resolve()) for o in found)
    else:
        os.environ.pop(OVERLAY_ENV, None)
    return found


def check_overlay_targets(overlays: Sequence[Overlay], scenarios: Sequence[str | Path] | None = None) -> None:
    """Every overlay must be for a scenario the command runs (``scenarios``: the names or ``.toml`` paths it
    was given), or, when the command runs its default scenarios (None), for a shipped scenario: an overlay
    that applies to nothing is a ScenarioError naming it, not silently ignored."""
    if not overlays:
        return
    if scenarios:
        names = sorted({load_scenario(s, overlays=False).name for s in scenarios})
    else:
        names = list(scenario_names())
    for ov in overlays:
        if ov.scenario not in names:
            runs = f"this command runs {', '.join(names)}" if scenarios else \
                f"not a shipped scenario ({', '.join(names)})"
            raise _err(f"overlay {ov.source}", "scenario", f"the overlay is for {ov.scenario!r}: {runs}")


def active_overlays() -> tuple[str, ...]:
    """The overlay files :func:`load_scenario` applies (see :func:`activate_overlays`)."""
    import os

    return tuple(p for p in os.environ.get(OVERLAY_ENV, "").split(os.pathsep) if p)


def scenario_path(name_or_path: str | Path) -> Path:
    """Resolve a scenario name (``heckstrasse``) or a path to a ``.toml`` file.

    A bare name is looked up among the shipped scenarios even when the working folder
    holds a file or folder of that name; anything with a suffix or a folder part is a path.
    """
    text = str(name_or_path)
    p = Path(name_or_path)
    is_name = p.suffix == "" and p.name == text and text not in (".", "..")
    if is_name:
        cand = scenarios_dir() / f"{text}.toml"
        if cand.is_file():
            return cand
        raise ScenarioError(f"unknown scenario {text!r}; known: {', '.join(scenario_names())}")
    if not p.exists():
        raise ScenarioError(f"{p}: scenario file does not exist")
    if not p.is_file():
        raise ScenarioError(f"{p}: is a folder, not a scenario file (.toml)")
    return p


MAX_GOALS = 1000
"""Most goals a scenario (or an overlay's ``[turning."ENTRY"]`` table, read before its scenario) may index."""

MAX_SCENARIO_BYTES = 4 * 1024 * 1024
"""Largest scenario (or overlay) file read [bytes] (the shipped ones are a few kB)."""


def load_scenario(name_or_path: str | Path | Scenario, *, overlays: bool = True) -> Scenario:
    """Load a scenario by name (``heckstrasse``) or from a ``.toml`` path (a Scenario is returned as is),
    with the active overlays for it applied (:func:`activate_overlays`; ``overlays=False``: without them)."""
    if isinstance(name_or_path, Scenario):
        return name_or_path
    if not isinstance(name_or_path, (str, Path)):
        raise ScenarioError(f"expected a scenario name or a .toml path, got {type(name_or_path).__name__} "
                            f"{name_or_path!r}"[:200])
    path = scenario_path(name_or_path)
    sc = parse_scenario(_read_toml(path), str(path))
    check_network(sc)
    for p in active_overlays() if overlays else ():
        ov = read_overlay(p)
        if ov.scenario == sc.name:
            sc = apply_overlay(sc, ov)
    return sc


def check_network(sc: Scenario) -> None:
    """The network file must exist and be a SUMO network, and every goal must lie within
    ``MAX_GOAL_OFF_NETWORK`` m of its boundary (see :mod:`recognizer.scenario_net`)."""
    from recognizer.scenario_net import MAX_GOAL_OFF_NETWORK, NetworkFileError, goal_off_network, network_extent

    try:
        extent = network_extent(sc.network_path)
    except NetworkFileError as e:
        raise _err(sc.source, "network", str(e)) from None
    except (OSError, ValueError) as e:  # e.g. a NUL byte or an over-long name
        raise _err(sc.source, "network", f"cannot open {sc.network!r}: {e}") from None
    if extent is None:
        return
    for i, g in enumerate(sc.goals):
        d = goal_off_network(extent, g.x, g.y)
        if d > MAX_GOAL_OFF_NETWORK:
            raise _err(sc.source, f"goals[{i}]", f"goal ({g.x:g}, {g.y:g}) m is {d:.0f} m outside the network "
                       f"{sc.network_path.name} (x {extent[0]:.0f}..{extent[2]:.0f}, y {extent[1]:.0f}..{extent[3]:.0f} m)")


def scenario_names() -> tuple[str, ...]:
    """Names of the shipped scenarios, sorted."""
    return tuple(sorted(p.stem for p in scenarios_dir().glob("*.toml")))


PAPER_SCENARIOS = (
    "heckstrasse", "bendplatz", "frankenburg", "neuweiler",
    "rdb1", "rdb2", "rdb3", "rdb4", "rdb5", "rdb6", "rdb7",
)
