"""``--agents replay``: the recordings replayed and the ego's slots in them.

Without ``--recordings DIR`` the project's own recordings are used: the scenario's whole split
simulated as dataset files into ``OUT/recordings`` (:func:`experiments.data.generate_recordings`,
seeded, clipped to the recorded area, as ``--traffic recorded`` makes them). The slots of every
recording of the scenario (:func:`ogrit_sim.env.replay_slots.find_slots`: recorded vehicles on the
case's ego path) are listed in the order of their recording and first frame; episode ``seed``
takes slot ``seed mod (number of slots)``, so episodes are paired across policies and levels
(more episodes than slots repeat them: the log says how many there are).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Callable, Sequence

from experiments.closed_loop.models import ClosedLoopError

REPLAY_RECORDING_SECONDS = 300.0  # [s] per simulated recording of the project's own


def prepare_recordings(scenarios: Sequence[str], out: Path, recordings, *, seed: int = 0, jobs: int = 1,
                       progress: bool = False, log: Callable[[str], object] = print) -> Path:
    """The recordings folder (``recordings``, or the project's own made in ``OUT/recordings``), checked
    to hold slots for every case of ``scenarios``."""
    from experiments.data import Traffic, generate_recordings
    from recognizer.scenario import load_scenario

    scs = [load_scenario(s) for s in scenarios]
    if recordings is None:
        recordings = generate_recordings(scs, Traffic(duration=REPLAY_RECORDING_SECONDS, seed=seed), Path(out),
                                         n_jobs=jobs, progress=progress)
    folder = Path(recordings)
    for sc in scs:
        for case in sc.cases:
            n = len(slots(str(folder.resolve()), sc.name, case.name))
            if n == 0:
                raise ClosedLoopError(f"{sc.name} case {case.name}: no recorded vehicle on the ego's path in "
                                      f"{folder / sc.name} (replay needs one to take the place of)")
            log(f"closed loop: {sc.name} case {case.name}: {n} recorded vehicles the ego can take the place of")
    return folder


@lru_cache(maxsize=8)
def _recordings(folder: str, scenario: str) -> tuple:
    from ogrit_sim.recordings import read_recording
    from recognizer.scenario import load_scenario

    sc = load_scenario(scenario)
    base = Path(folder) / scenario
    files = sorted(base.glob("*_tracks.csv")) if base.is_dir() else []
    if not files:
        raise ClosedLoopError(f"{base}: no recordings (NN_tracks.csv, ...) of {scenario}")
    return tuple(read_recording(p, sc) for p in files)


@lru_cache(maxsize=16)
def slots(folder: str, scenario: str, case: str) -> tuple:
    """(recording, slot) pairs of a case in the recordings under ``folder``, in a fixed order."""
    from ogrit_sim.env import CasePlan, find_slots
    from recognizer.map import RoadMap
    from recognizer.scenario import load_scenario

    sc = load_scenario(scenario)
    m = RoadMap.from_scenario(sc)
    plan = CasePlan(sc, case, m)
    return tuple((rec, s) for rec in _recordings(folder, scenario) for s in find_slots(rec, plan, m))


def slot_for(job):
    """(recording, slot) of an episode job (``seed mod`` the number of slots)."""
    found = slots(job.settings.recordings, job.scenario, job.case)
    if not found:
        raise ClosedLoopError(f"{job.scenario} case {job.case}: no slot for the ego in {job.settings.recordings}")
    return found[job.seed % len(found)]


__all__ = ["prepare_recordings", "slots", "slot_for", "REPLAY_RECORDING_SECONDS"]
