"""The road map's data: lanes, junction connections and the map error.

Re-exported by :mod:`recognizer.map.road_map` (``from recognizer.map.road_map import Lane`` keeps working).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from recognizer.errors import OgritSimError


class MapError(OgritSimError, ValueError):
    """A network file is missing or corrupt, a lane id is unknown, or a point is off the network."""


@dataclass(frozen=True, eq=False)
class Lane:
    """One SUMO lane.

    Attributes:
        id: SUMO lane id.  edge: SUMO edge id.  index: 0 = rightmost lane of the edge.
        shape: (n, 2) centreline [m].  length: length of ``shape`` [m].  width: [m].
        is_internal: inside a junction.  junction: junction id of an internal lane, else None.
        allows_cars: passenger cars may drive on it (a *driving lane*).
        section: lane-change group: the edge id for normal lanes, the lane id itself for
            internal lanes (lanes of different junction connections share nothing).
        speed: speed limit [m/s].  from_junction, to_junction: junctions at either end
            (for an internal lane both are its own junction).
    """

    id: str
    edge: str
    index: int
    shape: np.ndarray
    length: float
    width: float
    is_internal: bool
    junction: str | None
    allows_cars: bool
    section: str
    speed: float
    from_junction: str | None
    to_junction: str | None


@dataclass(frozen=True)
class Connection:
    """A junction connection from one normal lane to another.

    ``via``: the internal lanes crossed, in order (may be empty); ``state``: SUMO link
    state ('M' major, 'm' minor, '=' equal, 's' stop, 'w' allway stop, ...);
    ``direction``: SUMO direction ('s', 'l', 'r', 't', 'L', 'R'); ``index``: link index
    within the junction (-1 when unknown).
    """

    from_lane: str
    to_lane: str
    via: tuple[str, ...]
    state: str
    direction: str
    junction: str
    index: int

    @property
    def is_major(self) -> bool:
        return self.state == "M"


MINOR_STATES = frozenset("msw")
"""SUMO link states that have to yield: minor, stop, allway stop."""


__all__ = ["MapError", "Lane", "Connection", "MINOR_STATES"]
