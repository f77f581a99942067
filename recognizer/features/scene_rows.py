"""The vehicles of one :class:`~recognizer.map.lane_geometry.Scene` grouped by lane, for the base features
``vehicle_in_front_*`` and ``oncoming_vehicle_*`` (:mod:`recognizer.features.extractor`).

A path or a crossing names a handful of lanes; looking up the scene's vehicles on those lanes
(rows in scene order) replaces a scan of every vehicle. The scans below visit the candidates
in scene order with a strict ``<``, so equal distances resolve as a scan of the whole scene
would. Plain Python: the candidate lists hold a few vehicles, where numpy's per-call cost
dominates.
"""

from __future__ import annotations

import math

import numpy as np

from recognizer.schema import NO_VEHICLE_DIST, NO_VEHICLE_SPEED


class SceneRows:
    """Rows of a scene per lane (increasing), the row of each vehicle id, and ``s`` [m] and
    ``|speed|`` [m/s] per row."""

    def __init__(self, scene):
        self.scene = scene
        self.rows: dict[str, list[int]] = {}
        for i, lane in enumerate(scene.lane.tolist()):
            self.rows.setdefault(lane, []).append(i)
        self.by_id = {v: i for i, v in enumerate(scene.ids.tolist())}
        self.s = scene.s.tolist()
        self.speed = np.abs(scene.speed).tolist()

    def _candidates(self, offsets: dict, exclude: str) -> list[tuple[int, float]]:
        me = self.by_id.get(exclude, -1)
        return sorted((i, off) for lane, off in offsets.items() for i in self.rows.get(lane, ()) if i != me)

    def front(self, offsets: dict, exclude: str, s0: float, min_ahead: float) -> tuple[float, float]:
        """(distance [m], speed [m/s]) of the nearest vehicle (not ``exclude``) more than
        ``min_ahead`` [m] ahead of ``s0`` [m] along a path whose lanes start at ``offsets``
        (lane -> [m] along the path); (NO_VEHICLE_DIST, NO_VEHICLE_SPEED) when none."""
        best, d_best = (NO_VEHICLE_DIST, NO_VEHICLE_SPEED), math.inf
        for i, off in self._candidates(offsets, exclude):
            d = off + self.s[i] - s0
            if d > min_ahead and d < d_best:
                d_best, best = d, (float(d), float(self.speed[i]))
        return best

    def oncoming(self, crossings, exclude: str, max_range: float) -> tuple[float, float]:
        """(distance [m] to its crossing point, speed [m/s]) of the nearest vehicle (not
        ``exclude``) within ``max_range`` [m] before the crossing point of any of ``crossings``."""
        best = (NO_VEHICLE_DIST, NO_VEHICLE_SPEED)
        for c in crossings:
            for i, off in self._candidates(c.offsets, exclude):
                d = off - self.s[i]
                if 0.0 < d < max_range and d < best[0]:
                    best = (float(d), float(self.speed[i]))
        return best
