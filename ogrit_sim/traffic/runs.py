"""One simulated run of a scenario's traffic as a recording, with SUMO's own counts of what went wrong.

:func:`simulate_recording` runs the scenario's demand from an empty network (as ``ogrit-sim simulate``
does: libsumo, one step per frame of the scenario's dataset, parked vehicles left out, the tracks
clipped to the scenario's ``recorded_area`` as a drone's are) and returns the
:class:`~ogrit_sim.recordings.Recording` of its tracks with the teleports and collisions SUMO counted
(over the whole network). The clip matters: compared unclipped, the simulated side of a realism or
calibration comparison held the free approaches beyond the drone's view that the recorded side lacks. :func:`ogrit_sim.traffic.realism.measure` then reads the tracks; calibration (issue 23)
calls the same function with a perturbed scenario.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Callable

from recognizer.scenario import Scenario, clip_to_recorded_area


@dataclass(frozen=True)
class SimulatedRun:
    """A simulated recording and SUMO's counts over the run."""

    recording: object  # ogrit_sim.recordings.Recording
    teleports: int
    collisions: int
    departed: int
    duration_s: float


def dataset_step(scenario: Scenario) -> float:
    """One frame [s] of the scenario's dataset: 1/frame_rate (inD/rounD) or the openDD period."""
    if scenario.dataset == "opendd":
        from ogrit_sim.recordings import OPENDD_FRAME_PERIOD

        return float(OPENDD_FRAME_PERIOD)
    return 1.0 / float(scenario.frame.frame_rate)


def simulate_recording(scenario: Scenario, *, duration: float, seed: int, rate: float | None = None,
                       progress: Callable[[float], None] | None = None) -> SimulatedRun:
    """Simulate ``duration`` [s] of ``scenario``'s demand (seed ``seed``) and record every vehicle.

    ``progress(fraction)`` is called about once a simulated second.
    """
    from ogrit_sim.bridge import Simulation
    from ogrit_sim.recordings import Recording

    step = dataset_step(scenario)
    counts = {"teleports": 0, "collisions": 0, "departed": 0}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # "no route passes goal ...": the demand's business
        sim = Simulation(scenario, seed=seed, step_length=step, demand=duration, rate=rate, parked=False).start()
    with sim:
        n = sim.steps_in(duration)
        every = max(1, int(round(1.0 / sim.delta_t)))
        api = sim.traci

        def frames():
            for k in range(n):
                frame = sim.step()
                counts["teleports"] += api.simulation.getStartingTeleportNumber()
                counts["collisions"] += api.simulation.getCollidingVehiclesNumber()
                counts["departed"] += api.simulation.getDepartedNumber()
                if progress is not None and (k % every == 0 or k == n - 1):
                    progress((k + 1) / n)
                yield frame

        rid = f"sim_{seed}" if scenario.dataset == "opendd" else str(90 + seed % 10)
        rec = Recording.from_frames(clip_to_recorded_area(frames(), scenario), scenario, rid)
    return SimulatedRun(rec, counts["teleports"], counts["collisions"], counts["departed"], float(duration))


__all__ = ["SimulatedRun", "dataset_step", "simulate_recording"]
