"""The experiment registry: modules found by their decorator, subcommands built from it,
shared flags defined once, a new experiment is one file."""

from __future__ import annotations

import sys
import textwrap

import pytest

import experiments
from experiments import registry
from experiments.config import run_config
from experiments.registry import SHARED_FLAGS, register_experiment
from ogrit_sim.cli import build_parser, main


@pytest.fixture
def clean_registry(monkeypatch):
    """A registry that forgets what a test registers (and re-discovers on demand)."""
    monkeypatch.setattr(registry, "_REGISTRY", dict(registry.experiments()))
    monkeypatch.setattr(registry, "_SKIPPED", dict(registry.skipped()))
    return registry


def _subcommands(parser, *path):
    for name in path:
        sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
        parser = sub.choices[name]
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    return sub.choices


def test_the_shipped_experiments_are_registered_and_are_the_cli():
    exps = registry.experiments()
    assert {"within", "cross-dataset", "speed", "verify", "demo"} <= set(exps)
    assert exps["within"].module == "experiments.runners.within" and exps["speed"].module == "experiments.runners.speed"
    parser = build_parser()
    assert set(_subcommands(parser, "experiment")) == set(exps)
    assert "demo" in _subcommands(parser)  # command=True: also `ogrit-sim demo`


def test_shared_flags_are_the_same_everywhere():
    parser = build_parser()
    exps = _subcommands(parser, "experiment")
    flags = {name: {o for a in p._actions for o in a.option_strings} for name, p in exps.items()}
    shared = {"--out", "--jobs", "--seed", "--traffic", "--recordings", "--replay", "--duration",
              "--max-recordings", "--max-egos", "--models", "--executor", "--rate", "--warmup", "--quiet"}
    for name in ("within", "speed", "verify", "cross-dataset"):
        assert shared <= flags[name], name
    assert "--scenarios" in flags["within"] and "--scenarios" not in flags["cross-dataset"]
    assert "--timeout" in flags["verify"] and "--timeout" not in flags["within"]
    assert flags["demo"] == {"-h", "--help", "--out", "--jobs", "--seed", "--executor", "--ray-address", "--quiet",
                             "--overlay"}
    assert all("--overlay" in f for f in flags.values())  # every experiment loads its scenarios with the overlays


def test_run_config_from_the_flags(tmp_path):
    args = build_parser().parse_args(["experiment", "within", "--out", str(tmp_path), "--seed", "5",
                                      "--max-egos", "2", "--duration", "60", "--rate", "900", "--warmup", "0",
                                      "--max-recordings", "1", "--models", "ogrit,grit", "--jobs", "3",
                                      "--scenarios", "heckstrasse", "--quiet"])
    cfg = run_config(args)
    assert (cfg.out, cfg.n_jobs, cfg.max_recordings, cfg.models, cfg.scenarios, cfg.progress) == \
        (tmp_path, 3, 1, ("ogrit", "grit"), ("heckstrasse",), False)
    t = cfg.traffic
    assert (t.kind, t.duration, t.warmup, t.seed, t.rate, t.replay) == ("simulated", 60.0, 0.0, 5, 900.0, False)
    assert (cfg.extraction.max_egos_per_step, cfg.extraction.seed) == (2, 5)


def test_a_registered_experiment_becomes_a_subcommand(clean_registry, tmp_path, capsys):
    seen = {}

    def add_arguments(parser):
        parser.add_argument("--levels", type=int, default=4)

    @register_experiment("toy", help="a toy", arguments=add_arguments, flags=("out", "seed"))
    def run(args):
        seen.update(vars(args))
        return {"table": "| toy | 1 |", "checks": ["PASS toy"]}

    assert main(["experiment", "toy", "--out", str(tmp_path / "o"), "--levels", "2", "--seed", "9"]) == 0
    assert (seen["levels"], seen["seed"], seen["out"]) == (2, 9, tmp_path / "o")
    out = capsys.readouterr().out
    assert out.splitlines()[1:] == ["| toy | 1 |", "PASS toy", "", f"results in {tmp_path / 'o'}"]
    assert main(["experiment", "toy", "--out", str(tmp_path), "--jobs", "2"]) == 2  # a flag it did not take
    assert capsys.readouterr().err.startswith("ogrit-sim experiment toy: error: unrecognized arguments: --jobs 2")


def test_user_errors_of_an_experiment_are_one_line(clean_registry, tmp_path, capsys):
    from experiments.evaluation.training import TrainingError

    @register_experiment("failing", flags=("out",))
    def run(args):
        raise TrainingError("heckstrasse: no training rows\n(check --max-recordings)")

    @register_experiment("denied", flags=("out",))
    def run2(args):
        raise PermissionError(13, "Permission denied", str(args.out / "x.json"))

    assert main(["experiment", "failing", "--out", str(tmp_path)]) == 2
    assert capsys.readouterr().err == ("ogrit-sim experiment failing: error: heckstrasse: no training rows; "
                                       "(check --max-recordings)\n")
    assert main(["experiment", "denied", "--out", str(tmp_path)]) == 2
    assert capsys.readouterr().err == f"ogrit-sim experiment denied: error: {tmp_path / 'x.json'}: Permission denied\n"


