"""The simulated traffic itself: does it flow, and does it drive like people.

* :mod:`~ogrit_sim.traffic.flow`: :func:`check_flow`, the gridlock check (teleports, backlog, throughput).
* :mod:`~ogrit_sim.traffic.realism`: the kinematic statistics the features read (lateral acceleration in
  turns, jerk, braking, headways, ...), each with its human reference band (pure numpy, on tracks).
* :mod:`~ogrit_sim.traffic.zones`: where a sample lies on a network (in a junction, offset from its lane).
* :mod:`~ogrit_sim.traffic.runs`: one simulated run as a recording, with SUMO's teleport and collision counts.
"""

from __future__ import annotations

from ogrit_sim.traffic.flow import check_flow, FlowReport
from ogrit_sim.traffic.realism import (BANDS, CALIBRATION_SAMPLES, SHARE_NAMES, STAT_NAMES, Band, Measured, UnknownStatisticError, band, bands_json, checks,
                                       combine, is_vehicle, measure, summary)
from ogrit_sim.traffic.runs import SimulatedRun, dataset_step, simulate_recording
from ogrit_sim.traffic.zones import NetworkZones

__all__ = ["check_flow", "FlowReport", "BANDS", "CALIBRATION_SAMPLES", "SHARE_NAMES", "STAT_NAMES", "Band", "Measured", "UnknownStatisticError", "band", "bands_json",
           "checks", "combine", "is_vehicle", "measure", "summary", "SimulatedRun", "dataset_step", "simulate_recording",
           "NetworkZones"]
