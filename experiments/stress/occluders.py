"""Synthetic occluders for the stress tests: perturbations of a scenario, swept from none to heavy.

A :class:`Perturbation` is one occluder ``kind`` at one ``level`` with a seed; it changes the
scenario (``dataclasses.replace`` of the frozen :class:`~recognizer.scenario.Scenario`) and/or
the occlusion detector, in the scenario's frame [m]:

==========  =======================================  ============================================
kind        level (0 = none)                         what changes
==========  =======================================  ============================================
parked      parked vans/trucks per 100 m of kerb     ``demand.parked_vehicles`` gets kerbside
                                                     boxes (vans 5-6.5 x 2.0-2.2 m, trucks
                                                     8-10 x 2.5 m) beside the rightmost car lane,
                                                     0.4 m clear of it (not SUMO vehicles: traffic
                                                     keeps flowing, as for today's parked cars)
boxes       number of static boxes                   ``buildings`` gets walls, hedges and kiosks
                                                     1-3 m beyond the kerb near the junction,
                                                     never overlapping a driving lane
buildings   buffer distance [m]                      every building polygon grown by ``level``,
                                                     never into a driving lane
range       range cut [m]                            detector radius ``100 - level`` (20 m at 80)
dropout     share of frames a target is lost         detector wrapper (:class:`DropoutDetector`)
traffic     share of trucks and buses                ``demand.truck_share`` (level 0 = the
                                                     scenario's own share)
==========  =======================================  ============================================

Placements are nested: the occluders of a level are a prefix of those of a heavier level with the
same seed (one seeded candidate order), so more level never means fewer occluders.
"""

from __future__ import annotations

import dataclasses
import hashlib
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely

from recognizer.errors import OgritSimError

ALL_KINDS = ("parked", "boxes", "buildings", "range", "dropout", "traffic")
HEAVY = {"parked": 6.0, "boxes": 24.0, "buildings": 4.0, "range": 80.0, "dropout": 0.5, "traffic": 0.6}
UNITS = {"parked": "vehicles per 100 m of kerb", "boxes": "boxes", "buildings": "buffer [m]",
         "range": "range cut [m] (100 m - radius)", "dropout": "dropout share", "traffic": "truck/bus share"}
KERB_CLEARANCE = 0.4  # [m] gap between the rightmost car lane's edge and a parked vehicle
ROI_MARGIN = 40.0  # [m] occluders lie within (farthest goal from the centre + this) of the junction centre
BURST_S = 1.0  # [s] mean length of a dropout burst
FULL_RANGE = 100.0  # [m] the unperturbed sensor range


class OccluderError(OgritSimError, ValueError):
    """Bad perturbation (unknown kind, level out of range)."""


def _rng(seed: int, *parts: Any) -> np.random.Generator:
    h = hashlib.sha256("/".join(map(str, (seed, *parts))).encode()).digest()
    return np.random.default_rng(int.from_bytes(h[:8], "little"))


# --------------------------------------------------------------------------- geometry of the road

def junction_centre(scenario) -> tuple[np.ndarray, float]:
    """Centre [m] (mean of the goal points) and radius [m] of the region where occluders go."""
    g = np.asarray(scenario.goal_points, dtype=float).reshape(-1, 2)
    c = g.mean(axis=0)
    return c, float(np.hypot(*(g - c).T).max() + ROI_MARGIN)


def lane_polygons(road_map) -> np.ndarray:
    """Shapely polygons of every driving lane (car lanes, junction lanes included) [m]."""
    lanes = [l for l in map(road_map.lane, road_map.lane_ids) if l.allows_cars]
    return np.array([shapely.buffer(shapely.LineString(l.shape), l.width / 2, cap_style="flat") for l in lanes],
                    dtype=object)


def kerb_lines(road_map) -> list[tuple[np.ndarray, float]]:
    """(centreline (n, 2) [m], width [m]) of the rightmost car lane of every normal edge."""
    out = []
    by_edge: dict[str, Any] = {}
    for l in map(road_map.lane, road_map.lane_ids):
        if l.allows_cars and not l.is_internal and (l.edge not in by_edge or l.index < by_edge[l.edge].index):
            by_edge[l.edge] = l
    for e in sorted(by_edge):
        out.append((by_edge[e].shape, by_edge[e].width))
    return out


def box_polygon(x: float, y: float, heading: float, length: float, width: float) -> np.ndarray:
    """Corners (4, 2) [m] of a box, counter-clockwise from rear-right."""
    c, s = np.cos(heading), np.sin(heading)
    local = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], float) * [length / 2, width / 2]
    return np.c_[x + c * local[:, 0] - s * local[:, 1], y + s * local[:, 0] + c * local[:, 1]]


