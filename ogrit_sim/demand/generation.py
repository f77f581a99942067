"""Traffic demand of a scenario: routes, Poisson arrivals and driver variability.

Routes run from every *entry* (a car edge starting at a dead-end node on the rim of the
map) through every scenario goal it can reach on to the map's fringe. A goal's edge is
the nearest car edge (within 5 m of the goal point) that some entry reaches and that
leads on to an exit; sumolib shortest paths (vClass passenger) join the pieces. The
turning shares at an entry follow the scenario goals' ``prior`` (uniform when the file
gives none); U-turn routes are left out. Arrivals are Poisson per entry with the
scenario's ``demand.rate_veh_h`` [veh/h] split evenly over the entries.

Every vehicle gets its own ``vType``: cars 4.0-5.0 m x 1.7-2.0 m, trucks/buses 8-12 m x 2.5 m
(narrower where a lane of its route is narrower: :func:`route_min_width`, so a wide vehicle does not
straddle a ring lane and block both), driven by SUMO's Extended Intelligent Driver Model (EIDM,
jerk-limited, no per-step noise) with the scenario's :class:`~recognizer.scenario.DriverConfig`
drawn per driver: speed factor, maximum acceleration, comfortable deceleration, desired time
headway, standstill gap, reaction time, gap acceptance at minor links (``jmTimegapMinor``),
``impatience``, a lateral offset in the lane (sublane model, ``latAlignment`` [m]),
``lcSublane``/``maxSpeedLat``, and a share of drivers that change lane late (low ``lcStrategic``,
high ``lcAssertive``), so the goal is not readable from the lane alone (``lcPushy``/``lcImpatience``
keep sublane changers from deadlocking). The lane-change model's other shape parameters are fixed
distributions here (``_lane_change``).
Same seed -> byte-identical file. Parked vehicles (``DemandConfig.parked_vehicles``) are
not SUMO vehicles: :class:`ogrit_sim.bridge.simulation.Simulation` adds them to every Frame.
:func:`ogrit_sim.traffic.flow.check_flow` is the gridlock check (teleports, backlog, throughput).

>>> from recognizer.scenario import load_scenario
>>> routes = scenario_routes(load_scenario("heckstrasse"))
>>> sorted({r.goal for rs in routes.values() for r in rs})
[0, 1, 2]
"""

from __future__ import annotations

import functools
import math
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence
from xml.sax.saxutils import quoteattr

import numpy as np

from ogrit_sim.demand.routes import (BOUNDARY_TOLERANCE, GOAL_EDGE_RADIUS, DemandError, DemandRoute,  # re-exported
                              boundary_edges, entry_weights, goal_edges, load_net, network_mtime, scenario_routes)
from recognizer.atomic import write_text
from recognizer.scenario import DemandConfig, DriverConfig, Scenario, load_scenario


@dataclass(frozen=True)
class VehicleSpec:
    """One vehicle of the demand: departure [s], route and its sampled vType attributes."""

    id: str
    depart: float
    route: int  # index into the flat route list
    cls: str  # "car" | "truck_bus"
    vtype: tuple[tuple[str, str], ...]
    depart_pos_lat: float  # [m] from the lane centre, + = left


# --------------------------------------------------------------------------- vehicle sampling

CAR_EMERGENCY_DECEL = 9.0  # [m/s^2] what a car's brakes can do (SUMO's default for passenger cars)
TRUCK_EMERGENCY_DECEL = 7.0  # [m/s^2]
WIDTH_CLEARANCE = 0.1  # [m] a vehicle is at least this much narrower than the narrowest lane of its route


def _clip_normal(rng, mean: float, std: float, lo: float, hi: float) -> float:
    return float(np.clip(rng.normal(mean, std), lo, hi))


def _driver(rng, mean: float, dev: float, lo: float, hi: float = math.inf) -> float:
    """One driver's value: normal(mean, dev) clipped to 2.5 deviations and to [lo, hi]."""
    return _clip_normal(rng, mean, dev, max(lo, mean - 2.5 * dev), min(hi, mean + 2.5 * dev))


