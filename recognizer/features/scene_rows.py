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
from typing import Collection

import numpy as np

from recognizer.schema import NO_VEHICLE_DIST, NO_VEHICLE_SPEED


class SceneRows:
    """Rows of a scene per lane (increasing), the row of each vehicle id, and ``s`` [m] and
    ``|speed|`` [m/s] per row.

    :meth:`front` and :meth:`oncoming` also name the vehicle found (None: none), and skip the
    ids in ``unseen`` (the vehicles an ego does not see, for the as-seen features)."""

    def __init__(self, scene):
        self.scene = scene
        self.rows: dict[str, list[int]] = {}
        for i, lane in enumerate(scene.lane.tolist()):
            self.rows.setdefault(lane, []).append(i)
        self.ids: list[str] = [str(v) for v in scene.ids.tolist()]
        self.by_id = {v: i for i, v in enumerate(self.ids)}
        self.s = scene.s.tolist()
        self.speed = np.abs(scene.speed).tolist()

    def _candidates(self, offsets: dict, exclude: str, unseen: Collection[str] = ()) -> list[tuple[int, float]]:
        me = self.by_id.get(exclude, -1)
        if not unseen:
            return sorted((i, off) for lane, off in offsets.items() for i in self.rows.get(lane, ()) if i != me)
        skip = {self.by_id[v] for v in unseen if v in self.by_id}
        skip.add(me)
        return sorted((i, off) for lane, off in offsets.items() for i in self.rows.get(lane, ()) if i not in skip)

    def front(self, offsets: dict, exclude: str, s0: float, min_ahead: float,
              unseen: Collection[str] = ()) -> tuple[float, float, str | None]:
        """(distance [m], speed [m/s], id) of the nearest vehicle (not ``exclude``, none of
        ``unseen``) more than ``min_ahead`` [m] ahead of ``s0`` [m] along a path whose lanes
        start at ``offsets`` (lane -> [m] along the path); (NO_VEHICLE_DIST, NO_VEHICLE_SPEED,
        None) when none."""
        best, d_best = (NO_VEHICLE_DIST, NO_VEHICLE_SPEED, None), math.inf
        for i, off in self._candidates(offsets, exclude, unseen):
            d = off + self.s[i] - s0
            if d > min_ahead and d < d_best:
                d_best, best = d, (float(d), float(self.speed[i]), self.ids[i])
        return best

    def oncoming(self, crossings, exclude: str, max_range: float,
                 unseen: Collection[str] = ()) -> tuple[float, float, str | None]:
        """(distance [m] to its crossing point, speed [m/s], id) of the nearest vehicle (not
        ``exclude``, none of ``unseen``) within ``max_range`` [m] before the crossing point of any
        of ``crossings``; (NO_VEHICLE_DIST, NO_VEHICLE_SPEED, None) when none."""
        best = (NO_VEHICLE_DIST, NO_VEHICLE_SPEED, None)
        for c in crossings:
            for i, off in self._candidates(c.offsets, exclude, unseen):
                d = off - self.s[i]
                if 0.0 < d < max_range and d < best[0]:
                    best = (float(d), float(self.speed[i]), self.ids[i])
        return best
