"""A Ray cluster of three nodes on loopback (``ray.cluster_utils.Cluster``): a sweep of stress
extraction jobs and a small closed-loop sweep, each spread over two worker nodes, give the local
pool's bytes, and killing one node mid-run loses nothing (its tasks are retried on the other)."""

from __future__ import annotations

import functools
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import pytest

pytestmark = [pytest.mark.sumo, pytest.mark.slow]


@dataclass(frozen=True)
class Counted:
    """A stress job that leaves a mark ``RECORDING.N`` each time it starts (N: how many times before)."""

    inner: object
    marks: str

    scenario = property(lambda self: self.inner.scenario)
    recording = property(lambda self: self.inner.recording)

    def inputs(self):
        return self.inner.inputs()


def run_counted(job: Counted):
    from experiments.stress.runner import run_stress_job

    marks = Path(job.marks)
    (marks / f"{job.recording}.{len(list(marks.glob(job.recording + '.*')))}").touch()
    return run_stress_job(job.inner)


def _jobs(marks: Path) -> list[Counted]:
    from experiments.data import ExtractionConfig, Traffic
    from experiments.stress.runner import stress_jobs
    from recognizer.scenario import load_scenario

    sc = load_scenario("bendplatz")
    by_level = stress_jobs(sc, Traffic(duration=15.0, warmup=5.0, seed=4), ExtractionConfig(max_egos_per_step=1, seed=4),
                           ("range", "dropout"), 2, seed=4, limit=1)
    flat = list({j.recording: j for lst in by_level.values() for j in lst}.values())
    assert len(flat) == 3  # none, range heavy, dropout heavy
    return [Counted(j, str(marks)) for j in flat]


def _listening(psutil) -> list[tuple[str, str]]:
    out = []
    for p in [psutil.Process(), *psutil.Process().children(recursive=True)]:
        try:
            out += [(p.name(), c.laddr.ip) for c in p.net_connections(kind="inet") if c.status == psutil.CONN_LISTEN]
        except psutil.Error:
            pass
    return out


def kill_a_busy_node(cluster, nodes, marks: Path, killed: list) -> threading.Thread:
    """A thread that removes (ungracefully) the node of ``nodes`` running an episode once another episode
    has finished: the lost node's task must be retried on the other."""
    from closed_loop_runs import running

    def watch():
        while not killed:
            finished, busy = running(marks)
            node = next((n for n in nodes if finished and n.node_id in busy), None)
            if node is not None:
                killed.append(node)
                cluster.remove_node(node, allow_graceful=False)
            time.sleep(0.02)

    thread = threading.Thread(target=watch, name="kill-a-busy-node", daemon=True)
    thread.start()
    return thread


def test_a_three_node_loopback_cluster_gives_the_local_bytes_and_survives_a_lost_node(tmp_path, monkeypatch):
    ray = pytest.importorskip("ray")
    psutil = pytest.importorskip("psutil")
    from ray.cluster_utils import Cluster

    import closed_loop_runs
    import experiments.closed_loop.jobs as episode_jobs
    from closed_loop_runs import TINY_SWEEP, episode_files, run_marked, without_command
    from experiments.closed_loop import run_closed_loop
    from experiments.data import RecordingCache, run_jobs
    from experiments.executors import make_executor

    assert not ray.is_initialized()
    for d in ("marks_local", "marks_ray", "marks_cl"):
        (tmp_path / d).mkdir()
    local = RecordingCache(tmp_path / "local")
    run_jobs(_jobs(tmp_path / "marks_local"), local, run_counted, progress=False)
    run_closed_loop(tmp_path / "cl_local", **TINY_SWEEP)

    cluster = Cluster(initialize_head=True, enable_token_auth=False,
                      head_node_args={"num_cpus": 0, "node_ip_address": "127.0.0.1"})  # tasks on the workers
    try:
        workers = [cluster.add_node(num_cpus=1, node_ip_address="127.0.0.1") for _ in range(2)]
        cluster.wait_for_nodes()
        ray.init(address=cluster.address, include_dashboard=False, log_to_driver=False)  # as --ray-address does
        ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])  # the workers cannot import this file
        assert len([n for n in ray.nodes() if n["Alive"]]) == 3
        assert all(n["NodeManagerAddress"] == "127.0.0.1" for n in ray.nodes())
        killed = []

        def kill_one(_index):  # the first finished job: both workers busy now, one loses its task
            if not killed:
                killed.append(workers[0])
                assert all(ip.startswith(("127.", "::ffff:127.")) for _, ip in _listening(psutil))
                cluster.remove_node(workers[0], allow_graceful=False)

        dist = RecordingCache(tmp_path / "ray")
        ex = make_executor("ray", ray_address=cluster.address)  # the TCP check passes: the head listens
        run_jobs(_jobs(tmp_path / "marks_ray"), dist, run_counted, progress=False, executor=ex, on_done=kill_one)

        # the closed loop: two worker nodes again, one lost while it runs an episode
        workers.append(cluster.add_node(num_cpus=1, node_ip_address="127.0.0.1"))
        cluster.wait_for_nodes()
        ray.cloudpickle.register_pickle_by_value(closed_loop_runs)
        monkeypatch.setattr(episode_jobs, "run_episode_job", functools.partial(run_marked, str(tmp_path / "marks_cl"),
                                                                               None, hold=2.0))
        lost: list = []
        watch = kill_a_busy_node(cluster, workers[1:], tmp_path / "marks_cl", lost)
        run_closed_loop(tmp_path / "cl_ray", executor="ray", ray_address=cluster.address, **TINY_SWEEP)
        lost.append(None)  # stops the watch
        watch.join(timeout=10)
    finally:
        ray.shutdown()
        cluster.shutdown()
    assert killed
    starts = sorted(p.name for p in (tmp_path / "marks_ray").iterdir())
    assert len(starts) >= 3 and {s.rsplit(".", 1)[0] for s in starts} == {
        s.rsplit(".", 1)[0] for s in (p.name for p in (tmp_path / "marks_local").iterdir())}
    files = sorted(p.relative_to(local.root) for p in local.root.rglob("*.parquet"))
    assert len(files) == 3
    for rel in files:
        assert (local.root / rel).read_bytes() == (dist.root / rel).read_bytes(), rel
    print(f"task starts on the cluster: {starts}")  # a ".1" is a retried task of the lost node

    assert lost[0] in workers[1:]
    cl_starts = closed_loop_runs.starts(tmp_path / "marks_cl")
    assert len(cl_starts) > 4 and {s.rsplit(".", 1)[0] for s in cl_starts} == {  # the busy episode retried
        "blind-5", "blind-6", "oracle-5", "oracle-6"}
    assert without_command(tmp_path / "cl_local" / "closed_loop.json") == without_command(
        tmp_path / "cl_ray" / "closed_loop.json")
    a, b = episode_files(tmp_path / "cl_local"), episode_files(tmp_path / "cl_ray")
    assert len(a) == 4 and a == b
    print(f"episode starts on the cluster: {cl_starts}")
