"""A read-only install (issue 24): when neither the package folder nor the user's cache folder is
writable, numba's ``cache=True`` used to fail at import ("cannot cache function ...: no locator
available") and took every command with it. Now the kernels are cached in a private temporary folder
(or compiled uncached) with one warning.

"Read-only" is made so that it holds for root too (chmod does not stop root): a copy of the packages
where every ``__pycache__`` is a plain file, and ``XDG_CACHE_HOME`` under a plain file, so no folder
can be created in either place.
"""

from __future__ import annotations

import os
import shutil
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from recognizer.occlusion.kernels import jit_cache

ROOT = Path(__file__).resolve().parents[4]

pytestmark = pytest.mark.skipif(not jit_cache.AVAILABLE, reason="numba is not installed or OGRIT_SIM_NO_JIT is set")


def _read_only_copy(dst: Path, packages=("recognizer",)) -> Path:
    """Copies of ``packages`` in which no ``__pycache__`` folder can exist."""
    for pkg in packages:
        shutil.copytree(ROOT / pkg, dst / pkg, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        for d in [dst / pkg, *(p for p in (dst / pkg).rglob("*") if p.is_dir())]:
            (d / "__pycache__").touch()
    return dst


@pytest.fixture()
def read_only(tmp_path):
    """(environment, temporary folder of the run): the copy first on the path, no writable cache folder."""
    src = _read_only_copy(tmp_path / "install")
    (tmp_path / "blocker").touch()
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "OGRIT_SIM_NO_JIT")}
    env.update(PYTHONPATH=str(src), PYTHONDONTWRITEBYTECODE="1", XDG_CACHE_HOME=str(tmp_path / "blocker" / "cache"),
               TMPDIR=str(tmp))
    return env, tmp


KERNEL = """
import warnings
warnings.simplefilter("always")
with warnings.catch_warnings(record=True) as caught:
    from recognizer.occlusion.kernels import occlusion_jit as oj
import recognizer, numpy as np
assert recognizer.__file__.startswith({src!r}), recognizer.__file__
print("warnings", len(caught))
for w in caught:
    print("warning", w.category.__name__, w.message)
out_lo, out_hi = np.zeros(2), np.zeros(2)
oj._outside(-20.0, 0.0, 40.0, 0.0, 10.0, out_lo, out_hi)  # compiles (or loads) one small kernel
print("result", out_lo.tolist(), out_hi.tolist())
print("hits", sum(oj._outside.stats.cache_hits.values()), "path", oj._outside.stats.cache_path)
"""


def _run(env, code: str, tmp_path=None):
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=300,
                          cwd=env["TMPDIR"])


def test_a_read_only_install_caches_the_kernels_in_a_private_temporary_folder(read_only):
    env, tmp = read_only
    code = KERNEL.format(src=env["PYTHONPATH"])
    first = _run(env, code)
    assert first.returncode == 0, first.stderr
    lines = first.stdout.splitlines()
    assert lines[0] == "warnings 1", first.stdout
    assert lines[1].startswith("warning KernelCacheWarning numba cannot cache the occlusion kernels") and \
        f"caching them in {tmp}" in lines[1], lines[1]
    folder = tmp / f"ogrit-sim-numba-{os.getuid()}"
    assert stat.S_IMODE(folder.stat().st_mode) == 0o700
    assert f"path {folder}" in first.stdout and "hits 0" in first.stdout
    # the same arithmetic as the installed package's kernel
    import numpy as np

    from recognizer.occlusion.kernels import occlusion_jit as oj

    lo, hi = np.zeros(2), np.zeros(2)
    oj._outside(-20.0, 0.0, 40.0, 0.0, 10.0, lo, hi)
    assert f"result {lo.tolist()} {hi.tolist()}" in first.stdout
    second = _run(env, code)  # the next process loads what the first compiled
    assert second.returncode == 0 and "hits 1" in second.stdout, second.stdout + second.stderr


def test_without_any_writable_folder_the_kernels_compile_uncached(read_only):
    env, _ = read_only
    blocked = str(Path(env["XDG_CACHE_HOME"]).parent / "tmp")  # under a plain file: no folder can be made there
    code = ("import tempfile\n"
            f"tempfile.gettempdir = lambda: {blocked!r}\n"
            f"tempfile.mkdtemp = lambda **k: tempfile.TemporaryFile(dir={blocked!r})\n") + KERNEL.format(
        src=env["PYTHONPATH"])
    r = _run(env, code)
    assert r.returncode == 0, r.stderr
    assert "warnings 1" in r.stdout and "compiling them in every process" in r.stdout, r.stdout
    assert "hits 0 path None" in r.stdout, r.stdout


def test_the_fixed_folder_is_used_only_when_private(tmp_path, monkeypatch):
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    fixed = tmp_path / f"ogrit-sim-numba-{os.getuid()}"
    assert jit_cache.fallback_cache_folder() == str(fixed)
    fixed.chmod(0o777)  # opened to others: another user could plant a pickle
    other = jit_cache.fallback_cache_folder()
    assert other != str(fixed) and Path(other).parent == tmp_path and stat.S_IMODE(Path(other).stat().st_mode) == 0o700
    shutil.rmtree(fixed)
    (tmp_path / "elsewhere").mkdir(mode=0o700)
    fixed.symlink_to(tmp_path / "elsewhere")  # a symlink is never followed
    assert jit_cache.fallback_cache_folder() not in (str(fixed), str(tmp_path / "elsewhere"))


def test_the_command_line_works_on_a_read_only_install_with_one_warning_line(tmp_path):
    """``ogrit-sim --help`` imports the kernels while its parser is built (the experiments' modules)."""
    src = _read_only_copy(tmp_path / "install", ("recognizer", "ogrit_sim", "experiments"))
    (tmp_path / "blocker").touch()
    (tmp_path / "tmp").mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "OGRIT_SIM_NO_JIT")}
    env.update(PYTHONPATH=str(src), PYTHONDONTWRITEBYTECODE="1", XDG_CACHE_HOME=str(tmp_path / "blocker" / "c"),
               TMPDIR=str(tmp_path / "tmp"))
    r = subprocess.run([sys.executable, "-m", "ogrit_sim.cli", "--help"], capture_output=True, text=True, env=env,
                       timeout=300, cwd=tmp_path)
    assert r.returncode == 0 and "goal recognition under occlusion" in r.stdout, r.stderr
    assert r.stderr.count("\n") == 1 and r.stderr.startswith("ogrit-sim: warning: numba cannot cache"), r.stderr