def test_module_add_arguments_and_a_config_run(clean_registry, tmp_path, monkeypatch, capsys):
    import types

    mod = types.ModuleType("experiments.toy_cfg")
    mod.add_arguments = lambda parser: parser.add_argument("--level", type=int, default=1)
    monkeypatch.setitem(sys.modules, "experiments.toy_cfg", mod)
    got = {}

    def run(cfg):
        got["cfg"] = cfg
        return None  # nothing to print but the footer

    run.__module__ = "experiments.toy_cfg"
    register_experiment("toy-cfg", flags=("out", "seed", "max_egos"))(run)
    assert main(["experiment", "toy-cfg", "--out", str(tmp_path), "--seed", "3", "--max-egos", "4",
                 "--level", "2"]) == 0
    cfg = got["cfg"]
    assert (cfg.out, cfg.traffic.seed, cfg.extraction.max_egos_per_step, cfg.n_jobs) == (tmp_path, 3, 4, 1)
    assert capsys.readouterr().out.strip() == f"results in {tmp_path}"


def test_registration_mistakes_are_caught(clean_registry):
    with pytest.raises(ValueError, match="unknown shared flag.*--nope|unknown shared flag"):
        register_experiment("bad", flags=("out", "nope"))
    with pytest.raises(ValueError, match="registered twice"):
        register_experiment("within")(lambda args: {})


def test_a_new_module_is_found_by_its_decorator(clean_registry, tmp_path, monkeypatch, capsys):
    (tmp_path / "toy_levels.py").write_text(textwrap.dedent('''
        from experiments.registry import register_experiment

        @register_experiment("toy-levels", help="found by discovery", flags=("out",))
        def run(args):
            return {"table": "levels", "footer": "done"}
    '''))
    (tmp_path / "needs_missing.py").write_text(textwrap.dedent('''
        import package_that_is_not_installed_xyz
        from experiments.registry import register_experiment

        @register_experiment("never")
        def run(args):
            return {}
    '''))
    (tmp_path / "plain_helper.py").write_text("raise RuntimeError('not an experiment: never imported')\n")
    monkeypatch.setattr(experiments, "__path__", [*experiments.__path__, str(tmp_path)])
    monkeypatch.setattr(registry, "_discovered", False)
    for m in ("experiments.toy_levels", "experiments.needs_missing"):
        monkeypatch.delitem(sys.modules, m, raising=False)
    assert "toy-levels" in registry.experiments() and "never" not in registry.experiments()
    assert registry.skipped()["experiments.needs_missing"] == "package_that_is_not_installed_xyz"
    assert main(["experiment", "toy-levels", "--out", str(tmp_path / "o")]) == 0
    assert capsys.readouterr().out.split() == ["levels", "done"]


def test_shared_flag_names_are_the_cli_table():
    from ogrit_sim.commands.experiment import _SHARED

    assert set(_SHARED) == set(SHARED_FLAGS)


def test_demo_and_within_are_wired_to_their_runners(tmp_path, monkeypatch, capsys):
    import experiments.runners.demo
    import experiments.runners.common

    calls = {}

    def fake_demo(out, **kw):
        calls["demo"] = (out, kw)
        return {"table": "T", "checks": ["PASS x"], "seconds": 3.2}

    monkeypatch.setattr(experiments.runners.demo, "run_demo", fake_demo)
    assert main(["demo", "--out", str(tmp_path / "d"), "--jobs", "1", "--seed", "4", "--quiet"]) == 0
    out, kw = calls["demo"]
    assert out == tmp_path / "d" and (kw["n_jobs"], kw["seed"], kw["progress"]) == (1, 4, False)
    assert capsys.readouterr().out.splitlines()[-1] == f"3 s; report: {tmp_path / 'd' / 'report.md'}"

    for name, fn in (("within", "run_within"), ("cross-dataset", "run_cross_dataset"), ("verify", "run_verify")):
        monkeypatch.setattr(experiments.runners.common, fn,
                            lambda cfg, _n=name, **kw: calls.update({_n: (cfg, kw)}) or {"table": _n})
    monkeypatch.setattr("experiments.runners.speed.run_speed", lambda cfg, **kw: calls.update({"speed": (cfg, kw)}) or
                        {"table": "speed"})
    for name in ("within", "cross-dataset", "verify", "speed"):
        assert main(["experiment", name, "--out", str(tmp_path / name), "--seed", "11", "--quiet"]) == 0
        cfg, kw = calls[name]
        assert cfg.out == tmp_path / name and cfg.traffic.seed == 11 and cfg.extraction.seed == 11
        assert capsys.readouterr().out.splitlines()[1] == name
    assert calls["verify"][1] == {"timeout_s": 60.0}
    assert calls["speed"][1] == {"cpu": False}
    assert main(["experiment", "speed", "--out", str(tmp_path / "s"), "--cpu", "--quiet"]) == 0
    assert calls["speed"][1] == {"cpu": True}
