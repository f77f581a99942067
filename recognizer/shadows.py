"""Shadow geometry kernels of the occlusion detector (see :mod:`recognizer.occlusion`).

A shadow is stored by three half-planes relative to the ego at the origin: the two rays
through the obstacle's widest vertex pair and the chord between them. Shadows are convex
and closed outwards (a point in one stays in it when moved away from the ego along its
ray), and so is the region beyond the range. The kernels clip segments against shadows
(Cyrus-Beck, one parameter interval per segment and shadow), test interval coverage, and
build the union of the shadows within range as polygons without boolean operations.
Everything is vectorised with numpy; only :func:`shadow_region` creates shapely polygons.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

EPS = 1e-9  # tolerance on edge parameters [-]
ARC_N = 128  # vertices of the range circle polygon


# --------------------------------------------------------------------------- shadows

@dataclass(frozen=True)
class Shadows:
    """Shadows of ``n`` obstacles relative to the ego at the origin.

    ``v1`` (n, 2): the vertex on the clockwise ray, ``v2`` (n, 2): the vertex on the
    counter-clockwise ray [m, relative to the ego]; ``owner`` (n,): index of the vehicle box
    that casts the shadow, -1 for buildings.
    """

    v1: np.ndarray
    v2: np.ndarray
    owner: np.ndarray

    def __len__(self) -> int:
        return len(self.owner)

    def half_planes(self) -> tuple[np.ndarray, np.ndarray]:
        """Constraints ``w . p >= c`` of each shadow: ``w`` (n, 3, 2), ``c`` (n, 3)."""
        v1, v2 = self.v1, self.v2
        d = v2 - v1
        w = np.stack([
            np.stack([-v1[:, 1], v1[:, 0]], axis=-1),   # left of ray 1: cross(v1, p) >= 0
            np.stack([v2[:, 1], -v2[:, 0]], axis=-1),   # right of ray 2: cross(p, v2) >= 0
            np.stack([d[:, 1], -d[:, 0]], axis=-1),     # beyond the chord v1 v2
        ], axis=1)
        c = np.zeros((len(self), 3))
        c[:, 2] = np.einsum("ij,ij->i", w[:, 2], v1)
        return w, c

    def select(self, mask: np.ndarray) -> "Shadows":
        return Shadows(self.v1[mask], self.v2[mask], self.owner[mask])


def shadow_pairs(verts: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Widest vertex pair of each obstacle seen from the origin.

    ``verts`` (n, k, 2) [m] relative to the ego; returns ``v1``, ``v2`` (n, 2) and
    ``ok`` (n,): the obstacle has a proper angular extent in (0, pi).
    """
    n = len(verts)
    if n == 0:
        z = np.zeros((0, 2))
        return z, z, np.zeros(0, bool)
    centre = verts.mean(axis=1)
    base = np.arctan2(centre[:, 1], centre[:, 0])
    ang = np.arctan2(verts[..., 1], verts[..., 0]) - base[:, None]
    ang = (ang + np.pi) % (2 * np.pi) - np.pi
    rows = np.arange(n)
    i1, i2 = ang.argmin(axis=1), ang.argmax(axis=1)
    span = ang[rows, i2] - ang[rows, i1]
    ok = (span > 1e-12) & (span < np.pi - 1e-6) & np.all(np.hypot(verts[..., 0], verts[..., 1]) > 1e-9, axis=1)
    return verts[rows, i1], verts[rows, i2], ok


def boxes_contain_origin(corners: np.ndarray) -> np.ndarray:
    """(m,) true where the convex quadrilateral (m, 4, 2), CCW or CW, contains the origin."""
    a = corners
    b = np.roll(corners, -1, axis=1)
    cr = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]  # cross(a, b) = cross(b - a, 0 - a)
    return np.all(cr >= 0, axis=1) | np.all(cr <= 0, axis=1)


# --------------------------------------------------------------------------- edge coverage

