"""Executors: the local spawn pool and Ray give the same results; workers die with their parent."""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from experiments.executors import ExecutorError, TaskError, local_ray_options, make_executor

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]


def test_unknown_executor_and_address_without_ray_are_clear_errors():
    with pytest.raises(ExecutorError, match="unknown executor 'dask'"):
        make_executor("dask", workers=2)
    with pytest.raises(ExecutorError, match="--ray-address needs --executor ray"):
        make_executor("local", workers=2, ray_address="head:6379")


@pytest.mark.parametrize("workers", [1, 2])
def test_local_pool_maps_every_item_and_names_the_failing_one(workers):
    ex = make_executor("local", workers=workers)
    got = dict(ex.map_unordered(math.sqrt, [0.0, 4.0, 9.0, 2.25]))
    assert got == {0: 0.0, 1: 2.0, 2: 3.0, 3: 1.5}
    with pytest.raises(TaskError) as err:
        list(ex.map_unordered(math.sqrt, [1.0, -1.0]))
    assert err.value.index == 1 and isinstance(err.value.error, ValueError)


# --------------------------------------------------------------------------- parent death

def _alive(pid: int) -> bool:
    """True while ``pid`` runs (a zombie waiting for its new parent to reap it counts as gone)."""
    try:
        import psutil

        return psutil.Process(pid).status() != psutil.STATUS_ZOMBIE
    except ImportError:
        try:
            return Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0] != "Z"
        except OSError:
            return False
    except Exception:  # psutil.NoSuchProcess
        return False


def _descendants(pid: int) -> set[int]:
    try:
        import psutil
    except ImportError:
        if not Path("/proc").is_dir():
            pytest.skip("neither psutil nor /proc to find the worker processes")
        kids = {int(p.name) for p in Path("/proc").iterdir() if p.name.isdigit() and _ppid(int(p.name)) == pid}
        return kids.union(*(_descendants(k) for k in kids)) if kids else set()
    try:
        return {c.pid for c in psutil.Process(pid).children(recursive=True)}
    except psutil.NoSuchProcess:
        return set()


def _ppid(pid: int) -> int:
    try:
        return int(Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[1])
    except (OSError, ValueError, IndexError):
        return -1


def _wait_gone(pids, timeout: float) -> set[int]:
    end = time.monotonic() + timeout
    left = {p for p in pids if _alive(p)}
    while left and time.monotonic() < end:
        time.sleep(0.1)
        left = {p for p in left if _alive(p)}
    return left


def _kill(pids) -> None:
    for p in pids:
        try:
            os.kill(p, signal.SIGKILL)
        except OSError:
            pass


def test_a_worker_whose_parent_dies_exits_by_polling_alone(tmp_path):
    """The portable path (macOS has no PR_SET_PDEATHSIG): the getppid() thread."""
    grandchild = ("import os, time; from experiments.executors import die_with_parent; "
                  "die_with_parent(os.getppid(), use_prctl=False); print(os.getpid(), flush=True); time.sleep(60)")
    child = (f"import subprocess, sys, time; p = subprocess.Popen([sys.executable, '-c', {grandchild!r}], "
             "stdout=sys.stdout); time.sleep(60)")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    parent = subprocess.Popen([sys.executable, "-c", child], stdout=subprocess.PIPE, env=env, text=True)
    gc_pid = int(parent.stdout.readline())
    try:
        assert _alive(gc_pid)
        parent.send_signal(signal.SIGKILL)
        parent.wait()
        assert _wait_gone([gc_pid], 3.0) == set()
    finally:
        _kill([gc_pid])


KILL_IDS = tuple(f"k{i}" for i in range(6))


def kill_jobs(out: Path):
    """Six 30 s heckstrasse recordings (also built by the killed subprocess)."""
    from experiments.data.dataset import ExtractionJob, Traffic
    from experiments.data.extract import ExtractionConfig

    traffic = Traffic("simulated", None, duration=30.0, warmup=10.0, seed=5)
    cfg = ExtractionConfig(max_egos_per_step=2, seed=5)
    return {("heckstrasse", "train"): [ExtractionJob("heckstrasse", r, traffic.simulated("heckstrasse", r), cfg)
                                       for r in KILL_IDS]}


def run_killable(out: str, executor: str) -> None:
    from experiments.data.dataset import build

    build(kill_jobs(Path(out)), Path(out), progress=False, executor=make_executor(executor, workers=2))


