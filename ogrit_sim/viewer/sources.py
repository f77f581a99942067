"""The frames of a view: a window of a recording, a SUMO simulation, or a recording replayed through SUMO.

Each source gives the same :class:`recognizer.frame.Frame` stream (the recognizer's one input) for
the time window ``[start, start + duration)`` [s], as a list (a view holds at most
:data:`MAX_DURATION` seconds), and says what it was in a small dict shown in the page. A bad window
(outside the recording, not a finite number, not positive) is a :class:`ViewerError` before
anything runs:

* :func:`recorded_frames`: an inD/rounD/openDD recording (:func:`ogrit_sim.recordings.read_recording`);
  ``start`` is in the recording's own time (frame / frame rate), by default its first frame;
* a replay (the recording driven through SUMO) is :func:`ogrit_sim.commands.view.replayed_frames`,
  over :func:`read` and :func:`recording_window` (``ogrit_sim.replay`` sits above this package);
* :func:`simulated_frames`: the scenario's simulated traffic (:class:`ogrit_sim.bridge.Simulation`,
  seeded), from ``start`` (by default ``SIMULATION_WARMUP``: the network fills first).
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path
from typing import Any

from ogrit_sim.viewer.errors import ViewerError
from recognizer.frame import Frame

MAX_DURATION = 600.0  # [s] the longest window a view holds
DEFAULT_DURATION = 60.0  # [s]
MAX_START = 86400.0  # [s] the latest window start: a simulation runs up to it first (simulate's longest run)
MAX_RATE = 1e5  # [veh/h] the highest insertion rate simulated (simulate --rate's bound)
SIMULATION_WARMUP = 30.0  # [s] simulated before a simulation's window starts, by default


def check_window(start: float | None, duration: float | None) -> None:
    """``0 <= start <= MAX_START`` and ``0 < duration <= MAX_DURATION``, both finite (None: the default)."""
    if start is not None and not (math.isfinite(start) and 0 <= start <= MAX_START):
        raise ViewerError(f"--start {start!r}: expected a finite time in [0, {MAX_START:g}] s")
    if duration is not None and not (math.isfinite(duration) and 0 < duration <= MAX_DURATION):
        raise ViewerError(f"--duration {duration!r}: expected a finite number of seconds in (0, {MAX_DURATION:g}]")


def read(scenario, path: str | Path, take: str | None):
    """The recording at ``path`` (of ``scenario``; ``take``: its id in a folder or the openDD take)."""
    from ogrit_sim.recordings import read_recording

    return read_recording(path, scenario, recording_id=take)


def recording_window(rec, start: float | None, duration: float | None) -> tuple[int, int]:
    """The frame numbers ``[first, stop)`` of the window in recording ``rec``; ViewerError when the
    window starts outside it. A window reaching past the recording's end is cut at the end."""
    check_window(start, duration)
    rate = rec.frame_rate
    t0, t1 = rec.first_frame / rate, (rec.last_frame + 1) / rate
    s = t0 if start is None else float(start)
    if not t0 - 1e-9 <= s < t1:
        raise ViewerError(f"--start {s:g}: recording {rec.recording_id} covers {t0:g} to {t1:g} s")
    first = int(round(s * rate))
    d = DEFAULT_DURATION if duration is None else float(duration)
    return first, min(rec.last_frame + 1, first + max(1, int(round(d * rate))))


def recorded_frames(scenario, path: str | Path, *, take: str | None = None, start: float | None = None,
                    duration: float | None = None) -> tuple[list[Frame], dict[str, Any]]:
    """The recorded frames of the window and the source's description."""
    rec = read(scenario, path, take)
    first, stop = recording_window(rec, start, duration)
    frames = list(rec.frames(first, stop))
    return frames, {"source": "recording", "recording": f"{Path(path).name} ({rec.dataset} {rec.recording_id})",
                    "window": f"{first / rec.frame_rate:g} to {stop / rec.frame_rate:g} s"}


def simulated_frames(scenario, *, seed: int, start: float | None = None, duration: float | None = None,
                     rate: float | None = None) -> tuple[list[Frame], dict[str, Any]]:
    """The scenario's simulated traffic in the window (seeded: the same seed gives the same frames)."""
    from ogrit_sim.bridge import Simulation

    check_window(start, duration)
    if rate is not None and not (math.isfinite(rate) and 0 < rate <= MAX_RATE):
        raise ViewerError(f"--rate {rate!r}: expected a finite insertion rate in (0, {MAX_RATE:g}] veh/h")
    s = SIMULATION_WARMUP if start is None else float(start)
    d = DEFAULT_DURATION if duration is None else float(duration)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # "no route passes goal ...": the demand's business
        sim = Simulation(scenario, seed=seed, demand=s + d, rate=rate).start()
    with sim:
        frames = [f for f in sim.frames(s + d) if f.time >= s - 1e-9]
    desc = {"source": "simulation (SUMO)", "seed": seed, "window": f"{s:g} to {s + d:g} s"}
    if rate is not None:
        desc["rate"] = f"{rate:g} veh/h"
    return frames, desc


__all__ = ["read", "recorded_frames", "simulated_frames", "recording_window", "check_window",
           "MAX_DURATION", "MAX_RATE", "MAX_START", "DEFAULT_DURATION", "SIMULATION_WARMUP"]
