"""Traffic demand: routes, arrivals, vehicle classes and driver parameters.

* :mod:`~ogrit_sim.demand.routes`: entries, exits and goal edges on the map's rim, and the routes between them.
* :mod:`~ogrit_sim.demand.generation`: Poisson arrivals, turning shares, vehicle types and the routes file.
"""

from __future__ import annotations

from ogrit_sim.demand.generation import per_entry_rates, sample_vehicles, total_rate, write_routes
from ogrit_sim.demand.routes import DemandError, DemandRoute, load_net, scenario_routes

__all__ = ["per_entry_rates", "sample_vehicles", "total_rate", "write_routes", "DemandError", "DemandRoute", "load_net", "scenario_routes"]
