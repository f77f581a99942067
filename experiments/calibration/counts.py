"""What calibration counts straight from the recorded tracks instead of fitting: the arrival rate at
every entry, the turning shares (entry -> goal), the class mix and the cars' sizes.

* *Entry* of a track: the scenario's demand entry edge (:func:`ogrit_sim.demand.scenario_routes`)
  whose car-lane centre line passes within ``ENTRY_RADIUS`` of the track's first position, heading
  within ``ENTRY_ANGLE`` of the lane's; a track that starts elsewhere (already inside the map when
  the recording began) counts for no entry.
* *Goal* of a track: its true goal by the authors' rule (:func:`experiments.data.true_goal`: the
  last scenario goal it passes within ``goal_threshold`` of).
* *Arrival rate* of an entry [veh/h]: its tracks / the recordings' duration.
* *Turning shares* of an entry: its tracks' goals, counted; an entry with fewer than
  ``MIN_ENTRY_TRACKS`` labelled tracks keeps the scenario's shares. Fewer than ``MIN_TRACKS``
  labelled tracks in all is an error (:class:`TooFewTracksError`, exit code 2).
* *Class mix*: the share of ``truck_bus`` among the vehicle tracks; *sizes*: mean and deviation of
  the cars' length and width [m] (the deviation corrected for the demand's clipping, so that the
  demand draws what was recorded).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Iterable, Sequence

import numpy as np

from recognizer.errors import UserError

ENTRY_RADIUS = 3.0  # [m] the first position of a track this close to an entry's lane centre line
ENTRY_ANGLE = math.radians(45.0)  # [rad]
MIN_TRACKS = 50  # labelled tracks (entry and goal known) needed to count turning shares at all
MIN_ENTRY_TRACKS = 20  # labelled tracks an entry needs for its own shares
LENGTH_CLIP, WIDTH_CLIP = 5 / 3, 15 / 8  # the demand clips car length / width at mean +- this many deviations


class TooFewTracksError(UserError):
    """The recordings hold too few labelled tracks to count turning shares."""


@dataclass(frozen=True)
class Counted:
    """The counted demand of a scenario (see the module docstring)."""

    entry_rates: dict[str, float]  # [veh/h]
    turning: dict[str, tuple[float, ...]]  # entry -> share per goal index (entries with enough tracks)
    entry_tracks: dict[str, int]  # labelled tracks per entry
    truck_share: float
    car_length: float  # [m]
    car_length_dev: float
    car_width: float
    car_width_dev: float
    tracks: int  # vehicle tracks
    labelled: int  # tracks with both an entry and a goal
    duration_s: float
    kept_shares: tuple[str, ...] = field(default=())  # entries with too few tracks (scenario's shares kept)

    def overlay_tables(self) -> dict:
        """The ``[demand]``, ``[entry_rates]`` and ``[turning]`` tables of an overlay."""
        return {"demand": {"rate_veh_h": round(sum(self.entry_rates.values()), 3),
                           "truck_share": round(self.truck_share, 4),
                           "car_length": round(self.car_length, 3), "car_length_dev": round(self.car_length_dev, 3),
                           "car_width": round(self.car_width, 3), "car_width_dev": round(self.car_width_dev, 3)},
                "entry_rates": {e: round(r, 3) for e, r in self.entry_rates.items()},
                "turning": {e: {str(g): round(s, 4) for g, s in enumerate(sh) if s > 0}
                            for e, sh in self.turning.items()}}


def clipped_std_factor(c: float) -> float:
    """Standard deviation of a standard normal clipped to [-c, c] (the factor the demand's clipping
    shrinks a deviation by)."""
    phi = math.exp(-c * c / 2) / math.sqrt(2 * math.pi)
    Phi = 0.5 * (1 + math.erf(c / math.sqrt(2)))
    return math.sqrt((2 * Phi - 1) - 2 * c * phi + 2 * c * c * (1 - Phi))


def _entry_lines(scenario):
    """Per entry edge: its car lanes as (segment starts (m, 2), vectors (m, 2), headings (m,))."""
    from ogrit_sim.demand import load_net, scenario_routes

    net = load_net(scenario)
    out = {}
    for entry in sorted(scenario_routes(scenario)):
        segs = [np.column_stack([s[:-1], s[1:] - s[:-1]]) for ln in net.getEdge(entry).getLanes()
                if ln.allows("passenger") for s in [np.asarray(ln.getShape())[:, :2]] if len(s) >= 2]
        seg = np.vstack(segs)
        out[entry] = (seg[:, :2], seg[:, 2:], np.arctan2(seg[:, 3], seg[:, 2]))
    return out


def entry_of(lines, x: float, y: float, heading: float) -> str | None:
    """The entry whose lane passes within ``ENTRY_RADIUS`` of (x, y) [m] heading along it, nearest first."""
    best, best_d = None, ENTRY_RADIUS
    p = np.array([x, y])
    for entry, (a, d, h) in lines.items():
        u = np.clip(np.einsum("ij,ij->i", p - a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-12), 0, 1)
        dist = np.hypot(*(p - a - u[:, None] * d).T)
        ok = np.abs((heading - h + np.pi) % (2 * np.pi) - np.pi) <= ENTRY_ANGLE
        if ok.any() and dist[ok].min() <= best_d:
            best, best_d = entry, float(dist[ok].min())
    return best


def count(scenario, recordings: Sequence, *, min_tracks: int = MIN_TRACKS,
          min_entry_tracks: int = MIN_ENTRY_TRACKS) -> Counted:
    """The counted demand of ``scenario`` from its ``recordings`` (:class:`ogrit_sim.recordings.Recording`)."""
    from experiments.data import true_goal
    from ogrit_sim.demand import scenario_routes
    from ogrit_sim.traffic import is_vehicle

    lines = _entry_lines(scenario)
    goals = scenario.goal_points
    per_entry: dict[str, list[int]] = {e: [] for e in lines}
    arrivals = {e: 0 for e in lines}
    n_tracks = n_trucks = 0
    lengths, widths = [], []
    duration = 0.0
    for rec in recordings:
        duration += float(rec.duration)
        for tr in _vehicles(rec.tracks, is_vehicle):
            n_tracks += 1
            if tr.cls == "truck_bus":
                n_trucks += 1
            else:
                lengths.append(float(tr.length))
                widths.append(float(tr.width))
            entry = entry_of(lines, float(tr.x[0]), float(tr.y[0]), float(tr.heading[0]))
            if entry is None:
                continue
            arrivals[entry] += 1
            xy = np.column_stack([tr.x, tr.y])
            g = true_goal(np.asarray(tr.frame) / rec.frame_rate, xy, goals, scenario.goal_threshold)
            if g is not None:
                per_entry[entry].append(g.goal_index)
    labelled = sum(len(v) for v in per_entry.values())
    if labelled < min_tracks:
        raise TooFewTracksError(
            f"{scenario.name}: {labelled} recorded tracks with a known entry and goal, at least {min_tracks} are "
            f"needed to count turning shares (of {n_tracks} vehicle tracks in {duration:.0f} s); give more recordings")
    if not duration > 0:
        raise TooFewTracksError(f"{scenario.name}: the recordings last 0 s")
    routes = scenario_routes(scenario)
    turning, kept = {}, []
    for entry, gs in per_entry.items():
        reach = sorted({r.goal for r in routes[entry] if r.goal is not None})
        if len(reach) < 2:
            continue  # one goal: nothing to share
        if len(gs) < min_entry_tracks:
            kept.append(entry)
            continue
        c = np.bincount(np.asarray(gs, int), minlength=len(scenario.goals)).astype(float)
        c[[i for i in range(len(c)) if i not in reach]] = 0.0  # a goal the demand cannot route there
        if c.sum() > 0:
            turning[entry] = tuple(float(v) for v in c / c.sum())
    L = np.asarray(lengths) if lengths else np.array([scenario.demand.car_length])
    W = np.asarray(widths) if widths else np.array([scenario.demand.car_width])
    return Counted(
        entry_rates={e: n / duration * 3600.0 for e, n in arrivals.items()}, turning=turning,
        entry_tracks={e: len(v) for e, v in per_entry.items()}, truck_share=n_trucks / max(n_tracks, 1),
        car_length=float(L.mean()), car_length_dev=float(L.std()) / clipped_std_factor(LENGTH_CLIP),
        car_width=float(W.mean()), car_width_dev=float(W.std()) / clipped_std_factor(WIDTH_CLIP),
        tracks=n_tracks, labelled=labelled, duration_s=duration, kept_shares=tuple(kept))


def _vehicles(tracks: Iterable, is_vehicle) -> Iterable:
    return (t for t in tracks if is_vehicle(t))


__all__ = ["Counted", "ENTRY_ANGLE", "ENTRY_RADIUS", "MIN_ENTRY_TRACKS", "MIN_TRACKS", "TooFewTracksError",
           "clipped_std_factor", "count", "entry_of"]
