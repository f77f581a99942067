"""Atomic writes for the experiments (on :mod:`ogrit_sim.atomic`), plus JSON output.

A reader (or a resumed run) therefore sees either the old file or the complete new
one, never a half-written file.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from ogrit_sim.atomic import atomic_path as _atomic_path
from ogrit_sim.atomic import write_text


def atomic_path(path: str | Path):
    """Temporary path beside ``path``, renamed to it on success (see :mod:`ogrit_sim.atomic`); the
    temporary name keeps ``path``'s extension so that writers that infer the format still work."""
    return _atomic_path(path, suffix=".tmp" + Path(path).suffix)


def _clean(obj: Any) -> Any:
    """JSON-safe copy: numpy scalars to Python, NaN/inf to None, tuples to lists."""
    if isinstance(obj, dict):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if hasattr(obj, "item") and callable(obj.item) and getattr(obj, "ndim", 1) == 0:
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, Path):
        return str(obj)
    return obj


def write_json(path: str | Path, data: Any) -> Path:
    """Write ``data`` as indented JSON atomically (NaN/inf become null)."""
    return write_text(path, json.dumps(_clean(data), indent=2, sort_keys=False) + "\n")
