"""Broken model plugins never kill a command (issue 24).

The registry is filled when a model is first looked up, never while the command line is built:
``ogrit-sim --help`` and commands that need no model (``scenarios list``) work whatever
``OGRIT_SIM_PLUGINS`` holds, and a command that needs a model gives one line naming the plugin and
the cause, exit code 2. A plugin class is its module and qualified name: one that only shares a
built-in's ``__qualname__`` never replaces it; replacing needs ``register_model(..., replace=True)``.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from importlib.metadata import EntryPoint
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ogrit_sim.cli import main
from recognizer.models import GoalRecognitionModel, ModelError, PluginError, model_class, register_model
from recognizer.models import registry

BASE = """
import numpy as np
from recognizer.models import GoalRecognitionModel, register_model

class Base(GoalRecognitionModel):
    def fit(self, samples, *, valid=None):
        return self
    def likelihood(self, samples, context=None):
        return np.ones(len(samples))
    def _state(self):
        return {}
    def _set_state(self, state, source):
        pass
"""

# plugin module source -> what the one line must say about it
BROKEN = {
    "raises": ("raise RuntimeError('boom at import')\n", r"RuntimeError: boom at import \(.*raises\.py line 1\)"),
    "syntax": ("def f(:\n", r"syntax error in .*syntax\.py line 1"),
    "exits": ("import sys\nsys.exit(5)\n", r"called sys\.exit\(5\) while being imported"),
    "exits_none": ("raise SystemExit\n", r"called sys\.exit\(None\)"),
    "taken": (BASE + "@register_model('ogrit')\nclass Mine(Base):\n    pass\n",
              r"model name 'ogrit' is taken by recognizer\.models\.ogrit\.OGRIT; taken\.Mine cannot take it"),
    "same_qualname": (BASE + "@register_model('ogrit')\nclass OGRIT(Base):\n    pass\n",
                      r"taken by recognizer\.models\.ogrit\.OGRIT; same_qualname\.OGRIT cannot take it"),
    "abstract": ("from recognizer.models import GoalRecognitionModel, register_model\n"
                 "@register_model('half')\nclass Half(GoalRecognitionModel):\n    pass\n",
                 r"abstract\.Half does not implement _set_state, _state, fit, likelihood"),
    "bad_import": ("import no_such_dependency_xyz\n", r"ModuleNotFoundError: No module named 'no_such_dependency_xyz'"),
}


@pytest.fixture()
def plugins(monkeypatch, tmp_path):
    """``use(spec, **modules)``: write the plugin modules into a folder on sys.path and set
    OGRIT_SIM_PLUGINS to ``spec``; the registry is restored afterwards."""
    saved = dict(registry._MODELS)
    monkeypatch.syspath_prepend(str(tmp_path))
    written: list[str] = []

    def use(spec: str, **modules: str) -> None:
        for name, text in modules.items():
            (tmp_path / f"{name}.py").write_text(text)
            written.append(name)
        monkeypatch.setenv(registry.PLUGINS_VARIABLE, spec)
        registry._plugins_loaded = False
        registry._plugin_errors.clear()

    yield use
    registry._MODELS.clear()
    registry._MODELS.update(saved)
    registry._plugins_loaded = False
    registry._plugin_errors.clear()
    for name in written:
        sys.modules.pop(name, None)


def _one_line(capsys) -> str:
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1, err
    return err.strip()


@pytest.mark.parametrize("name", sorted(BROKEN))
def test_a_broken_plugin_is_one_line_for_the_command_that_needs_models(plugins, capsys, tmp_path, name):
    source, pattern = BROKEN[name]
    plugins(name, **{name: source})
    assert main(["--help"]) == 0 and "ogrit-sim" in capsys.readouterr().out
    assert main(["scenarios", "list"]) == 0 and "heckstrasse" in capsys.readouterr().out
    assert main(["train", "--help"]) == 0
    capsys.readouterr()
    code = main(["train", "--samples", str(tmp_path / "none.parquet"), "--out", str(tmp_path / "m.json")])
    line = _one_line(capsys)
    assert code == 2
    assert line.startswith("ogrit-sim train: error: OGRIT_SIM_PLUGINS plugin "), line
    assert f"'{name}'" in line
    import re

    assert re.search(pattern, line), line
    assert not (tmp_path / "m.json").exists()
    # every later lookup says the same, not only the first one
    with pytest.raises(PluginError, match=name):
        model_class("ogrit")
    assert model_class.__module__ == "recognizer.models.registry"


@pytest.mark.parametrize("spec, words", [
    ("nosuch_plugin_xyz", "no module named 'nosuch_plugin_xyz' (importable from the working folder or PYTHONPATH)"),
    ("nosuch_pkg_xyz.sub", "no module named 'nosuch_pkg_xyz'"),
    ("my_models.py", "give the module name 'my_models', not a file name"),
    ("a/b", "not a module name"),
    ("-x", "not a module name"),
])
def test_a_plugin_that_is_not_there_or_not_a_module_name(plugins, capsys, tmp_path, spec, words):
    plugins(spec)
    code = main(["experiment", "within", "--out", str(tmp_path / "run")])
    line = _one_line(capsys)
    assert code == 2 and words in line and line.startswith("ogrit-sim experiment within: error:"), line
    assert not (tmp_path / "run").exists()


def test_every_failing_plugin_is_named_in_the_one_line(plugins):
    plugins("ok_one, raises ,,nosuch_plugin_xyz", ok_one=BASE + "@register_model('ok_one')\nclass One(Base):\n    pass\n",
            raises=BROKEN["raises"][0])
    with pytest.raises(PluginError) as e:
        registry.available_models()
    msg = str(e.value)
    assert "\n" not in msg and "'raises'" in msg and "'nosuch_plugin_xyz'" in msg and "ok_one" not in msg


def test_a_class_that_only_shares_a_built_ins_qualname_never_replaces_it(plugins):
    builtin = model_class("ogrit")
    plugins("same_qualname", same_qualname=BROKEN["same_qualname"][0])
    with pytest.raises(PluginError, match="cannot take it"):
        model_class("ogrit")
    assert registry._MODELS["ogrit"] is builtin


def test_replacing_a_built_in_needs_the_explicit_opt_in_and_says_so(plugins):
    plugins("replaces", replaces=BASE + "@register_model('ogrit', replace=True)\nclass OGRIT(Base):\n    pass\n")
    with pytest.warns(UserWarning, match=r"built-in recognizer\.models\.ogrit\.OGRIT is replaced by replaces\.OGRIT"):
        cls = model_class("ogrit")
    assert cls.__module__ == "replaces"


def test_the_same_class_again_is_harmless_and_a_reloaded_one_is_the_same_model():
    cls = model_class("ogrit")
    assert register_model("ogrit")(cls) is cls
    clone = type(cls.__name__, (cls,), {"__module__": cls.__module__, "__qualname__": cls.__qualname__})
    try:
        assert register_model("ogrit")(clone) is clone  # what importlib.reload(recognizer.models.ogrit) gives
    finally:
        registry._MODELS["ogrit"] = cls


def test_an_entry_point_that_fails_or_takes_a_name_is_named(plugins, monkeypatch):
    plugins("", taken=BROKEN["taken"][0].replace("@register_model('ogrit')\n", ""))
    eps = [EntryPoint("broken", "no_such_ep_module_xyz:Model", registry.ENTRY_POINT_GROUP),
           EntryPoint("ogrit", "taken:Mine", registry.ENTRY_POINT_GROUP)]
    import importlib.metadata

    monkeypatch.setattr(importlib.metadata, "entry_points", lambda group=None: [e for e in eps if e.group == group])
    with pytest.raises(PluginError) as e:
        registry.available_models()
    msg = str(e.value)
    assert "model plugin entry point 'broken' (no_such_ep_module_xyz:Model): ModuleNotFoundError" in msg
    assert "model plugin entry point 'ogrit' (taken:Mine): model name 'ogrit' is taken" in msg


def test_a_good_plugin_still_works(plugins):
    plugins("good_one", good_one=BASE + "@register_model('good_one')\nclass Good(Base):\n    pass\n")
    assert "good_one" in registry.available_models() and model_class("good_one").__module__ == "good_one"
    assert "good_one" not in registry.built_in_models()


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(spec=st.text(max_size=40))
def test_help_works_whatever_the_variable_holds(plugins, capsys, spec):
    if "\x00" in spec:
        spec = spec.replace("\x00", "")
    plugins(spec)
    assert main(["--help"]) == 0
    assert main(["scenarios", "list"]) == 0
    assert main(["train", "--help"]) == 0
    capsys.readouterr()


def test_the_installed_command_with_a_broken_plugin(tmp_path):
    """The console script in a fresh process (the parser is built before main's error handling)."""
    (tmp_path / "exits.py").write_text(BROKEN["exits"][0])
    env = {**os.environ, registry.PLUGINS_VARIABLE: "exits", "PYTHONPATH": str(tmp_path)}
    run = lambda *a: subprocess.run([sys.executable, "-m", "ogrit_sim.cli", *a], capture_output=True,  # noqa: E731
                                    text=True, env=env, cwd=tmp_path, timeout=120)
    r = run("--help")
    assert r.returncode == 0 and "ogrit-sim" in r.stdout, r.stderr
    r = run("scenarios", "list")
    assert r.returncode == 0 and "heckstrasse" in r.stdout, r.stderr
    r = run("train", "--samples", "s.parquet", "--out", "m.json")
    assert r.returncode == 2 and r.stderr.strip() == (
        "ogrit-sim train: error: OGRIT_SIM_PLUGINS plugin 'exits': called sys.exit(5) while being imported"), r.stderr
