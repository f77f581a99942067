"""The one shortest-path search of the project (Dijkstra), for any graph given by a neighbour function.

>>> edges = {"a": [("b", 1.0), ("c", 5.0)], "b": [("c", 1.0)], "c": []}
>>> shortest_path("a", "c", lambda n: edges[n])
['a', 'b', 'c']
"""

from __future__ import annotations

import heapq
import itertools
import math
from typing import Callable, Hashable, Iterable, TypeVar

N = TypeVar("N", bound=Hashable)


def shortest_path(start: N, goal: N | Callable[[N], bool], neighbours: Callable[[N], Iterable[tuple[N, float]]]
                  ) -> list[N] | None:
    """Cheapest node sequence from ``start`` to ``goal`` (a node, or a predicate saying which nodes are
    goals); ``neighbours(n)`` yields ``(next node, cost >= 0)``. None when unreachable. Ties are broken by
    insertion order, so the result is deterministic."""
    is_goal = goal if callable(goal) else (lambda n: n == goal)
    best = {start: 0.0}
    prev: dict = {}
    tie = itertools.count()
    heap = [(0.0, next(tie), start)]
    while heap:
        d, _, cur = heapq.heappop(heap)
        if is_goal(cur):
            path = [cur]
            while path[-1] in prev:
                path.append(prev[path[-1]])
            return path[::-1]
        if d > best.get(cur, math.inf):
            continue
        for n, w in neighbours(cur):
            nd = d + w
            if nd < best.get(n, math.inf):
                best[n], prev[n] = nd, cur
                heapq.heappush(heap, (nd, next(tie), n))
    return None