def _candidates(road_map, scenario, offset_of, step: float = 1.0) -> list[tuple[float, float, float, int]]:
    """(x, y, heading, kerb index) every ``step`` [m] along each kerb line shifted right by
    ``offset_of(lane_width)`` [m], inside the junction region."""
    centre, radius = junction_centre(scenario)
    out = []
    for k, (shape, width) in enumerate(kerb_lines(road_map)):
        line = shapely.LineString(shape).offset_curve(-offset_of(width))
        if line.is_empty or line.geom_type != "LineString" or line.length < step:
            continue
        s = np.arange(step / 2, line.length, step)
        p = np.array([line.interpolate(v).coords[0] for v in s])
        q = np.array([line.interpolate(min(v + 0.5, line.length)).coords[0] for v in s])
        r = np.array([line.interpolate(max(v - 0.5, 0.0)).coords[0] for v in s])
        hd = np.arctan2(q[:, 1] - r[:, 1], q[:, 0] - r[:, 0])
        near = np.hypot(*(p - centre).T) <= radius
        out += [(float(a), float(b), float(h), k) for (a, b), h in zip(p[near], hd[near])]
    return out


def kerb_length(road_map, scenario) -> float:
    """Length [m] of kerb (rightmost car lane edges) inside the junction region."""
    centre, radius = junction_centre(scenario)
    disc = shapely.Point(*centre).buffer(radius)
    return float(sum(shapely.LineString(s).intersection(disc).length for s, _ in kerb_lines(road_map)))


def _place(road_map, scenario, n: int, rng: np.random.Generator, offset_of, size_of) -> list[np.ndarray]:
    """At most ``n`` boxes (corners (4, 2) [m]) at seeded kerbside candidates, each clear of every
    driving lane, building, parked vehicle and earlier box (greedy in one seeded order)."""
    if n <= 0:
        return []
    cands = _candidates(road_map, scenario, offset_of)
    order = rng.permutation(len(cands))
    sizes = [size_of(rng) for _ in range(len(cands))]  # drawn up front: placement k is the same at any n
    lanes = shapely.union_all(lane_polygons(road_map))
    shapely.prepare(lanes)
    taken = [shapely.Polygon(b) for b in scenario.buildings]
    taken += [shapely.Polygon(box_polygon(p.x, p.y, p.heading, p.length, p.width))
              for p in scenario.demand.parked_vehicles]
    placed: list[np.ndarray] = []
    for i in order:
        x, y, h, _ = cands[i]
        length, width, off = sizes[i]
        cx, cy = x - np.sin(h) * off, y + np.cos(h) * off  # off < 0: further right (away from the road)
        corners = box_polygon(cx, cy, h, length, width)
        poly = shapely.Polygon(corners)
        if lanes.intersects(poly) or any(poly.distance(t) < 0.5 for t in taken):
            continue
        placed.append(corners)
        taken.append(poly)
        if len(placed) >= n:
            break
    return placed


def _van_or_truck(rng: np.random.Generator) -> tuple[float, float, float]:
    if rng.random() < 0.6:
        length, width = float(rng.uniform(5.0, 6.5)), float(rng.uniform(2.0, 2.2))
    else:
        length, width = float(rng.uniform(8.0, 10.0)), 2.5
    return length, width, -width / 2  # kerb line is the lane edge + clearance: centre half a width further


def _static_box(rng: np.random.Generator) -> tuple[float, float, float]:
    kind = rng.choice(3)
    if kind == 0:  # wall
        length, width = float(rng.uniform(4.0, 10.0)), 0.3
    elif kind == 1:  # hedge
        length, width = float(rng.uniform(3.0, 8.0)), 1.0
    else:  # kiosk
        length = width = float(rng.uniform(2.5, 3.5))
    return length, width, -(float(rng.uniform(1.0, 3.0)) + width / 2)


def parked_boxes(road_map, scenario, per_100m: float, seed: int) -> list[np.ndarray]:
    """Kerbside vans and trucks: ``per_100m`` per 100 m of kerb in the junction region."""
    n = int(round(per_100m * kerb_length(road_map, scenario) / 100.0))
    return _place(road_map, scenario, n, _rng(seed, "parked"), lambda w: w / 2 + KERB_CLEARANCE, _van_or_truck)


def static_boxes(road_map, scenario, n: int, seed: int) -> list[np.ndarray]:
    """``n`` walls, hedges and kiosks 1-3 m beyond the kerb near the junction."""
    return _place(road_map, scenario, int(n), _rng(seed, "boxes"), lambda w: w / 2, _static_box)


