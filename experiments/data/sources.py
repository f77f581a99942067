"""Frame sources: where the Frame stream of one recording comes from.

* :class:`RecordedSource`: recorded traffic in inD / rounD / openDD files (the user's
  data folder, or recordings written by ``ogrit-sim simulate``), read back through
  :func:`ogrit_sim.recordings.read_recording`.
* :class:`SimulatedSource`: one SUMO episode of the scenario's traffic demand
  (:class:`ogrit_sim.bridge.simulation.Simulation` with ``demand=``), streamed straight into the
  extractor, no files written.

Both are small frozen dataclasses (picklable for the process pool) with a
:meth:`key` that identifies their inputs for the cache. Simulated recordings get a
deterministic seed from the scenario name, the recording id and a base seed
(:func:`simulation_seed`), one recording per split id.
"""

from __future__ import annotations

import hashlib
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterator

from recognizer.frame import Frame
from recognizer.errors import OgritSimError


class SourceError(OgritSimError, ValueError):
    """A recording cannot be found or opened (names the scenario, recording and place)."""


def simulation_seed(scenario: str, recording: str, base_seed: int = 0) -> int:
    """Deterministic SUMO seed of simulated recording ``recording`` of ``scenario``."""
    h = hashlib.sha256(f"{scenario}/{recording}/{base_seed}".encode()).digest()
    return int.from_bytes(h[:4], "little") % (2 ** 31 - 1)


@dataclass(frozen=True)
class SimulatedSource:
    """A SUMO episode: ``duration`` [s] of frames after ``warmup`` [s] of filling the network.

    Frame times are shifted so that the first kept frame is at ``step_length``.
    ``rate`` [veh/h] overrides the scenario's insertion rate. ``step_length`` [s]
    defaults to one frame of the scenario's dataset (1/25 s inD/rounD, 0.033366 s openDD),
    as ``ogrit-sim simulate`` does.
    """

    scenario: str
    recording: str
    seed: int
    duration: float
    warmup: float = 0.0
    rate: float | None = None
    step_length: float | None = None

    def key(self) -> dict[str, Any]:
        return {"kind": "simulated", "scenario": self.scenario, "recording": self.recording, "seed": self.seed,
                "duration": self.duration, "warmup": self.warmup, "rate": self.rate,
                "step_length": self.step_length}

    def frames(self) -> Iterator[Frame]:
        from recognizer.scenario import load_scenario

        yield from simulated_frames(self, load_scenario(self.scenario))


def simulated_frames(source: SimulatedSource, scenario) -> Iterator[Frame]:
    """The SUMO episode of ``source``, simulated with the scenario object ``scenario`` (maybe perturbed),
    clipped to the scenario's recorded area (what a drone sees: the network may reach beyond it)."""
    from ogrit_sim.bridge import Simulation

    step = source.step_length or dataset_step(scenario)
    total = source.warmup + source.duration
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # "no route passes goal ...": the demand's business
        sim = Simulation(scenario, seed=source.seed, step_length=step, demand=total, rate=source.rate).start()
    area = scenario.recorded_area
    with sim:
        for f in sim.frames(total):
            if f.time > source.warmup + 1e-9:
                yield shift_frame(f if area is None else area.clip(f), source.warmup, step)


def dataset_step(scenario) -> float:
    """One frame [s] of the scenario's dataset (:func:`ogrit_sim.traffic.dataset_step`)."""
    from ogrit_sim.traffic import dataset_step as step

    return step(scenario)


def shift_frame(f: Frame, warmup: float, step: float) -> Frame:
    """``f`` with its time moved back by ``warmup`` [s] and its frame number recounted in steps of ``step`` [s]."""
    if warmup == 0:
        return f
    t = round(f.time - warmup, 9)
    return Frame(t, f.ids, f.x, f.y, f.heading, f.speed, f.acceleration, f.length, f.width, f.cls, f.lane,
                 frame=int(round(t / step)), lat_acceleration=f.lat_acceleration)


@dataclass(frozen=True)
class RecordedSource:
    """Recording ``recording`` of ``scenario`` in ``path`` (inD/rounD folder or file, openDD sqlite).

    openDD: the take is the table named ``recording``, else (a number) the
    ``int(recording)``-th table in name order.
    """

    scenario: str
    recording: str
    path: str
    replay: bool = False  # drive the recording through SUMO and take the Frames from SUMO

    def files(self) -> list[Path]:
        p = Path(self.path)
        if p.suffix == ".sqlite" or p.is_file():
            return [p]
        prefix = self.recording.zfill(2) if self.recording.isdigit() else self.recording
        return [p / f"{prefix}_{part}.csv" for part in ("tracks", "tracksMeta", "recordingMeta")]

    def key(self) -> dict[str, Any]:
        from experiments.data.cache import file_fingerprint

        missing = [str(f) for f in self.files() if not f.exists()]
        if missing:
            raise SourceError(f"{self.scenario} recording {self.recording}: missing file(s) {', '.join(missing)}")
        return {"kind": "recorded", "scenario": self.scenario, "recording": self.recording,
                "files": [file_fingerprint(f) for f in self.files()], "replay": self.replay}

    def read(self):
        """The :class:`ogrit_sim.recordings.Recording`."""
        from ogrit_sim.recordings import read_recording

        p = Path(self.path)
        rid: str | None = self.recording
        if p.suffix == ".sqlite":
            rid = _opendd_table(p, self.recording)
        return read_recording(p, self.scenario, recording_id=rid)

    def frames(self) -> Iterator[Frame]:
        """The recording's Frames; with ``replay``, the same traffic driven through SUMO
        (:class:`ogrit_sim.replay.Replayer`, keepRoute 2, pedestrians and bicycles dropped),
        so positions, headings and lanes come from the simulator."""
        if not self.replay:
            return self.read().frames()
        from ogrit_sim.replay import Replayer
        from recognizer.scenario import load_scenario

        return Replayer(load_scenario(self.scenario), self.read(), vru="drop", check_lanes=False).frames()


def _opendd_table(path: Path, recording: str) -> str:
    import sqlite3

    con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        tables = [r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table' ORDER BY name")]
    finally:
        con.close()
    if recording in tables:
        return recording
    if recording.isdigit() and int(recording) < len(tables):
        return tables[int(recording)]
    raise SourceError(f"{path}: no take {recording!r} (tables: {', '.join(tables) or 'none'})")


def find_recording(folder: str | Path, scenario, recording: str) -> RecordedSource | None:
    """The recording ``recording`` of ``scenario`` under ``folder``, or None when absent.

    Looked for (in order): ``folder/SCENARIO/NN_tracks.csv``, ``folder/NN_tracks.csv``
    (inD/rounD), ``folder/SCENARIO/trajectories_SCENARIO_v3.sqlite``,
    ``folder/trajectories_SCENARIO_v3.sqlite`` (openDD).
    """
    folder = Path(folder)
    name = scenario.name
    if scenario.dataset == "opendd":
        fname = f"trajectories_{name}_v3.sqlite"
        for cand in (folder / name / fname, folder / fname):
            if cand.is_file():
                try:
                    _opendd_table(cand, recording)
                except SourceError:
                    return None
                return RecordedSource(name, recording, str(cand))
        return None
    prefix = recording.zfill(2) if recording.isdigit() else recording
    for d in (folder / name, folder):
        if all((d / f"{prefix}_{part}.csv").is_file() for part in ("tracks", "tracksMeta", "recordingMeta")):
            return RecordedSource(name, recording, str(d))
    return None
