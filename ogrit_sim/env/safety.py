"""Safety of the ego, measured by SUMO's own instruments, with a body-overlap cross-check.

* **SSM device** on the ego (:func:`ssm_arguments`): SUMO's surrogate safety measures per
  encounter with another vehicle: minimum time to collision (TTC), maximum deceleration rate
  to avoid a crash (DRAC) and post-encroachment time (PET), each with its conflict type
  (crossing, merging, following, ... from the lanes and the junction's foe matrix;
  :data:`ENCOUNTER_TYPES`), written to a file that :func:`read_ssm` parses per foe.
* **Collisions**: SUMO's own check with ``--collision.check-junctions`` (on junction-internal
  lanes too), read every step with ``simulation.getCollisions()``; :class:`Footprints` is the
  project's cross-check at each decision frame: the overlap of the vehicles' bodies bent along the
  paths their fronts took, as SUMO draws them (:func:`collides` is the straight boxes' exact test).
* **Fault** as nuPlan assigns it (:func:`at_fault`): a collision is not the ego's fault when the
  ego stood still or was hit from behind (the other vehicle's front against the ego's rear half,
  driving the same way).

An episode is **unsafe** (:func:`unsafe`) on a collision, or against a vehicle whose true path
conflicts with the ego's (SUMO's foe matrix): TTC < ``UNSAFE_TTC``, PET < ``UNSAFE_PET`` or
DRAC > ``UNSAFE_DRAC``, **measured once the ego is committed**: from the first decision at which
stopping at its stop line would take more than ``UNSAFE_DRAC`` (or it is past the line). Before
that, SSM's values assume the ego drives on into the junction, which it need not: an ego that
can still stop at its line with a comfortable deceleration is not in danger, whatever the device
extrapolates. (Without this rule a waiting left-turner crossing ahead of an ego that approaches its
line to stop there read as DRAC 4.1-4.3 m/s^2 for every policy, ``cautious`` included, in about a
third of the episodes at Heckstrasse's case ``c``.)

>>> import numpy as np
>>> ego = np.array([0.0, 0.0, 0.0, 10.0, 4.5, 1.8])             # x, y, heading, speed, length, width
>>> cars = np.array([[30.0, 0.0, np.pi, 0.0, 4.5, 1.8], [3.0, 1.0, 0.5, 5.0, 4.5, 1.8]])
>>> collides(ego, cars).tolist()
[False, True]
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

UNSAFE_TTC = 1.5  # [s]
UNSAFE_PET = 1.0  # [s]
UNSAFE_DRAC = 3.4  # [m/s^2]
SSM_MEASURES = ("TTC", "DRAC", "PET")
SSM_THRESHOLDS = (3.0, 2.0, 2.0)  # [s, m/s^2, s]: SUMO logs a conflict beyond these (well past the unsafe ones)
SSM_RANGE = 50.0  # [m] the device's detection range
STOPPED = 0.5  # [m/s] an ego slower than this at a collision stood still
SAME_WAY = math.radians(30.0)  # [rad]

ENCOUNTER_TYPES = {
    0: "noconflict_ahead", 1: "following", 2: "following_follower", 3: "following_leader",
    4: "on_adjacent_lanes", 5: "merging", 6: "merging_leader", 7: "merging_follower", 8: "merging_adjacent",
    9: "crossing", 10: "crossing_leader", 11: "crossing_follower", 12: "ego_entered_conflict_area",
    13: "foe_entered_conflict_area", 14: "both_entered_conflict_area", 15: "ego_left_conflict_area",
    16: "foe_left_conflict_area", 17: "both_left_conflict_area", 18: "following_passed", 19: "merging_passed",
    20: "oncoming", 21: "noconflict_behind", 22: "collision", 23: "egoleader_foe_left_conflict_area",
}
"""SUMO's SSM encounter types (``MSDevice_SSM::EncounterType``)."""


def ssm_arguments(vid: str, out_file: str | Path) -> list[str]:
    """SUMO options equipping vehicle ``vid`` (only it) with an SSM device writing to ``out_file``,
    and SUMO's collision check on junctions."""
    return ["--device.ssm.explicit", vid, "--device.ssm.measures", " ".join(SSM_MEASURES),
            "--device.ssm.thresholds", " ".join(f"{x:g}" for x in SSM_THRESHOLDS),
            "--device.ssm.range", f"{SSM_RANGE:g}", "--device.ssm.file", str(out_file),
            "--collision.check-junctions", "true"]