def grown_buildings(buildings, distance: float, road_map=None) -> tuple:
    """Each building polygon buffered by ``distance`` [m] (mitred corners, simplified to 5 cm).

    With ``road_map`` a grown building never covers a driving lane (nor comes within
    ``KERB_CLEARANCE`` of one): the lanes are cut out, and of what remains only the pieces that
    touch the original building are kept (a building does not jump across a road). Without this
    a 4 m buffer reaches into the lanes at corners, and an ego driving inside a building sees
    through it."""
    if distance <= 0:
        return tuple(buildings)
    lanes = None
    if road_map is not None:
        lanes = shapely.union_all(lane_polygons(road_map)).buffer(KERB_CLEARANCE)
        shapely.prepare(lanes)
    out = []
    for b in buildings:
        orig = shapely.Polygon(b)
        g = orig.buffer(distance, join_style="mitre", mitre_limit=3.0)
        if lanes is not None and lanes.intersects(g):
            g = shapely.union_all([orig, g.difference(lanes)])
            parts = [q for q in getattr(g, "geoms", [g]) if q.geom_type == "Polygon" and q.intersects(orig)]
            g = max(parts, key=lambda q: q.area)
        g = g.simplify(0.05)
        out.append(tuple((float(x), float(y)) for x, y in np.asarray(g.exterior.coords)[:-1]))
    return tuple(out)


def _corners_to_parked(corners: np.ndarray):
    from recognizer.scenario import ParkedVehicle

    c = np.asarray(corners)
    centre = c.mean(axis=0)
    dx, dy = c[1] - c[0]
    return ParkedVehicle(float(centre[0]), float(centre[1]), float(np.arctan2(dy, dx)),
                         float(np.hypot(dx, dy)), float(np.hypot(*(c[3] - c[0]))))


# --------------------------------------------------------------------------- perturbation

@dataclass(frozen=True)
class Perturbation:
    """One occluder ``kind`` at ``level`` (units in :data:`UNITS`), seeded; level 0 is no change."""

    kind: str
    level: float
    seed: int = 0

    def __post_init__(self):
        if self.kind not in ALL_KINDS:
            raise OccluderError(f"unknown occluder kind {self.kind!r} (known: {', '.join(ALL_KINDS)})")
        if not (np.isfinite(self.level) and self.level >= 0):
            raise OccluderError(f"{self.kind}: level must be >= 0, got {self.level!r}")
        if self.kind == "range" and self.level >= FULL_RANGE:
            raise OccluderError(f"range: the cut must be below {FULL_RANGE:g} m, got {self.level!r}")
        if self.kind in ("dropout", "traffic") and self.level > 1:
            raise OccluderError(f"{self.kind}: level is a share in [0, 1], got {self.level!r}")

    @property
    def is_none(self) -> bool:
        return self.level == 0

    @property
    def tag(self) -> str:
        """Short name for files: ``none`` or ``KIND-LEVEL-sSEED``."""
        return "none" if self.is_none else f"{self.kind}-{self.level:g}-s{self.seed}"

    def to_dict(self) -> dict[str, Any]:
        return {"kind": "none"} if self.is_none else dataclasses.asdict(self)

    def apply(self, scenario, road_map=None):
        """The perturbed scenario (the same object when nothing in it changes)."""
        if self.is_none or self.kind in ("range", "dropout"):
            return scenario
        if self.kind == "buildings":
            road_map = road_map if road_map is not None else _road_map(scenario)
            return dataclasses.replace(scenario, buildings=grown_buildings(scenario.buildings, self.level, road_map))
        if self.kind == "traffic":
            return dataclasses.replace(scenario, demand=dataclasses.replace(scenario.demand, truck_share=self.level))
        road_map = road_map if road_map is not None else _road_map(scenario)
        if self.kind == "boxes":
            boxes = static_boxes(road_map, scenario, int(round(self.level)), self.seed)
            return dataclasses.replace(scenario, buildings=tuple(scenario.buildings) + tuple(
                tuple((float(x), float(y)) for x, y in b) for b in boxes))
        vans = tuple(_corners_to_parked(c) for c in parked_boxes(road_map, scenario, self.level, self.seed))
        return dataclasses.replace(scenario, demand=dataclasses.replace(
            scenario.demand, parked_vehicles=tuple(scenario.demand.parked_vehicles) + vans))

    def radius(self, base: float = FULL_RANGE) -> float:
        """The detector's range [m]."""
        return base - self.level if self.kind == "range" else base

    def detector(self, scenario, radius: float):
        """The occlusion detector of the perturbed ``scenario`` (dropout-wrapped for ``dropout``)."""
        from recognizer.occlusion import OcclusionDetector

        det = OcclusionDetector(scenario.buildings, radius=radius)
        if self.kind == "dropout" and not self.is_none:
            return DropoutDetector(det, self.level, seed=self.seed)
        return det


