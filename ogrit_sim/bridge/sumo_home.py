"""Lazy lookup of the SUMO installation.

SUMO comes from the ``eclipse-sumo`` wheel (``sumo.SUMO_HOME``); otherwise the
``SUMO_HOME`` environment variable is used. Nothing here runs at import time.
"""

from __future__ import annotations

import functools
import os
import shutil
from pathlib import Path
from recognizer.errors import OgritSimError


class SumoNotFoundError(OgritSimError, RuntimeError):
    """Raised when no SUMO installation can be found."""


@functools.lru_cache(maxsize=1)
def sumo_home() -> Path:
    """Return the SUMO home folder (the wheel's first, then ``$SUMO_HOME``)."""
    try:
        import sumo  # the eclipse-sumo wheel

        home = Path(sumo.SUMO_HOME)
        if (home / "bin").is_dir():
            return home
    except ImportError:
        pass
    env = os.environ.get("SUMO_HOME")
    if env and (Path(env) / "bin").is_dir():
        return Path(env)
    raise SumoNotFoundError(
        "SUMO not found: install the 'eclipse-sumo' wheel (pip install eclipse-sumo) "
        "or set SUMO_HOME to a SUMO installation"
    )


def sumo_binary(name: str = "sumo") -> str:
    """Full path of a SUMO executable such as ``sumo``, ``sumo-gui`` or ``netconvert``."""
    try:
        home = sumo_home()
    except SumoNotFoundError:
        found = shutil.which(name)
        if found:
            return found
        raise
    for cand in (home / "bin" / name, home / "bin" / f"{name}.exe"):
        if cand.exists():
            return str(cand)
    found = shutil.which(name)
    if found:
        return found
    raise SumoNotFoundError(f"SUMO executable {name!r} not found in {home / 'bin'} nor on PATH")
