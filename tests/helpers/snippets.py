"""The fenced code blocks of a Markdown file, and how to run them (tests of the README and the guide).

A block's test is set by an HTML comment on the line before its fence (invisible when rendered):

* ``<!-- test: slow (why) -->``: runs only in the slow test, after the demo, in the folder that holds
  ``ogrit-demo/``;
* ``<!-- test: fragment (why) -->``: not runnable on its own (names defined by the reader's own code);
* ``<!-- test: after `CMD` -->``: run the shell command CMD first, in the same folder.

Blocks without a comment run in the fast tests. ``python`` blocks run as a script; ``bash`` blocks run
line by line (comments dropped, ``\\`` continuations joined).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

_FENCE = re.compile(r"^```(\w*)\s*$")
_MARK = re.compile(r"^<!--\s*test:\s*(\w+)(.*?)-->\s*$")


@dataclass(frozen=True)
class Block:
    """One fenced block: its language, code, test marker (``""``, ``slow``, ``fragment``, ``after``), the
    marker's argument and the line it starts on."""

    lang: str
    code: str
    marker: str
    argument: str
    line: int

    def commands(self) -> list[str]:
        """The shell commands of a ``bash`` block, one per (joined) line, comments dropped."""
        out, current = [], ""
        for raw in self.code.splitlines():
            line = raw.split(" #", 1)[0].rstrip() if not raw.lstrip().startswith("#") else ""
            if not line and not current:
                continue
            if line.endswith("\\"):
                current += line[:-1] + " "
                continue
            out.append((current + line).strip())
            current = ""
        return [c for c in out if c]


def blocks(path: Path) -> list[Block]:
    """Every fenced block of the Markdown file ``path``, with its test marker."""
    lines = path.read_text(encoding="utf-8").splitlines()
    out, i = [], 0
    while i < len(lines):
        m = _FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        start, lang = i, m.group(1)
        j = i + 1
        while j < len(lines) and not lines[j].startswith("```"):
            j += 1
        mark = _MARK.match(lines[start - 1]) if start else None
        marker, arg = (mark.group(1), mark.group(2).strip()) if mark else ("", "")
        out.append(Block(lang, "\n".join(lines[start + 1:j]), marker, arg, start + 1))
        i = j + 1
    return out


def env() -> dict[str, str]:
    """The environment the snippets run in: this interpreter's, Ray on loopback only."""
    e = dict(os.environ, RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER="0", MPLBACKEND="Agg")
    e["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{e.get('PATH', '')}"
    return e


def run_block(block: Block, cwd: Path, timeout: float = 600.0) -> None:
    """Run ``block`` in ``cwd`` (its ``after`` command first); raise AssertionError with the output on failure."""
    if block.marker == "after":
        run_shell(block.argument.strip("`"), cwd, timeout)
    if block.lang == "python":
        script = cwd / f"snippet_{block.line}.py"
        script.write_text(block.code + "\n", encoding="utf-8")
        _check(subprocess.run([sys.executable, str(script)], cwd=cwd, env=env(), capture_output=True, text=True,
                              timeout=timeout), f"python block at line {block.line}")
    elif block.lang == "bash":
        for cmd in block.commands():
            run_shell(cmd, cwd, timeout)
    else:
        raise ValueError(f"block at line {block.line}: cannot run a {block.lang!r} block")


def run_shell(cmd: str, cwd: Path, timeout: float = 600.0) -> None:
    _check(subprocess.run(cmd, shell=True, cwd=cwd, env=env(), capture_output=True, text=True, timeout=timeout),
           cmd)


def _check(res: subprocess.CompletedProcess, what: str) -> None:
    assert res.returncode == 0, f"{what} failed ({res.returncode}):\n{res.stdout[-3000:]}\n{res.stderr[-3000:]}"
