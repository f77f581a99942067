"""Checks of the simulated traffic itself.

* :mod:`~ogrit_sim.traffic.flow`: :func:`check_flow`, the gridlock check (teleports, backlog, throughput).
"""

from __future__ import annotations

from ogrit_sim.traffic.flow import check_flow, FlowReport

__all__ = ["check_flow", "FlowReport"]