@dataclass(frozen=True)
class Encounter:
    """One SSM conflict of the ego with ``foe``: the lowest TTC [s], highest DRAC [m/s^2] and the
    PET [s] (None when not measured), with the encounter type of each (:data:`ENCOUNTER_TYPES`)."""

    foe: str
    begin: float
    end: float
    ttc: float | None = None
    drac: float | None = None
    pet: float | None = None
    ttc_type: str | None = None
    drac_type: str | None = None
    pet_type: str | None = None
    ttc_time: float | None = None  # [s] when each extreme value was measured
    drac_time: float | None = None
    pet_time: float | None = None

    @property
    def unsafe(self) -> bool:
        """Any of the measures beyond its threshold, whenever it was measured."""
        return self.unsafe_from(-math.inf)

    def unsafe_from(self, t: float) -> bool:
        """A measure beyond its threshold at or after ``t`` [s] (a measure without its time counts)."""
        def after(when):
            return when is None or when >= t
        return ((self.ttc is not None and self.ttc < UNSAFE_TTC and after(self.ttc_time))
                or (self.pet is not None and self.pet < UNSAFE_PET and after(self.pet_time))
                or (self.drac is not None and self.drac > UNSAFE_DRAC and after(self.drac_time)))

    def to_dict(self) -> dict:
        return {k: getattr(self, k) for k in ("foe", "begin", "end", "ttc", "drac", "pet", "ttc_type",
                                              "drac_type", "pet_type", "ttc_time", "drac_time", "pet_time")}


def _value(el) -> tuple[float | None, str | None, float | None]:
    """(value, encounter type, time [s]) of one SSM measure element."""
    if el is None or el.get("value") in (None, "NA"):
        return None, None, None
    t = el.get("type")
    kind = ENCOUNTER_TYPES.get(int(t), t) if t not in (None, "NA") and t.isdigit() else t
    when = el.get("time")
    return float(el.get("value")), kind, (None if when in (None, "NA") else float(when))


def read_ssm(path: str | Path, ego: str = "ego") -> list[Encounter]:
    """The encounters of ``ego`` in an SSM output file (empty when the file is missing or empty)."""
    p = Path(path)
    if not p.is_file() or p.stat().st_size == 0:
        return []
    try:
        root = ET.parse(p).getroot()
    except ET.ParseError:  # SUMO was killed mid-write: the conflicts written so far are lost
        return []
    out = []
    for c in root.iter("conflict"):
        if c.get("ego") != ego:
            continue
        ttc, ttc_t, ttc_w = _value(c.find("minTTC"))
        drac, drac_t, drac_w = _value(c.find("maxDRAC"))
        pet, pet_t, pet_w = _value(c.find("PET"))
        out.append(Encounter(str(c.get("foe")), float(c.get("begin", "nan")), float(c.get("end", "nan")),
                             ttc, drac, pet, ttc_t, drac_t, pet_t, ttc_w, drac_w, pet_w))
    return out


def at_fault(ego: np.ndarray, other: np.ndarray) -> bool:
    """nuPlan's rule for a collision of ``ego`` with ``other`` (rows as in :func:`collides`): not the
    ego's fault when it stood still or was hit from behind by a vehicle driving the same way."""
    if ego[3] < STOPPED:
        return False
    fwd = np.array([math.cos(ego[2]), math.sin(ego[2])])
    rel = other[:2] - ego[:2]
    dh = abs((other[2] - ego[2] + math.pi) % (2 * math.pi) - math.pi)
    behind = float(rel @ fwd) < 0.0
    return not (behind and dh < SAME_WAY and other[3] >= ego[3] - 0.5)


def committed(stop_distance: float | None, speed: float) -> bool:
    """The ego can no longer stop at its stop line ``stop_distance`` [m] ahead (None or <= 0: past
    it) at speed ``speed`` [m/s] braking at most ``UNSAFE_DRAC``."""
    return stop_distance is None or stop_distance <= 0.0 or speed * speed / (2.0 * stop_distance) > UNSAFE_DRAC


def unsafe(collided: bool, encounters, conflicting: set[str], committed_at: float = -math.inf) -> bool:
    """The episode's verdict (module docstring): a collision, or an encounter with a vehicle in
    ``conflicting`` (the ids whose true path conflicts with the ego's) unsafe at or after
    ``committed_at`` [s] (when the ego became committed; ``inf``: never, so only a collision counts)."""
    return bool(collided or any(e.unsafe_from(committed_at) for e in encounters if e.foe in conflicting))


