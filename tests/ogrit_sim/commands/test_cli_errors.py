"""The command line's errors: one hierarchy, one line, exit code 2, nothing written.

Every CLI number and output path is checked while parsing (``ogrit_sim.commands.args``):
``--rate inf``, ``--seed -3``, ``--seed 2**70``, ``goals --x nan``, an output folder that
is a file, an output file that is a folder, a folder we may not write into. The CLI runs
in-process (``main([...])``).
"""

from __future__ import annotations

import contextlib
import importlib
import io
import os
import tempfile
import warnings
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ogrit_sim.cli import error_line, main
from recognizer.errors import OgritSimError

# (module, class, the base it had before OgritSimError: kept so `except ValueError` still works)
ERROR_CLASSES = [
    ("recognizer.models", "ModelError", ValueError), ("recognizer.models", "ModelFileError", ValueError),
    ("recognizer.samples", "SamplesError", ValueError), ("recognizer.occlusion.history", "HistoryError", LookupError),
    ("recognizer.trees.arrays", "TreeError", ValueError), ("recognizer.scenario", "ScenarioError", ValueError),
    ("recognizer.verification.propositions", "PropositionError", ValueError), ("recognizer.features.extractor", "FeatureError", ValueError),
    ("recognizer.occlusion.detector", "OcclusionError", ValueError), ("recognizer.map.road_map", "MapError", ValueError),
    ("recognizer.pipeline", "RecognizerError", ValueError),
    ("recognizer.models.sequences", "LSTMError", ValueError), ("recognizer.models", "NotFittedError", ValueError),
    ("recognizer.features.queries", "QueryError", ValueError), ("recognizer.features.context", "ContextError", ValueError),
    ("recognizer.map.netfile", "NetworkFileError", ValueError),
    ("recognizer.baselines.igp2", "IGP2Error", ValueError),
    ("ogrit_sim.bridge.sumo_home", "SumoNotFoundError", RuntimeError),
    ("ogrit_sim.recordings", "RecordingError", ValueError), ("ogrit_sim.bridge.simulation", "SimulationError", RuntimeError),
    ("ogrit_sim.replay", "ReplayError", ValueError), ("ogrit_sim.demand.generation", "DemandError", ValueError),
    ("ogrit_sim.networks.build", "NetworkBuildError", RuntimeError),
    ("experiments.data.extract", "ExtractionError", ValueError), ("experiments.evaluation.metrics", "MetricsError", ValueError),
    ("experiments.evaluation.training", "TrainingError", ValueError), ("experiments.data.sources", "SourceError", ValueError),
    ("experiments.data.cache", "CacheError", RuntimeError),
]


@pytest.mark.parametrize("module,name,old_base", ERROR_CLASSES, ids=[c[1] for c in ERROR_CLASSES])
def test_every_user_error_derives_from_the_one_base(module, name, old_base):
    cls = getattr(importlib.import_module(module), name)
    assert issubclass(cls, OgritSimError) and issubclass(cls, old_base)
    assert cls("x").exit_code == 2


def test_the_one_mapper_makes_one_line():
    from recognizer.models import ModelError

    assert error_line("ogrit-sim train", ModelError("a.json: bad\n  key 'x'\n")) == "ogrit-sim train: error: a.json: bad; key 'x'"
    e = PermissionError(13, "Permission denied", "/data/out")
    assert error_line("ogrit-sim map", e) == "ogrit-sim map: error: /data/out: Permission denied"
    e = IsADirectoryError(21, "Is a directory", "/d/.a.csv.x1.tmp.csv", None, "/d/a.csv")  # os.replace(tmp, target)
    assert error_line("ogrit-sim simulate", e) == "ogrit-sim simulate: error: /d/a.csv: Is a directory"


@pytest.mark.sumo
def test_simulate_onto_a_folder_named_like_its_file(tmp_path, capsys):
    (tmp_path / "07_tracks.csv").mkdir()
    assert main(SIM + ["--duration", "2", "--recording-id", "7", "--out", str(tmp_path)]) == 2
    _one_line_error(capsys, "simulate", f"{tmp_path / '07_tracks.csv'}: Is a directory")
    assert [p.name for p in tmp_path.iterdir()] == ["07_tracks.csv"]


def test_debug_variable_gives_the_traceback(monkeypatch, capsys):
    from recognizer.scenario import ScenarioError

    assert main(["goals", "atlantis", "--x", "0", "--y", "0", "--heading-deg", "0"]) == 2
    assert capsys.readouterr().err.startswith("ogrit-sim goals: error: unknown scenario 'atlantis'")
    monkeypatch.setenv("OGRIT_SIM_DEBUG", "1")
    with pytest.raises(ScenarioError):
        main(["goals", "atlantis", "--x", "0", "--y", "0", "--heading-deg", "0"])


def _one_line_error(capsys, command: str, *needles: str) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith(f"ogrit-sim {command}: error: "), err
    for n in needles:
        assert n in err, (n, err)
    return err


