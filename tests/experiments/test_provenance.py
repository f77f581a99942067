import json
import os
import platform
import subprocess
import sys

from experiments.provenance import git_commit, provenance


def test_provenance_names_the_command_seed_version_and_commit():
    p = provenance(seed=7, command="ogrit-sim demo --out x")
    assert p["command"] == "ogrit-sim demo --out x" and p["seed"] == 7
    import ogrit_sim

    assert p["version"] == ogrit_sim.__version__
    head = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
    if head:  # a git checkout (CI clones one)
        assert git_commit().split("-")[0] == head


def test_the_command_defaults_to_this_process():
    code = "from experiments.provenance import provenance; print(provenance(1)['command'])"
    out = subprocess.run([sys.executable, "-c", code, "--flag", "a b"], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "ogrit-sim --flag 'a b'"


def test_python_dash_m_of_the_cli_is_named_as_the_command(monkeypatch):
    from pathlib import Path

    import ogrit_sim
    from experiments.config import command_line

    cli = str(Path(ogrit_sim.__file__).with_name("cli.py"))
    monkeypatch.setattr(sys, "argv", [cli, "experiment", "stress", "--out", "x"])
    assert command_line() == "ogrit-sim experiment stress --out x"
    monkeypatch.setattr(sys, "argv", ["/elsewhere/cli.py", "run"])  # someone else's cli.py keeps its name
    assert command_line() == "cli.py run"


def test_the_cli_reads_the_commit_when_a_command_starts(tmp_path, capsys):
    """A long run's result files name the checkout it started from: the commit is read once, at the
    command's start (here a command that fails on its arguments, after the start)."""
    from ogrit_sim.cli import main

    git_commit.cache_clear()
    assert main(["experiment", "closed-loop", "--out", str(tmp_path / "o"), "--policies", "nobody"]) == 2
    assert git_commit.cache_info().currsize == 1 and git_commit.cache_info().misses == 1
    provenance(seed=0)
    assert git_commit.cache_info().misses == 1  # the result file's provenance reuses it


def test_the_machine_names_the_simd_numpys_exp_and_log_run_on():
    """``machine`` says what the last digits depend on: with numpy's AVX-512 paths switched off, exp and log run
    on X86_V3 and give other last bits (so the demo's OGRIT scores differ in the fourth digit)."""
    code = ("import hashlib, json, numpy as np; from experiments.provenance import provenance; "
            "x = np.random.default_rng(0).normal(0, 10, 100003); "
            "y = np.concatenate([np.exp(x / 10), np.log(np.abs(x) + 1)]); "
            "print(json.dumps([provenance(0)['machine'], hashlib.sha256(y.tobytes()).hexdigest()]))")
    runs = {}
    for label, off in (("default", None), ("v3", "X86_V4 AVX512_ICL AVX512_SPR")):
        env = {k: v for k, v in os.environ.items() if k != "NPY_DISABLE_CPU_FEATURES"}
        if off:
            env["NPY_DISABLE_CPU_FEATURES"] = off
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env)
        runs[label] = json.loads(out.stdout.strip().splitlines()[-1])
    (m, bits), (m3, bits3) = runs["default"], runs["v3"]
    assert m["arch"] == (platform.machine() or None) and m["numpy_simd"]
    if m["numpy_simd"] == "X86_V4":  # an AVX-512 machine: the switch moves exp/log to AVX2, and their bits
        assert m3["numpy_simd"] == "X86_V3" and bits3 != bits
    else:
        assert m3["numpy_simd"] == m["numpy_simd"]