def _axes(h: np.ndarray) -> np.ndarray:
    """Unit axes (n, 2, 2) of boxes with headings ``h`` [rad]: forward and left."""
    c, s = np.cos(h), np.sin(h)
    return np.stack([np.stack([c, s], -1), np.stack([-s, c], -1)], axis=1)


def collides(ego: np.ndarray, others: np.ndarray) -> np.ndarray:
    """(m,) bool: the ego's box overlaps each other box.

    ``ego``: (6,) and ``others``: (m, 6) rows ``x, y, heading, speed, length, width``
    (box centre [m], heading [rad], speed [m/s], size [m]).
    """
    others = np.atleast_2d(others)
    if not len(others):
        return np.zeros(0, bool)
    d = others[:, :2] - ego[None, :2]
    half_e = np.array([ego[4], ego[5]]) / 2
    half_o = others[:, 4:6] / 2
    ax_e = _axes(np.array([ego[2]]))[0]  # (2, 2)
    ax_o = _axes(others[:, 2])  # (m, 2, 2)
    sep = np.zeros(len(others), bool)
    for k in range(2):  # the ego's axes
        a = ax_e[k]
        r_o = (np.abs(ax_o @ a) * half_o).sum(axis=1)
        sep |= np.abs(d @ a) > half_e[k] + r_o
    for k in range(2):  # the other boxes' axes
        a = ax_o[:, k]  # (m, 2)
        r_e = (np.abs(a @ ax_e.T) * half_e).sum(axis=1)
        sep |= np.abs((d * a).sum(axis=1)) > half_o[:, k] + r_e
    return ~sep


TRAIL_POINTS = 60  # front positions kept a vehicle (12 m of body at 0.2 m apart)
TRAIL_MIN_STEP = 0.2  # [m] the trail's points are this far apart (the newest moves with the front until then)
TRAIL_JUMP = 1.0  # [m] a sideways move this large (an instantaneous lane change, a teleport) restarts the trail
TRAIL_LEAP = 5.0  # [m] so does a move ahead this large (125 m/s at SUMO's 0.04 s steps: a teleport)


class Footprints:
    """The cross-check's vehicle bodies, bent as SUMO bends them: the path the front bumper took.

    SUMO draws a vehicle along its lanes, from its front position back ``length`` along the lanes it
    came by, so a vehicle in a curve is a curved strip. A straight box drawn back from the front along
    SUMO's angle (the chord from the back to the front) cuts the curve instead: at Frankenburg the
    straight boxes of vehicles passing each other in opposite curves overlapped where their bodies did
    not. Here a vehicle's body is its front's trail (a point a SUMO step, :meth:`update`; at the 0.2 s
    of a decision the chords between the points were as far off the curve as the overlaps were deep),
    cut at its length and extended straight back along the oldest heading where the trail is shorter,
    widened to its width (``shapely``'s buffer with flat ends). A straight trail gives exactly the box
    of :func:`collides`. A sideways jump of the front (SUMO's instantaneous lane change without the
    sublane model) restarts the trail, as SUMO redraws the vehicle on its new lane.
    """

    def __init__(self) -> None:
        self._trails: dict[str, list[tuple[float, float, float]]] = {}  # id -> [(x, y, heading)], newest last

    def update(self, ids, x, y, heading) -> None:
        """Append the front bumpers ``x, y`` [m] of vehicles ``ids``, heading ``heading`` [rad]."""
        for vid, px, py, h in zip(ids, x, y, heading):
            trail = self._trails.setdefault(str(vid), [])
            if trail:
                lx, ly, _ = trail[-1]
                dx, dy = px - lx, py - ly
                c, s = math.cos(h), math.sin(h)
                if abs(-dx * s + dy * c) > TRAIL_JUMP or not -0.05 < dx * c + dy * s < TRAIL_LEAP:
                    trail.clear()  # jumped sideways, back or far ahead (a teleport): no trail to follow
                elif len(trail) > 1 and math.hypot(px - trail[-2][0], py - trail[-2][1]) < TRAIL_MIN_STEP:
                    trail.pop()  # the newest point moves on until it is TRAIL_MIN_STEP past the one before
            trail.append((float(px), float(py), float(h)))
            if len(trail) > TRAIL_POINTS:
                del trail[0]

    def centreline(self, vid: str, length: float) -> np.ndarray:
        """(k, 2) the body's centre line of ``vid`` [m], front first, ``length`` [m] long."""
        trail = self._trails[str(vid)]
        pts = np.array(trail, float)[::-1]
        along = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts[:, :2], axis=0).T))])
        k = int(np.searchsorted(along, length))  # the first point at least ``length`` back
        if k < len(pts):
            f = (length - along[k - 1]) / max(along[k] - along[k - 1], 1e-12)
            end = pts[k - 1, :2] + f * (pts[k, :2] - pts[k - 1, :2])
            return np.vstack([pts[:k, :2], end])
        h = pts[-1, 2]  # the trail is shorter than the body: straight on back along its oldest heading
        return np.vstack([pts[:, :2], pts[-1, :2] - (length - along[-1]) * np.array([math.cos(h), math.sin(h)])])

    def body(self, vid: str, length: float, width: float):
        """``vid``'s body: a ``shapely`` polygon."""
        return _widened(self.centreline(vid, length), width)

    def overlap(self, vid: str, length: float, width: float, others, lengths, widths) -> np.ndarray:
        """(m,) bool: the body of ``vid`` overlaps the body of each of ``others``. The bodies' chord
        boxes, widened by how far each body bends off its chord, are tested first (:func:`_boxes_overlap`);
        only the pairs whose boxes overlap are tested exactly (``shapely``)."""
        import shapely

        if not len(others):
            return np.zeros(0, bool)
        lines = [self.centreline(v, ln) for v, ln in zip([vid, *others], [length, *lengths])]
        boxes = [_chord_box(line, w) for line, w in zip(lines, [width, *widths])]
        out = np.array([_boxes_overlap(boxes[0], b) for b in boxes[1:]])
        if out.any():
            k = np.flatnonzero(out)
            out[k] = shapely.intersects(_widened(lines[0], width), [_widened(lines[j + 1], widths[j]) for j in k.tolist()])
        return out

    def forget(self, keep) -> None:
        """Drop the trails of vehicles not in ``keep``."""
        keep = set(map(str, keep))
        for vid in [v for v in self._trails if v not in keep]:
            del self._trails[vid]


