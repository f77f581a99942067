"""Replay fidelity: position error after each step, lane agreement, vehicles SUMO could not place."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from typing import Any, Sequence

import numpy as np

from recognizer.frame import Frame


@dataclass
class ReplayReport:
    """What a replay did and how faithful it was.

    Position errors [m] compare the box centre SUMO reports after each step with the
    recorded one (replayed, placed vehicles on recorded frames). Lanes: for recorded
    cars/trucks (not parked), SUMO's lane against the road map's nearest lane for the
    recorded point and heading; ``lane_mismatches`` counts a lane other than the nearest
    (often the overlapping start of a junction-internal lane), ``lane_not_candidate`` a lane
    that is not within 3 m / 45 deg of the point at all, ``off_network`` a vehicle SUMO holds off every lane ('') where the map finds one.
    """

    recording_id: str
    scenario: str
    keep_route: int
    vru: str
    steps: int = 0
    vehicle_steps: int = 0  # moveToXY calls that placed a vehicle
    seconds: float = 0.0  # wall time of the replay [s]
    drive_seconds: float = 0.0  # of which adding and moving vehicles (vehicle.add, moveToXY, setSpeed) [s]
    step_seconds: float = 0.0  # of which SUMO's step and reading its state back [s]
    position_error_mean: float = float("nan")
    position_error_median: float = float("nan")
    position_error_p95: float = float("nan")
    position_error_max: float = float("nan")
    position_samples: int = 0
    speed_error_mean: float = float("nan")  # SUMO's getSpeed vs recorded [m/s] (the Frame carries the recorded)
    lane_checked: int = 0
    lane_mismatches: int = 0
    lane_not_candidate: int = 0
    off_network: int = 0
    lane_mismatch_examples: list[dict[str, Any]] = field(default_factory=list)
    unplaced: dict[str, str] = field(default_factory=dict)  # vehicle id -> why
    dropped: list[str] = field(default_factory=list)  # VRUs left out (vru="drop")
    sumo_driven: list[str] = field(default_factory=list)
    route_fallbacks: list[str] = field(default_factory=list)  # keepRoute 1 vehicles switched to 2

    @property
    def us_per_vehicle_step(self) -> float:
        """Wall time per placed vehicle per step [us] (SUMO stepping included)."""
        return self.seconds * 1e6 / self.vehicle_steps if self.vehicle_steps else float("nan")

    @property
    def us_per_move(self) -> float:
        """Time spent adding/moving per placed vehicle per step [us] (SUMO's step excluded)."""
        return self.drive_seconds * 1e6 / self.vehicle_steps if self.vehicle_steps else float("nan")

    @property
    def lane_mismatch_rate(self) -> float:
        return self.lane_mismatches / self.lane_checked if self.lane_checked else float("nan")

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["us_per_vehicle_step"] = self.us_per_vehicle_step
        d["us_per_move"] = self.us_per_move
        d["lane_mismatch_rate"] = self.lane_mismatch_rate
        return {k: (None if isinstance(v, float) and not np.isfinite(v) else v) for k, v in d.items()}

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=2)

    def format(self) -> str:
        """A short human-readable summary."""
        lines = [
            f"replay of recording {self.recording_id} on {self.scenario} (keepRoute {self.keep_route}, "
            f"VRUs {self.vru}): {self.steps} steps, {self.vehicle_steps} vehicle-steps in {self.seconds:.2f} s "
            f"({self.us_per_vehicle_step:.1f} us per vehicle per step, {self.us_per_move:.1f} of it moving)",
            f"position error [m]: mean {self.position_error_mean:.4f}, median {self.position_error_median:.4f}, "
            f"p95 {self.position_error_p95:.4f}, max {self.position_error_max:.4f} ({self.position_samples} samples)",
            f"lanes: {self.lane_mismatches} of {self.lane_checked} differ from the map's nearest lane "
            f"({100 * (self.lane_mismatch_rate if self.lane_checked else 0):.2f} %), {self.lane_not_candidate} not near "
            f"the point, {self.off_network} off the network; SUMO speed error {self.speed_error_mean:.3f} m/s",
            f"not placed by SUMO: {len(self.unplaced)}"
            + (" (" + ", ".join(f"{k}: {v}" for k, v in list(self.unplaced.items())[:10]) + ")" if self.unplaced else ""),
        ]
        if self.dropped:
            lines.append(f"dropped VRUs: {len(self.dropped)}")
        if self.route_fallbacks:
            lines.append(f"switched from keepRoute 1 to 2 (off their route): {len(self.route_fallbacks)}")
        if self.sumo_driven:
            lines.append(f"driven by SUMO: {', '.join(self.sumo_driven)}")
        return "\n".join(lines)


