"""The road map: lanes, the lane graph and right of way, read from a SUMO ``.net.xml``.

* :mod:`~recognizer.map.road_map`: :class:`RoadMap` (lanes, junction-internal lanes, roundabouts,
  nearest-lane queries; cached per network file).
* :mod:`~recognizer.map.lanes`: :class:`Lane`, :class:`Connection` and :class:`MapError`.
* :mod:`~recognizer.map.netfile`: reading the network file with sumolib (no SUMO process).
* :mod:`~recognizer.map.index`: polyline projection and the vectorised segment index.
* :mod:`~recognizer.map.right_of_way`: SUMO link states and the junction response matrix.
* :mod:`~recognizer.map.graph`: shortest paths over the lane graph.
* :mod:`~recognizer.map.crossings`: where two lane paths cross or merge.
* :mod:`~recognizer.map.turns`: turn geometry: the radius along a path, the speed a turn allows at a
  lateral acceleration, smoothing of shapes (the networks' turn speeds are built from it).
* :mod:`~recognizer.map.conflicts`: whether two junction paths conflict (:func:`paths_conflict`,
  the notion the closed loop and the stress tests' decisions share).
* :mod:`~recognizer.map.lane_geometry`: the cached per-map geometry the features read
  (lane polygons, paths, vehicles placed on lanes: :class:`Scene`).
"""

from __future__ import annotations

from recognizer.map.conflicts import CONFLICT_CLEARANCE, junction_via, paths_conflict
from recognizer.map.crossings import Crossing
from recognizer.map.graph import shortest_path
from recognizer.map.lane_geometry import build_scene, LaneGeometry, Scene
from recognizer.map.lanes import MINOR_STATES, Connection, Lane, MapError
from recognizer.map.netfile import NetworkFileError, read_net
from recognizer.map.right_of_way import RightOfWay
from recognizer.map.road_map import RoadMap
from recognizer.map.turns import TURN_LAT_ACC, min_radius, turn_speed, turn_speeds

__all__ = ["CONFLICT_CLEARANCE", "junction_via", "paths_conflict", "Crossing", "shortest_path", "build_scene",
           "LaneGeometry", "Scene", "MINOR_STATES", "Connection", "Lane", "MapError", "NetworkFileError", "read_net",
           "RightOfWay", "RoadMap", "TURN_LAT_ACC", "min_radius", "turn_speed", "turn_speeds"]
