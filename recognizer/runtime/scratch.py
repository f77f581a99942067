"""Scratch folders that a killed process does not leave behind.

A :class:`tempfile.TemporaryDirectory` is removed when its block ends, but not when its process is
killed (``kill -9``, the OOM killer, a session that ends): the LSTM's memory-mapped training data, a
2.8 GB folder at paper scale, stayed in ``/tmp`` once per killed run. :func:`scratch_folder` names
its folder after the process (``PREFIX<pid>-...``), and before it makes one it removes the folders of
that prefix whose process no longer runs (:func:`sweep_scratch`).
"""

from __future__ import annotations

import os
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator


def alive(pid: int) -> bool:
    """Process ``pid`` runs (or exists under another user)."""
    if pid <= 0:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def sweep_scratch(prefix: str, root: str | Path | None = None) -> list[Path]:
    """Remove the folders ``root/PREFIX<pid>-*`` (``root``: the system's temporary folder) whose
    process ``pid`` no longer runs; returns the removed folders."""
    removed = []
    for p in sorted(Path(root or tempfile.gettempdir()).glob(f"{prefix}*-*")):
        pid = p.name[len(prefix):].split("-", 1)[0]
        if p.is_dir() and pid.isdigit() and not alive(int(pid)):
            shutil.rmtree(p, ignore_errors=True)
            removed.append(p)
    return removed


@contextmanager
def scratch_folder(prefix: str, root: str | Path | None = None) -> Iterator[Path]:
    """A new folder ``root/PREFIX<pid>-XXXX`` for the block, removed when it ends; the folders of
    killed processes with the same prefix are removed first (:func:`sweep_scratch`)."""
    sweep_scratch(prefix, root)
    with tempfile.TemporaryDirectory(prefix=f"{prefix}{os.getpid()}-", dir=root) as tmp:
        yield Path(tmp)


__all__ = ["alive", "scratch_folder", "sweep_scratch"]