def _vtype(rng: np.random.Generator, demand: DemandConfig, drivers: DriverConfig,
           truck: bool) -> tuple[str, dict[str, float | str]]:
    """Sample one vehicle's vType attributes (SI units)."""
    d = drivers
    sf = _driver(rng, d.speed_factor_mean + (d.truck_speed_factor_offset if truck else 0.0), d.speed_factor_dev, 0.5)
    tau = _driver(rng, d.tau + (d.truck_tau_offset if truck else 0.0), d.tau_dev, 0.3)
    gap = _driver(rng, d.min_gap + (d.truck_min_gap_offset if truck else 0.0), d.min_gap_dev, 0.5)
    if truck:
        vclass = "bus" if rng.random() < 0.4 else "truck"
        a = {"vClass": vclass, "length": float(rng.uniform(8.0, 12.0)), "width": 2.5,
             "accel": _driver(rng, d.truck_accel, 0.2, 0.5), "decel": _driver(rng, d.truck_decel, d.decel_dev, 1.0),
             "emergencyDecel": TRUCK_EMERGENCY_DECEL, "color": "0.2,0.4,0.8"}
    else:
        L, Ld, W, Wd = demand.car_length, demand.car_length_dev, demand.car_width, demand.car_width_dev
        a = {"vClass": "passenger", "length": _clip_normal(rng, L, Ld, L - 5 / 3 * Ld, L + 5 / 3 * Ld),
             "width": _clip_normal(rng, W, Wd, W - 15 / 8 * Wd, W + 15 / 8 * Wd), "accel": _driver(rng, d.accel, d.accel_dev, 0.8),
             "decel": _driver(rng, d.decel, d.decel_dev, 1.0), "emergencyDecel": CAR_EMERGENCY_DECEL,
             "color": "0.9,0.8,0.1"}
    a["decel"] = min(a["decel"], a["emergencyDecel"])
    a.update({
        "carFollowModel": "EIDM", "tau": tau, "minGap": gap,
        "treaction": _driver(rng, d.reaction_time, d.reaction_time_dev, 0.0),
        "speedFactor": sf, "speedDev": 0.0, "maxSpeed": max(5.0, demand.speed_limit * sf * 1.05),
        "impatience": _clip_normal(rng, d.impatience, 0.2, 0.0, 1.0),
        "jmTimegapMinor": _driver(rng, d.gap_acceptance, d.gap_acceptance_dev, 0.2),
        **_lane_change(rng, rng.random() < d.late_lane_change_share),
    })
    lat = float(rng.normal(0.0, d.lat_variation)) if d.lat_variation > 0 else 0.0
    return ("truck_bus" if truck else "car"), {**a, "latAlignment": lat}


def _lane_change(rng, late: bool) -> dict[str, float]:
    """The lane-change model's attributes of one driver (SL2015 with the sublane model)."""
    return {
        "lcStrategic": float(rng.uniform(0.05, 0.3)) if late else _clip_normal(rng, 1.0, 0.3, 0.5, 2.0),
        "lcAssertive": float(rng.uniform(1.5, 3.0)) if late else _clip_normal(rng, 1.0, 0.15, 0.7, 1.5),
        "lcSpeedGain": float(rng.uniform(0.5, 1.5)), "lcCooperative": float(rng.uniform(0.5, 1.0)),
        "lcSublane": float(rng.uniform(0.2, 0.6)), "maxSpeedLat": _clip_normal(rng, 1.0, 0.25, 0.4, 1.6),
        "minGapLat": 0.4,
        # sublane model: some pushiness and impatience keep lane changers on multi-lane rings from deadlocking;
        # more (0.4-0.8) squeezed cars abreast into one wide lane, where they blocked each other (rdb2, Neuweiler)
        "lcPushy": float(rng.uniform(0.0, 0.3)), "lcImpatience": float(rng.uniform(0.3, 0.7)),
        "lcTimeToImpatience": 5.0,
    }


def _car_lane_widths(edge) -> list[float]:
    return [ln.getWidth() for ln in edge.getLanes() if ln.allows("passenger")]


