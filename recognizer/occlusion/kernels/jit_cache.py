"""numba's ``njit`` for the occlusion kernels, working on a read-only install.

``@njit(cache=True)`` looks for a writable cache folder when a kernel is *decorated* (at import):
next to the source (``__pycache__``), then the user's cache folder (``~/.cache/numba``), and
fails with "cannot cache function ...: no locator available" when neither is writable (a system-wide
or read-only install, a locked-down home). Then, with one :class:`KernelCacheWarning`, the kernels
are cached in this user's private folder under the system temporary folder
(:func:`fallback_cache_folder`: ``ogrit-sim-numba-UID``, created mode 0700, used only when it is a real
folder owned by this user and closed to others, otherwise a fresh private ``mkdtemp`` folder), so
that only the first process compiles; when even that fails they are compiled uncached in every
process. ``NUMBA_CACHE_DIR`` pointing at a writable folder chooses the folder instead (numba's own
setting, tried first).

Without numba (or with ``OGRIT_SIM_NO_JIT=1``) :data:`AVAILABLE` is False and ``njit`` returns the
functions as they are (the array kernels run instead).
"""

from __future__ import annotations

import os
import stat
import tempfile
import warnings
from typing import Any, Callable

try:  # pragma: no cover - exercised by the environment, not by a test
    if os.environ.get("OGRIT_SIM_NO_JIT", "") not in ("", "0"):
        raise ImportError("OGRIT_SIM_NO_JIT is set")
    from numba import njit as _numba_njit
    AVAILABLE = True
except ImportError:  # pragma: no cover
    AVAILABLE = False
    _numba_njit = None


class KernelCacheWarning(UserWarning):
    """numba cannot cache the compiled kernels where it looks (a read-only install): they are cached
    in a private temporary folder, or compiled in every process."""


_decided: list[str | None] = []  # [] undecided; [folder] the fallback cache folder; [None] uncached


def fallback_cache_folder() -> str | None:
    """This user's private kernel cache folder under the system temporary folder, or None when no
    temporary folder is writable. A folder of the fixed name that is a symlink, not ours or open to
    others is never used (a fresh ``mkdtemp`` folder then): numba's cache index is a pickle."""
    getuid = getattr(os, "getuid", None)
    try:
        folder = None
        if getuid is not None:
            fixed = os.path.join(tempfile.gettempdir(), f"ogrit-sim-numba-{getuid()}")
            try:
                os.mkdir(fixed, 0o700)
            except FileExistsError:
                pass
            st = os.lstat(fixed)
            if stat.S_ISDIR(st.st_mode) and st.st_uid == getuid() and not st.st_mode & 0o077:
                folder = fixed
        if folder is None:
            folder = tempfile.mkdtemp(prefix="ogrit-sim-numba-")
        tempfile.TemporaryFile(dir=folder).close()  # writable?
        return folder
    except OSError:
        return None


def _decide() -> str | None:
    """The fallback folder (or None: uncached), chosen once per process with one warning."""
    if not _decided:
        folder = fallback_cache_folder()
        _decided.append(folder)
        where = (f"caching them in {folder}" if folder is not None
                 else "compiling them in every process (~30 s each), uncached")
        warnings.warn(f"numba cannot cache the occlusion kernels beside the package or in the user's cache folder "
                      f"(neither is writable): {where}; set NUMBA_CACHE_DIR to a writable folder to choose",
                      KernelCacheWarning, stacklevel=4)
    return _decided[0]


def _compile(func: Callable, options: dict[str, Any]):
    if not options.get("cache"):
        return _numba_njit(**options)(func)
    try:
        return _numba_njit(**options)(func)
    except RuntimeError as e:
        if "no locator available" not in str(e):
            raise
    folder = _decide()
    if folder is not None:
        from numba.core import config

        previous = config.CACHE_DIR
        config.CACHE_DIR = folder  # numba's user-provided locator, only while this kernel is decorated
        try:
            return _numba_njit(**options)(func)
        except RuntimeError as e:
            if "no locator available" not in str(e):
                raise
        finally:
            config.CACHE_DIR = previous
    return _numba_njit(**{**options, "cache": False})(func)


def njit(*args, **options):
    """``numba.njit`` (``@njit`` or ``@njit(cache=True, ...)``) with the read-only fallback above;
    the plain function without numba."""
    if args and callable(args[0]):
        return args[0] if not AVAILABLE else _compile(args[0], options)
    if not AVAILABLE:
        return lambda f: f
    return lambda f: _compile(f, options)


__all__ = ["AVAILABLE", "KernelCacheWarning", "fallback_cache_folder", "njit"]
