"""The resumable result cache (JSON document + arrays) and its runner on the executor."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest

from experiments.data.cache import CacheError
from experiments.data.results import ResultCache, run_result_jobs
from experiments.executors import make_executor


@dataclass(frozen=True)
class SquareJob:
    key: str
    x: float
    log: str  # a file each computation appends its key to
    salt: list = field(default_factory=list, compare=False, hash=False)  # mutable: inputs seen differently

    def inputs(self):
        return {"x": self.x, "salt": list(self.salt)}


def square(job: SquareJob):
    with open(job.log, "a") as f:
        f.write(job.key + "\n")
    if job.x < 0:
        raise ValueError("negative")
    return {"square": job.x ** 2}, {"range": np.arange(int(job.x)), "x": np.array([job.x])}


def _computed(log: Path) -> list[str]:
    return log.read_text().split() if log.exists() else []


def test_results_in_order_stored_and_a_rerun_computes_nothing(tmp_path):
    log = tmp_path / "log"
    jobs = [SquareJob(str(i), float(i), str(log)) for i in (3, 1, 2)]
    got = run_result_jobs(jobs, tmp_path / "c", square)
    assert [doc["square"] for doc, _ in got] == [9.0, 1.0, 4.0]
    assert got[0][1]["range"].tolist() == [0, 1, 2] and got[0][1]["x"].dtype == float
    meta = json.loads((tmp_path / "c" / "3.json").read_text())
    assert meta["arrays"] == ["range", "x"] and meta["result"] == {"square": 9.0} and meta["inputs"]["x"] == 3.0
    files = {p: p.read_bytes() for p in (tmp_path / "c").iterdir()}
    done = []
    again = run_result_jobs(jobs, tmp_path / "c", square, on_done=done.append)
    assert _computed(log) == ["3", "1", "2"] and sorted(done) == [0, 1, 2]  # nothing computed twice
    assert {p: p.read_bytes() for p in (tmp_path / "c").iterdir()} == files
    assert [d for d, _ in again] == [d for d, _ in got]
    changed = [SquareJob("1", 5.0, str(log))]  # other inputs under the same key: redone
    assert run_result_jobs(changed, tmp_path / "c", square)[0][0]["square"] == 25.0


def test_a_failing_job_keeps_the_finished_ones_and_the_rerun_does_only_the_rest(tmp_path):
    log = tmp_path / "log"
    jobs = [SquareJob("a", 2.0, str(log)), SquareJob("b", -1.0, str(log)), SquareJob("c", 3.0, str(log))]
    with pytest.raises(ValueError, match="^b: negative"):  # a user error keeps its type, named
        run_result_jobs(jobs, tmp_path / "c", square)
    assert _computed(log) == ["a", "b"]
    fixed = [jobs[0], SquareJob("b", 1.0, str(log)), jobs[2]]
    assert [d["square"] for d, _ in run_result_jobs(fixed, tmp_path / "c", square)] == [4.0, 1.0, 9.0]
    assert _computed(log) == ["a", "b", "b", "c"]


def test_a_torn_or_foreign_entry_is_redone_and_temporaries_swept(tmp_path):
    log = tmp_path / "log"
    job = SquareJob("k", 2.0, str(log))
    root = tmp_path / "c"
    run_result_jobs([job], root, square)
    cache = ResultCache(root)
    npz, manifest = cache.paths("k")
    npz.write_bytes(b"not a zip")  # the arrays torn: not a finished entry
    (root / ".k.json.abc.tmp.json").write_text("{")  # what a killed writer left
    assert not cache.is_done("k", job.inputs())
    run_result_jobs([job], root, square)
    assert _computed(log) == ["k", "k"] and not list(root.glob(".*"))
    manifest.write_text("[1, 2]")  # not an object
    assert not cache.is_done("k", job.inputs())


def test_a_worker_that_sees_other_inputs_refuses_the_job(tmp_path):
    from experiments.data.results import _run_one

    job = SquareJob("k", 2.0, str(tmp_path / "log"))
    with pytest.raises(CacheError, match="k: this worker sees other inputs than the run's \\(x\\)"):
        _run_one(square, str(tmp_path / "c"), (job, {"x": 3.0, "salt": []}))
    with pytest.raises(CacheError, match="same key"):
        run_result_jobs([job, job], tmp_path / "c", square)


def test_the_local_pool_gives_the_same_files_as_inline(tmp_path):
    """Two spawn workers (this test module is importable: tests/ is on the path of the workers too)."""
    pytest.importorskip("experiments")
    outs = {}
    for w in (1, 2):
        log = tmp_path / f"log{w}"
        jobs = [SquareJob(str(i), float(i), str(log)) for i in range(4)]
        run_result_jobs(jobs, tmp_path / f"c{w}", square, executor=make_executor("local", workers=w))
        outs[w] = {p.name: p.read_bytes() for p in (tmp_path / f"c{w}").glob("*.npz")}
    assert outs[1] == outs[2] and len(outs[1]) == 4