def _entries(cache: Path) -> set[str]:
    """The recordings with a manifest in ``cache`` (not the hidden temporary files an atomic write
    leaves when it is killed: ``.NAME.XXXX.tmp.json``)."""
    return {p.stem for p in cache.glob("*.json") if not p.name.startswith(".")}


def _kill_after_the_first_recording(out: Path, executor: str, timeout: float) -> set[str]:
    """Run :func:`run_killable` in a subprocess, SIGKILL it once a recording is cached, assert
    that every process it started is gone within ``timeout`` [s]; the recordings finished."""
    code = (f"import sys; sys.path.insert(0, {str(HERE)!r}); import test_executors as t; "
            f"t.run_killable({str(out)!r}, {executor!r})")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    proc = subprocess.Popen([sys.executable, "-c", code], env=env, stderr=subprocess.PIPE)
    cache = out / "cache" / "heckstrasse"
    seen: set[int] = set()
    try:
        end = time.monotonic() + 120
        while not _entries(cache):
            assert proc.poll() is None, proc.stderr.read().decode()[-2000:]
            assert time.monotonic() < end, "no recording cached within 120 s"
            seen |= _descendants(proc.pid)
            time.sleep(0.05)
        seen |= _descendants(proc.pid)
        assert len(seen) >= 3  # local: two workers and multiprocessing's resource tracker
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        survivors = _wait_gone(seen, timeout)
        assert survivors == set(), f"processes {sorted(survivors)} outlived their parent"
    finally:
        proc.kill()
        _kill(seen)
    done = _entries(cache)
    assert done <= set(KILL_IDS) and done
    assert all((cache / f"{d}.parquet").exists() for d in done)  # a manifest is written after its samples
    # a worker killed while writing leaves only a hidden temporary file (never the entry's name), and a
    # samples file whose manifest was not written yet is no entry: both are redone by the next run
    assert all(p.name.startswith(".") or p.suffix in (".parquet", ".json") for p in cache.iterdir())
    return done


@pytest.mark.sumo
def test_kill_9_of_the_parent_leaves_no_worker_and_a_rerun_redoes_only_the_rest(tmp_path, monkeypatch):
    import experiments.data.dataset as dataset

    done = _kill_after_the_first_recording(tmp_path, "local", 5.0)
    assert done < set(KILL_IDS)
    calls: list[str] = []
    real = dataset.run_extraction
    monkeypatch.setattr(dataset, "run_extraction", lambda job: calls.append(job.recording) or real(job))
    out = dataset.build(kill_jobs(tmp_path), tmp_path, n_jobs=1, progress=False)
    assert sorted(calls) == sorted(set(KILL_IDS) - done)
    assert not list((tmp_path / "cache" / "heckstrasse").glob(".*"))  # the rerun swept what the kill left
    assert set(out[("heckstrasse", "train")]["recording"]) == set(KILL_IDS)


@pytest.mark.sumo
def test_kill_9_of_a_ray_driver_stops_its_local_ray_instance(tmp_path):
    pytest.importorskip("ray")
    _kill_after_the_first_recording(tmp_path, "ray", 15.0)


# --------------------------------------------------------------------------- Ray

@pytest.fixture(scope="module")
def local_ray():
    ray = pytest.importorskip("ray")
    if not ray.is_initialized():
        ray.init(**local_ray_options(2), include_dashboard=False, log_to_driver=False)
    ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])  # Ray workers cannot import this file
    yield ray
    ray.shutdown()


def test_ray_maps_every_item_and_names_the_failing_one(local_ray):
    ex = make_executor("ray", workers=2)
    assert dict(ex.map_unordered(math.sqrt, [0.0, 4.0, 9.0])) == {0: 0.0, 1: 2.0, 2: 3.0}
    with pytest.raises(TaskError) as err:
        list(ex.map_unordered(math.sqrt, [1.0, -1.0, 4.0]))
    assert err.value.index == 1 and isinstance(err.value.error, ValueError)


def timed_nap(seconds: float) -> tuple[int, float, float]:
    t0 = time.time()
    time.sleep(seconds)
    return os.getpid(), t0, time.time()