SIM = ["simulate", "heckstrasse", "--duration", "5", "--seed", "0", "--quiet"]


@pytest.mark.parametrize("flag,value", [("--rate", "inf"), ("--duration", "inf"), ("--duration", "nan"),
                                        ("--seed", "-3"), ("--seed", str(2 ** 70)), ("--seed", str(2 ** 31)),
                                        ("--duration", "-5"), ("--rate", "0")])
def test_simulate_bad_numbers(tmp_path, capsys, flag, value):
    out = tmp_path / "out"
    assert main(SIM + ["--out", str(out), f"{flag}={value}"]) == 2
    _one_line_error(capsys, "simulate", f"argument {flag}", repr(value))
    assert not out.exists()


def test_goals_nan_gives_only_the_error(capsys):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        assert main(["goals", "heckstrasse", "--x", "nan", "--y", "0", "--heading-deg", "0"]) == 2
    assert caught == []
    _one_line_error(capsys, "goals", "argument --x", "'nan'")


def test_largest_seed_is_accepted():
    from ogrit_sim.commands.args import SEED_LIMIT, seed_int

    assert seed_int(str(SEED_LIMIT - 1)) == 2 ** 31 - 1


# ----------------------------------------------------------------- output paths

@pytest.fixture
def a_file(tmp_path) -> Path:
    f = tmp_path / "taken"
    f.write_text("not a folder")
    return f


def _tree(root: Path) -> list[str]:
    return sorted(str(p.relative_to(root)) for p in root.rglob("*"))


@pytest.mark.parametrize("argv", [
    ["simulate", "heckstrasse", "--duration", "5", "--seed", "0", "--out", "{file}"],
    ["simulate", "heckstrasse", "--duration", "5", "--seed", "0", "--out", "{file}/sub"],
    ["experiment", "within", "--out", "{file}"],
    ["experiment", "verify", "--out", "{file}/deeper/still"],
    ["demo", "--out", "{file}"],
    ["map", "heckstrasse", "--out", "{file}/x.png"],
    ["verify", "m.json", "--json-out", "{file}/v.json"],
], ids=["simulate", "simulate-under", "within", "verify-under", "demo", "map-under", "verify-json-under"])
def test_a_file_where_a_folder_is_expected(tmp_path, a_file, capsys, argv):
    before = _tree(tmp_path)
    argv = [a.format(file=a_file) for a in argv]
    assert main(argv) == 2
    command = argv[0] if argv[0] != "experiment" else f"experiment {argv[1]}"
    _one_line_error(capsys, command, str(a_file), "is a file")
    assert _tree(tmp_path) == before and a_file.read_text() == "not a folder"


@pytest.mark.parametrize("argv", [
    ["map", "heckstrasse", "--out", "{dir}"],
    ["verify", "m.json", "--json-out", "{dir}"],
    ["goals", "heckstrasse", "--x", "0", "--y", "0", "--heading-deg", "0", "--json-out", "{dir}"],
    ["train", "--samples", "s.parquet", "--out", "{dir}"],
    ["draw-tree", "m.json", "--goal-type", "exit-left", "--out", "{dir}"],
], ids=["map", "verify", "goals", "train", "draw-tree"])
def test_a_folder_where_a_file_is_expected(tmp_path, capsys, argv):
    folder = tmp_path / "folder"
    folder.mkdir()
    argv = [a.format(dir=folder) for a in argv]
    assert main(argv) == 2
    _one_line_error(capsys, argv[0], str(folder), "is a folder, expected a file")
    assert list(folder.iterdir()) == []


def test_deprecated_json_path_to_a_folder(tmp_path, capsys):
    folder = tmp_path / "folder"
    folder.mkdir()
    assert main(["verify", "m.json", "--json", str(folder)]) == 2
    err = capsys.readouterr().err.splitlines()
    assert "deprecated" in err[0] and "--json-out" in err[0]
    assert err[1].startswith("ogrit-sim verify: error: argument --json: ") and "is a folder" in err[1]


@pytest.mark.parametrize("argv", [
    ["simulate", "heckstrasse", "--duration", "5", "--seed", "0", "--out", "{ro}/rec"],
    ["experiment", "within", "--out", "{ro}"],
    ["map", "heckstrasse", "--out", "{ro}/x.png"],
    ["verify", "m.json", "--json-out", "{ro}/v.json"],
], ids=["simulate", "experiment", "map", "verify"])
def test_a_folder_we_may_not_write_into(tmp_path, capsys, monkeypatch, argv):
    ro = tmp_path / "ro"
    ro.mkdir()
    if os.geteuid() == 0:  # root writes anywhere: pretend to be a user without write permission on `ro`
        import ogrit_sim.commands.args as args_mod

        real = os.access
        monkeypatch.setattr(args_mod.os, "access", lambda p, mode: False if Path(p) == ro else real(p, mode))
    else:
        ro.chmod(0o555)
    try:
        argv = [a.format(ro=ro) for a in argv]
        assert main(argv) == 2
        command = argv[0] if argv[0] != "experiment" else f"experiment {argv[1]}"
        _one_line_error(capsys, command, f"folder {ro} is not writable")
        assert list(ro.iterdir()) == []
    finally:
        ro.chmod(0o755)


