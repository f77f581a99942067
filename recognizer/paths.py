"""Where the shipped networks and scenario files live, and this user's cache folder.

From a source checkout or an editable install they are the top-level ``networks/``
and ``scenarios/`` folders of the repository; a built wheel carries copies under
``recognizer/_data/``. The environment variables ``OGRIT_SIM_NETWORKS`` and
``OGRIT_SIM_SCENARIOS`` override both. :func:`user_cache_dir` is the per-user folder for
caches that outlive a run (``OGRIT_SIM_CACHE``, else ``$XDG_CACHE_HOME/ogrit-sim``, else
``~/.cache/ogrit-sim``), never a fixed folder of the shared temporary directory.
"""

from __future__ import annotations

import os
from pathlib import Path

_PKG = Path(__file__).resolve().parent


def _resolve(kind: str) -> Path:
    env = os.environ.get(f"OGRIT_SIM_{kind.upper()}")
    if env:
        return Path(env)
    wheel = _PKG / "_data" / kind
    if wheel.is_dir():
        return wheel
    checkout = _PKG.parent / kind
    if checkout.is_dir():
        return checkout
    raise FileNotFoundError(
        f"cannot find the {kind}/ folder: looked in {wheel} and {checkout}; "
        f"set OGRIT_SIM_{kind.upper()} to point at it"
    )


def networks_dir() -> Path:
    """Folder holding ``NAME.net.xml`` and the network sources ``src/NAME/``."""
    return _resolve("networks")


def scenarios_dir() -> Path:
    """Folder holding the scenario files ``NAME.toml``."""
    return _resolve("scenarios")


def shared_reference_dir() -> Path | None:
    """``../shared/reference`` beside the repository, or None when absent (used by tests/benchmarks only)."""
    env = os.environ.get("OGRIT_SIM_SHARED")
    candidates = [Path(env)] if env else []
    candidates += [_PKG.parent.parent / "shared" / "reference", Path.cwd().parent / "shared" / "reference"]
    for c in candidates:
        if (c / "ogrit_maps").is_dir():
            return c
    return None


def user_cache_dir(*parts: str) -> Path:
    """This user's cache folder ``OGRIT_SIM_CACHE`` / ``$XDG_CACHE_HOME/ogrit-sim`` / ``~/.cache/ogrit-sim``
    (``%LOCALAPPDATA%`` on Windows), joined with ``parts`` and created, readable by this user only (0700)."""
    env = os.environ.get("OGRIT_SIM_CACHE")
    if env:
        base = Path(env)
    else:
        root = os.environ.get("XDG_CACHE_HOME") or (os.environ.get("LOCALAPPDATA") if os.name == "nt" else None)
        base = (Path(root) if root and Path(root).is_absolute() else Path.home() / ".cache") / "ogrit-sim"
    path = base.joinpath(*parts)
    path.mkdir(mode=0o700, parents=True, exist_ok=True)
    return path
