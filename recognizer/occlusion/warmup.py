"""Loading (or compiling, the first time on a machine) the compiled occlusion kernels on a tiny scene.

The kernels (:mod:`recognizer.occlusion.kernels`) are cached by numba per machine; the first
process to need them compiles them (~30-45 s on 2 cores), every later one loads them from the cache
(~1 s). :func:`warm_kernels` does it once, so that no query pays for it, and says so when it compiles
(:func:`kernels_cached` tells a compile from a cache load before it starts).
"""

from __future__ import annotations

import sys
import time
from typing import Callable

import numpy as np
import shapely

from recognizer.frame import Frame
from recognizer.occlusion.detector import OcclusionDetector
from recognizer.occlusion.kernels import occlusion_jit
from recognizer.occlusion.piece_ops import pieces_outside


COMPILE_MESSAGE = "compiling occlusion kernels, once per machine, ~30 s ..."


def _stderr(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def _dispatchers() -> list:
    """The compiled kernels (numba dispatchers) of :mod:`recognizer.occlusion.kernels`."""
    from recognizer.occlusion.kernels import clip_jit, region_jit, shadows_jit

    mods = (occlusion_jit, clip_jit, region_jit, shadows_jit)
    return [v for m in mods for v in vars(m).values()
            if getattr(v, "py_func", None) is not None and getattr(v, "__module__", None) == m.__name__]


def kernels_cached() -> bool | None:
    """Whether numba's cache holds every compiled kernel for the current sources (True: a load, ~1 s;
    False: a compile, ~30 s); None without numba (the numpy reference runs, nothing compiles) or when
    numba's cache cannot be inspected."""
    if not occlusion_jit.AVAILABLE:
        return None
    try:
        return all(bool(d._cache._cache_file._load_index()) for d in _dispatchers())  # numba's cache index
    except Exception:  # numba's internals moved: we cannot tell
        return None


def warm_kernels(announce: Callable[[str], object] | None = _stderr) -> None:
    """Load (or compile, the first time on a machine) the compiled occlusion kernels on a tiny
    scene, so that no query pays for it (:mod:`recognizer.occlusion.kernels.occlusion_jit`).

    A compile is announced before it starts (:data:`COMPILE_MESSAGE`) and its time after, through
    ``announce`` (default: a line on stderr; None: silent); a cache load says nothing."""
    compiling = announce is not None and kernels_cached() is False
    if compiling:
        announce(COMPILE_MESSAGE)
    t0 = time.perf_counter()
    _warm()
    if compiling:
        announce(f"compiled the occlusion kernels in {time.perf_counter() - t0:.0f} s (cached for later runs)")


def _warm() -> None:
    det = OcclusionDetector([[(10.0, -2.0), (14.0, -2.0), (14.0, 2.0), (10.0, 2.0)]])
    box = np.array([[[20.0, -1.0], [24.0, -1.0], [24.0, 1.0], [20.0, 1.0]]])
    res = det.occluded((0.0, 0.0), box)
    frame = Frame(0.0, np.array(["a", "b"], dtype=object), np.array([0.0, 22.0]), np.zeros(2), np.zeros(2),
                  np.zeros(2), np.zeros(2), np.full(2, 4.0), np.full(2, 2.0), np.array(["car", "car"], dtype=object),
                  np.array(["", ""], dtype=object))
    det.for_frame(frame, "a")  # (a frame's corners are read only: another signature of the compiled pass)
    res.occluded_stretches_many([np.array([[0.0, 5.0], [30.0, 5.0]])])
    _ = res.region
    if occlusion_jit.AVAILABLE:  # the kernels of the occluded lane pieces, with the argument types they get
        line = np.array([0.0, 10.0])
        occlusion_jit.midpoints(np.array([[1.0, 2.0]]), 0.0, 5.0, True, line, line.copy(), line.copy())
        ii, jj = occlusion_jit.close_boxes(np.array([[0.0, 0.0, 1.0, 1.0], [1.2, 0.0, 2.0, 1.0]]), 0.5)
        occlusion_jit.join_labels(2, ii[np.array([True])], jj[np.array([True])])
        lane = np.empty(1, dtype=object)  # a lane across the box's shadow: the compiled clipper
        lane[0] = shapely.Polygon([(15.0, -3.3), (40.0, -3.1), (40.0, 3.2), (15.0, 3.1)])
        ring = np.ascontiguousarray(shapely.get_coordinates(lane[0].exterior)[:-1])
        if res.visible_ring is not None:
            pieces_outside(lane, [ring], res.visible_ring)


__all__ = ["COMPILE_MESSAGE", "kernels_cached", "warm_kernels"]
