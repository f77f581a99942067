"""The project's scripts (``benchmarks/``, ``tools/``, ``docs/hooks/``) imported as modules by path, as the
tests of their functions need them: they are not part of an installed package."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

ROOT = Path(__file__).resolve().parents[2]


def load_script(relative: str, *, register: bool = False) -> ModuleType:
    """The script at ``ROOT / relative`` as a fresh module named after its file. ``register``: put it in
    ``sys.modules`` first (a script whose dataclasses look their module up needs it)."""
    path = ROOT / relative
    spec = importlib.util.spec_from_file_location(path.stem, path)
    mod = importlib.util.module_from_spec(spec)
    if register:
        sys.modules[path.stem] = mod
    spec.loader.exec_module(mod)
    return mod
