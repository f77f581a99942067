"""The gridlock check: simulate a scenario's demand and count what flows (teleports, backlog,
throughput). Above both :mod:`ogrit_sim.demand.generation` (the routes) and :mod:`ogrit_sim.bridge.simulation` (SUMO).
"""

from __future__ import annotations

from dataclasses import dataclass

from ogrit_sim.demand import sample_vehicles, total_rate
from ogrit_sim.bridge import Simulation
from recognizer.scenario import Scenario, load_scenario

@dataclass(frozen=True)
class FlowReport:
    """Outcome of :func:`check_flow`: counts over the run and derived rates."""

    scenario: str
    duration: float  # [s]
    rate: float  # [veh/h] requested
    loaded: int
    departed: int
    arrived: int
    teleports: int
    collisions: int
    backlog: int  # vehicles due to depart but still waiting at the end
    max_running: int

    @property
    def throughput(self) -> float:
        """Arrivals per hour [veh/h]."""
        return self.arrived / self.duration * 3600.0 if self.duration else 0.0

    @property
    def ok(self) -> bool:
        """No teleports and at most 5 % (or 5 vehicles) of the loaded demand left waiting."""
        return self.teleports == 0 and self.backlog <= max(5, 0.05 * self.loaded)


def check_flow(scenario: Scenario | str, *, duration: float = 600.0, seed: int = 0, rate: float | None = None,
               step_length: float = 0.04, time_to_teleport: float = 300.0, backend: str = "libsumo",
               lateral_resolution: float | str | None = "auto") -> FlowReport:
    """Simulate ``duration`` [s] of the scenario's demand and count what flows (gridlock check).

    Uses SUMO's teleport detector (``time_to_teleport`` [s]): a jam makes vehicles teleport.
    """
    sc = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    rate = total_rate(sc) if rate is None else float(rate)
    loaded = len(sample_vehicles(sc, duration=duration, seed=seed, rate=rate)[1])
    n = dict(departed=0, arrived=0, teleports=0, collisions=0, max_running=0)
    with Simulation(sc, seed=seed, step_length=step_length, demand=duration, rate=rate, parked=False,
                    time_to_teleport=time_to_teleport, backend=backend,
                    lateral_resolution=lateral_resolution) as sim:
        api = sim.traci
        for _ in range(int(round(duration / step_length))):
            api.simulationStep()
            n["departed"] += api.simulation.getDepartedNumber()
            n["arrived"] += api.simulation.getArrivedNumber()
            n["teleports"] += api.simulation.getStartingTeleportNumber()
            n["collisions"] += api.simulation.getCollidingVehiclesNumber()
            n["max_running"] = max(n["max_running"], api.vehicle.getIDCount())
        backlog = loaded - n["departed"]
    return FlowReport(sc.name, float(duration), rate, loaded, backlog=backlog, **n)
