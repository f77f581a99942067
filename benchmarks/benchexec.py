"""The scale-out benchmarks' executors: a local Ray instance per worker count, its start-up timed apart."""

from __future__ import annotations

import contextlib
import time
from typing import Iterator


@contextlib.contextmanager
def executor_session(kind: str, workers: int) -> Iterator[None]:
    """For ``kind == "ray"``: a new local Ray instance with ``workers`` CPUs, loopback only, for the block
    (its start-up printed, not counted in the block's time); nothing for the local pool."""
    if kind != "ray":
        yield
        return
    from experiments.executors import local_ray_options

    opts = local_ray_options(workers)  # loopback only; sets the environment before Ray is imported
    import ray

    t0 = time.perf_counter()
    ray.init(**opts, include_dashboard=False, log_to_driver=False)
    print(f"{'':<8} (local Ray instance with {workers} CPU(s) started in {time.perf_counter() - t0:.1f} s)")
    try:
        yield
    finally:
        ray.shutdown()
