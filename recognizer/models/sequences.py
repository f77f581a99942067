"""Sequences of a samples table for the LSTM baseline.

The rows with the same :data:`SEQUENCE_KEY` (scenario, recording, ego_id, target_id,
goal_index) form one sequence in time order (:func:`sequence_index`); :func:`pad_sequences`
turns sequences of per-row values into padded (batch, steps, ...) arrays and their
validity mask.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from recognizer.models.base import ModelError
from recognizer.samples import Samples

SEQUENCE_KEY: tuple[str, ...] = ("scenario", "recording", "ego_id", "target_id", "goal_index")


class LSTMError(ModelError):
    """The LSTM baseline is misused (bad parameter, no torch, bad sequence, not fitted)."""


@dataclass(frozen=True)
class SequenceIndex:
    """Rows of a samples table grouped into time-ordered sequences.

    ``order[p]`` is the table row at sorted position ``p``; positions
    ``starts[s] .. starts[s] + lengths[s] - 1`` are sequence ``s`` in time order;
    ``sequence[p]`` is the sequence of position ``p``.
    """

    order: np.ndarray  # (n_rows,) int
    starts: np.ndarray  # (n_sequences,) int
    lengths: np.ndarray  # (n_sequences,) int
    sequence: np.ndarray  # (n_rows,) int


def sequence_index(samples: Samples) -> SequenceIndex:
    """Group rows by :data:`SEQUENCE_KEY` and sort each group by time. Goals that are no
    scenario goal (``goal_index`` < 0, e.g. online) are told apart by type and position
    (rounded to 0.1 m). Raises :class:`LSTMError` when a sequence has two rows at one time.
    """
    codes = [np.unique(samples[c].astype(str), return_inverse=True)[1].ravel() for c in SEQUENCE_KEY[:-1]]
    codes.append(np.unique(samples["goal_index"], return_inverse=True)[1].ravel())
    extra, um = np.zeros(len(samples), dtype=np.int64), np.flatnonzero(samples["goal_index"] < 0)
    if len(um):
        tags = [f"{g}@{x:.1f},{y:.1f}" for g, x, y in zip(samples["goal_type"][um], samples["goal_x"][um],
                                                        samples["goal_y"][um])]
        extra[um] = np.unique(tags, return_inverse=True)[1].ravel() + 1
    codes.append(extra)
    time = samples["time"]
    order = np.lexsort((time, *reversed(codes)))
    key = np.column_stack([c[order] for c in codes])
    new = np.ones(len(order), dtype=bool)
    new[1:] = np.any(key[1:] != key[:-1], axis=1)
    dup = np.flatnonzero(~new & np.r_[False, time[order][1:] == time[order][:-1]])
    if len(dup):
        r = int(order[dup[0]])
        who = ", ".join(f"{c}={samples[c][r]!r}" for c in SEQUENCE_KEY)
        raise LSTMError(f"{samples.source}: rows {int(order[dup[0] - 1])} and {r} are both at time "
                        f"{samples['time'][r]} s in the sequence {who}; each sequence needs one row per time")
    starts = np.flatnonzero(new)
    return SequenceIndex(order, starts, np.diff(np.r_[starts, len(order)]), np.cumsum(new) - 1)


def pad_sequences(values: np.ndarray, starts: np.ndarray, lengths: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Sequences (``starts``, ``lengths``) of ``values`` (n, ...) padded to (b, L, ...) and
    the (b, L) validity mask; padding is zero (it follows the data, so a causal network's
    outputs at valid steps do not see it)."""
    steps = np.arange(int(lengths.max()))
    valid = steps[None, :] < lengths[:, None]
    out = values[np.where(valid, starts[:, None] + steps[None, :], 0)]
    out[~valid] = 0
    return out, valid
