"""Operations on occluded lane pieces (:mod:`recognizer.occlusion.piece_ops`) on known geometry."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from recognizer.occlusion.piece_ops import MAX_OCCLUDED_DIST, distance_to, union_area


def _arr(*geoms):
    out = np.empty(len(geoms), dtype=object)
    out[:] = geoms
    return out


def test_union_area_decides_by_bounds_or_by_the_union():
    pieces = _arr(
        shapely.box(0, 0, 4, 2.5), shapely.box(2, 0, 6, 2.5),        # 10 + 10 m^2 overlapping by 5: union 15
        shapely.box(20, 0, 23, 3), shapely.box(20.5, 0, 23.5, 3),    # 9 + 9 overlapping by 7.5: union 10.5
        shapely.box(40, 0, 45, 3), shapely.box(45, 0, 46, 1),        # 15 alone is larger than 12
        shapely.box(60, 0, 62, 2), shapely.box(62, 0, 64, 2),        # 4 + 4 < 12 summed
        shapely.box(80, 0, 81, 1))                                   # alone: its own area
    comp = np.array([0, 0, 2, 2, 4, 4, 6, 6, 8])
    got = union_area(pieces, comp)
    np.testing.assert_allclose(got, [15, 15, 10.5, 10.5, 15, 15, 8, 8, 1], atol=1e-9)
    assert (got > 12).tolist() == [True, True, False, False, True, True, False, False, False]
    np.testing.assert_allclose(union_area(pieces[:1], comp[:1]), [10.0])


def test_distance_to_the_nearest_piece_within_range():
    pieces = _arr(shapely.box(10, -1, 12, 1), shapely.box(0, 40, 2, 42))
    pts = shapely.points
    assert distance_to(pieces, pts([[0.0, 0.0], [5.0, 0.0]])) == pytest.approx(5.0)
    assert MAX_OCCLUDED_DIST == 30.0 and distance_to(pieces, pts([[1.0, 75.0]])) is None  # 33 m away
    assert distance_to(pieces, pts([[1.0, 70.0]])) == pytest.approx(28.0)
    assert distance_to(pieces[:1], pts([[100.0, 100.0]])) is None  # its box is out of range
    assert distance_to(pieces[:0], pts([[0.0, 0.0]])) is None
