"""What one ego saw of one target: the visibility records of the query builder
(:mod:`recognizer.features.queries`, whose docstring gives the rules of ``target_1s_occluded`` and of the
first visible state).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np

from recognizer.occlusion.history import VehicleState

VISIBILITY_MEMORY = 5.0
"""[s] of per-(ego, target) visibility records kept at least (as long as the history when it is longer)."""
ONE_SECOND = 1.0
"""[s] the look-back of ``target_1s_occluded``."""
RECORD_MAX_AGE = 0.5
"""[s] how much older than ``t - 1 s`` the record used for ``target_1s_occluded`` may be."""
_TOL = 1e-6  # [s] two times this close are the same


@dataclass
class Sighting:
    """What one ego saw of one target: record times [s] with visibility, and the first visible state."""

    times: deque = field(default_factory=deque)
    visible: deque = field(default_factory=deque)
    first_visible: VehicleState | None = None
    memory: float | None = VISIBILITY_MEMORY  # [s] records kept (None: all)

    def record(self, t: float, vis: bool) -> None:
        if self.times and t <= self.times[-1] + _TOL:
            return
        self.times.append(t)
        self.visible.append(vis)
        while self.memory is not None and self.times and self.times[0] < t - self.memory:
            self.times.popleft()
            self.visible.popleft()

    def visible_1s_before(self, t: float) -> bool:
        """Visible at the latest record in [t - 1.5 s, t - 1 s] (False when there is none)."""
        for ti, v in zip(reversed(self.times), reversed(self.visible)):  # newest first
            if ti <= t - ONE_SECOND + _TOL:
                return bool(v and ti >= t - ONE_SECOND - RECORD_MAX_AGE - _TOL)
        return False

    def visible_at(self, times: np.ndarray) -> np.ndarray:
        """Per time [s]: the visibility of the latest record at or before it (False before the first)."""
        return visible_at(np.asarray(self.times, float), np.asarray(self.visible, bool), times)


def visible_at(record_times: np.ndarray, record_visible: np.ndarray, times: np.ndarray) -> np.ndarray:
    """Per time in ``times`` [s]: ``record_visible`` of the latest record at or before it (False before
    the first record); ``record_times`` [s] increasing."""
    times = np.asarray(times, float)
    if not len(record_times):
        return np.zeros(len(times), bool)
    k = np.searchsorted(record_times, times + _TOL, side="right") - 1
    return np.where(k >= 0, record_visible[np.clip(k, 0, None)], False)


__all__ = ["ONE_SECOND", "RECORD_MAX_AGE", "Sighting", "VISIBILITY_MEMORY", "visible_at"]
