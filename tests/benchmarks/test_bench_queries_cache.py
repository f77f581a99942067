"""``benchmarks/bench_queries.py``'s traffic cache (issue 24): it used to unpickle files from the fixed,
world-writable folder ``/tmp/ogrit_bench_queries``, where anyone on the machine could plant code. Now
the cache is this user's folder (0700) and the format is npz loaded with ``allow_pickle=False``."""

from __future__ import annotations

import os
import pickle
import stat
import tempfile
from pathlib import Path

import numpy as np
import pytest
from scripts import load_script

from recognizer.frame import Frame

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture()
def bench(monkeypatch, tmp_path):
    monkeypatch.delenv("OGRIT_SIM_CACHE", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    return load_script("benchmarks/bench_queries.py")


def _frames() -> list[Frame]:
    out = []
    for k in range(5):
        n = 1 + k % 3
        ids = np.array([f"v{i}" for i in range(n)], dtype=object)
        r = np.arange(n, dtype=float) + k
        out.append(Frame(0.04 * k, ids, r, -r, 0.1 * r, 2 * r, r - 1, np.full(n, 4.5), np.full(n, 1.8),
                         np.array(["car", "parked", "truck_bus"][:n], dtype=object),
                         np.array(["e1_0", "", ":j_0_0"][:n], dtype=object), k, np.where(r > 1, r, np.nan)))
    return out


def test_the_cache_is_this_users_folder_not_the_shared_temp_dir(bench, tmp_path):
    f = bench.cache_file("heckstrasse", 120.0, 1)
    assert f.parent == tmp_path / "xdg" / "ogrit-sim" / "bench_queries"
    assert not str(f).startswith(str(Path(tempfile.gettempdir()) / "ogrit_bench"))
    assert stat.S_IMODE(f.parent.stat().st_mode) == 0o700 and f.suffix == ".npz"
    src = (ROOT / "benchmarks" / "bench_queries.py").read_text()
    assert "import pickle" not in src and "pickle.load" not in src and "allow_pickle=True" not in src


def test_frames_round_trip_exactly(bench, tmp_path):
    frames = _frames()
    p = tmp_path / "f.npz"
    bench.save_frames(p, frames)
    back = bench.load_frames(p)
    assert len(back) == len(frames)
    for a, b in zip(frames, back):
        assert a.time == b.time and a.frame == b.frame
        for c in ("ids", "cls", "lane"):
            assert getattr(b, c).dtype == object and getattr(a, c).tolist() == getattr(b, c).tolist()
        for c in ("x", "y", "heading", "speed", "acceleration", "length", "width", "lat_acceleration"):
            np.testing.assert_array_equal(getattr(a, c), getattr(b, c))


class _Planted:
    def __reduce__(self):
        return (os.system, ("touch planted",))


def test_a_planted_pickle_is_refused_without_running_it(bench, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    p = bench.cache_file("heckstrasse", 1.0, 1)
    p.write_bytes(pickle.dumps(_Planted()))
    with pytest.raises(Exception):
        bench.traffic("heckstrasse", 1.0, 1)
    np.savez(p, time=np.array([_Planted()], dtype=object), allow_pickle=True)  # an npz holding a pickled object
    with pytest.raises(ValueError, match="allow_pickle"):
        bench.load_frames(p)
    assert not (tmp_path / "planted").exists()
