"""``benchmarks/network_fidelity.py``: ``--at COMMIT[=LABEL]`` names a commit of this repository or is a usage
error (the measuring itself needs the reference maps of ``../shared`` and is the benchmark's own run)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from scripts import load_script

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def nf():
    sys.path.insert(0, str(ROOT / "benchmarks"))  # (its benchjson import, as when run as a script)
    return load_script("benchmarks/network_fidelity.py")


def _head() -> str:
    try:
        return subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, check=True,
                              cwd=ROOT).stdout.strip()
    except (subprocess.CalledProcessError, FileNotFoundError):
        pytest.skip("not a git checkout")


def test_a_commit_is_named_by_its_short_hash_and_its_label_or_subject(nf):
    head = _head()
    assert nf._commit("HEAD=the networks now") == {"commit": head[:7], "subject": "the networks now"}
    subject = subprocess.run(["git", "log", "-1", "--format=%s"], capture_output=True, text=True, cwd=ROOT).stdout
    assert nf._commit(head) == {"commit": head[:7], "subject": subject.strip()}


def test_an_unknown_commit_or_scenario_is_a_usage_error(nf, capsys):
    _head()
    for argv, says in ((["--at", "no-such-commit-xyz=label"], "not a commit of this repository"),
                       (["atlantis"], "unknown scenario 'atlantis'")):
        with pytest.raises(SystemExit) as e:
            nf.main(argv)
        assert e.value.code == 2 and says in capsys.readouterr().err
