"""Where a result came from: the ``provenance`` object every result file carries.

``{"command": ..., "seed": ..., "version": ..., "commit": ...}``: the command line that made it
(shell-quoted), the seed of its random sources, the package version and the git commit of the
checkout it ran from (``"<sha>-dirty"`` when tracked files were modified, ``None`` outside a git
checkout, e.g. a wheel install), read once a process: ``ogrit-sim`` reads it when a command starts,
so an hours-long run is not labelled with a commit made while it ran. The docs' results and performance pages are rendered from
result files and show their provenance, so a number can always be traced to the run that made it.

Beyond ``../shared/DESIGN.md``'s four keys, ``"machine"`` says what the last digits depend on:
``{"arch": "x86_64", "numpy_simd": "X86_V4"}``, the instruction set numpy dispatches its float64 ``exp`` and
``log`` to (:func:`numpy.lib.introspect.opt_func_info`; None where it cannot say). The same code and seed give
the same result on one machine; on a CPU without AVX-512 (``X86_V3``) those functions differ in the last bits,
and the demo's OGRIT scores in the fourth digit (``docs/limitations.md``).

>>> p = provenance(seed=3, command="ogrit-sim demo --out d")
>>> sorted(p), p["seed"], p["command"]
(['command', 'commit', 'machine', 'seed', 'version'], 3, 'ogrit-sim demo --out d')
"""

from __future__ import annotations

import functools
import subprocess
from pathlib import Path
from typing import Any

import ogrit_sim
from experiments.config import command_line


@functools.lru_cache(maxsize=1)
def git_commit() -> str | None:
    """The commit of the checkout this package runs from, ``-dirty`` appended when tracked files differ;
    None when the package is not in a git checkout (or git is missing)."""
    root = Path(ogrit_sim.__file__).resolve().parent.parent
    if not (root / ".git").exists():
        return None
    try:
        sha = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True,
                             timeout=5, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=5, check=True).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None
    return f"{sha}-dirty" if dirty else sha


@functools.lru_cache(maxsize=1)
def machine() -> dict[str, str | None]:
    """``{"arch": platform.machine(), "numpy_simd": the target numpy dispatches float64 exp and log to}``
    (``numpy_simd``: None when numpy cannot say; the targets joined by a comma when the two differ)."""
    import platform

    simd = None
    try:
        from numpy.lib.introspect import opt_func_info

        info = opt_func_info(func_name="^(exp|log)$", signature="float64")
        targets = {sig["current"] for f in info.values() for sig in f.values()}
        simd = targets.pop() if len(targets) == 1 else ",".join(sorted(targets)) or None
    except (ImportError, AttributeError, KeyError, TypeError, ValueError):  # numpy < 2.0, or another layout
        pass
    return {"arch": platform.machine() or None, "numpy_simd": simd}


def provenance(seed: Any, command: str | None = None) -> dict[str, Any]:
    """The ``provenance`` object of a result file (see the module docstring); ``command`` defaults to
    this process's command line (:func:`experiments.config.command_line`)."""
    return {"command": command if command is not None else command_line(), "seed": seed,
            "version": ogrit_sim.__version__, "commit": git_commit(), "machine": dict(machine())}


__all__ = ["git_commit", "machine", "provenance"]
