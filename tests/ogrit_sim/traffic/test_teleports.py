"""A driver waiting for a gap is not teleported (SUMO: the ``--time-to-teleport`` the bridge passes)."""

from __future__ import annotations

import numpy as np

from recognizer.scenario import load_scenario


def test_a_driver_waiting_long_for_a_gap_at_heckstrasse_is_not_teleported():
    """Seed 3: on Heckstrasse's minor road a driver stands for about two minutes (the head, a
    left-turner, waits for a gap in both directions of the major road), which SUMO's teleport
    counter (speed < 0.1 m/s) would have ended at the old 60 s. With SUMO's default 300 s nobody is
    teleported and the track is whole (seeds 0-7, 300 s: 0 teleports; standstills up to 152 s)."""
    from ogrit_sim.bridge.simulation import DEFAULT_TIME_TO_TELEPORT
    from ogrit_sim.traffic.runs import simulate_recording

    assert DEFAULT_TIME_TO_TELEPORT == 300.0
    run = simulate_recording(load_scenario("heckstrasse"), duration=300.0, seed=3)
    assert run.teleports == 0
    longest = 0.0
    for t in run.recording.tracks:
        still = np.hypot(t.vx, t.vy) < 0.1
        # the longest run of standing frames of the track [s]
        edges = np.diff(np.concatenate([[0], still.astype(int), [0]]))
        starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
        if len(starts):
            longest = max(longest, float((ends - starts).max()) * 0.04)
    assert longest > 60.0  # the case happened: a driver stood longer than the old limit