def test_ray_runs_one_task_at_a_time_per_worker_process_and_per_cpu(local_ray):
    spans = [r for _, r in make_executor("ray", workers=2).map_unordered(timed_nap, [0.3] * 6)]
    by_pid: dict[int, list[tuple[float, float]]] = {}
    for pid, t0, t1 in spans:
        by_pid.setdefault(pid, []).append((t0, t1))
    for runs in by_pid.values():  # one simulation per process: a worker's tasks never overlap
        runs.sort()
        assert all(a[1] <= b[0] for a, b in zip(runs, runs[1:]))
    edges = sorted([(t0, 1) for _, t0, _ in spans] + [(t1, -1) for _, _, t1 in spans], key=lambda e: (e[0], e[1]))
    assert max(np.cumsum([d for _, d in edges])) <= 2  # num_cpus=1 per task on 2 CPUs


@dataclass(frozen=True)
class MarkerJob:
    scenario: str
    recording: str
    marks: str

    def inputs(self):
        return {"recording": self.recording}


def crash_once(job: MarkerJob):
    """compute(job): the worker process dies (as if killed) on the first attempt of recording "1"."""
    from recognizer.samples import COLUMNS, Samples

    mark = Path(job.marks) / f"{job.recording}.{len(list(Path(job.marks).glob(job.recording + '.*')))}"
    mark.touch()
    if job.recording == "1" and mark.suffix == ".0":
        os._exit(9)
    n = int(job.recording) + 1
    cols = {c: np.zeros(n) for c, k in COLUMNS.items() if k == "float64"}
    cols.update(sample_id=np.arange(n), label=np.ones(n, bool), goal_index=np.zeros(n, int),
                scenario=["heckstrasse"] * n, recording=[job.recording] * n, ego_id=["e"] * n,
                target_id=["t"] * n, goal_type=["straight-on"] * n)
    return Samples(cols)


def test_ray_retries_a_task_whose_worker_died_and_keeps_finished_work(local_ray, tmp_path):
    from experiments.data.cache import RecordingCache, run_jobs

    marks = tmp_path / "marks"
    marks.mkdir()
    jobs = [MarkerJob("heckstrasse", str(i), str(marks)) for i in range(3)]
    out = run_jobs(jobs, RecordingCache(tmp_path / "cache"), crash_once, progress=False,
                   executor=make_executor("ray", workers=2))
    assert [len(s) for s in out] == [1, 2, 3]
    assert sorted(p.name for p in marks.iterdir()) == ["0.0", "1.0", "1.1", "2.0"]  # only "1" ran twice


@pytest.mark.sumo
def test_ray_and_the_local_pool_write_the_same_files_byte_for_byte(local_ray, tmp_path):
    from experiments.data.dataset import Traffic
    from experiments.data.extract import ExtractionConfig
    from experiments.config import RunConfig
    from experiments.runners.common import run_within

    outs = {}
    for kind in ("local", "ray"):
        out = tmp_path / kind
        run_within(RunConfig(out=out, traffic=Traffic("simulated", None, duration=45.0, warmup=10.0, seed=1),
                             extraction=ExtractionConfig(max_egos_per_step=2, seed=1), n_jobs=2,
                             executor=kind, max_recordings=1, scenarios=("heckstrasse",), progress=False,
                             command="pytest executors", log=lambda s: None))
        outs[kind] = out
    files = sorted(p.relative_to(outs["local"]) for p in (outs["local"] / "cache").rglob("*.parquet"))
    assert len(files) == 3
    files.append(Path("heckstrasse") / "metrics.json")
    for rel in files:
        assert (outs["local"] / rel).read_bytes() == (outs["ray"] / rel).read_bytes(), rel


def test_cli_executor_flags_reach_the_run_and_bad_ones_are_one_line_errors(tmp_path, monkeypatch, capsys):
    import experiments.runners.common as runners
    from ogrit_sim.cli import main

    seen = {}
    monkeypatch.setattr(runners, "run_within", lambda cfg: seen.update(cfg=cfg) or {"table": ""})
    assert main(["experiment", "within", "--out", str(tmp_path), "--executor", "ray",
                 "--ray-address", "head:6379", "--quiet"]) == 0
    assert seen["cfg"].executor == "ray" and seen["cfg"].ray_address == "head:6379"
    monkeypatch.undo()
    assert main(["experiment", "within", "--out", str(tmp_path), "--ray-address", "head:6379",
                 "--scenarios", "heckstrasse", "--quiet"]) == 2
    assert "--ray-address needs --executor ray" in capsys.readouterr().err
    monkeypatch.setitem(sys.modules, "ray", None)  # as if Ray were not installed
    with pytest.raises(ExecutorError, match=r"pip install 'ogrit-sim\[ray\]'"):
        make_executor("ray", workers=2)