class FidelityMeter:
    """Accumulates position errors and lane agreement frame by frame (``road_map`` None: no lanes)."""

    MAX_EXAMPLES = 10

    def __init__(self, road_map=None):
        self.road_map = road_map
        self.errors: list[np.ndarray] = []
        self.checked = self.mismatch = self.not_cand = self.off = 0
        self.speed_errors: list[np.ndarray] = []
        self.examples: list[dict[str, Any]] = []

    def add(self, frame: Frame, tracks: Sequence, dense: dict[str, np.ndarray], by_id: dict[str, int],
            placed: set[str], sumo_driven: set[int]) -> None:
        j_idx, r_idx = [], []
        for j, vid in enumerate(frame.ids.tolist()):
            r = by_id.get(vid)
            if r is not None and vid in placed and dense["recorded"][r]:
                j_idx.append(j)
                r_idx.append(r)
        if not j_idx:
            return
        j, r = np.array(j_idx), np.array(r_idx)
        self.errors.append(np.hypot(frame.x[j] - dense["x"][r], frame.y[j] - dense["y"][r]))
        if self.road_map is None:
            return
        veh = np.array([tracks[dense["track"][i]].is_vehicle and not tracks[dense["track"][i]].parked for i in r])
        if not veh.any():
            return
        j, r = j[veh], r[veh]
        # SUMO's lane is the lane under the front bumper: ask the map about the same point
        half = np.array([tracks[dense["track"][i]].length for i in r]) / 2
        h = dense["heading"][r]
        xy = np.column_stack([dense["x"][r] + half * np.cos(h), dense["y"][r] + half * np.sin(h)])
        near = self.road_map.nearest_lanes(xy, h)
        for jj, cand in zip(j.tolist(), near):
            if not cand:
                continue
            self.checked += 1
            lane = frame.lane[jj]
            if lane == "":
                self.off += 1
            elif lane != cand[0]:
                self.mismatch += 1
                self.not_cand += lane not in cand
                if len(self.examples) < self.MAX_EXAMPLES:
                    self.examples.append({"vehicle": str(frame.ids[jj]), "frame": int(frame.frame),
                                          "sumo_lane": str(lane), "map_lane": cand[0]})

    def add_speed(self, sumo_frame: Frame, dense: dict[str, np.ndarray], by_id: dict[str, int],
                  placed: set[str]) -> None:
        """SUMO's speed against the recorded one (placed vehicles on recorded frames)."""
        pairs = [(j, by_id[v]) for j, v in enumerate(sumo_frame.ids.tolist())
                 if v in placed and v in by_id and dense["recorded"][by_id[v]]]
        if pairs:
            j, r = (np.array(p) for p in zip(*pairs))
            self.speed_errors.append(np.abs(sumo_frame.speed[j] - dense["speed"][r]))

    def fill(self, report: ReplayReport) -> None:
        e = np.concatenate(self.errors) if self.errors else np.zeros(0)
        if len(e):
            report.position_error_mean = float(e.mean())
            report.position_error_median = float(np.median(e))
            report.position_error_p95 = float(np.percentile(e, 95))
            report.position_error_max = float(e.max())
        report.position_samples = int(len(e))
        report.lane_checked, report.lane_mismatches, report.off_network = self.checked, self.mismatch, self.off
        report.lane_not_candidate = self.not_cand
        if self.speed_errors:
            report.speed_error_mean = float(np.concatenate(self.speed_errors).mean())
        report.lane_mismatch_examples = list(self.examples)
