"""Safety measures of the ego in one frame: collision and time to collision.

* **Collision**: the ego's box overlaps another vehicle's box (parked ones included);
  exact for the oriented rectangles (separating-axis test, vectorised over vehicles).
* **Time to collision** [s]: under constant velocity (each vehicle keeps its speed and
  heading), the first time within ``TTC_HORIZON`` at which the ego and a vehicle touch,
  each vehicle covered by ``N_DISCS`` discs along its length (radius: half the diagonal
  of a ``length / N_DISCS`` slice, so the discs cover the box). ``inf`` when nothing
  touches within the horizon, 0 when the discs already overlap. Vehicles *behind* the
  ego driving the same way (heading within 30 deg, centre behind the ego's centre) are
  left out: closing in on the ego from behind is the follower's business, and the
  measure is about conflicts the ego drives into.

>>> import numpy as np
>>> ego = np.array([[0.0, 0.0, 0.0, 10.0, 4.5, 1.8]])           # x, y, heading, speed, length, width
>>> car = np.array([[30.0, 0.0, np.pi, 0.0, 4.5, 1.8]])          # stopped 30 m ahead, facing the ego
>>> bool(collides(ego[0], car)[0]), round(float(time_to_collision(ego[0], car)[0]), 2)
(False, 2.47)
"""

from __future__ import annotations

import numpy as np

TTC_HORIZON = 5.0  # [s] how far ahead the constant-velocity prediction looks
N_DISCS = 3  # discs per vehicle
SAME_WAY = np.radians(30.0)  # [rad] heading difference under which a vehicle behind is a follower


def _axes(h: np.ndarray) -> np.ndarray:
    """Unit axes (n, 2, 2) of boxes with headings ``h`` [rad]: forward and left."""
    c, s = np.cos(h), np.sin(h)
    return np.stack([np.stack([c, s], -1), np.stack([-s, c], -1)], axis=1)


def collides(ego: np.ndarray, others: np.ndarray) -> np.ndarray:
    """(m,) bool: the ego's box overlaps each other box.

    ``ego``: (6,) and ``others``: (m, 6) rows ``x, y, heading, speed, length, width``
    (box centre [m], heading [rad], speed [m/s], size [m]).
    """
    others = np.atleast_2d(others)
    if not len(others):
        return np.zeros(0, bool)
    d = others[:, :2] - ego[None, :2]
    half_e = np.array([ego[4], ego[5]]) / 2
    half_o = others[:, 4:6] / 2
    ax_e = _axes(np.array([ego[2]]))[0]  # (2, 2)
    ax_o = _axes(others[:, 2])  # (m, 2, 2)
    sep = np.zeros(len(others), bool)
    for k in range(2):  # the ego's axes
        a = ax_e[k]
        r_o = (np.abs(ax_o @ a) * half_o).sum(axis=1)
        sep |= np.abs(d @ a) > half_e[k] + r_o
    for k in range(2):  # the other boxes' axes
        a = ax_o[:, k]  # (m, 2)
        r_e = (np.abs(a @ ax_e.T) * half_e).sum(axis=1)
        sep |= np.abs((d * a).sum(axis=1)) > half_o[:, k] + r_e
    return ~sep


def _discs(rows: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Disc centres (m, N_DISCS, 2) [m], radii (m,) [m] and velocities (m, 2) [m/s]."""
    h, ln, wd = rows[:, 2], rows[:, 4], rows[:, 5]
    fwd = np.stack([np.cos(h), np.sin(h)], -1)
    off = (np.arange(N_DISCS) + 0.5) / N_DISCS - 0.5  # fractions of the length
    centres = rows[:, None, :2] + off[None, :, None] * ln[:, None, None] * fwd[:, None, :]
    radius = np.hypot(ln / (2 * N_DISCS), wd / 2)
    return centres, radius, fwd * rows[:, 3:4]


def time_to_collision(ego: np.ndarray, others: np.ndarray, horizon: float = TTC_HORIZON) -> np.ndarray:
    """(m,) time to collision [s] of the ego with each other vehicle (``inf``: none within ``horizon``,
    or a follower behind the ego); rows as in :func:`collides`."""
    others = np.atleast_2d(others)
    if not len(others):
        return np.zeros(0)
    ce, re, ve = _discs(ego[None, :])
    co, ro, vo = _discs(others)
    p = co[:, None, :, :] - ce[0][None, :, None, :]  # (m, N, N, 2): other disc - ego disc
    u = (vo - ve)[:, None, None, :]
    rr = (ro + re[0])[:, None, None]
    a = (u * u).sum(-1)
    b = 2 * (p * u).sum(-1)
    c = (p * p).sum(-1) - rr ** 2
    disc = b * b - 4 * a * c
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(a > 1e-12, (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a), np.inf)
    t = np.where(c <= 0, 0.0, np.where((disc >= 0) & (t >= 0), t, np.inf))
    ttc = t.reshape(len(others), -1).min(axis=1)
    fwd = np.array([np.cos(ego[2]), np.sin(ego[2])])
    dh = np.abs((others[:, 2] - ego[2] + np.pi) % (2 * np.pi) - np.pi)
    behind = ((others[:, :2] - ego[None, :2]) @ fwd < 0) & (dh < SAME_WAY)
    ttc[behind] = np.inf
    return np.where(ttc <= horizon, ttc, np.inf)


def frame_rows(frame, rows: np.ndarray | int | None = None) -> np.ndarray:
    """(n, 6) rows ``x, y, heading, speed, length, width`` of a :class:`recognizer.frame.Frame`
    ((6,) for one row number)."""
    if isinstance(rows, (int, np.integer)):
        return frame_rows(frame, np.array([rows]))[0]
    idx = slice(None) if rows is None else rows
    return np.column_stack([frame.x[idx], frame.y[idx], frame.heading[idx], frame.speed[idx],
                            frame.length[idx], frame.width[idx]]).astype(float)
