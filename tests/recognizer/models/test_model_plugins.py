"""Models as plugins: the registry, scikit-learn's conventions, a user's model from its own file."""

import importlib
import json
import sys
from pathlib import Path

import numpy as np
import pytest
from model_testdata import make_samples

from recognizer.models import (GoalRecognitionModel, ModelError, NotFittedError, available_models, load_model,
                               make_model, register_model)
from recognizer.models.registry import PLUGINS_VARIABLE, reload_plugins

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"


def test_the_base_class_is_abstract():
    with pytest.raises(TypeError):
        GoalRecognitionModel()


def test_constructor_only_stores_and_fit_validates():
    m = make_model("ogrit", max_depth="seven")  # stored as given ...
    assert m.get_params()["max_depth"] == "seven"
    with pytest.raises(ModelError, match="max_depth"):
        m.fit(make_samples([{"label": True}, {"label": False}]))  # ... rejected by fit
    assert m.set_params(max_depth=3) is m and m.max_depth == 3
    with pytest.raises(ModelError, match="no parameter"):
        m.set_params(depth=3)


def test_not_fitted_error_and_learned_attributes_end_in_underscore():
    m = make_model("ogrit")
    with pytest.raises(NotFittedError, match="not fitted"):
        m.predict_proba(make_samples([{"label": True}]))
    m.fit(make_samples([{"label": k % 2 == 0} for k in range(40)]))
    assert m.is_fitted() and [k for k in vars(m) if k.endswith("_")] == ["trees_"]


def test_each_model_declares_its_search():
    from recognizer.models import model_class

    assert model_class("ogrit").search_space().grid == {"ccp_alpha": (1e-3, 3e-4, 1e-4)}
    assert model_class("grit").search_space().per_scenario
    assert model_class("ogrit_oracle").search_space().share_from == "ogrit"
    assert model_class("lstm").search_space().grid == {}
    assert {"explain", "draw", "verify"} <= model_class("ogrit").supports and "draw" not in model_class("lstm").supports


def test_a_taken_name_is_refused():
    with pytest.raises(ModelError, match="taken"):
        @register_model("ogrit")
        class Other(GoalRecognitionModel):  # noqa: F811
            def fit(self, samples, *, valid=None): ...
            def likelihood(self, samples, context=None): ...
            def _state(self): ...
            def _set_state(self, state, source): ...


def test_a_users_model_from_its_own_file_by_environment_variable(monkeypatch, tmp_path):
    monkeypatch.syspath_prepend(str(EXAMPLES))
    monkeypatch.setenv(PLUGINS_VARIABLE, "my_models")
    sys.modules.pop("my_models", None)
    reload_plugins()
    assert "heading_only" in available_models()
    rows = [{"label": lab, "goal_index": gi, "sample_id": k, "angle_to_goal": 0.1 if lab else 1.2}
            for k in range(10) for gi, lab in ((0, True), (1, False))]
    s = make_samples(rows)
    m = make_model("heading_only").fit(s)
    p = m.predict_proba(s)
    assert p[0] == pytest.approx(np.exp(-0.1 / m.scale_) / (np.exp(-0.1 / m.scale_) + np.exp(-1.2 / m.scale_)))
    back = load_model(m.save(tmp_path / "h.json"))
    np.testing.assert_array_equal(back.predict_proba(s), p)
    assert json.loads((tmp_path / "h.json").read_text())["model"] == "heading_only"
    with pytest.raises(ModelError, match="does not support explain"):
        m.explain(s, 0)


def test_a_broken_plugin_is_named(monkeypatch):
    monkeypatch.setenv(PLUGINS_VARIABLE, "no_such_module_xyz")
    with pytest.raises(ModelError, match="no_such_module_xyz"):
        reload_plugins()
    monkeypatch.delenv(PLUGINS_VARIABLE)
    reload_plugins()
    importlib.invalidate_caches()