def route_min_width(net, edges: Sequence[str]) -> float:
    """The narrowest car lane [m] of the edges of a route (junction lanes are as wide as the lane
    they leave)."""
    widths = [w for e in edges for w in _car_lane_widths(net.getEdge(e))]
    return min(widths) if widths else 3.0


def sample_vehicles(scenario: Scenario, *, duration: float, seed: int, rate: float | None = None,
                    ) -> tuple[list[DemandRoute], list[VehicleSpec]]:
    """The flat route list and the vehicles departing in [0, duration) [s], in depart order."""
    cfg = scenario.demand
    rate = total_rate(scenario) if rate is None else float(rate)
    if not (rate >= 0 and math.isfinite(rate)):
        raise DemandError(f"scenario {scenario.name!r}: insertion rate must be >= 0 veh/h, got {rate!r}")
    if not (duration >= 0 and math.isfinite(duration)):
        raise DemandError(f"scenario {scenario.name!r}: duration must be >= 0 s, got {duration!r}")
    routes = scenario_routes(scenario)
    flat = [r for e in sorted(routes) for r in routes[e]]
    entry_rates = per_entry_rates(scenario, rate)
    rng = np.random.default_rng(seed)
    events: list[tuple[float, int, int]] = []
    for ei, entry in enumerate(sorted(routes)):
        idx = [i for i, r in enumerate(flat) if r.entry == entry]
        p = np.array([flat[i].share for i in idx])
        t = 0.0
        entry_rate = entry_rates[entry] / 3600.0  # [veh/s]
        while entry_rate > 0:
            t += float(rng.exponential(1.0 / entry_rate))
            if t >= duration:
                break
            events.append((round(t, 2), ei, int(idx[rng.choice(len(idx), p=p / p.sum())])))
    events.sort()
    net = load_net(scenario)
    allowed = {(ri, vc): all(net.getEdge(e).allows(vc) for e in flat[ri].edges)
               for ri in {ri for _, _, ri in events} for vc in ("truck", "bus")}
    widths = {ri: _route_widths(scenario, flat[ri]) for ri in {ri for _, _, ri in events}}
    vehicles = []
    for n, (t, _, ri) in enumerate(events):
        cls, attrs = _vtype(rng, cfg, scenario.drivers, rng.random() < cfg.truck_share)
        if cls == "truck_bus" and not allowed[(ri, attrs["vClass"])]:
            cls, attrs = _vtype(rng, cfg, scenario.drivers, False)  # the route is closed to trucks/buses
        entry_width, route_width = widths[ri]
        attrs["width"] = min(float(attrs["width"]), route_width - WIDTH_CLEARANCE)
        # the offset fits every lane of the route: on a wide flared entry a larger one put two cars abreast in
        # one lane, which the sublane model could not untangle at the ring (rdb2, Neuweiler: teleports)
        half_free = max(0.0, (min(entry_width, route_width) - float(attrs["width"])) / 2 - 0.2)
        lat = float(np.clip(attrs["latAlignment"], -half_free, half_free))
        attrs["latAlignment"] = lat
        vehicles.append(VehicleSpec(str(n), t, ri, cls, tuple(attrs.items()), lat))
    return flat, vehicles


def total_rate(scenario: Scenario) -> float:
    """The insertion rate [veh/h] summed over the entries: of ``entry_rates`` when the scenario has them,
    else ``demand.rate_veh_h``."""
    if scenario.entry_rates:
        return float(sum(r for _, r in scenario.entry_rates))
    return float(scenario.demand.rate_veh_h)


def per_entry_rates(scenario: Scenario, rate: float | None = None) -> dict[str, float]:
    """Arrival rate [veh/h] of every entry of :func:`scenario_routes`: the scenario's ``entry_rates``
    (an entry they leave out gets 0) or ``demand.rate_veh_h`` split by the entries' weights; ``rate``
    [veh/h] rescales them to that sum."""
    routes = scenario_routes(scenario)
    if scenario.entry_rates:
        given = dict(scenario.entry_rates)
        unknown = sorted(set(given) - set(routes))
        if unknown:
            raise DemandError(f"scenario {scenario.name!r}: entry_rates for {unknown[0]!r}, which is not an entry "
                              f"of {scenario.network_path.name} (entries: {', '.join(sorted(routes))})")
        out = {e: float(given.get(e, 0.0)) for e in sorted(routes)}
    else:
        weights = entry_weights(scenario)
        total_w = sum(weights[e] for e in routes)
        out = {e: scenario.demand.rate_veh_h * weights[e] / total_w for e in sorted(routes)}
    if rate is not None:
        total = sum(out.values())
        out = {e: (r * float(rate) / total if total > 0 else float(rate) / len(out)) for e, r in out.items()}
    return out


