"""Shadow geometry kernels of the occlusion detector (see :mod:`recognizer.occlusion.detector`).

A shadow is stored by three half-planes relative to the ego at the origin: the two rays
through the obstacle's widest vertex pair and the chord between them. Shadows are convex
and closed outwards (a point in one stays in it when moved away from the ego along its
ray), and so is the region beyond the range. The kernels clip segments against shadows
(Cyrus-Beck, one parameter interval per segment and shadow) and test interval coverage;
:mod:`recognizer.occlusion.region` builds the union of the shadows as polygons.

Culling. A segment can meet a shadow only if their angular intervals (seen from the ego)
overlap and the segment reaches as far as the shadow's chord, so the clipping is done only
for such (segment, shadow) pairs (:func:`arcs`, :func:`arcs_overlap`, :func:`chord_distance`,
:func:`pair_table`, :func:`table_intervals`), with a margin that keeps every pair whose
interval could be non-empty. Coverage does not depend on empty intervals and only grows with
more intervals, so culled results are the same as unculled ones.
Everything is vectorised with numpy.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

EPS = 1e-9  # tolerance on edge parameters [-]
ARC_N = 128  # vertices of the range circle polygon
CULL_ANGLE = 1e-7  # [rad] angular intervals are widened by this before the overlap test
CULL_REL = 1e-7  # [-] relative slack of the distance test of the culling
CULL_MIN_PAIRS = 256  # boxes x shadows above which the occlusion pass culls (below, culling costs more)
TWO_PI = 2 * np.pi  # [rad] a full turn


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

    @classmethod
    def with_half_planes(cls, v1: np.ndarray, v2: np.ndarray, owner: np.ndarray, w: np.ndarray,
                         c: np.ndarray) -> "Shadows":
        """Shadows whose half-planes ``w`` (n, 3, 2), ``c`` (n, 3) are already known (as
        :meth:`half_planes` would compute them; kept read only)."""
        out = cls(v1, v2, owner)
        object.__setattr__(out, "_half_planes", (_read_only(w), _read_only(c)))
        return out

    def half_planes(self) -> tuple[np.ndarray, np.ndarray]:
        """Constraints ``w . p >= c`` of each shadow: ``w`` (n, 3, 2), ``c`` (n, 3) (computed once:
        the arrays are shared, read only)."""
        hit = self.__dict__.get("_half_planes")
        if hit is None:
            hit = tuple(_read_only(a) for a in self._build_half_planes())
            object.__setattr__(self, "_half_planes", hit)
        return hit

    def _build_half_planes(self) -> tuple[np.ndarray, np.ndarray]:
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
        """The shadows where ``mask`` holds (their half-planes, if already computed, carried over)."""
        out = Shadows(self.v1[mask], self.v2[mask], self.owner[mask])
        hit = self.__dict__.get("_half_planes")
        if hit is not None:
            object.__setattr__(out, "_half_planes", tuple(_read_only(a[mask]) for a in hit))
        return out

    def with_owner(self, owner: np.ndarray) -> "Shadows":
        """The same shadows with other owner indices (e.g. frame rows); half-planes carried over."""
        out = Shadows(self.v1, self.v2, owner)
        hit = self.__dict__.get("_half_planes")
        if hit is not None:
            object.__setattr__(out, "_half_planes", hit)
        return out


def _read_only(a: np.ndarray) -> np.ndarray:
    a.setflags(write=False)
    return a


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


def next_corners(corners: np.ndarray) -> np.ndarray:
    """The corners (m, k, 2) shifted by one: corner ``i + 1`` (mod k) at ``i`` (``np.roll`` is slower)."""
    return np.concatenate([corners[:, 1:], corners[:, :1]], axis=1)


def boxes_contain_origin(corners: np.ndarray) -> np.ndarray:
    """(m,) true where the convex quadrilateral (m, 4, 2), CCW or CW, contains the origin."""
    a = corners
    b = next_corners(corners)
    cr = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]  # cross(a, b) = cross(b - a, 0 - a)
    return np.all(cr >= 0, axis=1) | np.all(cr <= 0, axis=1)


# --------------------------------------------------------------------------- edge coverage

def pair_intervals(a: np.ndarray, b: np.ndarray, w: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cyrus-Beck parameter interval of segments ``a + t b``, t in [0, 1], inside shadows given by
    their half-planes ``w . p >= c``; all arguments broadcast: ``a``, ``b`` (..., 2),
    ``w`` (..., 3, 2), ``c`` (..., 3). Returns ``lo``, ``hi`` (...), ``lo = inf, hi = -inf`` when empty.
    """
    shape = np.broadcast_shapes(a.shape[:-1], w.shape[:-2])
    lo, hi, bad = np.zeros(shape), np.ones(shape), np.zeros(shape, bool)
    ax, ay, bx, by = a[..., 0], a[..., 1], b[..., 0], b[..., 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        for k in range(3):                             # the shadow's three half-planes
            wx, wy = w[..., k, 0], w[..., k, 1]
            num = ax * wx + ay * wy                    # g(0); the rays' c is 0
            if k == 2:
                num -= c[..., k]
            nden = bx * -wx + by * -wy                 # -g'(t), so that t = num / nden = -g(0) / g'(t)
            t = num / nden
            np.maximum(lo, np.where(nden < 0, t, 0.0), out=lo)  # (ufunc where= is much slower)
            np.minimum(hi, np.where(nden > 0, t, 1.0), out=hi)
            bad |= (nden == 0) & (num < 0)
    empty = bad | (lo > hi)
    lo[empty] = np.inf
    hi[empty] = -np.inf
    return lo, hi


def edge_intervals(a: np.ndarray, b: np.ndarray, shadows: Shadows) -> tuple[np.ndarray, np.ndarray]:
    """Parameter interval of each segment ``a + t b``, t in [0, 1], inside each shadow (no culling).

    ``a``, ``b`` (E, 2); returns ``lo``, ``hi`` (E, n) with ``lo = inf, hi = -inf`` when empty.
    """
    w, c = shadows.half_planes()                       # (n,3,2), (n,3)
    if len(a) == 0 or len(shadows) == 0:
        return np.full((len(a), len(shadows)), np.inf), np.full((len(a), len(shadows)), -np.inf)
    return pair_intervals(a[:, None, :], b[:, None, :], w[None], c[None])


# --------------------------------------------------------------------------- culling

def wrap_angle(x: np.ndarray) -> np.ndarray:
    """Angles in (-2 pi, 2 pi) [rad] mapped to [0, 2 pi) (``x % (2 pi)`` is many times slower)."""
    return x + np.where(x < 0, TWO_PI, 0.0)


def arcs(v1: np.ndarray, v2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Angular intervals from ``v1`` counter-clockwise to ``v2`` (n, 2) [m]: start in [0, 2 pi)
    and span in [0, 2 pi) [rad]."""
    a1 = wrap_angle(np.arctan2(v1[:, 1], v1[:, 0]))
    return a1, wrap_angle(wrap_angle(np.arctan2(v2[:, 1], v2[:, 0])) - a1)


def arcs_overlap(s1: np.ndarray, sp1: np.ndarray, s2: np.ndarray, sp2: np.ndarray) -> np.ndarray:
    """(n1, n2) true where angular intervals ``[s1, s1 + sp1]`` (n1,) and ``[s2, s2 + sp2]`` (n2,)
    [rad] overlap after widening both by :data:`CULL_ANGLE` on each side (wrap-around at 2 pi
    handled: one interval starts inside the other). A span >= 2 pi is the whole circle."""
    d = s2[None, :] - s1[:, None]                           # start of 2 after start of 1, in (-2 pi, 2 pi)
    d += np.where(d < 0, TWO_PI, 0.0)                       # (faster than %)
    return (d <= (sp1 + 2 * CULL_ANGLE)[:, None]) | (TWO_PI - d <= (sp2 + 2 * CULL_ANGLE)[None, :])


def chord_distance(v1: np.ndarray, v2: np.ndarray) -> np.ndarray:
    """(n,) distance [m] from the origin to each chord ``v1 v2`` (n, 2): the nearest point of
    the shadow, since a shadow lies beyond its chord inside the wedge of its rays."""
    d = v2 - v1
    dd = np.einsum("ij,ij->i", d, d)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.clip(np.where(dd > 0, -np.einsum("ij,ij->i", v1, d) / dd, 0.0), 0.0, 1.0)
    p = v1 + t[:, None] * d
    return np.hypot(p[:, 0], p[:, 1])


def may_meet(box_start: np.ndarray, box_span: np.ndarray, box_far: np.ndarray, shadow_start: np.ndarray,
             shadow_span: np.ndarray, shadow_near: np.ndarray) -> np.ndarray:
    """(m, n) false only where box i (angular interval, farthest point [m]) certainly misses
    shadow j (angular interval, nearest point [m]): disjoint angles or the box nearer than the chord."""
    reach = box_far[:, None] * (1 + CULL_REL) + CULL_REL >= shadow_near[None, :]
    return reach & arcs_overlap(box_start, box_span, shadow_start, shadow_span)


def segment_distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(...) distance [m] from the origin to segments ``a + t b``, t in [0, 1] (``a``, ``b`` (..., 2))."""
    bb = np.maximum(b[..., 0] * b[..., 0] + b[..., 1] * b[..., 1], 1e-300)
    t = np.clip(-(a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1]) / bb, 0.0, 1.0)
    return np.hypot(a[..., 0] + t * b[..., 0], a[..., 1] + t * b[..., 1])


def box_extent(corners: np.ndarray, v1: np.ndarray, v2: np.ndarray, proper: np.ndarray) -> tuple[np.ndarray, ...]:
    """Angular start, span [rad], nearest and farthest distance [m] of convex boxes (m, k, 2) [m]
    seen from the origin, given their widest vertex pairs ``v1``, ``v2`` (m, 2) and whether these
    bound the box (``proper`` (m,): false for a box around the origin or wider than pi, whose
    span is then 4 pi, the whole circle, and its nearest distance 0)."""
    near = segment_distance(corners, next_corners(corners) - corners).min(axis=1, initial=np.inf)
    start, span = arcs(v1, v2)
    return (start, np.where(proper, span, 2 * TWO_PI), np.where(proper, near, 0.0),
            np.hypot(corners[..., 0], corners[..., 1]).max(axis=1, initial=0.0))


def segment_pairs(a: np.ndarray, b: np.ndarray, shadows: Shadows, radius: float) -> tuple[np.ndarray, ...]:
    """The (segment, shadow) pairs that may meet (see :func:`may_meet`; segments ``a + t b`` (E, 2)
    [m] wholly beyond ``radius`` meet none) and their intervals: ``rows``, ``cols``, ``lo``, ``hi`` (P,)."""
    e = a + b
    cross = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]      # > 0: the segment turns counter-clockwise
    t_a, t_e = np.arctan2(a[:, 1], a[:, 0]), np.arctan2(e[:, 1], e[:, 0])
    ccw = cross > 0
    start = wrap_angle(np.where(ccw, t_a, t_e))
    span = np.where(cross != 0, wrap_angle(wrap_angle(np.where(ccw, t_e, t_a)) - start), 2 * TWO_PI)  # 0: through the origin
    far = np.maximum(np.hypot(a[:, 0], a[:, 1]), np.hypot(e[:, 0], e[:, 1]))
    meet = may_meet(start, span, far, *arcs(shadows.v1, shadows.v2), chord_distance(shadows.v1, shadows.v2))
    rows, cols = np.nonzero(meet & (segment_distance(a, b) <= radius * (1 + CULL_REL))[:, None])
    w, c = shadows.half_planes()
    return (rows, cols) + pair_intervals(a[rows], b[rows], w[cols], c[cols])


