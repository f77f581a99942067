"""Trajectories of the IGP2 baseline: the observed track (input) and the planned or
assembled trajectories the costs are computed on.

:class:`ObservedTrajectory` is what the ego saw of a target: times [s] (n,), centre
``x, y`` [m], ``heading`` [rad], ``speed`` [m/s] and ``visible`` (n,) bool. Values of
samples with ``visible`` False are never used (the ego did not see them).

:class:`Trajectory` is a path with per-point velocity, heading and time step:
``dt[0] = 0`` and ``dt[k]`` the time from point k-1 to point k [s].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from recognizer.errors import OgritSimError


class IGP2Error(OgritSimError, ValueError):
    """Bad input to the IGP2 baseline (trajectory arrays, goals, priors, parameters)."""


class ObservedTrajectoryError(IGP2Error):
    """An :class:`ObservedTrajectory` is malformed: lengths differ, values are not finite,
    times do not increase, or no sample is visible."""


_FIELDS = ("times", "x", "y", "heading", "speed", "visible")


@dataclass(frozen=True, eq=False)
class ObservedTrajectory:
    """The target's track as seen by the ego (all arrays (n,), n >= 1).

    Attributes: ``times`` [s] strictly increasing; ``x, y`` [m]; ``heading`` [rad];
    ``speed`` [m/s] >= 0; ``visible`` bool (defaults to all True). Arrays are copied,
    made read-only and validated; :class:`ObservedTrajectoryError` names the problem.
    """

    times: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    speed: np.ndarray
    visible: np.ndarray | None = None

    def __post_init__(self):
        n = None
        for name in _FIELDS:
            raw = getattr(self, name)
            if name == "visible" and raw is None:
                raw = np.ones(0 if n is None else n, dtype=bool)
            try:
                a = np.array(raw, dtype=bool if name == "visible" else float)
            except (TypeError, ValueError):
                raise ObservedTrajectoryError(f"ObservedTrajectory.{name} is not numeric: {raw!r:.80}") from None
            if a.ndim != 1:
                raise ObservedTrajectoryError(f"ObservedTrajectory.{name} must be 1-D, got shape {a.shape}")
            if n is None:
                n = len(a)
                if n == 0:
                    raise ObservedTrajectoryError("ObservedTrajectory.times is empty")
            elif len(a) != n:
                raise ObservedTrajectoryError(f"ObservedTrajectory.{name} has {len(a)} entries, times has {n}")
            if name != "visible":
                bad = np.flatnonzero(~np.isfinite(a))
                if len(bad):
                    raise ObservedTrajectoryError(f"ObservedTrajectory.{name}[{bad[0]}] is not finite: {a[bad[0]]}")
            a.setflags(write=False)
            object.__setattr__(self, name, a)
        steps = np.diff(self.times)
        if np.any(steps <= 0):
            k = int(np.flatnonzero(steps <= 0)[0])
            raise ObservedTrajectoryError(f"ObservedTrajectory.times must increase: times[{k}]={self.times[k]} "
                                          f">= times[{k + 1}]={self.times[k + 1]}")
        if np.any(self.speed < 0):
            k = int(np.flatnonzero(self.speed < 0)[0])
            raise ObservedTrajectoryError(f"ObservedTrajectory.speed[{k}] is negative: {self.speed[k]}")
        if not self.visible.any():
            raise ObservedTrajectoryError("ObservedTrajectory: no sample is visible")

    def __len__(self) -> int:
        return len(self.times)

    @classmethod
    def from_track(cls, track) -> "ObservedTrajectory":
        """From any object with the same six array attributes (e.g. the project's
        ``recognizer.features.context.ObservedTrack``); ``visible`` may be missing (all seen)."""
        try:
            arrays = [getattr(track, name) for name in _FIELDS[:-1]]
        except AttributeError as e:
            raise ObservedTrajectoryError(f"{type(track).__name__} is not a track: {e}") from None
        return cls(*arrays, getattr(track, "visible", None))

    @property
    def first_visible(self) -> int:
        """Index of the first visible sample."""
        return int(np.flatnonzero(self.visible)[0])

    @property
    def last_visible(self) -> int:
        """Index of the last visible sample (the current state of the inference)."""
        return int(np.flatnonzero(self.visible)[-1])

    def state(self, i: int) -> tuple[float, float, float, float]:
        """(x [m], y [m], heading [rad], speed [m/s]) of sample ``i``."""
        return float(self.x[i]), float(self.y[i]), float(self.heading[i]), float(self.speed[i])

    def gaps(self) -> list[tuple[int, int]]:
        """(i, j) index pairs of visible samples with only hidden samples between them."""
        vis = np.flatnonzero(self.visible)
        jumps = np.flatnonzero(np.diff(vis) > 1)
        return [(int(vis[k]), int(vis[k + 1])) for k in jumps]


@dataclass(frozen=True, eq=False)
class Trajectory:
    """Points ``xy`` (n, 2) [m] with ``velocity`` (n,) [m/s], ``heading`` (n,) [rad] and
    ``dt`` (n,) [s] (``dt[0] = 0``, ``dt[k]`` = time from point k-1 to k)."""

    xy: np.ndarray
    velocity: np.ndarray
    heading: np.ndarray
    dt: np.ndarray

    def __len__(self) -> int:
        return len(self.velocity)

    @property
    def times(self) -> np.ndarray:
        """Time of each point from the first [s]."""
        return np.cumsum(self.dt)

    @property
    def duration(self) -> float:
        return float(self.dt.sum())

    @classmethod
    def from_path(cls, xy: np.ndarray, velocity: np.ndarray) -> "Trajectory":
        """Heading from the path direction, ``dt`` = segment length / mean speed."""
        return cls(xy, velocity, path_heading(xy), path_dt(xy, velocity))

    def then(self, other: "Trajectory") -> "Trajectory":
        """This trajectory followed by ``other`` without ``other``'s first point (the
        junction point, which is this trajectory's last); its first step keeps
        ``other.dt[1]``."""
        return Trajectory(np.concatenate([self.xy, other.xy[1:]]), np.concatenate([self.velocity, other.velocity[1:]]),
                          np.concatenate([self.heading, other.heading[1:]]), np.concatenate([self.dt, other.dt[1:]]))


MIN_MEAN_SPEED = 0.05  # [m/s] floor of the mean speed in dt = ds / mean speed (a stopped step)


def path_dt(xy: np.ndarray, velocity: np.ndarray) -> np.ndarray:
    """Time steps [s]: segment length / mean speed of its ends (first = 0)."""
    ds = np.hypot(*np.diff(xy, axis=0).T)
    mean_v = np.maximum(0.5 * (velocity[1:] + velocity[:-1]), MIN_MEAN_SPEED)
    return np.concatenate([[0.0], ds / mean_v])


def unwrap(h: np.ndarray) -> np.ndarray:
    """Angles [rad] with jumps of more than pi removed (as ``np.unwrap``, faster for 1-D arrays)."""
    if len(h) < 2:
        return np.asarray(h, dtype=float).copy()
    d = np.diff(h)
    d = np.mod(d + np.pi, 2 * np.pi) - np.pi
    return np.concatenate([[h[0]], h[0] + np.cumsum(d)])


def path_heading(xy: np.ndarray) -> np.ndarray:
    """Heading [rad] of a path at its points (central differences, one-sided at the ends)."""
    if len(xy) < 2:
        return np.zeros(len(xy))
    d = np.gradient(xy, axis=0)
    return np.arctan2(d[:, 1], d[:, 0])


__all__ = ["IGP2Error", "ObservedTrajectoryError", "ObservedTrajectory", "Trajectory", "path_dt", "path_heading",
           "unwrap"]