@functools.lru_cache(maxsize=256)
def _route_widths_cached(scenario: Scenario, mtime: float, edges: tuple[str, ...]) -> tuple[float, float]:
    net = load_net(scenario)
    entry = _car_lane_widths(net.getEdge(edges[0]))
    return (min(entry) if entry else 3.0), route_min_width(net, edges)


def _route_widths(scenario: Scenario, route: DemandRoute) -> tuple[float, float]:
    """(narrowest car lane of the route's entry edge, narrowest car lane along the route) [m]."""
    return _route_widths_cached(scenario, network_mtime(scenario), route.edges)


# --------------------------------------------------------------------------- writing

def _fmt(v) -> str:
    return f"{v:.4g}" if isinstance(v, float) else str(v)


def routes_xml(scenario: Scenario, *, duration: float, seed: int, rate: float | None = None) -> str:
    """The ``.rou.xml`` text of the demand (see :func:`write_routes`)."""
    flat, vehicles = sample_vehicles(scenario, duration=duration, seed=seed, rate=rate)
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- ogrit-sim demand: scenario={scenario.name} seed={seed} duration={duration} "
             f"rate={total_rate(scenario) if rate is None else rate} veh/h -->",
             '<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
             'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">']
    for v in vehicles:
        attrs = " ".join(f"{k}={quoteattr(_fmt(x))}" for k, x in v.vtype)
        lines.append(f'    <vType id="t{v.id}" {attrs}/>')
    for i, r in enumerate(flat):
        lines.append(f'    <route id="r{i}" edges={quoteattr(" ".join(r.edges))}/>'
                     f'  <!-- goal {r.goal} share {r.share:.3f} -->')
    for v in vehicles:
        lines.append(f'    <vehicle id="{v.id}" type="t{v.id}" route="r{v.route}" depart="{v.depart:.2f}" '
                     f'departLane="best" departSpeed="max" departPosLat="{v.depart_pos_lat:.3f}"/>')
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def uncovered_goals(scenario: Scenario) -> list[int]:
    """Indices of the scenario goals that no demand route passes (a network problem)."""
    covered = {r.goal for rs in scenario_routes(scenario).values() for r in rs}
    return [i for i in range(len(scenario.goals)) if i not in covered]


def write_routes(scenario: Scenario | str, out_dir: str | Path, *, duration: float, seed: int,
                 rate: float | None = None) -> Path:
    """Write ``<scenario>_<seed>.rou.xml`` into ``out_dir`` (atomically) and return its path.

    Args:
        scenario: a :class:`Scenario` or a scenario name.
        duration: [s] vehicles depart in [0, duration).
        seed: seed of all sampling (numpy ``default_rng``).
        rate: total insertion rate [veh/h]; default the scenario's ``demand.rate_veh_h``.

    Warns (``UserWarning``) when some scenario goal is not reachable on the network.
    """
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    missing = uncovered_goals(scenario)
    if missing:
        warnings.warn(f"scenario {scenario.name!r}: no route passes goal(s) {missing} on "
                      f"{scenario.network_path.name}", stacklevel=2)
    text = routes_xml(scenario, duration=duration, seed=seed, rate=rate)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"{scenario.name}_{seed}.rou.xml"
    return write_text(path, text)


__all__ = ["BOUNDARY_TOLERANCE", "GOAL_EDGE_RADIUS", "DemandError", "DemandRoute", "VehicleSpec", "boundary_edges",
           "entry_weights", "goal_edges", "load_net", "per_entry_rates", "route_min_width", "routes_xml", "sample_vehicles", "scenario_routes",
           "total_rate", "uncovered_goals", "write_routes"]
