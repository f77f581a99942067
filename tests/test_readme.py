"""Every Python block and shell command of the README (and of the user guide) runs here.

* The install commands (``python3 -m venv .venv && . .venv/bin/activate && pip install -e '.[...]' && CMD``):
  the install is what ``.ci/run`` does (checked here: the same extras, the same test command), so ``CMD``
  is what runs: the demo in the slow test, the test command by CI itself.
* Blocks marked ``<!-- test: slow -->`` need the demo's output: they run in one slow test, after
  ``ogrit-sim demo --out ogrit-demo``, in the folder that holds it.
* Every other block runs in a fresh folder (those that start SUMO are marked ``sumo`` here).
"""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest
from snippets import Block, blocks, run_block, run_shell

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
GUIDE = sorted((ROOT / "docs" / "guide").glob("*.md"))
INSTALL = re.compile(r"^python3 -m venv \.venv && \. \.venv/bin/activate && pip install -e '(\.\[[a-z,]+\])'"
                     r"(?: && (.+))?$")
MAX_README_LINES = 200


def _runnable(path: Path) -> list[Block]:
    """The blocks of ``path`` that the fast tests run (no marker, or ``after``)."""
    return [b for b in blocks(path) if b.lang in ("python", "bash") and b.marker in ("", "after")]


def _install_lines() -> list[re.Match]:
    return [m for b in blocks(README) if b.lang == "bash" for c in b.commands() if (m := INSTALL.match(c))]


def _fast_readme_blocks() -> list[Block]:
    return [b for b in _runnable(README) if not any(INSTALL.match(c) for c in b.commands())]


def test_the_readme_is_short_and_shows_the_two_commands():
    assert len(README.read_text(encoding="utf-8").splitlines()) <= MAX_README_LINES
    rest = {m.group(2) for m in _install_lines()}
    assert rest == {"ogrit-sim demo --out ogrit-demo", "python -m pytest"}


def test_the_readme_install_and_test_command_are_what_ci_runs():
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    for m in _install_lines():
        extras = m.group(1)
        assert f"pip install -e '.[test,lstm,ray]'" in ci
        assert set(extras[2:-1].split(",")) <= {"test", "lstm", "ray"}, extras  # CI installs a superset
    assert re.search(r"^python -m pytest$", ci, re.M), "CI must run the README's test command, as written"


@pytest.mark.sumo
@pytest.mark.parametrize("block", _fast_readme_blocks(), ids=lambda b: f"README:{b.line}")
def test_readme_block_runs(block, tmp_path):
    run_block(block, tmp_path)


@pytest.mark.sumo
@pytest.mark.parametrize("block", [b for p in GUIDE for b in _runnable(p) if b.lang == "python"],
                         ids=lambda b: f"guide:{b.line}")
def test_guide_python_block_runs(block, tmp_path):
    run_block(block, tmp_path)


@pytest.fixture(scope="module")
def demo_folder(tmp_path_factory):
    """A folder holding ``ogrit-demo/``, made by the README's demo command (minutes)."""
    (demo,) = [m.group(2) for m in _install_lines() if m.group(2).startswith("ogrit-sim demo")]
    folder = tmp_path_factory.mktemp("readme-demo")
    run_shell(demo + " --quiet", folder, timeout=1800)
    assert (folder / "ogrit-demo" / "report.md").exists()
    return folder


@pytest.mark.slow
@pytest.mark.sumo
@pytest.mark.demo  # not in the default run (pyproject addopts): python -m pytest -m demo
def test_the_slow_blocks_run_after_the_demo(demo_folder):
    slow = [b for p in (README, *GUIDE) for b in blocks(p) if b.marker == "slow"]
    assert slow, "the README's ten-line example is marked slow"
    for b in slow:
        run_block(b, demo_folder)


def test_every_block_is_runnable_or_says_why():
    for path in (README, *GUIDE):
        for b in blocks(path):
            if b.lang in ("python", "bash"):
                assert b.marker in ("", "slow", "fragment", "after"), f"{path.name}:{b.line}: {b.marker}"
                if b.marker in ("slow", "fragment"):
                    assert b.argument, f"{path.name}:{b.line}: say why the block is {b.marker}"
                if b.marker == "after":
                    shlex.split(b.argument.strip("`"))
