"""The drawable occluded region: the union of the shadows within range (see :mod:`recognizer.occlusion.kernels.shadows`).

Built from the lower envelope of the chords without boolean operations: along each direction
theta the occluded part of the disc is ``rho(theta) <= r <= radius`` with ``rho`` the nearest
chord covering theta. The envelope changes only at shadow rays, chord crossings and chord /
circle crossings; between these angles one chord (or the circle) is nearest, so each maximal
run of chord-covered angles gives one polygon: the envelope outwards, the circle back. Only
chords whose angular intervals overlap are intersected with each other.
"""

from __future__ import annotations

import numpy as np
import shapely

from recognizer.occlusion.kernels import occlusion_jit, region_jit
from recognizer.occlusion.kernels import ARC_N, TWO_PI, Shadows, arcs, arcs_overlap, wrap_angle

def _ring(points: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """``points`` + ``offset`` without consecutive near-duplicates, the last and first included
    (they upset GEOS)."""
    p = points + offset
    step = np.hypot(*np.diff(p, axis=0).T)
    p = p[np.concatenate([[True], step > 1e-7])]
    return p[:-1] if len(p) > 3 and np.hypot(*(p[-1] - p[0])) <= 1e-7 else p


def shadow_region(shadows: Shadows, radius: float, offset=(0.0, 0.0)) -> shapely.Geometry:
    """Union of the shadows within ``radius`` [m] of the origin, shifted by ``offset`` [m]: a
    (multi)polygon, empty when nothing within range is occluded (see the module docstring)."""
    if len(shadows) == 0:
        return shapely.Polygon()
    if occlusion_jit.AVAILABLE:
        return _from_rings(*region_jit.region_rings(np.ascontiguousarray(shadows.v1, dtype=float),
                                                       np.ascontiguousarray(shadows.v2, dtype=float),
                                                       float(radius), float(offset[0]), float(offset[1])),
                           radius, np.asarray(offset, float))
    return shadow_region_arrays(shadows, radius, offset)


def _from_rings(kind: int, pts: np.ndarray, ring: np.ndarray, runs: int, radius: float,
                off: np.ndarray) -> shapely.Geometry:
    """The geometry of :func:`recognizer.occlusion.kernels.occlusion_jit.region_rings`' rings."""
    if kind == 0:
        return shapely.Polygon()
    if kind == 1:
        ang = np.arange(ARC_N) * (TWO_PI / ARC_N)
        poly = shapely.Polygon(_ring(radius * np.stack([np.cos(ang), np.sin(ang)], 1), off), [pts])
        return poly if poly.is_valid else shapely.make_valid(poly)
    polys = shapely.polygons(shapely.linearrings(pts, indices=ring))
    out = polys[0] if runs == 1 else shapely.multipolygons(polys)
    return out if out.is_valid else shapely.make_valid(out)


def shadow_region_arrays(shadows: Shadows, radius: float, offset=(0.0, 0.0)) -> shapely.Geometry:
    """:func:`shadow_region` by array operations (the reference of the compiled kernel)."""
    if len(shadows) == 0:
        return shapely.Polygon()
    v1, d = shadows.v1, shadows.v2 - shadows.v1
    nrm = np.stack([d[:, 1], -d[:, 0]], axis=1)
    c = np.einsum("ij,ij->i", nrm, v1)
    a1, span = arcs(shadows.v1, shadows.v2)
    theta = _cut_angles(v1, d, a1, span, radius)
    lo, hi = theta[:-1], theta[1:]
    keep = hi - lo > 1e-12
    lo, hi = lo[keep], hi[keep]
    active, env_all = _envelope(lo, hi, nrm, c, a1, span, radius)
    covered = active >= 0
    off = np.asarray(offset, float)
    if covered.all():
        ang = np.arange(ARC_N) * (TWO_PI / ARC_N)
        poly = shapely.Polygon(_ring(radius * np.stack([np.cos(ang), np.sin(ang)], 1), off),
                               [_ring(env_all.reshape(-1, 2), off)])
        return poly if poly.is_valid else shapely.make_valid(poly)
    if not covered.any():
        return shapely.Polygon()
    first_gap = int(np.argmin(covered))  # start the sweep in a gap so runs do not wrap
    order = np.arange(first_gap, first_gap + len(lo)) % len(lo)
    covered, env_all = covered[order], env_all[order]
    wrap = np.where(order < first_gap, TWO_PI, 0.0)
    edges = np.diff(covered.astype(np.int8), prepend=0, append=0)
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1
    return _runs_to_polygons(env_all, covered, lo[order[starts]] + wrap[starts], hi[order[ends]] + wrap[ends],
                             radius, off)


def _cut_angles(v1: np.ndarray, d: np.ndarray, a1: np.ndarray, span: np.ndarray, radius: float) -> np.ndarray:
    """Sorted angles in [0, 2 pi] [rad] where the envelope may change: shadow rays, chord / circle
    and chord / chord crossings (only of chords ``v1 + t d`` whose angular intervals overlap)."""
    n = len(v1)
    cuts = [a1, wrap_angle(a1 + span - TWO_PI), [0.0, TWO_PI]]
    out = (v1[:, 0] ** 2 + v1[:, 1] ** 2 > radius ** 2) | ((v1 + d)[:, 0] ** 2 + (v1 + d)[:, 1] ** 2 > radius ** 2)
    if out.any():  # chords with both ends within range do not cross the circle
        v, dd = v1[out], d[out]
        A, B = np.einsum("ij,ij->i", dd, dd), 2 * np.einsum("ij,ij->i", v, dd)
        disc = np.sqrt(np.maximum(B * B - 4 * A * (np.einsum("ij,ij->i", v, v) - radius ** 2), 0.0))
        for t in ((-B - disc) / (2 * A), (-B + disc) / (2 * A)):
            ok = (t > 0) & (t < 1)
            p = v[ok] + t[ok, None] * dd[ok]
            cuts.append(wrap_angle(np.arctan2(p[:, 1], p[:, 0])))
    if n > 1:
        j, k = np.nonzero(np.triu(arcs_overlap(a1, span, a1, span), 1))
        den = d[j, 0] * d[k, 1] - d[j, 1] * d[k, 0]
        w = v1[k] - v1[j]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (w[:, 0] * d[k, 1] - w[:, 1] * d[k, 0]) / den
            u = (w[:, 0] * d[j, 1] - w[:, 1] * d[j, 0]) / den
        ok = (t > 0) & (t < 1) & (u > 0) & (u < 1)
        p = v1[j[ok]] + t[ok, None] * d[j[ok]]
        cuts.append(wrap_angle(np.arctan2(p[:, 1], p[:, 0])))
    return np.unique(np.concatenate([np.asarray(x, float) for x in cuts]))


def _envelope(lo: np.ndarray, hi: np.ndarray, nrm: np.ndarray, c: np.ndarray, a1: np.ndarray, span: np.ndarray,
              radius: float) -> tuple[np.ndarray, np.ndarray]:
    """The nearest chord of each angle interval ``[lo, hi]`` (K,) [rad] (chords ``nrm . p = c``
    with angular intervals ``a1``, ``span``): its index or -1 where no chord within ``radius``
    covers the interval, and its end points (K, 2, 2) [m] (zero where -1)."""
    mid = 0.5 * (lo + hi)
    um = np.stack([np.cos(mid), np.sin(mid)], axis=1)
    inside = wrap_angle(mid[:, None] - a1[None, :]) < span[None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        rho = np.where(inside, c[None, :] / (um @ nrm.T), np.inf)
    best = rho.argmin(axis=1)
    active = np.where(rho[np.arange(len(mid)), best] < radius, best, -1)
    cov = active >= 0
    env_all = np.zeros((len(mid), 2, 2))
    jj = active[cov]
    ang = np.stack([lo[cov], hi[cov]], axis=1)                      # both ends of each interval
    u = np.stack([np.cos(ang), np.sin(ang)], axis=-1)               # (K', 2, 2)
    env_all[cov] = u * (c[jj][:, None] / np.einsum("kjd,kd->kj", u, nrm[jj]))[..., None]
    return active, env_all


def _runs_to_polygons(env_all: np.ndarray, covered: np.ndarray, ts: np.ndarray, te: np.ndarray, radius: float,
                      offset: np.ndarray) -> shapely.Geometry:
    """One polygon per run of covered angle intervals: the envelope points (``env_all`` (K, 2, 2),
    two per interval) outwards, then the range circle back from ``te`` to ``ts`` [rad]; all
    rings built in one vectorised pass."""
    step = TWO_PI / ARC_N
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
    pts, ring = pts[keep], ring[keep]
    first = np.flatnonzero(np.concatenate([[True], ring[1:] != ring[:-1]]))  # ... also between a ring's ends
    last = np.concatenate([first[1:], [len(ring)]]) - 1
    drop = (last - first + 1 > 3) & (np.hypot(*(pts[last] - pts[first]).T) <= 1e-7)
    keep = np.ones(len(pts), bool)
    keep[last[drop]] = False
    polys = shapely.polygons(shapely.linearrings(pts[keep], indices=ring[keep]))
    out = polys[0] if n_runs == 1 else shapely.multipolygons(polys)
    return out if out.is_valid else shapely.make_valid(out)
