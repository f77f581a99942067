"""Where parallel work runs: a local spawn process pool (the default) or Ray tasks.

Both executors have one method, :meth:`map_unordered(fn, items)`, yielding
``(index, fn(items[index]))`` in completion order; a task that raises ends the map
with :class:`TaskError` (``.index``, ``.error``: the task's own exception), after the
remaining tasks are stopped. ``fn`` must be picklable by reference (a module-level
function or a :func:`functools.partial` of one) and should write its result to disk
itself: the experiments' cache stores every recording atomically in the worker that
made it, so nothing finished is lost when a task, a worker or the parent dies.

* ``local``: :class:`concurrent.futures.ProcessPoolExecutor` with the ``spawn`` start
  method (libsumo allows one simulation per process; a process runs one task at a
  time). With one worker or one item the tasks run inline, in this process. Workers
  exit when their parent dies, even by ``kill -9``: on Linux by
  ``prctl(PR_SET_PDEATHSIG, SIGKILL)``, on every platform by a daemon thread polling
  ``os.getppid()`` every :data:`~recognizer.runtime.PARENT_POLL` seconds
  (:func:`recognizer.runtime.die_with_parent`). multiprocessing's resource tracker
  holds a pipe that only the parent and the workers write to, so it sees end-of-file
  and exits once they are gone.
* ``ray``: one Ray task per item (``num_cpus=1``, so a worker process runs one
  simulation at a time; ``max_retries`` re-runs a task whose worker died). Without an
  address a new local Ray instance with ``workers`` CPUs is started (and stopped when
  this process ends, even by ``kill -9``); with one (``HEAD:6379``, or ``auto`` for the
  cluster ``ray start`` made on this machine) the running cluster is joined. When Ray is
  already initialised in this process (``ray.init`` by the caller), that is used. Every node must have the
  project installed and see the output folder at the same path (a shared filesystem).
  Ray is an optional extra: ``pip install 'ogrit-sim[ray]'``.

  **A local instance is local**: Ray has no authentication, and left to itself it takes
  this machine's outward interface address as its node address, so its GCS, raylet and
  workers would listen on the network. A local instance is started with
  ``_node_ip_address="127.0.0.1"`` and ``RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0`` in the
  environment (set before Ray is imported, inherited by its processes), so every socket
  it listens on is bound to loopback. Only ``ray_address`` joins another machine; before
  Ray is asked to, a plain TCP connection to ``HOST:PORT`` is tried for at most
  :data:`CONNECT_TIMEOUT` seconds, so an address that nothing listens on is one line
  within seconds (Ray itself retries for minutes).
"""

from __future__ import annotations

import concurrent.futures as cf
import os
import socket
import sys
from typing import Any, Callable, Iterator, Protocol, Sequence

from recognizer.errors import OgritSimError
from recognizer.runtime import die_with_parent

EXECUTORS = ("local", "ray")
RAY_MAX_RETRIES = 2  # re-runs of a Ray task whose worker process died
LOOPBACK = "127.0.0.1"  # the node address of every local Ray instance
RAY_LOCAL_ENV = {"RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER": "0"}  # read by Ray at import: node address = loopback
CONNECT_TIMEOUT = 5.0  # [s] for the TCP check of a --ray-address
RAY_DEFAULT_PORT = 6379  # the GCS port of ``ray start --head``


class ExecutorError(OgritSimError, RuntimeError):
    """An executor cannot be made (unknown kind, Ray missing or unreachable)."""


class TaskError(RuntimeError):
    """Task ``index`` failed with ``error`` (its own exception, or Ray's when the worker died)."""

    def __init__(self, index: int, error: BaseException):
        super().__init__(f"task {index}: {type(error).__name__}: {error}")
        self.index, self.error = index, error


class Executor(Protocol):
    kind: str
    workers: int

    def map_unordered(self, fn: Callable[[Any], Any], items: Sequence[Any]) -> Iterator[tuple[int, Any]]: ...