def test_a_folder_we_may_not_look_into(tmp_path, capsys, monkeypatch):
    secret = tmp_path / "secret"
    real = Path.exists

    def exists(self, *a, **k):
        if self == secret / "out":
            raise PermissionError(13, "Permission denied", str(self))
        return real(self, *a, **k)

    monkeypatch.setattr(Path, "exists", exists)
    assert main(SIM + ["--out", str(secret / "out")]) == 2
    _one_line_error(capsys, "simulate", f"argument --out: {secret / 'out'}: Permission denied")


# ----------------------------------------------------------------- commands without their action

@pytest.mark.parametrize("argv,shows", [(["networks"], "build"), (["experiment"], "within")])
def test_a_group_without_its_action_prints_help_and_exits_2(capsys, argv, shows):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"usage: ogrit-sim {argv[0]}") and shows in err


# ----------------------------------------------------------------- property: bad numbers never pass

FINITE_BAD = ["nan", "NaN", "inf", "-inf", "Infinity", "1e400", "-1e999", "", "1,5", "twelve"]


def _bad(kind: str):
    nonfinite = st.sampled_from(FINITE_BAD)
    if kind == "finite":
        return nonfinite
    if kind == "positive":
        return nonfinite | st.floats(max_value=0.0, allow_nan=False, allow_infinity=False).map(repr)
    if kind == "nonnegative":
        return nonfinite | st.floats(max_value=-1e-300, allow_nan=False, allow_infinity=False).map(repr)
    if kind == "count":
        return st.integers(max_value=0).map(str) | st.sampled_from(["1.5", "inf", "nan", "3e2", "", "x"])
    assert kind == "seed"
    return (st.integers(max_value=-1) | st.integers(min_value=2 ** 31, max_value=2 ** 200)).map(str) \
        | st.sampled_from(["1.5", "inf", "nan", "2**70", ""])


# command prefix (without the bad flag), then (flag, kind) of each numeric flag
CASES = {
    "simulate": (["simulate", "heckstrasse", "--duration", "5", "--seed", "0", "--out", "{out}"],
                 [("--duration", "positive"), ("--rate", "positive"), ("--seed", "seed")]),
    "goals": (["goals", "heckstrasse", "--x", "86", "--y", "-56", "--heading-deg", "143", "--json-out",
               "{out}/goals.json"],
              [("--x", "finite"), ("--y", "finite"), ("--heading-deg", "finite"), ("--max-depth", "count")]),
    "experiment within": (["experiment", "within", "--out", "{out}"],
                          [("--jobs", "count"), ("--seed", "seed"), ("--duration", "positive"),
                           ("--warmup", "nonnegative"), ("--rate", "positive"), ("--max-recordings", "count"),
                           ("--max-egos", "count")]),
    "experiment verify": (["experiment", "verify", "--out", "{out}"], [("--timeout", "positive")]),
    "demo": (["demo", "--out", "{out}"], [("--jobs", "count"), ("--seed", "seed")]),
}


@st.composite
def bad_command(draw):
    name = draw(st.sampled_from(sorted(CASES)))
    prefix, flags = CASES[name]
    flag, kind = draw(st.sampled_from(flags))
    return name, prefix, flag, draw(_bad(kind))


@settings(max_examples=150, deadline=None)
@given(bad_command())
def test_bad_numbers_exit_2_with_one_line_and_write_nothing(case):
    name, prefix, flag, value = case
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "out"
        argv = [a.format(out=out) for a in prefix] + [f"{flag}={value}"]
        err, stdout = io.StringIO(), io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(stdout), \
                warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            code = main(argv)
        text = err.getvalue()
        assert code == 2, (argv, text)
        assert text.count("\n") == 1 and text.startswith(f"ogrit-sim {name}: error: argument {flag}: "), text
        assert stdout.getvalue() == "" and caught == []
        assert list(Path(tmp).iterdir()) == []


@pytest.mark.parametrize("module", ["recognizer.errors", "ogrit_sim.commands.args"])
def test_docstring_examples(module):
    import doctest

    res = doctest.testmod(importlib.import_module(module))
    assert res.attempted > 0 and res.failed == 0


@pytest.mark.parametrize("value", ["0\x1e0", "a\u2028b", "x\ny", "x\rfog", "\x1c", "q\x85"])
def test_a_value_with_a_line_break_is_typed_back_on_one_line(tmp_path, capsys, value):
    """argparse echoes the bad value: a record separator or U+2028 in it split the error line in two for
    any reader that splits lines as Python does (issue 24; found by the generated stress flags)."""
    assert main(["experiment", "stress", "--out", str(tmp_path / "s"), "--kinds", value]) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and "unknown occluder kind" in err, repr(err)
    assert not (tmp_path / "s").exists()