def test_a_worker_running_other_code_refuses_the_job(tmp_path):
    from experiments.data.cache import CacheError, RecordingCache, run_jobs

    @dataclass(frozen=True)
    class OldJob:
        scenario: str = "heckstrasse"
        recording: str = "7"

        def inputs(self):
            return {"code": "0.0.1+000000000000"}

    with pytest.raises(CacheError, match="heckstrasse/7: this worker runs code .* install the same ogrit-sim"):
        run_jobs([OldJob()], RecordingCache(tmp_path), crash_once, progress=False)


# --------------------------------------------------------------------------- Ray on loopback only

def _closed_port() -> tuple[object, int]:
    """(socket, port): a port on 127.0.0.1 bound by this test but not listening, so a connection
    to it is refused (the socket is held so that no one else takes the port meanwhile)."""
    import socket

    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.bind(("127.0.0.1", 0))
    return s, s.getsockname()[1]


def _is_loopback(ip: str) -> bool:
    import ipaddress

    a = ipaddress.ip_address(ip.split("%")[0])
    mapped = getattr(a, "ipv4_mapped", None)
    return (mapped or a).is_loopback


def test_the_suite_pins_ray_to_loopback():
    """conftest sets RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0 before Ray is imported: Ray's node address is
    127.0.0.1 for every test, whichever starts Ray first."""
    assert os.environ.get("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER") == "0"
    pytest.importorskip("ray")
    from ray._private import ray_constants, services

    assert ray_constants.ENABLE_RAY_CLUSTER is False
    assert services.get_node_ip_address() == "127.0.0.1"  # the running instance's, or the one a new one takes
    assert _is_loopback("::ffff:127.0.0.1") and _is_loopback("::1") and not _is_loopback("10.1.2.3")


def test_a_local_ray_instance_is_started_on_loopback(monkeypatch):
    """The executor starts its local instance with the loopback node address and the environment
    setting (checked on the keywords it passes to ray.init, without starting a second instance)."""
    ray = pytest.importorskip("ray")
    import experiments.executors as executors

    seen = {}
    monkeypatch.delenv("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER")
    monkeypatch.setattr(ray, "is_initialized", lambda: False)
    monkeypatch.setattr(ray, "init", lambda **kw: seen.update(kw))
    monkeypatch.setattr(executors, "_reap_with_this_process", lambda: None)
    make_executor("ray", workers=3)._connect()
    assert seen["_node_ip_address"] == "127.0.0.1" and seen["address"] == "local" and seen["num_cpus"] == 3
    assert os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] == "0"
    seen.clear()
    srv = __import__("socket").create_server(("127.0.0.1", 0))  # something listening: the address is joined
    try:
        make_executor("ray", ray_address=f"127.0.0.1:{srv.getsockname()[1]}")._connect()
    finally:
        srv.close()
    assert "_node_ip_address" not in seen and seen["address"].startswith("127.0.0.1:")


def test_a_calibration_search_on_ray_gives_the_trials_of_the_local_pool(local_ray, tmp_path):
    """calibrate's search (CMA-ES, batches of 3 on 2 CPUs, a cheap stand-in trial) on Ray: the same trial
    files, apart from their ``seconds``, as inline in this process."""
    pytest.importorskip("optuna")
    pytest.importorskip("cmaes")
    import search_runs

    local_ray.cloudpickle.register_pickle_by_value(search_runs)
    inline, files_inline, _ = search_runs.run_search(tmp_path / "inline", search_runs.FinishingOrder(3), budget=12)
    on_ray, files_ray, _ = search_runs.run_search(tmp_path / "ray", make_executor("ray", workers=3), budget=12)
    assert len(files_ray) == 12 and files_ray == files_inline


