"""The replay's error (a :class:`~ogrit_sim.recordings.RecordingError`: the CLI prints it as one line)."""

from __future__ import annotations

from ogrit_sim.recordings import RecordingError


class ReplayError(RecordingError):
    """A replay request is invalid (unknown track id, bad option, unreachable ego route)."""