def make_executor(kind: str = "local", *, workers: int = 1, ray_address: str | None = None) -> Executor:
    """The executor ``kind`` ("local" or "ray") with ``workers`` parallel processes.

    ``ray_address`` joins a running Ray cluster (``ray`` only); ``workers`` is then
    unused: Ray schedules one task per CPU of the whole cluster.
    """
    if kind not in EXECUTORS:
        raise ExecutorError(f"unknown executor {kind!r} (local, ray)")
    if workers < 1:
        raise ExecutorError(f"workers must be at least 1, got {workers}")
    if kind == "local":
        if ray_address:
            raise ExecutorError("--ray-address needs --executor ray")
        return LocalExecutor(workers)
    return RayExecutor(workers, ray_address)


# --------------------------------------------------------------------------- local pool

class LocalExecutor:
    """A spawn process pool of ``workers`` processes that die with their parent."""

    kind = "local"

    def __init__(self, workers: int = 1):
        self.workers = int(workers)

    def map_unordered(self, fn, items):
        items = list(items)
        if self.workers <= 1 or len(items) <= 1:
            yield from _inline(fn, items)
            return
        yield from _pooled(fn, items, min(self.workers, len(items)))


def _inline(fn, items) -> Iterator[tuple[int, Any]]:
    for i, item in enumerate(items):
        try:
            result = fn(item)
        except Exception as e:
            raise TaskError(i, e) from e
        yield i, result


def _pooled(fn, items, workers: int) -> Iterator[tuple[int, Any]]:
    """Run on a spawn pool. On an error, Ctrl-C or an abandoned iteration the workers are
    stopped at once (a plain ``with`` pool waits for queued tasks and can hang on Ctrl-C)."""
    import multiprocessing

    pool = cf.ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                                  initializer=die_with_parent, initargs=(os.getpid(),))
    try:
        futures = {pool.submit(fn, item): i for i, item in enumerate(items)}
        for fut in cf.as_completed(futures):
            i = futures[fut]
            try:
                result = fut.result()
            except Exception as e:  # the task's exception, or BrokenProcessPool when a worker died
                raise TaskError(i, e) from e
            yield i, result
    except BaseException:
        _stop(pool)
        raise
    pool.shutdown(wait=True)


def _stop(pool: cf.ProcessPoolExecutor) -> None:
    procs = list((getattr(pool, "_processes", None) or {}).values())  # private, but the only handle on them
    pool.shutdown(wait=False, cancel_futures=True)
    for proc in procs:
        if proc.is_alive():
            proc.terminate()
    for proc in procs:
        proc.join(timeout=5)


# --------------------------------------------------------------------------- Ray

class RayExecutor:
    """Ray tasks on a local Ray instance (``workers`` CPUs) or on the cluster at ``address``."""

    kind = "ray"

    def __init__(self, workers: int = 1, address: str | None = None, *, max_retries: int = RAY_MAX_RETRIES):
        self.workers, self.address, self.max_retries = int(workers), address, max_retries
        if not address:
            os.environ.update(RAY_LOCAL_ENV)  # before Ray is imported: it reads the setting once
        ray = _import_ray()  # fail now, with the install hint, not at the first task
        if address and not ray.is_initialized():
            check_address(address)  # and now, before anything is written, not after minutes of Ray's retries

    def _connect(self):
        ray = _import_ray()
        if not ray.is_initialized():
            kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
            if self.address:
                kwargs["address"] = self.address
            else:  # "local": always a new instance (None would join a cluster found in /tmp/ray or RAY_ADDRESS)
                kwargs.update(local_ray_options(self.workers))
            try:
                ray.init(**kwargs)
            except (ConnectionError, RuntimeError, ValueError) as e:
                where = f"the Ray cluster at {self.address}" if self.address else "a local Ray instance"
                raise ExecutorError(f"cannot start or join {where}: {e}") from e
            if not self.address:
                _reap_with_this_process()
        return ray

    def map_unordered(self, fn, items):
        items = list(items)
        if not items:
            return
        ray = self._connect()
        task = ray.remote(num_cpus=1, max_retries=self.max_retries)(_call)
        refs = {task.remote(fn, item): i for i, item in enumerate(items)}
        pending = list(refs)
        try:
            while pending:
                done, pending = ray.wait(pending, num_returns=1)
                for ref in done:
                    i = refs[ref]
                    try:
                        result = ray.get(ref)
                    except ray.exceptions.RayTaskError as e:
                        cause = getattr(e, "cause", None)
                        raise TaskError(i, cause if isinstance(cause, Exception) else e) from e
                    except ray.exceptions.RayError as e:  # worker died max_retries + 1 times, node lost, ...
                        raise TaskError(i, e) from e
                    yield i, result
        except BaseException:
            for ref in pending:
                ray.cancel(ref, force=True)
            raise


