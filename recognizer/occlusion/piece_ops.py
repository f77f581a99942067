"""Operations on occluded lane pieces (arrays of shapely polygons [m]) for
:mod:`recognizer.occlusion.lane_pieces`: the lane pieces in a region's polygons, the join of pieces
closer than ``PIECE_JOIN`` into components, their areas, which of them cover the occluded
stretches of the centrelines, and the distance to the nearest (see that module's docstring for
the rule they implement).
"""

from __future__ import annotations

import numpy as np
import shapely

from recognizer.occlusion.kernels import clip_jit, occlusion_jit

MIN_OCCLUDED_AREA = 12.0  # [m^2] a 4 x 3 m car
MAX_OCCLUDED_DIST = 30.0  # [m]
MIN_MIDLINE_OVERLAP = 1.0  # [m]
FRONT_LOOKAHEAD = 60.0    # [m]
PIECE_JOIN = 0.5          # [m] occluded pieces of consecutive lanes closer than this are one piece


EMPTY = np.zeros(0, dtype=object)


def pieces_by_part(polys: np.ndarray, lane_bounds: np.ndarray, region: shapely.MultiPolygon) -> list[np.ndarray]:
    """The parts of each lane area ``polys`` (n,) [m] in ``region`` (all lanes within range): each
    lane is intersected only with the region's polygons whose bounding box meets its own. The
    region's polygons are disjoint (one per run of shadowed directions, separated by visible
    ones), so the pieces are those of the intersection with the whole region, at a fraction of
    the cost (GEOS then handles only the nearby polygons' vertices; pairs that do not meet are
    skipped, and a lane wholly inside one polygon is its own piece, by prepared predicates)."""
    parts = shapely.get_parts(region)
    pb = shapely.bounds(parts)
    lb = lane_bounds[:, None, :]
    meet = (lb[..., 0] <= pb[None, :, 2]) & (lb[..., 2] >= pb[None, :, 0]) & \
           (lb[..., 1] <= pb[None, :, 3]) & (lb[..., 3] >= pb[None, :, 1])
    li, pi = np.nonzero(meet)
    out = [EMPTY] * len(polys)
    if not len(li):
        return out
    shapely.prepare(parts)  # cheap predicates first: most pairs are disjoint or the lane lies inside
    hit = shapely.intersects(parts[pi], polys[li])
    li, pi = li[hit], pi[hit]
    inside = shapely.contains_properly(parts[pi], polys[li])
    inter = polys[li].copy()  # a lane inside a polygon of the region is its own piece
    inter[~inside] = shapely.intersection(polys[li[~inside]], parts[pi[~inside]])
    full = ~shapely.is_empty(inter)
    pieces, owner = shapely.get_parts(inter[full], return_index=True)
    lane_of = li[full][owner]
    order = np.argsort(lane_of, kind="stable")
    pieces, lane_of = pieces[order], lane_of[order]
    bounds = np.searchsorted(lane_of, np.arange(len(polys) + 1))
    for i in np.flatnonzero(np.diff(bounds)):
        out[i] = pieces[bounds[i]:bounds[i + 1]]
    return out


