"""Bad model files: a clear ModelFileError naming the file, never a crash deep inside (issue: bad input)."""

import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from model_testdata import make_samples

from recognizer.models import ModelFileError, load_model, make_model


@pytest.fixture(scope="module")
def good_doc(tmp_path_factory):
    rows = [{"label": k % 3 == 0, "speed": float(k % 7), "sample_id": k // 2, "goal_index": k % 2}
            for k in range(120)]
    path = make_model("ogrit", ccp_alpha=1e-4).fit(make_samples(rows)).save(
        tmp_path_factory.mktemp("m") / "good.json")
    return json.loads(path.read_text())


def test_deeply_nested_json_is_a_model_file_error(tmp_path):
    p = tmp_path / "deep.json"
    p.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(ModelFileError, match="deep.json: JSON nested deeper than"):
        load_model(p)


def test_a_parameter_of_the_wrong_type_is_a_model_file_error(tmp_path, good_doc):
    p = tmp_path / "seven.json"
    p.write_text(json.dumps({**good_doc, "params": {**good_doc["params"], "max_depth": "seven"}}))
    with pytest.raises(ModelFileError, match="seven.json: .*max_depth must be an integer"):
        load_model(p)


JSON = st.recursive(st.none() | st.booleans() | st.integers(-10**20, 10**20) | st.floats(allow_nan=False)
                    | st.text(max_size=8), lambda c: st.lists(c, max_size=4) | st.dictionaries(st.text(max_size=6), c,
                                                                                              max_size=4),
                    max_leaves=12)


def _paths(doc, prefix=()):
    """Every (path, value) of a JSON document."""
    yield prefix, doc
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(doc, list) and doc:
        yield from _paths(doc[0], prefix + (0,))


@settings(max_examples=150, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_any_mutated_model_file_loads_to_finite_predictions_or_is_a_clear_error(tmp_path, good_doc, data):
    paths = [p for p, _ in _paths(good_doc) if p]
    path = data.draw(st.sampled_from(paths))
    doc = json.loads(json.dumps(good_doc))
    node = doc
    for k in path[:-1]:
        node = node[k]
    if data.draw(st.booleans()) and isinstance(node, dict):
        del node[path[-1]]
    else:
        node[path[-1]] = data.draw(JSON)
    f = tmp_path / "mutated.json"
    f.write_text(json.dumps(doc))
    try:
        model = load_model(f)
    except ModelFileError as e:
        assert str(f) in str(e) and "\n" not in str(e)
        return
    p = model.predict_proba(make_samples([{"speed": 3.0, "sample_id": 0, "goal_index": g} for g in (0, 1)]))
    assert np.all(np.isfinite(p)) and p.sum() == pytest.approx(1.0)