def edge_intervals(a: np.ndarray, b: np.ndarray, shadows: Shadows) -> tuple[np.ndarray, np.ndarray]:
    """Parameter interval of each segment ``a + t b``, t in [0, 1], inside each shadow.

    ``a``, ``b`` (E, 2); returns ``lo``, ``hi`` (E, n) with ``lo = inf, hi = -inf`` when empty.
    """
    w, c = shadows.half_planes()                       # (n,3,2), (n,3)
    E, n = len(a), len(shadows)
    lo = np.zeros((E, n))
    hi = np.ones((E, n))
    bad = np.zeros((E, n), bool)
    with np.errstate(divide="ignore", invalid="ignore"):
        for k in range(3):                             # the shadow's three half-planes
            num = a @ w[:, k].T - c[:, k]              # g(0) (E, n)
            den = b @ w[:, k].T                        # g'(t)
            t = -num / den
            pos, neg = den > 0, den < 0
            np.maximum(lo, np.where(pos, t, 0.0), out=lo)
            np.minimum(hi, np.where(neg, t, 1.0), out=hi)
            bad |= ~pos & ~neg & (num < 0)
    empty = bad | (lo > hi)
    lo[empty] = np.inf
    hi[empty] = -np.inf
    return lo, hi


def outside_intervals(a: np.ndarray, b: np.ndarray, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Parts of each segment farther than ``radius`` from the origin: (E, 2) ``lo``, ``hi``."""
    A = np.einsum("ed,ed->e", b, b)
    B = 2 * np.einsum("ed,ed->e", a, b)
    C = np.einsum("ed,ed->e", a, a) - radius ** 2
    disc = B * B - 4 * A * C
    sq = np.sqrt(np.maximum(disc, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = np.where(A > 0, (-B - sq) / (2 * A), -np.inf)
        t2 = np.where(A > 0, (-B + sq) / (2 * A), np.inf)
    never_inside = (disc <= 0) | (A == 0) & (C >= 0)
    lo = np.full((len(a), 2), np.inf)
    hi = np.full((len(a), 2), -np.inf)
    first = (t1 >= 0) & ~never_inside
    lo[first, 0], hi[first, 0] = 0.0, np.minimum(t1[first], 1.0)
    last = (t2 <= 1) & ~never_inside
    lo[last, 1], hi[last, 1] = np.maximum(t2[last], 0.0), 1.0
    lo[never_inside & (C >= 0), 0], hi[never_inside & (C >= 0), 0] = 0.0, 1.0
    return lo, hi


def covered(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """(E,) true where the union of the intervals of each row covers [0, 1]."""
    if lo.shape[1] == 0:
        return np.zeros(len(lo), bool)
    order = np.argsort(lo, axis=1)
    lo = np.take_along_axis(lo, order, axis=1)
    hi = np.take_along_axis(hi, order, axis=1)
    reach = np.maximum.accumulate(hi, axis=1)
    before = np.maximum(np.concatenate([np.zeros((len(lo), 1)), reach[:, :-1]], axis=1), 0.0)
    gap = (lo > before + EPS) & (before < 1.0 - EPS)
    return ~gap.any(axis=1) & (reach[:, -1] >= 1.0 - EPS)


def box_edges(corners: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Edges ``a + t b`` of boxes (m, k, 2): ``a``, ``b`` (m * k, 2)."""
    return corners.reshape(-1, 2), (np.roll(corners, -1, axis=1) - corners).reshape(-1, 2)


def edges_covered(a: np.ndarray, b: np.ndarray, lo: np.ndarray, hi: np.ndarray, radius: float,
                  usable: np.ndarray | None = None, outside=None) -> np.ndarray:
    """(E,) true where each edge is covered by its shadow intervals (where ``usable``) and the
    parts of it beyond ``radius`` (``outside``: those parts if already known)."""
    if usable is not None:
        lo, hi = np.where(usable, lo, np.inf), np.where(usable, hi, -np.inf)
    olo, ohi = outside_intervals(a, b, radius) if outside is None else outside
    return covered(np.concatenate([lo, olo], axis=1), np.concatenate([hi, ohi], axis=1))


def boxes_occluded(corners: np.ndarray, shadows: Shadows, radius: float) -> np.ndarray:
    """(m,) true where the whole outline of each box (m, k, 2) [m, ego at origin] is occluded."""
    m, k = corners.shape[:2]
    if m == 0:
        return np.zeros(0, bool)
    a, b = box_edges(corners)
    lo, hi = edge_intervals(a, b, shadows)
    return edges_covered(a, b, lo, hi, radius).reshape(m, k).all(axis=1)


# --------------------------------------------------------------------------- region



def _ring(points: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """``points`` + ``offset`` without consecutive near-duplicates (they upset GEOS)."""
    p = points + offset
    step = np.hypot(*np.diff(p, axis=0).T)
    return p[np.concatenate([[True], step > 1e-7])]


def shadow_region(shadows: Shadows, radius: float, offset=(0.0, 0.0)) -> shapely.Geometry:
    """Union of the shadows within ``radius`` of the origin, built from the lower envelope.

    The shadows are closed outwards, so along each direction theta the occluded part of the
    disc is ``rho(theta) <= r <= radius`` with ``rho`` the nearest chord covering theta. The
    envelope changes only at shadow rays, chord crossings and chord / circle crossings; between
    these angles one chord (or the circle) is nearest, so each maximal run of chord-covered
    angles gives one polygon: the envelope outwards, the circle back.
    """
    n = len(shadows)
    if n == 0:
        return shapely.Polygon()
    two_pi = 2 * np.pi
    v1, v2 = shadows.v1, shadows.v2
    d = v2 - v1
    nrm = np.stack([d[:, 1], -d[:, 0]], axis=1)
    c = np.einsum("ij,ij->i", nrm, v1)
    a1 = np.arctan2(v1[:, 1], v1[:, 0]) % two_pi
    span = (np.arctan2(v2[:, 1], v2[:, 0]) - a1) % two_pi
    cuts = [a1, (a1 + span) % two_pi, [0.0]]
    # chord / circle crossings
    A, B, C = np.einsum("ij,ij->i", d, d), 2 * np.einsum("ij,ij->i", v1, d), np.einsum("ij,ij->i", v1, v1) - radius ** 2
    disc = np.sqrt(np.maximum(B * B - 4 * A * C, 0.0))
    for t in ((-B - disc) / (2 * A), (-B + disc) / (2 * A)):
        ok = (t > 0) & (t < 1)
        p = v1[ok] + t[ok, None] * d[ok]
        cuts.append(np.arctan2(p[:, 1], p[:, 0]) % two_pi)
    # chord / chord crossings
    if n > 1:
        j, k = np.triu_indices(n, 1)
        den = d[j, 0] * d[k, 1] - d[j, 1] * d[k, 0]
        w = v1[k] - v1[j]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (w[:, 0] * d[k, 1] - w[:, 1] * d[k, 0]) / den
            u = (w[:, 0] * d[j, 1] - w[:, 1] * d[j, 0]) / den
        ok = (t > 0) & (t < 1) & (u > 0) & (u < 1)
        p = v1[j[ok]] + t[ok, None] * d[j[ok]]
        cuts.append(np.arctan2(p[:, 1], p[:, 0]) % two_pi)
    theta = np.unique(np.concatenate([np.asarray(x, float) for x in cuts] + [[two_pi]]))
    lo, hi = theta[:-1], theta[1:]
    keep = hi - lo > 1e-12
    lo, hi = lo[keep], hi[keep]
    mid = 0.5 * (lo + hi)
    um = np.stack([np.cos(mid), np.sin(mid)], axis=1)
    inside = ((mid[:, None] - a1[None, :]) % two_pi) < span[None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        rho = np.where(inside, c[None, :] / (um @ nrm.T), np.inf)
    best = rho.argmin(axis=1)
    active = np.where(rho[np.arange(len(mid)), best] < radius, best, -1)

    def on_chord(ang: np.ndarray, jj: np.ndarray) -> np.ndarray:
        u = np.stack([np.cos(ang), np.sin(ang)], axis=1)
        return u * (c[jj] / np.einsum("ij,ij->i", u, nrm[jj]))[:, None]

    covered = active >= 0
    env_all = np.zeros((len(mid), 2, 2))
    env_all[covered] = np.stack([on_chord(lo[covered], active[covered]), on_chord(hi[covered], active[covered])], 1)
    if covered.all():
        pts = env_all.reshape(-1, 2)
        ang = np.arange(ARC_N) * (two_pi / ARC_N)
        off = np.asarray(offset, float)
        poly = shapely.Polygon(_ring(radius * np.stack([np.cos(ang), np.sin(ang)], 1), off), [_ring(pts, off)])
        return poly if poly.is_valid else shapely.make_valid(poly)
    if not covered.any():
        return shapely.Polygon()
    first_gap = int(np.flatnonzero(~covered)[0])  # start the sweep in a gap so runs do not wrap
    order = np.roll(np.arange(len(mid)), -first_gap)
    lo, hi, active, env_all = lo[order], hi[order], active[order], env_all[order]
    wrapped = np.arange(len(order)) >= len(order) - first_gap
    lo, hi = lo + wrapped * two_pi, hi + wrapped * two_pi
    covered = active >= 0
    edges = np.diff(np.concatenate([[0], covered.astype(np.int8), [0]]))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
    return _runs_to_polygons(env_all, covered, lo[starts], hi[ends - 1], radius, np.asarray(offset, float))


def _runs_to_polygons(env_all: np.ndarray, covered: np.ndarray, ts: np.ndarray, te: np.ndarray, radius: float,
                      offset: np.ndarray) -> shapely.Geometry:
    """One polygon per run of covered angle intervals: the envelope points (``env_all`` (K, 2, 2),
    two per interval) outwards, then the range circle back from ``te`` to ``ts`` [rad]; all
    rings built in one vectorised pass."""
    step = 2 * np.pi / ARC_N
    n_runs = len(ts)
    run_of = np.cumsum(np.diff(np.concatenate([[0], covered.astype(np.int8)])) == 1) - 1
    env = env_all[covered].reshape(-1, 2)
    env_ring = np.repeat(run_of[covered], 2)
    k_top = np.floor((te - 1e-12) / step).astype(int)
    k_bot = np.floor(ts / step).astype(int) + 1
    count = np.maximum(k_top - k_bot + 1, 0)
    grid_ring = np.repeat(np.arange(n_runs), count)
    grid_pos = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
    grid_ang = (k_top[grid_ring] - grid_pos) * step
    ang = np.concatenate([te, grid_ang, ts])
    arc = radius * np.stack([np.cos(ang), np.sin(ang)], axis=1)
    pts = np.concatenate([env, arc])
    ring = np.concatenate([env_ring, np.arange(n_runs), grid_ring, np.arange(n_runs)])
    sec = np.concatenate([np.zeros(len(env)), np.ones(n_runs), np.full(len(grid_ang), 2), np.full(n_runs, 3)])
    pos = np.concatenate([np.arange(len(env)), np.zeros(n_runs), grid_pos, np.zeros(n_runs)])
    o = np.lexsort((pos, sec, ring))
    pts, ring = pts[o] + offset, ring[o]
    keep = np.ones(len(pts), bool)
    keep[1:] = (np.hypot(*np.diff(pts, axis=0).T) > 1e-7) | (ring[1:] != ring[:-1])  # GEOS dislikes near-duplicates
    polys = shapely.polygons(shapely.linearrings(pts[keep], indices=ring[keep]))
    out = polys[0] if n_runs == 1 else shapely.multipolygons(polys)
    return out if out.is_valid else shapely.make_valid(out)