def pieces_outside(polys: np.ndarray, rings: list, visible: np.ndarray) -> list[np.ndarray | None]:
    """The pieces (n,) of each lane area ``polys`` [m] outside the ring ``visible`` (P, 2) [m]
    (:attr:`~recognizer.occlusion.detector.OcclusionResult.visible_ring`: the occluded part, in the shadows
    or beyond range), by the compiled clipper (:func:`recognizer.occlusion.kernels.clip_jit.difference_each`), one
    call for all lanes. ``rings``: per lane its exterior ring without the closing point, or None
    (:meth:`~recognizer.map.lane_geometry.LaneGeometry.lane_ring`). None for a lane the clipper leaves to
    GEOS (a ring it does not take, a degenerate crossing, the visible ring inside the lane)."""
    lens = [0 if r is None else len(r) for r in rings]
    off = np.zeros(len(rings) + 1, np.int64)
    np.cumsum(lens, out=off[1:])
    got = [r for r in rings if r is not None]
    sxy = np.ascontiguousarray(np.concatenate(got)) if got else np.zeros((0, 2))
    status, pts, ring_off, lane_of = clip_jit.difference_each(sxy, off, visible)
    ring_polys = shapely.from_ragged_array(shapely.GeometryType.POLYGON, pts, (ring_off, np.arange(len(lane_of) + 1))) \
        if len(lane_of) else EMPTY
    bounds = np.searchsorted(lane_of, np.arange(len(polys) + 1)).tolist()  # rings are in lane order
    out: list[np.ndarray | None] = []
    for i, st in enumerate(status.tolist()):
        if st == clip_jit.RINGS:
            out.append(ring_polys[bounds[i]:bounds[i + 1]])
        elif st == clip_jit.SUBJECT:  # wholly occluded: the lane is its own piece
            one = np.empty(1, dtype=object)
            one[0] = polys[i]
            out.append(one)
        else:
            out.append(EMPTY if st == clip_jit.EMPTY else None)
    return out


_PAIRS: dict[int, tuple[np.ndarray, np.ndarray]] = {}


def pairs(n: int) -> tuple[np.ndarray, np.ndarray]:
    """``np.triu_indices(n, 1)``, cached per ``n`` (read only; building them cost more than the join)."""
    hit = _PAIRS.get(n)
    if hit is None:
        hit = np.triu_indices(n, 1)
        for a in hit:
            a.setflags(write=False)
        if n <= 256:
            _PAIRS[n] = hit
    return hit


def join(pieces: np.ndarray) -> np.ndarray:
    """Component id (n,) of each piece: pieces closer than ``PIECE_JOIN`` are one component
    (compiled pair filter and labelling when numba is there, else :func:`join_arrays`)."""
    if len(pieces) < 2 or not occlusion_jit.AVAILABLE:
        return join_arrays(pieces)
    ii, jj = occlusion_jit.close_boxes(shapely.bounds(pieces), PIECE_JOIN)
    near = shapely.dwithin(pieces[ii], pieces[jj], PIECE_JOIN)
    return occlusion_jit.join_labels(len(pieces), ii[near], jj[near])


def join_arrays(pieces: np.ndarray) -> np.ndarray:
    """:func:`join` by array operations and a Python union loop."""
    comp = np.arange(len(pieces))
    if len(pieces) > 1:
        ii, jj = pairs(len(pieces))  # the pairs in the order of a row-major scan
        b = shapely.bounds(pieces)
        gx = np.maximum(np.maximum(b[ii, 0] - b[jj, 2], b[jj, 0] - b[ii, 2]), 0.0)
        gy = np.maximum(np.maximum(b[ii, 1] - b[jj, 3], b[jj, 1] - b[ii, 3]), 0.0)
        maybe = gx * gx + gy * gy <= PIECE_JOIN * PIECE_JOIN * (1 + 1e-9)  # boxes closer than the pieces
        ii, jj = ii[maybe], jj[maybe]
        near = shapely.dwithin(pieces[ii], pieces[jj], PIECE_JOIN)
        ii, jj = ii[near], jj[near]
        labels = comp.tolist()
        for i, j in zip(ii.tolist(), jj.tolist()):   # union-find on a handful of pieces
            ci, cj = labels[i], labels[j]
            if ci != cj:
                labels = [ci if c == cj else c for c in labels]
        comp = np.array(labels, dtype=comp.dtype)
    return comp


def summed_area(pieces: np.ndarray, comp: np.ndarray) -> np.ndarray:
    """Area [m^2] of each component (indexed by component id), the sum of its pieces' areas."""
    if not len(pieces):
        return np.zeros(0)
    return np.bincount(comp, weights=shapely.area(pieces), minlength=len(pieces))


