"""A simulated run is recorded as a drone records it: clipped to the scenario's recorded area."""

from __future__ import annotations

import numpy as np

from recognizer.scenario import load_scenario


def test_a_simulated_run_is_clipped_to_the_recorded_area_as_the_recordings_are():
    """Heckstrasse's network reaches about 100 m beyond its recorded area (the approaches are extended so
    that traffic arrives at its speed). ``simulate_recording`` feeds the realism comparison and every
    calibration trial, whose other side is a recording, clipped to the area by the drone (or by
    ``ogrit-sim simulate``): unclipped, the simulated side held free-flowing approach samples that no
    recording has (the recovery benchmark's free speeds read 5 % high, its headways 0.15 s long)."""
    from ogrit_sim.traffic.runs import simulate_recording

    sc = load_scenario("heckstrasse")
    area = sc.recorded_area
    run = simulate_recording(sc, duration=120.0, seed=0)
    tracks = [t for t in run.recording.tracks if len(t.frame)]
    assert len(tracks) >= 15
    x = np.concatenate([t.x for t in tracks])
    y = np.concatenate([t.y for t in tracks])
    assert area.contains(x, y).all()
    # the tracks begin where the vehicles cross into the area, on its rim (not at the network's own entries)
    rim = [min(t.x[0] - area.x[0], area.x[1] - t.x[0], t.y[0] - area.y[0], area.y[1] - t.y[0]) for t in tracks]
    assert np.median(rim) < 2.0