def box_pair_intervals(corners: np.ndarray, rows: np.ndarray, cols: np.ndarray, w: np.ndarray,
                       c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Intervals (P, k) of the edges of box ``rows[p]`` (boxes (m, k, 2), edge ``i`` from corner
    ``i`` to ``i + 1``) inside shadow ``cols[p]`` (half-planes ``w`` (n, 3, 2), ``c`` (n, 3))."""
    a = corners[rows]
    return pair_intervals(a, next_corners(a) - a, w[cols][:, None], c[cols][:, None])


def pairs_covered(rows: np.ndarray, lo: np.ndarray, hi: np.ndarray, olo: np.ndarray, ohi: np.ndarray) -> np.ndarray:
    """(m,) true where every edge of box ``i`` is covered by the intervals (P, k) of the pairs with
    ``rows == i`` (``rows`` (P,) ascending) and its parts beyond range ``olo``, ``ohi`` (m, k, 2)."""
    m, k = olo.shape[:2]
    cnt = np.bincount(rows, minlength=m)
    K = int(cnt.max(initial=0))
    slot = np.arange(len(rows)) - (np.cumsum(cnt) - cnt)[rows]
    LO, HI = np.full((m, K + 2, k), np.inf), np.full((m, K + 2, k), -np.inf)
    LO[rows, slot], HI[rows, slot] = lo, hi
    LO[:, K:], HI[:, K:] = olo.transpose(0, 2, 1), ohi.transpose(0, 2, 1)
    LO, HI = LO.transpose(0, 2, 1).reshape(m * k, K + 2), HI.transpose(0, 2, 1).reshape(m * k, K + 2)
    return covered(LO, HI).reshape(m, k).all(axis=1)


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
    """(E,) true where the union of the intervals of each row covers [0, 1] (up to gaps of
    :data:`EPS`). A function of each row's set of intervals: it ignores empty intervals
    (``lo = inf``) and order, and never turns false when intervals are added."""
    E, K = lo.shape
    if K == 0:
        return np.zeros(E, bool)
    flat = (np.argsort(lo, axis=1) + (np.arange(E) * K)[:, None]).ravel()
    lo, hi = lo.ravel()[flat].reshape(E, K), hi.ravel()[flat].reshape(E, K)
    reach = np.maximum.accumulate(hi, axis=1)
    before = np.empty_like(lo)
    before[:, 0] = 0.0
    np.maximum(reach[:, :-1], 0.0, out=before[:, 1:])
    gap = (lo > before + EPS) & (before < 1.0 - EPS)
    return ~gap.any(axis=1) & (reach[:, -1] >= 1.0 - EPS)


def box_edges(corners: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Edges ``a + t b`` of boxes (m, k, 2): ``a``, ``b`` (m * k, 2)."""
    return corners.reshape(-1, 2), (next_corners(corners) - corners).reshape(-1, 2)


def edges_covered(a: np.ndarray, b: np.ndarray, lo: np.ndarray, hi: np.ndarray, radius: float,
                  usable: np.ndarray | None = None, outside=None) -> np.ndarray:
    """(E,) true where each edge is covered by its shadow intervals (where ``usable``) and the
    parts of it beyond ``radius`` (``outside``: those parts if already known)."""
    if usable is not None:
        lo, hi = np.where(usable, lo, np.inf), np.where(usable, hi, -np.inf)
    olo, ohi = outside_intervals(a, b, radius) if outside is None else outside
    return covered(np.concatenate([lo, olo], axis=1), np.concatenate([hi, ohi], axis=1))


def boxes_occluded(corners: np.ndarray, shadows: Shadows, radius: float) -> np.ndarray:
    """(m,) true where the whole outline of each box (m, k, 2) [m, ego at origin] is occluded
    (convex boxes; each box is clipped only against the shadows that :func:`may_meet` it)."""
    m, k = corners.shape[:2]
    if m == 0:
        return np.zeros(0, bool)
    a, b = box_edges(corners)
    olo, ohi = outside_intervals(a, b, radius)
    v1, v2, ok = shadow_pairs(corners)
    start, span, near, far = box_extent(corners, v1, v2, ok & ~boxes_contain_origin(corners))
    meet = may_meet(start, span, far, *arcs(shadows.v1, shadows.v2), chord_distance(shadows.v1, shadows.v2))
    rows, cols = np.nonzero(meet & (near <= radius * (1 + CULL_REL))[:, None])  # the rest: beyond range
    lo, hi = box_pair_intervals(corners, rows, cols, *shadows.half_planes())
    return pairs_covered(rows, lo, hi, olo.reshape(m, k, 2), ohi.reshape(m, k, 2))