def union_area(pieces: np.ndarray, comp: np.ndarray) -> np.ndarray:
    """Per piece (n,), the area [m^2] of the union of its component (pieces of oncoming lanes of
    different crossings may overlap), or a value on the same side of ``MIN_OCCLUDED_AREA``: the
    union needs no boolean operation when its largest piece alone is larger, or the summed area
    smaller (a union's area lies between the two)."""
    area = shapely.area(pieces)
    if len(pieces) < 2:
        return area
    total: dict[int, float] = {}
    largest: dict[int, float] = {}
    members: dict[int, int] = {}
    for c, a in zip(comp.tolist(), area.tolist()):  # a handful of pieces: plain Python is quickest
        total[c] = total.get(c, 0.0) + a
        largest[c] = max(largest.get(c, 0.0), a)
        members[c] = members.get(c, 0) + 1
    hi, lo = MIN_OCCLUDED_AREA * (1 + 1e-9), MIN_OCCLUDED_AREA * (1 - 1e-9)
    per = {}
    for c, n in members.items():
        if n == 1 or total[c] < lo:
            per[c] = total[c]
        elif largest[c] > hi:
            per[c] = largest[c]
        else:
            per[c] = float(shapely.area(shapely.union_all(pieces[comp == c])))
    return np.array([per[c] for c in comp.tolist()])


class Lines(list):
    """The occluded centreline stretches of some lanes, [(x (m,), y (m,) of their middle points
    [m], their lengths (m,) [m])], with ``total``, the sum of the lengths [m]."""

    total = 0.0


def may_be_relevant(lines) -> bool:
    """Whether a piece can cover more than ``MIN_MIDLINE_OVERLAP`` [m] of the occluded stretches
    ``lines`` (as :func:`relevant` reads them): only when they are longer than that in total, so
    shorter ones need no lane pieces at all (exact)."""
    if not lines:
        return False
    total = lines.total if isinstance(lines, Lines) else sum(float(ln.sum()) for _, _, ln in lines)
    return total > MIN_MIDLINE_OVERLAP


def relevant(pieces: np.ndarray, comp: np.ndarray, lines) -> np.ndarray:
    """Mask (n,) of the lane pieces whose component covers more than ``MIN_MIDLINE_OVERLAP`` [m]
    of the centrelines' occluded stretches ``lines`` = [(x (m,), y (m,) of their middle points
    [m], their lengths (m,) [m])] (:meth:`recognizer.occlusion.lane_pieces.OccludedPieces._midpoints`). An occluded stretch of a
    lane's centreline is a connected part of that lane's occluded area, so it lies in the piece
    holding its middle."""
    if not len(pieces):
        return np.zeros(0, bool)
    if not lines:
        return np.zeros(len(pieces), bool)
    px, py, ln = (np.concatenate(v) for v in zip(*lines)) if len(lines) > 1 else lines[0]
    inside = shapely.intersects_xy(pieces[:, None], px[None, :], py[None, :])  # (pieces, stretches)
    hit = inside.any(axis=0)
    covered = np.bincount(comp[inside.argmax(axis=0)][hit], weights=ln[hit], minlength=int(comp.max()) + 1)
    return (covered > MIN_MIDLINE_OVERLAP)[comp]


def distance_to(pieces: np.ndarray, points: np.ndarray) -> float | None:
    """Distance [m] from the nearest of ``points`` (k,) (shapely points [m]) to the nearest piece,
    None when none is within ``MAX_OCCLUDED_DIST``."""
    if not len(pieces):
        return None
    d = float(shapely.distance(pieces[:, None], points[None, :]).min())
    return d if d <= MAX_OCCLUDED_DIST else None


__all__ = ["EMPTY", "FRONT_LOOKAHEAD", "Lines", "MAX_OCCLUDED_DIST", "MIN_MIDLINE_OVERLAP", "MIN_OCCLUDED_AREA",
           "PIECE_JOIN", "distance_to", "join", "join_arrays", "may_be_relevant", "pairs", "pieces_by_part", "pieces_outside",
           "relevant", "summed_area", "union_area"]