def local_ray_options(workers: int) -> dict[str, Any]:
    """``ray.init`` keywords of a new local Ray instance with ``workers`` CPUs, bound to loopback
    (also sets :data:`RAY_LOCAL_ENV` in this process's environment, which Ray's processes inherit)."""
    os.environ.update(RAY_LOCAL_ENV)
    return {"address": "local", "num_cpus": int(workers), "_node_ip_address": LOOPBACK}


def split_address(address: str) -> tuple[str, int] | None:
    """``(host, port)`` of a Ray address (``HOST[:PORT]``, ``ray://HOST:PORT``, ``[IPv6]:PORT``;
    port :data:`RAY_DEFAULT_PORT` when absent), None for ``auto`` / ``local`` (found by Ray on this
    machine); ExecutorError for a malformed one."""
    text = address.strip()
    if text in ("auto", "local"):
        return None
    if "://" in text:
        text = text.split("://", 1)[1]
    text = text.rstrip("/")
    if text.startswith("["):  # [IPv6]:PORT
        host, _, rest = text[1:].partition("]")
        port_text = rest[1:] if rest.startswith(":") else ""
    else:
        host, _, port_text = text.rpartition(":") if ":" in text else (text, "", "")
    try:
        port = int(port_text) if port_text else RAY_DEFAULT_PORT
    except ValueError:
        port = -1
    if not host or not 0 < port < 65536:
        raise ExecutorError(f"--ray-address {address!r}: expected HOST:PORT (e.g. head:6379), ray://HOST:PORT or auto")
    return host, port


def check_address(address: str, timeout: float = CONNECT_TIMEOUT) -> None:
    """ExecutorError (one line) unless something accepts a TCP connection at ``address``
    within ``timeout`` seconds (``auto`` / ``local``: not checked, Ray finds them itself)."""
    hp = split_address(address)
    if hp is None:
        return
    try:
        with socket.create_connection(hp, timeout=timeout):
            pass
    except socket.timeout:
        raise ExecutorError(f"--ray-address {address}: no answer within {timeout:g} s "
                            f"(is the Ray head running, and its port open?)") from None
    except OSError as e:
        why = e.strerror or type(e).__name__
        raise ExecutorError(f"--ray-address {address}: cannot connect ({why}): is a Ray head running there "
                            f"(ray start --head)?") from None


# Runs in a small process of its own: blocks on a pipe from the driver; at end-of-file (the
# driver exited or was killed) it kills the local Ray instance's processes still running
# (Ray's dashboard and runtime-env agents outlive a SIGKILLed driver otherwise). A process
# is killed only if its start time is the recorded one (no reused pid is touched).
_REAPER = r"""
import json, sys
sys.path[:0] = json.loads(sys.argv[1])
import psutil
procs = json.loads(sys.argv[2])
sys.stdin.buffer.read()
for pid, created in procs:
    try:
        p = psutil.Process(pid)
        if abs(p.create_time() - created) < 1e-3:
            p.kill()
    except psutil.Error:
        pass
"""
_reapers: list = []  # keeps the pipes open for this process's lifetime


def _reap_with_this_process() -> None:
    """Make the local Ray instance just started by ``ray.init`` die with this process."""
    import json
    import subprocess

    try:
        import psutil  # Ray bundles it
    except ImportError:
        return
    procs = [[c.pid, c.create_time()] for c in psutil.Process().children(recursive=True)]
    _reapers.append(subprocess.Popen([sys.executable, "-c", _REAPER, json.dumps(sys.path), json.dumps(procs)],
                                     stdin=subprocess.PIPE, start_new_session=True))


def _call(fn, item):
    """The Ray task: ``fn(item)`` in a Ray worker process."""
    return fn(item)


def _import_ray():
    try:
        import ray
    except ImportError as e:
        raise ExecutorError("--executor ray needs Ray: pip install 'ogrit-sim[ray]'") from e
    return ray