def _widened(line: np.ndarray, width: float):
    """The polygon of centre line ``line`` [m] widened to ``width`` [m]: flat ends, round joints."""
    import shapely

    return shapely.buffer(shapely.LineString(line), width / 2, cap_style="flat", join_style="round", quad_segs=4)


def _chord_box(line: np.ndarray, width: float) -> tuple[float, float, float, float, float]:
    """The box (``x, y, heading, length, width``) of the chord from ``line``'s last point to its
    first, widened on each side by the line's farthest distance from the chord and lengthened by
    ``width`` (a flat end square to a bent line's end juts past the chord's end): it holds the body."""
    d = line[0] - line[-1]
    n = float(np.hypot(*d))
    u = d / n if n > 0 else np.array([1.0, 0.0])
    bulge = float(np.abs((line - line[-1]) @ np.array([-u[1], u[0]])).max())
    mid = (line[0] + line[-1]) / 2
    return float(mid[0]), float(mid[1]), math.atan2(u[1], u[0]), n + width, width + 2 * bulge


def _boxes_overlap(a, b) -> bool:
    """Two boxes (``x, y, heading, length, width``) overlap: :func:`collides` for one pair, in scalars
    (a SUMO step's few pairs cost less so than numpy's overhead on tiny arrays)."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    ca, sa, cb, sb = math.cos(a[2]), math.sin(a[2]), math.cos(b[2]), math.sin(b[2])
    for ux, uy in ((ca, sa), (-sa, ca), (cb, sb), (-sb, cb)):
        ra = a[3] / 2 * abs(ca * ux + sa * uy) + a[4] / 2 * abs(-sa * ux + ca * uy)
        rb = b[3] / 2 * abs(cb * ux + sb * uy) + b[4] / 2 * abs(-sb * ux + cb * uy)
        if abs(dx * ux + dy * uy) > ra + rb:
            return False
    return True


def frame_rows(frame, rows: np.ndarray | int | None = None) -> np.ndarray:
    """(n, 6) rows ``x, y, heading, speed, length, width`` of a :class:`recognizer.frame.Frame`
    ((6,) for one row number)."""
    if isinstance(rows, (int, np.integer)):
        return frame_rows(frame, np.array([rows]))[0]
    idx = slice(None) if rows is None else rows
    return np.column_stack([frame.x[idx], frame.y[idx], frame.heading[idx], frame.speed[idx],
                            frame.length[idx], frame.width[idx]]).astype(float)


__all__ = ["committed", "Encounter", "ENCOUNTER_TYPES", "UNSAFE_TTC", "UNSAFE_PET", "UNSAFE_DRAC", "ssm_arguments", "read_ssm",
           "at_fault", "unsafe", "collides", "frame_rows", "Footprints"]