def test_every_socket_of_a_local_ray_instance_listens_on_loopback(local_ray):
    """psutil: every socket the instance's processes (this process's children: GCS, raylet, agents,
    workers) listen on is bound to a loopback address."""
    psutil = pytest.importorskip("psutil")
    assert [r for _, r in make_executor("ray", workers=2).map_unordered(abs, [-1, -2])]  # workers up
    procs = [psutil.Process(), *psutil.Process().children(recursive=True)]
    listening = []
    for p in procs:
        try:
            listening += [(p.name(), c.laddr.ip, c.laddr.port) for c in p.net_connections(kind="inet")
                          if c.status == psutil.CONN_LISTEN]
        except psutil.Error:  # exited meanwhile
            pass
    names = {n for n, _, _ in listening}
    assert any("gcs_server" in n for n in names) and any("raylet" in n for n in names), listening
    assert all(_is_loopback(ip) for _, ip, _ in listening), [x for x in listening if not _is_loopback(x[1])]
    assert all(n["NodeManagerAddress"] == "127.0.0.1" for n in local_ray.nodes())


def test_a_ray_address_nothing_listens_on_fails_fast_in_one_line(monkeypatch):
    """A closed port on 127.0.0.1 (a plain TCP check, Ray never contacts it): one line within seconds."""
    ray = pytest.importorskip("ray")
    from experiments.executors import check_address, split_address

    sock, port = _closed_port()
    try:
        t0 = time.perf_counter()
        with pytest.raises(ExecutorError, match=rf"--ray-address 127.0.0.1:{port}: cannot connect") as e:
            check_address(f"127.0.0.1:{port}")
        monkeypatch.setattr(ray, "is_initialized", lambda: False)  # as in a fresh process
        monkeypatch.setattr(ray, "init", lambda **kw: pytest.fail("Ray was asked to connect"))
        with pytest.raises(ExecutorError, match="cannot connect"):
            make_executor("ray", ray_address=f"ray://127.0.0.1:{port}")
        assert time.perf_counter() - t0 < 10.0 and "\n" not in str(e.value)
    finally:
        sock.close()
    assert split_address("auto") is None and split_address("head") == ("head", 6379)
    assert split_address("[::1]:7000") == ("::1", 7000) and split_address("ray://h:10001") == ("h", 10001)
    with pytest.raises(ExecutorError, match="expected HOST:PORT"):
        split_address("head:port")


def test_cli_with_a_ray_address_nothing_listens_on_exits_2_within_seconds(tmp_path):
    """The whole command (a fresh process): exit code 2, one line on stderr, nothing written."""
    pytest.importorskip("ray")
    sock, port = _closed_port()
    out = tmp_path / "out"
    try:
        t0 = time.perf_counter()
        r = subprocess.run([sys.executable, "-m", "ogrit_sim.cli", "experiment", "stress", "--out", str(out),
                            "--executor", "ray", "--ray-address", f"127.0.0.1:{port}", "--quiet"],
                           capture_output=True, text=True, timeout=60, cwd=ROOT)
        seconds = time.perf_counter() - t0
    finally:
        sock.close()
    assert r.returncode == 2, r.stderr
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and f"127.0.0.1:{port}" in lines[0], r.stderr
    assert seconds < 20.0  # the check's own bound is 5 s; the rest is Python and the imports
    assert not out.exists() or not any(out.rglob("*"))


def test_the_lstms_training_processes_exit_when_the_fit_is_killed(tmp_path):
    """``LSTMModel.fit(jobs=2)`` trains in its own pool: killed by ``kill -9`` mid-training, its
    workers go too (they would otherwise train for nobody and write the checkpoint beside a rerun's)."""
    pytest.importorskip("torch")
    fit = ("import sys; sys.path.insert(0, 'tests/recognizer/models'); from test_lstm import toy, TINY, LSTMModel; "
           "from recognizer.samples import Samples; "
           "s = Samples.concat([toy(30, seed=1, gtype='exit-left', prefix='a'), toy(30, seed=2, gtype='exit-right', "
           "prefix='b')]); print('start', flush=True); "
           "LSTMModel(**{**TINY, 'epochs': 100000, 'patience': 100000}).fit(s, jobs=2)")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    parent = subprocess.Popen([sys.executable, "-c", fit], stdout=subprocess.PIPE, env=env, text=True, cwd=ROOT)
    workers: set[int] = set()
    try:
        assert parent.stdout.readline().strip() == "start"
        end = time.monotonic() + 60
        while len(workers) < 3 and time.monotonic() < end:  # two workers and the resource tracker
            time.sleep(0.2)
            workers = _descendants(parent.pid)
        assert len(workers) >= 3, workers
        time.sleep(1.0)  # the workers have started training
        parent.send_signal(signal.SIGKILL)
        parent.wait()
        assert _wait_gone(workers, 5.0) == set()
    finally:
        parent.kill()
        _kill(workers)
