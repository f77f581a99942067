"""The SUMO bridge: start SUMO, step it, and stream every vehicle's state as Frames.

* :mod:`~ogrit_sim.bridge.simulation`: :class:`Simulation` (libsumo by default, TraCI for a GUI
  or several clients).
* :mod:`~ogrit_sim.bridge.frames`: reading a running simulation into Frames.
* :mod:`~ogrit_sim.bridge.command`: pose conversions, the vClass map and the SUMO command line.
* :mod:`~ogrit_sim.bridge.sumo_home`: the lazy lookup of the SUMO installation.
"""

from __future__ import annotations

from ogrit_sim.bridge.simulation import Simulation, SimulationError, from_sumo_pose, to_sumo_pose
from ogrit_sim.bridge.sumo_home import sumo_binary

__all__ = ["Simulation", "SimulationError", "from_sumo_pose", "sumo_binary", "to_sumo_pose"]
