"""Synthetic traffic without SUMO: vehicles at constant speed along seeded random lane routes of a map.

For benchmarks and tests of the recognizer on the real maps (``benchmarks/bench_recognizer.py``,
``bench_scaling.py``, ``tests/recognizer/test_query_speedups.py``). Every tenth vehicle is a
truck or bus (10 m x 2.5 m), the others cars (4.5 m x 1.8 m); speeds are U(4, 12) [m/s].
Nothing here is used by the recognizer itself.
"""

from __future__ import annotations

import numpy as np

from recognizer.frame import Frame
from recognizer.map import RoadMap


class RouteTraffic:
    """``n`` vehicles ``v0 .. v{n-1}`` driving along random lane routes of ``road_map`` (seeded)."""

    def __init__(self, road_map: RoadMap, n: int, seed: int):
        rng = np.random.default_rng(seed)
        lanes = [i for i in road_map.lane_ids if road_map.lane(i).allows_cars and not road_map.lane(i).is_internal
                 and road_map.lane(i).length > 10]
        self.m = road_map
        self.routes: list[list[str]] = []
        self.s0: list[float] = []
        self.v: list[float] = []
        for _ in range(n):
            route = [lanes[int(rng.integers(len(lanes)))]]
            for _ in range(8):
                succ = road_map.successors(route[-1])
                if not succ:
                    break
                route.append(succ[int(rng.integers(len(succ)))])
            self.routes.append(route)
            self.s0.append(float(rng.uniform(0, road_map.lane(route[0]).length)))
            self.v.append(float(rng.uniform(4, 12)))
        self.cls = np.array(["truck_bus" if k % 10 == 9 else "car" for k in range(n)], dtype=object)

    def _pose(self, k: int, t: float) -> tuple[float, float, float, str]:
        """Centre x, y [m], heading [rad] and lane of vehicle ``k`` at time ``t`` [s]."""
        s = self.s0[k] + self.v[k] * t
        route = self.routes[k]
        for i, lane in enumerate(route):
            length = self.m.lane(lane).length
            if s <= length or i == len(route) - 1:
                s = min(s, length)
                x, y = self.m.point_at(lane, s)
                return x, y, self.m.heading_at(lane, s), lane
            s -= length
        raise AssertionError("unreachable: a route has at least one lane")

    def frame(self, t: float) -> Frame:
        """The traffic at time ``t`` [s] as a :class:`Frame`."""
        n = len(self.routes)
        x, y, h, lane = (np.array(c) for c in zip(*[self._pose(k, t) for k in range(n)]))
        big = self.cls == "truck_bus"
        return Frame(t, np.array([f"v{k}" for k in range(n)], dtype=object), x.astype(float), y.astype(float),
                     h.astype(float), np.array(self.v), np.zeros(n), np.where(big, 10.0, 4.5),
                     np.where(big, 2.5, 1.8), self.cls, lane.astype(object))