def _road_map(scenario):
    from recognizer.map import RoadMap

    return RoadMap.from_scenario(scenario)


def levels_for(kind: str, n: int, scenario=None) -> list[float]:
    """``n`` levels of ``kind`` from none to heavy (:data:`HEAVY`), increasing; for ``traffic``
    the first is the scenario's own truck share."""
    if kind not in ALL_KINDS:
        raise OccluderError(f"unknown occluder kind {kind!r} (known: {', '.join(ALL_KINDS)})")
    if n < 2:
        raise OccluderError(f"levels: need at least 2 (none and heavy), got {n}")
    lo = 0.0
    if kind == "traffic" and scenario is not None:
        lo = float(scenario.demand.truck_share)
    vals = np.linspace(lo, max(HEAVY[kind], lo), n)
    if kind in ("parked", "boxes"):
        vals = np.round(vals, 1 if kind == "parked" else 0)
    return [round(float(v), 4) for v in vals]


def perturbation(kind: str, level: float, seed: int, scenario) -> Perturbation:
    """The :class:`Perturbation`, with the scenario's own truck share mapped to level 0 (no change)."""
    if kind == "traffic" and abs(level - float(scenario.demand.truck_share)) < 1e-9:
        return Perturbation(kind, 0.0, seed)
    return Perturbation(kind, float(level), seed)


# --------------------------------------------------------------------------- dropout

class DropoutDetector:
    """An occlusion detector that also loses each target in bursts.

    Per (ego, target) a seeded continuous-time two-state Markov chain (seed from ``seed``, the
    ego and the target ids) alternates *seen* and *lost* periods with exponential lengths: lost
    periods have mean ``burst`` [s], seen periods ``burst * (1 - share) / share`` [s], so the
    long-run share of time lost is ``share``; the chain starts at t = 0 in its stationary
    distribution. The state at a time does not depend on when or how often it is asked. A lost
    car / truck-bus is marked hidden in :meth:`for_frame`'s result (the visibility memory and the
    indicators see it as hidden); the shadows are unchanged.
    """

    def __init__(self, inner, share: float, *, burst: float = BURST_S, seed: int = 0):
        if not 0 <= share < 1:
            raise OccluderError(f"dropout share must be in [0, 1), got {share!r}")
        if not burst > 0:
            raise OccluderError(f"dropout burst must be positive [s], got {burst!r}")
        self.inner, self.share, self.burst, self.seed = inner, float(share), float(burst), int(seed)
        self._chains: dict[tuple[str, str], list] = {}

    def __getattr__(self, name):  # buildings, radius, occluded, ... of the wrapped detector
        return getattr(self.inner, name)

    def lost(self, ego: str, target: str, t: float) -> bool:
        """Whether ``ego`` has lost ``target`` at time ``t`` [s]."""
        if self.share <= 0:
            return False
        ch = self._chains.get((ego, target))
        if ch is None:
            rng = _rng(self.seed, "dropout", ego, target)
            ch = self._chains[(ego, target)] = [rng, [0.0], bool(rng.random() < self.share)]
        rng, switches, first_lost = ch
        seen_mean = self.burst * (1 - self.share) / self.share
        while switches[-1] <= t:
            lost_now = first_lost ^ (len(switches) % 2 == 0)  # state of the period starting at switches[-1]
            switches.append(switches[-1] + float(rng.exponential(self.burst if lost_now else seen_mean)))
        k = int(np.searchsorted(switches, t, side="right"))  # t in period k - 1
        return bool(first_lost ^ ((k - 1) % 2 == 1))

    def for_frame(self, frame, ego_id: str, *, skip: bool = True):
        from recognizer.frame import TARGET_CLASSES
        from recognizer.occlusion import OcclusionResult

        res = self.inner.for_frame(frame, ego_id, skip=skip)
        t = float(frame.time)
        drop = np.array([str(v) != ego_id and c in TARGET_CLASSES and self.lost(ego_id, str(v), t)
                         for v, c in zip(frame.ids.tolist(), frame.cls.tolist())], dtype=bool)
        return OcclusionResult(res.ego_xy, res.radius, res.hidden | drop, res.shadows)
