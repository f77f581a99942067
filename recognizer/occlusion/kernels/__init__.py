"""The occlusion kernels: numpy reference geometry and the compiled (numba) passes tested against it.

* :mod:`~recognizer.occlusion.kernels.shadows`: the shadows' geometry in numpy (:class:`Shadows`,
  angular intervals, box tests): the reference.
* :mod:`~recognizer.occlusion.kernels.reference`: the whole occlusion pass in numpy arrays.
* :mod:`~recognizer.occlusion.kernels.occlusion_jit`, :mod:`~recognizer.occlusion.kernels.shadows_jit`:
  the compiled pass (hidden flags, occluded stretches, piece helpers).
* :mod:`~recognizer.occlusion.kernels.region_jit`: the shadows' envelope and the visible ring.
* :mod:`~recognizer.occlusion.kernels.clip_jit`: the compiled polygon clipper.
* :mod:`~recognizer.occlusion.kernels.jit_cache`: numba's ``njit`` with a fallback cache folder for
  read-only installs (:class:`KernelCacheWarning`).

Each compiled module has ``AVAILABLE`` (numba importable); without numba the reference runs.
"""

from __future__ import annotations

from recognizer.occlusion.kernels.shadows import (ARC_N, TWO_PI, arcs, arcs_overlap, boxes_occluded, Shadows,
    wrap_angle)
from recognizer.occlusion.kernels.jit_cache import KernelCacheWarning
from recognizer.occlusion.kernels import clip_jit, jit_cache, occlusion_jit, reference, region_jit, shadows_jit  # noqa: E402  (submodules)

__all__ = ["ARC_N", "TWO_PI", "arcs", "arcs_overlap", "boxes_occluded", "KernelCacheWarning", "Shadows", "wrap_angle",
           "clip_jit", "jit_cache", "occlusion_jit", "reference", "region_jit", "shadows_jit"]
