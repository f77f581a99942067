"""Who drives the other road users of an episode: SUMO's drivers or the recorded trajectories.

=============  ================================================================================
``yielding``   the scenario's demand driven by SUMO's drivers as they are: they give way to an ego
               that takes their right of way (braking hard if need be), so its mistakes vanish
``reactive``   the same drivers, but those with right of way over the ego do not give way to it when
               it takes their right of way (SUMO's ``junctionModel.ignoreIDs`` set to the ego on
               each of them as it departs); those that must yield to the ego still do, and every
               driver still follows it and avoids rear-ending it (car following is untouched)
``replay``     non-reactive log replay: the road users of a recording driven along their recorded
               trajectories through SUMO (:class:`ogrit_sim.replay.Replayer`, ``moveToXY`` every
               frame), the ego taking the place of a recorded vehicle on its route, inserted where
               and when that vehicle was recorded (nuPlan's open-loop agents, closed-loop ego)
=============  ================================================================================

A :class:`Traffic` starts the SUMO run (:meth:`Traffic.start`) and advances it one step at a time
(:meth:`Traffic.step`, returning a :class:`recognizer.frame.Frame` only when asked for one).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Sequence

from recognizer.errors import OgritSimError
from recognizer.frame import Frame

AGENTS = ("reactive", "yielding", "replay")
IGNORE_IDS = "junctionModel.ignoreIDs"


class AgentsError(OgritSimError, ValueError):
    """Unknown agents, or a replay without a usable recording."""


class Traffic(ABC):
    """The other road users of one episode (see the module docstring)."""

    agents = "?"

    ended = False  # the traffic has run out (a replayed recording's end): the episode is truncated

    def __init__(self) -> None:
        self.simulation = None
        self.ego: str | None = None

    @abstractmethod
    def start(self, seed: int, extra_args: Sequence[str]):
        """Start SUMO; returns the :class:`ogrit_sim.bridge.Simulation`."""

    @abstractmethod
    def step(self, want_frame: bool) -> Frame | None:
        """Advance one SUMO step; the Frame after it when ``want_frame``."""

    def close(self) -> None:
        if self.simulation is not None:
            self.simulation.close()
            self.simulation = None

    def route_of(self, vid: str) -> tuple[str, ...]:
        """Vehicle ``vid``'s route (SUMO edges; () when SUMO has none for it)."""
        try:
            return tuple(self.simulation.traci.vehicle.getRoute(vid))
        except Exception:  # noqa: BLE001 - a parked vehicle, or one that is gone
            return ()


class DemandTraffic(Traffic):
    """The scenario's demand (``duration`` [s] of departures at ``rate`` [veh/h]), SUMO-driven;
    ``reactive``: the drivers for whom ``has_priority(vehicle id)`` holds (default: all) do not give
    way to vehicle ``ego`` at junctions."""

    def __init__(self, scenario, *, agents: str, duration: float, step_length: float, rate: float | None = None,
                 ego: str = "ego", has_priority=None) -> None:
        super().__init__()
        if agents not in ("reactive", "yielding"):
            raise AgentsError(f"DemandTraffic drives reactive or yielding agents, not {agents!r}")
        self.scenario, self.agents, self.duration = scenario, agents, float(duration)
        self.step_length, self.rate, self.ego = float(step_length), rate, ego
        self.has_priority = has_priority  # (vehicle id) -> its route has right of way over the ego's (reactive)
        self.on_depart = None  # (api, vehicle id) -> None, called for every vehicle as it departs

    def start(self, seed: int, extra_args: Sequence[str]):
        from ogrit_sim.bridge import Simulation

        self.simulation = Simulation(self.scenario, seed=seed, step_length=self.step_length, demand=self.duration,
                                     rate=self.rate, extra_args=tuple(extra_args)).start()
        return self.simulation

    def step(self, want_frame: bool) -> Frame | None:
        sim = self.simulation
        api = sim.traci
        api.simulationStep()
        if self.agents == "reactive" or self.on_depart is not None:
            for vid in api.simulation.getDepartedIDList():
                if self.on_depart is not None:
                    self.on_depart(api, vid)
                if self.agents == "reactive" and vid != self.ego and (self.has_priority is None
                                                                      or self.has_priority(vid)):
                    api.vehicle.setParameter(vid, IGNORE_IDS, self.ego)
        return sim.frame() if want_frame else None


class ReplayTraffic(Traffic):
    """A recording replayed through SUMO (:class:`ogrit_sim.replay.Replayer`); the ego's slot (the
    recorded vehicle it replaces) is left out of the replay."""

    agents = "replay"

    def __init__(self, scenario, recording, *, ego: str = "ego", road_map=None) -> None:
        super().__init__()
        self.scenario, self.recording, self.ego, self.road_map = scenario, recording, ego, road_map
        self._frames = None
        self.replayer = None
        self.ended = False
        self._tracks = {str(t.id): t for t in recording.tracks}

    def route_of(self, vid: str) -> tuple[str, ...]:
        """The roads a replayed vehicle was recorded on (:func:`ogrit_sim.replay.routes.track_route`);
        the ego's SUMO route."""
        t = self._tracks.get(vid)
        if t is None or self.road_map is None:
            return super().route_of(vid) if self.simulation is not None else ()
        from ogrit_sim.replay import track_route

        return tuple(track_route(self.road_map, t))

    def start(self, seed: int, extra_args: Sequence[str]):
        from ogrit_sim.replay import Replayer

        self.replayer = Replayer(self.scenario, self.recording, seed=seed, check_lanes=False,
                                 extra_args=tuple(extra_args))
        self._frames = self.replayer.frames()
        first = next(self._frames)  # the generator starts SUMO and replays the first frame
        self.simulation = self.replayer.simulation
        self._last = self._on_sumo_clock(first)
        return self.simulation

    def step(self, want_frame: bool) -> Frame | None:
        """The next replayed frame, on SUMO's clock; None once the recording has ended (SUMO is closed
        then: :attr:`ended`)."""
        try:
            frame = next(self._frames)
        except StopIteration:
            self.ended, self.simulation = True, None
            return None
        self._last = self._on_sumo_clock(frame)
        return self._last

    def _on_sumo_clock(self, frame: Frame) -> Frame:
        """``frame`` (the replayer's, stamped with the recording's time) at SUMO's time [s]: the episode's
        clock, which SUMO's collision list and SSM device also use (a slot late in a recording
        otherwise started the ego's clock a minute before its frames' and ended the episode at once)."""
        import dataclasses

        return dataclasses.replace(frame, time=float(self.simulation.traci.simulation.getTime()))

    def close(self) -> None:
        if self._frames is not None:
            close = getattr(self._frames, "close", None)
            if close is not None:
                close()  # the replayer's own `with Simulation` closes SUMO
            self._frames = None
        self.simulation = None


__all__ = ["AGENTS", "AgentsError", "Traffic", "DemandTraffic", "ReplayTraffic", "IGNORE_IDS"]
