"""Model files whose parameters would allocate or spawn without bound (issue 24): every parameter that
sizes memory or threads on load is bounded, the bound is in the one-line error, and nothing is allocated
before the file's tensors are checked. A hypothesis test generates the parameters of every built-in model."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from model_testdata import make_samples

from recognizer.models import ModelError, ModelFileError, load_model, make_model

torch = pytest.importorskip("torch")

from recognizer.models.lstm import LIMITS, MAX_NETWORKS  # noqa: E402

TINY = dict(hidden_size=4, fc_size=6, epochs=3, lr=1e-2, batch_size=10, seed=3)


def _rows(n: int = 40) -> list[dict]:
    return [{"label": k % 2 == 0, "speed": float(k % 7), "sample_id": k // 2, "goal_index": k % 2,
             "target_id": f"t{k // 8}", "time": float((k // 2) % 4), "angle_to_goal": 0.1 * (k % 3)} for k in range(n)]


@pytest.fixture(scope="module")
def lstm_doc(tmp_path_factory) -> dict:
    path = make_model("lstm", **TINY).fit(make_samples(_rows())).save(tmp_path_factory.mktemp("m") / "lstm.json")
    return json.loads(path.read_text())


@pytest.fixture(scope="module")
def docs(tmp_path_factory, lstm_doc) -> dict[str, dict]:
    out = {"lstm": lstm_doc}
    d = tmp_path_factory.mktemp("docs")
    for name in ("ogrit", "grit", "igp2"):
        out[name] = json.loads(make_model(name).fit(make_samples(_rows())).save(d / f"{name}.json").read_text())
    return out


def _write(tmp_path, doc: dict, name: str = "m.json"):
    p = tmp_path / name
    p.write_text(json.dumps(doc))
    return p


@pytest.mark.parametrize("param, value", [("hidden_size", 200_000), ("fc_size", 10 ** 9), ("num_threads", 1_000_000),
                                          ("seed", 2 ** 64), ("epochs", 10 ** 12), ("batch_size", 10 ** 12),
                                          ("hidden_size", 0), ("num_threads", 0)])
def test_lstm_parameters_that_size_memory_or_threads_are_bounded(tmp_path, lstm_doc, param, value):
    lo, hi = LIMITS[param]
    p = _write(tmp_path, {**lstm_doc, "params": {**lstm_doc["params"], param: value}})
    t0 = time.perf_counter()
    with pytest.raises(ModelFileError) as e:
        load_model(p)
    assert time.perf_counter() - t0 < 5.0
    msg = str(e.value)
    assert "\n" not in msg and str(p) in msg and f"{lo} <= {param} <= {hi}" in msg and repr(value) in msg, msg


def test_an_lstm_is_bounded_when_fitted_too():
    with pytest.raises(ModelError, match=r"hidden_size must be an integer 1 <= hidden_size <= 2048"):
        make_model("lstm", hidden_size=200_000).fit(make_samples(_rows()))


def test_too_many_networks_is_a_clear_error(tmp_path, lstm_doc):
    nets = lstm_doc["trees"]["networks"]
    one = next(iter(nets.values()))
    many = {f"type{k}": one for k in range(MAX_NETWORKS + 1)}
    p = _write(tmp_path, {**lstm_doc, "trees": {**lstm_doc["trees"], "networks": many}})
    with pytest.raises(ModelFileError, match=f"1 to {MAX_NETWORKS} networks"):
        load_model(p)
    p = _write(tmp_path, {**lstm_doc, "trees": {**lstm_doc["trees"], "networks": {f"t{k}": one for k in range(3)}}})
    assert len(load_model(p).networks_) == 3  # a few are fine


def test_the_largest_sizes_allocate_nothing_until_the_file_holds_their_tensors(tmp_path, lstm_doc):
    """hidden 2048 / fc 16384 (202 MB a network) in 64 networks whose tensors are absent: the error comes
    from the file's tensors, checked against shapes on torch's meta device, before any network is built
    (peak RSS of a fresh process grows by less than 60 MB; building one network first would add 202 MB)."""
    nets = {f"type{k}": {"tensors": {}} for k in range(MAX_NETWORKS)}
    doc = {**lstm_doc, "params": {**lstm_doc["params"], "hidden_size": 2048, "fc_size": 16384},
           "trees": {**lstm_doc["trees"], "networks": nets}}
    p = _write(tmp_path, doc)
    code = textwrap.dedent(f"""
        import torch
        from recognizer.models import ModelFileError, load_model
        def hwm():
            return [int(l.split()[1]) for l in open("/proc/self/status") if l.startswith("VmHWM")][0]
        before = hwm()
        try:
            load_model({str(p)!r})
        except ModelFileError as e:
            print("error:", e)
        print("grew_kb", hwm() - before)
    """)
    try:
        open("/proc/self/status").close()
    except OSError:
        pytest.skip("no /proc/self/status here")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert "tensors must be" in r.stdout, r.stdout + r.stderr
    grew = int(r.stdout.split("grew_kb")[1])
    assert grew < 60_000, r.stdout


def test_igp2_search_size_is_bounded(tmp_path, docs):
    doc = docs["igp2"]
    p = _write(tmp_path, {**doc, "params": {**doc["params"], "max_expansions": 10 ** 12}})
    with pytest.raises(ModelFileError, match=r"max_expansions <= 100000.*1000000000000"):
        load_model(p)


# --------------------------------------------------------------------------- generated parameters

VALUES = (st.integers(-2 ** 70, 2 ** 70) | st.integers(-3, 3000) | st.floats(allow_nan=True, allow_infinity=True)
          | st.none() | st.booleans() | st.text(max_size=6) | st.lists(st.integers(0, 3), max_size=3))
PROPS = settings(max_examples=120, deadline=None, derandomize=True,
                 suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])


@PROPS
@given(data=st.data())
def test_generated_model_file_parameters_load_or_give_one_line(tmp_path, docs, data):
    """Any value in any parameter of any built-in model's file: a one-line ModelFileError naming the
    file, or a model that loads (quickly) and predicts finite posteriors."""
    name = data.draw(st.sampled_from(sorted(docs)))
    doc = json.loads(json.dumps(docs[name]))
    params = doc["params"]
    keys = sorted(params) + (["hidden_size", "fc_size", "num_threads", "seed"] if name == "lstm" else [])
    for key in data.draw(st.lists(st.sampled_from(keys), min_size=1, max_size=3, unique=True)):
        params[key] = data.draw(VALUES)
    p = tmp_path / "gen.json"
    p.write_text(json.dumps(doc, allow_nan=True))
    t0 = time.perf_counter()
    try:
        model = load_model(p)
    except ModelFileError as e:
        assert str(p) in str(e) and "\n" not in str(e)
        return
    assert time.perf_counter() - t0 < 10.0
    if name == "igp2":  # plans on a query context, not on feature rows
        return
    prob = model.predict_proba(make_samples(_rows(8)))
    assert np.all(np.isfinite(prob)) and math.isclose(float(prob[:2].sum()), 1.0, rel_tol=1e-9)
