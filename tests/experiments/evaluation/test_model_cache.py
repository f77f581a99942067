"""A rerun reuses the trained models whose inputs have not changed, and retrains the others."""

from __future__ import annotations

import numpy as np
import pytest
from model_testdata import two_scenario_table

import experiments.evaluation.model_cache as model_cache
from experiments.evaluation.model_cache import fit_or_reuse, samples_digest


def _fit(tmp_path, train, valid, names=("ogrit", "ogrit_oracle", "grit")):
    return fit_or_reuse(names, train, valid, folder=tmp_path / "models", cache=tmp_path / "cache" / "models",
                        log=lambda s: None)


def test_a_rerun_trains_nothing_and_predicts_the_same(tmp_path, monkeypatch):
    train, valid = two_scenario_table(300, 0), two_scenario_table(200, 1)
    first, sel1 = _fit(tmp_path, train, valid)
    files = {p.name: p.read_bytes() for p in (tmp_path / "models").iterdir()}

    def no_training(*a, **k):
        raise AssertionError("a model with unchanged inputs was trained again")

    monkeypatch.setattr(model_cache, "fit_model", no_training)
    again, sel2 = _fit(tmp_path, train, valid)
    assert {n: s.to_dict() for n, s in sel1.items()} == {n: s.to_dict() for n, s in sel2.items()}
    for name in first:
        assert np.array_equal(first[name].predict_proba(valid), again[name].predict_proba(valid))
    assert {p.name: p.read_bytes() for p in (tmp_path / "models").iterdir()} == files


def test_changed_samples_or_a_changed_model_file_retrain(tmp_path):
    train, valid = two_scenario_table(300, 0), two_scenario_table(200, 1)
    _fit(tmp_path, train, valid, names=("ogrit",))
    trained = []
    real = model_cache.fit_model

    def counting(name, *a, **k):
        trained.append(name)
        return real(name, *a, **k)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(model_cache, "fit_model", counting)
        _fit(tmp_path, two_scenario_table(300, 2), valid, names=("ogrit",))  # other training samples
        assert trained == ["ogrit"]
        (tmp_path / "models" / "ogrit.json").write_text("{}")  # a model file that is not the one trained
        _fit(tmp_path, two_scenario_table(300, 2), valid, names=("ogrit",))
        assert trained == ["ogrit", "ogrit"]


def test_the_samples_digest_sees_every_column():
    t = two_scenario_table(50, 0)
    cols = dict(t.columns)
    cols["speed"] = cols["speed"].copy()
    cols["speed"][3] += 1e-9
    from recognizer.samples import Samples

    assert samples_digest(t) == samples_digest(two_scenario_table(50, 0))
    assert samples_digest(t) != samples_digest(Samples(cols))


@pytest.mark.parametrize("manifest", [b"\xff\xfe not utf-8", b"[1, 2]", b"[" * 100_000, None])
def test_a_manifest_that_is_not_ours_retrains_not_a_traceback(tmp_path, manifest):
    """A model manifest that is not UTF-8, not a JSON object, nested too deeply or of another version
    (no 'selection'): the model is trained again (issue 24)."""
    import json

    train, valid = two_scenario_table(300, 0), two_scenario_table(200, 1)
    _fit(tmp_path, train, valid, names=("ogrit",))
    path = tmp_path / "cache" / "models" / "ogrit.json"
    if manifest is None:
        meta = json.loads(path.read_text())
        del meta["selection"]
        manifest = json.dumps(meta).encode()
    path.write_bytes(manifest)
    trained = []
    real = model_cache.fit_model

    def counting(name, *a, **k):
        trained.append(name)
        return real(name, *a, **k)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(model_cache, "fit_model", counting)
        models, _ = _fit(tmp_path, train, valid, names=("ogrit",))
    assert trained == ["ogrit"] and models["ogrit"].is_fitted()


def per_target(s):
    """One target per query, so each query is a sequence of its own (as the LSTM needs)."""
    from recognizer.samples import Samples

    cols = dict(s.columns)
    cols["target_id"] = np.array([f"t{i}" for i in s["sample_id"]], dtype=object)
    return Samples(cols)


def test_training_processes_give_the_same_model_and_count_in_its_cpu_time(tmp_path):
    pytest.importorskip("torch")
    train, valid = per_target(two_scenario_table(120, 0)), per_target(two_scenario_table(60, 1))
    params = {"lstm": {"hidden_size": 8, "fc_size": 16, "epochs": 3}}
    files, cpu = {}, {}
    for jobs in (1, 2):
        out = tmp_path / f"jobs{jobs}"
        fit_or_reuse(["lstm"], train, valid, folder=out / "models", cache=out / "cache", params=params,
                     log=lambda s: None, jobs=jobs)
        files[jobs] = (out / "models" / "lstm.json").read_bytes()
        cpu[jobs] = model_cache.training_cpu(out / "cache")["lstm"]
    assert files[1] == files[2]  # two goal types trained in two processes: the same file
    assert cpu[2] > 0.5 * cpu[1] > 0.0  # the processes' CPU time counts (this process alone spends ~none)


def test_a_run_killed_while_the_lstm_trains_resumes_its_last_epoch(tmp_path, monkeypatch):
    """The LSTM trains with a checkpoint folder under the cache: a rerun after a kill resumes it,
    gives the file an uninterrupted run writes (but for its resumption record), counts the killed
    process's CPU, and deletes the checkpoint once the model is saved."""
    pytest.importorskip("torch")
    import json

    import recognizer.models.lstm as lstm_mod

    train, valid = per_target(two_scenario_table(120, 0)), per_target(two_scenario_table(60, 1))
    params = {"lstm": {"hidden_size": 8, "fc_size": 16, "epochs": 4, "patience": 100}}
    run = lambda out: fit_or_reuse(["lstm"], train, valid, folder=out / "models",  # noqa: E731
                                   cache=out / "cache", params=params, log=lambda s: None)
    whole = run(tmp_path / "whole")[0]["lstm"]
    real, calls = lstm_mod.bucketed_batches, []

    def killed_in_epoch_3(*a, **k):
        calls.append(1)
        if len(calls) == 3:
            raise KeyboardInterrupt
        return real(*a, **k)

    monkeypatch.setattr(lstm_mod, "bucketed_batches", killed_in_epoch_3)
    with pytest.raises(KeyboardInterrupt):
        run(tmp_path / "killed")
    ckpt = list((tmp_path / "killed" / "cache" / "checkpoints").glob("lstm-*/*.pt"))
    assert len(ckpt) == 1  # the first goal type's network, after its second epoch
    monkeypatch.setattr(lstm_mod, "bucketed_batches", real)
    resumed = run(tmp_path / "killed")[0]["lstm"]
    for g, net in whole.networks_.items():
        a, b = net.state_dict(), resumed.networks_[g].state_dict()
        assert all(torch_equal(a[k], b[k]) for k in a), g
    first = sorted(whole.networks_)[0]
    assert resumed.history_[first]["resumed_after_epoch"] == 2 and resumed.earlier_cpu_s > 0
    meta = json.loads((tmp_path / "killed" / "cache" / "lstm.json").read_text())
    assert meta["cpu_s"] >= resumed.earlier_cpu_s
    assert not (tmp_path / "killed" / "cache" / "checkpoints").exists() or \
        not any((tmp_path / "killed" / "cache" / "checkpoints").iterdir())


def torch_equal(a, b) -> bool:
    import torch

    return bool(torch.equal(a, b))
