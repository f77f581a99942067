import json
from dataclasses import dataclass

import numpy as np
import pytest

from experiments.data.cache import CacheError, RecordingCache, inputs_hash, run_jobs
from recognizer.samples import COLUMNS, Samples


def _table(n: int, recording: str) -> Samples:
    cols = {c: np.zeros(n) for c, k in COLUMNS.items() if k == "float64"}
    cols.update(sample_id=np.arange(n), label=np.ones(n, bool), goal_index=np.zeros(n, int),
                scenario=["heckstrasse"] * n, recording=[recording] * n, ego_id=["e"] * n,
                target_id=["t"] * n, goal_type=["straight-on"] * n)
    cols["speed"] = np.arange(n, dtype=float)
    return Samples(cols)


@dataclass(frozen=True)
class FakeJob:
    scenario: str
    recording: str
    seed: int = 0

    def inputs(self):
        return {"recording": self.recording, "seed": self.seed}


class Counter:
    """compute(job): counts calls; raises (a simulated crash) at call number ``crash_at``."""

    def __init__(self, crash_at=None):
        self.calls, self.crash_at = [], crash_at

    def __call__(self, job):
        self.calls.append(job.recording)
        if self.crash_at is not None and len(self.calls) == self.crash_at:
            raise KeyboardInterrupt  # the user pressed Ctrl-C / the machine died here
        return _table(int(job.recording) + 1, job.recording)


def test_resume_after_interruption_redoes_only_the_rest(tmp_path):
    jobs = [FakeJob("heckstrasse", str(i)) for i in range(5)]
    cache = RecordingCache(tmp_path / "cache")
    first = Counter(crash_at=3)
    with pytest.raises(KeyboardInterrupt):
        run_jobs(jobs, cache, first, progress=False)
    assert first.calls == ["0", "1", "2"]
    assert sorted(p.name for p in (tmp_path / "cache" / "heckstrasse").iterdir()) == \
        ["0.json", "0.parquet", "1.json", "1.parquet"]  # no temporary file left, nothing of job 2
    second = Counter()
    out = run_jobs(jobs, cache, second, progress=False)
    assert second.calls == ["2", "3", "4"]
    assert [len(s) for s in out] == [1, 2, 3, 4, 5]
    assert out[3]["speed"].tolist() == [0.0, 1.0, 2.0, 3.0]
    third = Counter()
    run_jobs(jobs, cache, third, progress=False)
    assert third.calls == []


def test_changed_inputs_are_redone(tmp_path):
    cache = RecordingCache(tmp_path)
    c = Counter()
    run_jobs([FakeJob("bendplatz", "1")], cache, c, progress=False)
    run_jobs([FakeJob("bendplatz", "1", seed=7)], cache, c, progress=False)
    assert c.calls == ["1", "1"]
    meta = json.loads((tmp_path / "bendplatz" / "1.json").read_text())
    assert meta["hash"] == inputs_hash({"recording": "1", "seed": 7}) and meta["n_rows"] == 2


def test_corrupt_entry_is_redone(tmp_path):
    cache = RecordingCache(tmp_path)
    job = FakeJob("heckstrasse", "0")
    run_jobs([job], cache, Counter(), progress=False)
    (tmp_path / "heckstrasse" / "0.parquet").write_bytes(b"garbage")
    c = Counter()
    assert len(run_jobs([job], cache, c, progress=False)[0]) == 1
    assert c.calls == ["0"]


def test_failing_job_names_scenario_and_recording(tmp_path):
    def boom(job):
        raise RuntimeError("libsumo died")

    with pytest.raises(CacheError, match="heckstrasse/3: RuntimeError: libsumo died"):
        run_jobs([FakeJob("heckstrasse", "3")], RecordingCache(tmp_path), boom, progress=False)


def test_inputs_hash_is_order_independent():
    assert inputs_hash({"a": 1, "b": [1, 2]}) == inputs_hash({"b": [1, 2], "a": 1})
    assert inputs_hash({"a": 1}) != inputs_hash({"a": 2})


def test_a_rerun_sweeps_the_temporary_files_a_killed_run_left(tmp_path):
    from experiments.data.cache import RecordingCache

    cache = RecordingCache(tmp_path)
    (tmp_path / "heckstrasse").mkdir()
    left = tmp_path / "heckstrasse" / ".7.parquet.abcd.tmp.parquet"
    left.write_bytes(b"half")
    keep = tmp_path / "heckstrasse" / "7.parquet"
    keep.write_bytes(b"entry")
    assert cache.sweep_temporaries() == 1 and not left.exists() and keep.exists()


def test_the_code_version_covers_the_whole_query_path():
    """Old cached samples are stale when any module that shapes them changes: the code version
    hashes whole packages (the query builder, the as-seen features, ...), and every listed path exists."""
    from pathlib import Path

    import ogrit_sim
    from experiments.data import cache

    root = Path(ogrit_sim.__file__).resolve().parent.parent
    assert all((root / rel).exists() for rel in cache._CODE_FILES), [r for r in cache._CODE_FILES
                                                                      if not (root / r).exists()]
    files = {p.relative_to(root).as_posix() for p in cache.code_files(root)}
    for rel in ("recognizer/features/queries.py", "recognizer/features/scene_rows.py", "recognizer/schema.py",
                "recognizer/samples.py", "recognizer/occlusion/lane_pieces.py", "recognizer/occlusion/sightings.py"):
        assert rel in files


def test_progress_callbacks_name_every_job_once(tmp_path):
    jobs = [FakeJob("heckstrasse", str(i)) for i in range(4)]
    cache = RecordingCache(tmp_path)
    run_jobs(jobs[:2], cache, Counter(), progress=False)
    seen: list[int] = []
    run_jobs(jobs, cache, Counter(), progress=False, on_done=seen.append)
    assert seen[:2] == [0, 1] and sorted(seen) == [0, 1, 2, 3]  # the cached ones first


@pytest.mark.parametrize("manifest", [b"\xff\xfe not utf-8", b"[1, 2]", b"5", b"[" * 100_000])
def test_a_manifest_that_is_not_ours_is_redone_not_a_traceback(tmp_path, manifest):
    """A manifest that is not UTF-8, not a JSON object or nested too deeply (issue 24): redone."""
    cache = RecordingCache(tmp_path)
    job = FakeJob("heckstrasse", "0")
    run_jobs([job], cache, Counter(), progress=False)
    (tmp_path / "heckstrasse" / "0.json").write_bytes(manifest)
    c = Counter()
    assert len(run_jobs([job], cache, c, progress=False)[0]) == 1
    assert c.calls == ["0"]
