"""Atomic file writes: write to a temporary file beside the target, then ``os.replace``.

A reader (or a resumed run) therefore sees either the old file or the complete new
one, never a half-written file; on any error the temporary file is removed and the
target is left as it was. The temporary file is hidden (``.NAME.XXXX.tmp``) so that
globs such as ``*.net.xml`` do not see it. Low level on purpose (standard library
only): the bottom layer, used by :mod:`recognizer`, :mod:`ogrit_sim` and :mod:`experiments`.
The temporary name keeps the target's extension, so writers that infer the format from it
(matplotlib, pyarrow) still work. :func:`write_json` writes JSON with NaN/inf as ``null``.

>>> import tempfile, pathlib
>>> out = pathlib.Path(tempfile.mkdtemp()) / "sub" / "a.txt"
>>> write_text(out, "hello").read_text()
'hello'
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import tempfile
from pathlib import Path
from typing import Any, Iterator


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike, *, suffix: str | None = None) -> Iterator[Path]:
    """Yield a temporary path beside ``path`` (its folder is created); when the block
    ends without an error the temporary file is renamed to ``path``, otherwise removed.

    ``suffix`` ends the temporary file's name (default ``.tmp`` + the target's extension,
    for tools that look at the extension).
    """
    path = Path(path)
    if suffix is None:
        suffix = ".tmp" + path.suffix
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=suffix, dir=path.parent)
    os.close(fd)
    try:
        yield Path(tmp)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the file the usual mode
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_text(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` (UTF-8) atomically to ``path``; returns ``path`` as a Path."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return Path(path)


def json_safe(obj: Any) -> Any:
    """JSON-safe copy: numpy scalars to Python, NaN/inf to None, tuples to lists, paths to str."""
    if isinstance(obj, dict):
        return {str(k): json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [json_safe(v) for v in obj]
    if hasattr(obj, "item") and callable(obj.item) and getattr(obj, "ndim", 1) == 0:
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, Path):
        return str(obj)
    return obj


def write_json(path: str | os.PathLike, data: Any) -> Path:
    """Write ``data`` as indented JSON atomically (NaN/inf become null)."""
    return write_text(path, json.dumps(json_safe(data), indent=2, sort_keys=False) + "\n")
