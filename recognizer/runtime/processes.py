"""Worker processes that do not outlive their parent.

A process pool's workers are the parent's children; when the parent is killed (``kill``, the OOM
killer, a session that ends) they are re-parented and would go on computing for nobody: an hours-long
LSTM network, say, still writing its training checkpoint beside the rerun's. :func:`die_with_parent`
(a pool initializer) makes a worker exit with its parent, even by ``kill -9``: on Linux by
``prctl(PR_SET_PDEATHSIG, SIGKILL)``, on every platform by a daemon thread polling ``os.getppid()``
every :data:`PARENT_POLL` seconds.
"""

from __future__ import annotations

import os
import sys
import threading
import time

PARENT_POLL = 0.25  # [s] between checks of a worker's parent


def die_with_parent(parent_pid: int, *, use_prctl: bool = True) -> None:
    """Make this process exit when process ``parent_pid`` (its parent) dies.

    Pool initializer. Linux: the kernel sends SIGKILL on the parent's death
    (``PR_SET_PDEATHSIG``); everywhere: a daemon thread exits the process when
    ``os.getppid()`` stops being ``parent_pid`` (the orphan was re-parented).
    """
    if use_prctl and sys.platform.startswith("linux"):
        _pdeathsig()
    if os.getppid() != parent_pid:  # the parent died before the watch started
        os._exit(1)
    threading.Thread(target=_watch_parent, args=(parent_pid,), name="die-with-parent", daemon=True).start()


def _pdeathsig() -> None:
    import ctypes
    import signal

    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)  # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError):  # no prctl (exotic libc): the polling thread remains
        pass


def _watch_parent(parent_pid: int) -> None:
    while os.getppid() == parent_pid:
        time.sleep(PARENT_POLL)
    os._exit(1)


__all__ = ["PARENT_POLL", "die_with_parent"]
