"""Scratch folders: removed after their block, and by the next one when their process was killed."""

from __future__ import annotations

import os
import subprocess
import sys
import time

from recognizer.runtime import alive, scratch_folder, sweep_scratch

PREFIX = "ogrit-test-scratch-"


def _dead_pid() -> int:
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid


def test_alive_tells_a_running_process_from_a_finished_one():
    assert alive(os.getpid())
    assert not alive(_dead_pid())
    assert not alive(0) and not alive(-3)


def test_sweep_removes_only_the_folders_of_finished_processes(tmp_path):
    dead = tmp_path / f"{PREFIX}{_dead_pid()}-abc"
    mine = tmp_path / f"{PREFIX}{os.getpid()}-abc"
    other = tmp_path / f"{PREFIX}x-abc"  # not a pid: not ours to judge
    for d in (dead, mine, other):
        (d / "sub").mkdir(parents=True)
        (d / "sub" / "a.npy").write_bytes(b"0" * 100)
    assert sweep_scratch(PREFIX, tmp_path) == [dead]
    assert not dead.exists() and mine.is_dir() and other.is_dir()


def test_a_killed_process_s_scratch_folder_is_removed_by_the_next_one(tmp_path):
    code = ("import sys, time\nfrom recognizer.runtime import scratch_folder\n"
            f"with scratch_folder({PREFIX!r}, sys.argv[1]) as d:\n"
            "    (d / 'data.npy').write_bytes(b'1' * 1000)\n    print(d, flush=True)\n    time.sleep(60)\n")
    p = subprocess.Popen([sys.executable, "-c", code, str(tmp_path)], stdout=subprocess.PIPE, text=True)
    left = tmp_path / os.path.basename(p.stdout.readline().strip())
    p.kill()
    p.wait()
    assert (left / "data.npy").is_file()  # SIGKILL: the block never ended
    with scratch_folder(PREFIX, tmp_path) as d:
        assert not left.exists() and d.is_dir() and d.name.startswith(f"{PREFIX}{os.getpid()}-")
        (d / "x").write_text("x")
    assert not d.exists() and not list(tmp_path.iterdir())


def test_a_running_process_s_scratch_folder_is_kept(tmp_path):
    code = ("import sys, time\nfrom recognizer.runtime import scratch_folder\n"
            f"with scratch_folder({PREFIX!r}, sys.argv[1]) as d:\n    print(d, flush=True)\n    time.sleep(60)\n")
    p = subprocess.Popen([sys.executable, "-c", code, str(tmp_path)], stdout=subprocess.PIPE, text=True)
    try:
        theirs = tmp_path / os.path.basename(p.stdout.readline().strip())
        with scratch_folder(PREFIX, tmp_path):
            time.sleep(0.01)
        assert theirs.is_dir()
    finally:
        p.kill()
        p.wait()
