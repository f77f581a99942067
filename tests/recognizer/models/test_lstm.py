"""The LSTM baseline: sequences built from a samples table (grouping, time order,
missing = -1), learning a separable toy problem, posteriors, determinism, files."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from recognizer.models import GoalRecognitionModel, ModelFileError, UNSEEN_LIKELIHOOD
from recognizer.samples import COLUMNS, Samples
from recognizer.schema import ALL_FEATURES, POSSIBLY_MISSING

torch = pytest.importorskip("torch")

from recognizer.models.lstm import (BUCKET_POOL, MISSING_VALUE, LSTMError, LSTMModel, bucketed_batches,  # noqa: E402
                                    sequence_index)

TINY = dict(hidden_size=8, fc_size=16, epochs=30, lr=1e-2, batch_size=10, seed=3)


# ----------------------------------------------------------------- tables
def table(rows: list[dict]) -> Samples:
    """A valid Samples table; every column a row does not name gets a constant."""
    defaults = {"sample_id": 0, "scenario": "toyville", "recording": "00", "ego_id": "ego", "target_id": "t0",
                "time": 0.0, "fraction": 0.5, "goal_index": 0, "goal_type": "straight-on", "goal_x": 0.0,
                "goal_y": 0.0, "label": False, **{f: 0.0 for f in ALL_FEATURES}, "speed": 8.0}
    cols = {c: [{**defaults, **r}[c] for r in rows] for c in COLUMNS}
    return Samples(cols, source="<lstm test>")


def toy(n_targets: int, seed: int, steps: int = 4, gtype: str = "straight-on", prefix: str = "t") -> Samples:
    """Two goals per query; the true goal has angle_to_goal ~ 0, the other ~ 1 rad."""
    rng = np.random.default_rng(seed)
    rows, sid = [], 0
    for k in range(n_targets):
        true = k % 2
        for step in range(steps):
            for g in range(2):
                angle = rng.normal(0.0, 0.1) + (0.0 if g == true else 1.0)
                rows.append({"sample_id": sid, "target_id": f"{prefix}{k}", "time": float(step), "goal_index": g,
                             "goal_type": gtype, "label": g == true, "angle_to_goal": angle,
                             "speed": rng.uniform(5.0, 10.0)})
            sid += 1
    return table(rows)


@pytest.fixture(scope="module")
def toy_model() -> LSTMModel:
    return LSTMModel(**TINY).fit(toy(30, seed=0))


# ----------------------------------------------------------------- interface
def test_module_imports_without_torch():
    code = ("import sys; sys.modules['torch'] = None\n"
            "from recognizer.models.lstm import LSTMModel, LSTMError\n"
            "m = LSTMModel(hidden_size=4)\n"
            "try:\n    m.likelihood(None)\nexcept LSTMError as e:\n    print('refused:', e)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert "refused" in out.stdout and "not fitted" in out.stdout
    code = ("import sys; sys.modules['torch'] = None\n"
            "from recognizer.models.lstm_net import torch_module\ntorch_module()\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode != 0 and "ogrit-sim[lstm]" in out.stderr


def test_is_a_goal_recognition_model_with_paper_defaults():
    m = LSTMModel()
    assert isinstance(m, GoalRecognitionModel) and m.name == "lstm"
    p = m.get_params()
    assert (p["hidden_size"], p["fc_size"], p["batch_size"], p["lr"], p["dropout"], p["epochs"]) == \
        (64, 725, 10, 1e-3, 0.2, 100)
    assert p["features"] is None and m.feature_list == list(ALL_FEATURES)  # the constructor only stores


@pytest.mark.parametrize("params, word", [({"hidden_size": 0}, "hidden_size"), ({"lr": -1.0}, "lr"),
                                          ({"dropout": 1.0}, "dropout"), ({"seed": -2}, "seed"),
                                          ({"features": ["speed", "wingspan"]}, "wingspan"),
                                          ({"epochs": 2.5}, "epochs"), ({"check_every": 0}, "check_every")])
def test_bad_parameters_are_named(params, word):
    m = LSTMModel(**params)  # scikit-learn's convention: the constructor only stores ...
    with pytest.raises(LSTMError, match=word):
        m.fit(toy(2, seed=1))  # ... fit validates


def test_not_fitted_and_bad_row(toy_model):
    s = toy(2, seed=1)
    with pytest.raises(LSTMError, match="not fitted"):
        LSTMModel().predict_proba(s)
    with pytest.raises(LSTMError, match="row 999 is not a row"):
        toy_model.explain(s, 999)


# ----------------------------------------------------------------- sequences
def test_sequences_are_grouped_by_key_and_ordered_by_time():
    # speed encodes (target, goal, time) so each input row can be traced back
    rows = [{"sample_id": 10 * t + 100 * k, "target_id": f"v{k}", "ego_id": "e", "goal_index": g,
             "time": float(t), "speed": 100.0 * k + 10.0 * g + t, "label": g == 0}
            for k in range(2) for t in range(4) for g in range(2)]
    rows.append({"sample_id": 999, "target_id": "v0", "ego_id": "other-ego", "time": 9.0, "speed": 7.0})
    perm = np.random.default_rng(5).permutation(len(rows))
    s = table([rows[i] for i in perm])
    idx = sequence_index(s)
    assert sorted(idx.lengths.tolist()) == [1, 4, 4, 4, 4]
    for start, n in zip(idx.starts, idx.lengths):
        rows_of = idx.order[start:start + n]
        assert len({(s["target_id"][r], s["ego_id"][r], s["goal_index"][r]) for r in rows_of}) == 1
        assert np.all(np.diff(s["time"][rows_of]) > 0)
    m = LSTMModel(features=["speed"], **TINY).fit(s)
    row = int(np.flatnonzero((s["target_id"] == "v1") & (s["goal_index"] == 1) & (s["time"] == 2.0))[0])
    seq = m.input_sequence(s, row)[:, 0]
    np.testing.assert_allclose(seq * m.std_[0] + m.mean_[0], [110.0, 111.0, 112.0], rtol=1e-5)
    lone = int(np.flatnonzero(s["ego_id"] == "other-ego")[0])
    assert m.input_sequence(s, lone).shape == (1, 1)  # another ego's view is another sequence


def test_duplicate_time_in_a_sequence_is_a_clear_error():
    s = table([{"target_id": "v7", "time": 1.0}, {"target_id": "v7", "time": 1.0, "sample_id": 1}])
    with pytest.raises(LSTMError, match=r"rows 0 and 1 are both at time 1.0 s.*target_id='v7'"):
        sequence_index(s)
    # goals that are no scenario goal (goal_index -1, as online) are told apart by type and position
    unmatched = [{"goal_index": -1, "goal_x": x, "time": t} for t in (0.0, 1.0) for x in (5.0, 40.0)]
    assert sorted(sequence_index(table(unmatched)).lengths.tolist()) == [2, 2]
    with pytest.raises(LSTMError, match="both at time 0.0 s"):
        sequence_index(table(unmatched + [{"goal_index": -1, "goal_x": 5.0, "time": 0.0}]))


def test_missing_features_are_fed_as_minus_one():
    rows = [{"sample_id": i, "time": float(i), "vehicle_in_front_dist": 10.0 + i, "vehicle_in_front_speed": 5.0,
             "label": i % 2 == 0} for i in range(4)]
    # hidden ground truth: a huge value the ego cannot see must not reach the network
    rows.append({"sample_id": 4, "time": 4.0, "vehicle_in_front_missing": 1.0, "vehicle_in_front_dist": 1000.0,
                 "vehicle_in_front_speed": 99.0, "label": True})
    s = table(rows)
    m = LSTMModel(**{**TINY, "epochs": 1}).fit(s, valid=s)
    x = m.input_sequence(s, 4)
    assert x.shape == (5, len(ALL_FEATURES))
    col = {f: j for j, f in enumerate(m.feature_list)}
    hidden = [f for f, ind in POSSIBLY_MISSING.items() if ind == "vehicle_in_front_missing"]
    assert sorted(hidden) == ["vehicle_in_front_dist", "vehicle_in_front_speed"]
    for f in hidden:
        assert x[-1, col[f]] == MISSING_VALUE
        assert np.all(x[:-1, col[f]] != MISSING_VALUE)
    assert x[-1, col["vehicle_in_front_missing"]] > 0  # the indicator itself is an ordinary input
    assert m.mean_[col["vehicle_in_front_dist"]] == pytest.approx(11.5)  # statistics ignore missing values
    np.testing.assert_allclose(x[:-1, col["vehicle_in_front_dist"]] * m.std_[col["vehicle_in_front_dist"]] + 11.5,
                               [10.0, 11.0, 12.0, 13.0], rtol=1e-5)


# ----------------------------------------------------------------- learning
def test_inputs_and_standardisation_in_row_chunks_equal_the_whole_table(monkeypatch):
    """A table longer than ``ROW_CHUNK`` is standardised and fed chunk by chunk: the same mean, std and inputs
    to the bit as the formulas on the whole table (so large training sets need no float64 copies)."""
    import recognizer.models.lstm as lstm_mod

    s = toy(40, seed=5)
    ind = POSSIBLY_MISSING["vehicle_in_front_dist"]
    cols = s.columns
    cols[ind] = (np.arange(len(s)) % 3 == 0).astype(float)
    cols["vehicle_in_front_dist"] = np.random.default_rng(1).uniform(0, 50, len(s))
    s = Samples(cols)
    m = LSTMModel(**TINY)
    X, present = s.matrix(m.feature_list), ~m.missing_mask(s)
    n = np.maximum(present.sum(0), 1)
    mean = np.where(present, X, 0.0).sum(0) / n
    std = np.sqrt(np.where(present, (X - mean) ** 2, 0.0).sum(0) / n)
    std = np.where(std > 1e-9, std, 1.0)
    z = (X - mean) / std
    z[~present] = MISSING_VALUE
    monkeypatch.setattr(lstm_mod, "ROW_CHUNK", 7)  # 320 rows: 46 chunks, the last one short
    got_mean, got_std = m._standardisation(s)
    assert np.array_equal(got_mean, mean) and np.array_equal(got_std, std)
    m.mean_, m.std_ = got_mean, got_std
    got = m.inputs(s)
    assert got.dtype == np.float32 and np.array_equal(got, z.astype(np.float32))
    assert (got[::3, m.feature_list.index("vehicle_in_front_dist")] == MISSING_VALUE).all()


def test_learns_a_separable_toy_problem(toy_model):
    test = toy(10, seed=42, prefix="test")
    p = toy_model.predict_proba(test)
    assert p[test["label"]].mean() > 0.9
    assert toy_model.history_["straight-on"]["monitor"] == "valid"
    assert set(toy_model.networks_) == {"straight-on"}


def test_prediction_of_a_row_only_depends_on_its_past(toy_model):
    s = toy(6, seed=7)
    full = toy_model.likelihood(s)
    early = s["time"] <= 1.0
    np.testing.assert_allclose(toy_model.likelihood(s.select(early)), full[early], rtol=1e-6, atol=1e-9)
    perm = np.random.default_rng(0).permutation(len(s))
    np.testing.assert_allclose(toy_model.likelihood(s.select(perm)), full[perm], rtol=1e-6, atol=1e-9)


def test_predict_proba_sums_to_one_per_query_with_unseen_goal_type(toy_model):
    s = toy(4, seed=3)
    rows = [{k: s[k][r] for k in COLUMNS} for r in range(len(s))]
    extra = [{**r, "goal_index": 2, "goal_type": "u-turn", "label": False} for r in rows if r["goal_index"] == 0]
    s3 = table(rows + extra)
    lik = toy_model.likelihood(s3)
    assert np.all(lik[s3["goal_type"] == "u-turn"] == UNSEEN_LIKELIHOOD)
    p = toy_model.predict_proba(s3)
    sums = np.bincount(s3.group_index()[1], weights=p)
    np.testing.assert_allclose(sums, 1.0, atol=1e-12)
    assert np.all(np.isfinite(p)) and np.all(p >= 0)


def test_one_network_per_goal_type():
    parts = [toy(6, seed=1, gtype="exit-left", prefix="a"), toy(6, seed=2, gtype="exit-right", prefix="b")]
    m = LSTMModel(**{**TINY, "epochs": 2}).fit(Samples.concat(parts))
    assert sorted(m.networks_) == ["exit-left", "exit-right"]
    assert all(h["epochs"] == 2 for h in m.history_.values())


def test_goal_types_trained_in_processes_give_the_same_weights():
    parts = [toy(12, seed=1, gtype="exit-left", prefix="a"), toy(8, seed=2, gtype="exit-right", prefix="b"),
             toy(6, seed=3, gtype="straight-on", prefix="c")]
    s = Samples.concat(parts)
    params = {**TINY, "epochs": 4}
    one = LSTMModel(**params).fit(s)
    two = LSTMModel(**params).fit(s, jobs=2)
    assert sorted(two.networks_) == sorted(one.networks_) == ["exit-left", "exit-right", "straight-on"]
    for g, net in one.networks_.items():
        a, b = net.state_dict(), two.networks_[g].state_dict()
        assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a), g
        assert not two.networks_[g].training  # in evaluation mode, like a network trained here
    assert two.history_ == one.history_
    np.testing.assert_array_equal(two.likelihood(s), one.likelihood(s))
    for bad in (0, -1, 1.5, True, 10 ** 6):
        with pytest.raises(LSTMError, match="jobs"):
            LSTMModel(**params).fit(s, jobs=bad)


def test_training_processes_read_one_memory_mapped_copy_of_the_data(tmp_path):
    """What the training processes open (:meth:`SequenceData.open`) is what was built, read-only
    memory maps, the same batches."""
    from recognizer.models.lstm_net import SequenceData

    s = toy(6, seed=4)
    m = LSTMModel(**TINY)
    m.mean_, m.std_ = m._standardisation(s)
    d = SequenceData.build(m, s)
    back = SequenceData.open(d.save(tmp_path / "train"))
    for k in SequenceData.FIELDS:
        ref = getattr(d.index, k) if hasattr(d.index, k) else getattr(d, k)
        got = getattr(back.index, k) if hasattr(back.index, k) else getattr(back, k)
        assert isinstance(got, np.memmap) and not got.flags.writeable and np.array_equal(got, ref), k
    seqs = d.sequences_of("straight-on")
    assert all(torch.equal(a, b) for a, b in zip(d.batch(torch, seqs, "straight-on"),
                                                  back.batch(torch, seqs, "straight-on")))


class _Killed(Exception):
    pass


def _kill_at_epoch(monkeypatch, epoch: int) -> None:
    """Make the epoch ``epoch`` of every network raise (as a killed process would stop), once."""
    import recognizer.models.lstm as lstm_mod

    real, calls = lstm_mod.bucketed_batches, {"n": 0}

    def batches(*a, **k):
        calls["n"] += 1
        if calls["n"] == epoch:
            raise _Killed
        return real(*a, **k)

    monkeypatch.setattr(lstm_mod, "bucketed_batches", batches)


def _same_weights(a: LSTMModel, b: LSTMModel) -> bool:
    return a.networks_.keys() == b.networks_.keys() and all(
        all(torch.equal(x, y) for x, y in zip(a.networks_[g].state_dict().values(),
                                              b.networks_[g].state_dict().values())) for g in a.networks_)


def test_a_killed_fit_resumes_from_its_checkpoint_to_the_uninterrupted_weights(tmp_path, monkeypatch):
    """Killed in epoch 4, the fit resumes after epoch 3 (weights, Adam, the learning-rate schedule,
    both generators, early stopping) and ends with the weights of a fit that ran in one go."""
    s = toy(12, seed=21)
    v = toy(6, seed=30, prefix="v")  # validation with the labels flipped: its loss rises every epoch, so
    v = Samples({**v.columns, "label": ~v["label"].astype(bool)}, source="flipped")  # lr halves, training stops
    params = {**TINY, "epochs": 8, "patience": 5, "lr_patience": 1}
    whole = LSTMModel(**params).fit(s, valid=v, checkpoint=tmp_path / "whole")  # in one go
    ref = whole.history_["straight-on"]
    assert ref["epochs"] == 6 and ref["best_check"] == 1  # stopped early: the schedule and counters matter
    _kill_at_epoch(monkeypatch, 4)
    with pytest.raises(_Killed):
        LSTMModel(**params).fit(s, valid=v, checkpoint=tmp_path / "ckpt")
    files = list((tmp_path / "ckpt").glob("*.pt"))
    assert len(files) == 1 and torch.load(files[0], weights_only=True)["epoch"] == 3
    monkeypatch.undo()
    resumed = LSTMModel(**params).fit(s, valid=v, checkpoint=tmp_path / "ckpt")
    assert _same_weights(resumed, whole)  # the best weights (kept from before the kill here) ...
    last = [torch.load(next((tmp_path / d).glob("*.pt")), weights_only=True) for d in ("whole", "ckpt")]
    assert last[0]["epoch"] == last[1]["epoch"] == 6 and last[0]["done"] and last[1]["done"]
    for k in last[0]["net"]:  # ... and the last epoch's, which every part of the state decides
        assert torch.equal(last[0]["net"][k], last[1]["net"][k]), k
    assert last[0]["opt"]["param_groups"][0]["lr"] == last[1]["opt"]["param_groups"][0]["lr"] == TINY["lr"] / 4
    np.testing.assert_array_equal(resumed.likelihood(s), whole.likelihood(s))
    h = resumed.history_["straight-on"]
    assert h["resumed_after_epoch"] == 3 and h["earlier_cpu_s"] > 0 and resumed.earlier_cpu_s == h["earlier_cpu_s"]
    assert {k: h[k] for k in ref} == ref  # the same epochs, checks, best check and loss
    # a finished checkpoint gives the same network again without training
    _kill_at_epoch(monkeypatch, 1)
    again = LSTMModel(**params).fit(s, valid=v, checkpoint=tmp_path / "ckpt")
    assert _same_weights(again, whole)


def test_a_checkpoint_of_other_training_or_a_corrupt_one_is_not_resumed(tmp_path):
    s = toy(8, seed=22)
    params = {**TINY, "epochs": 2}
    ref = LSTMModel(**params).fit(s)
    LSTMModel(**{**params, "lr": 5e-3}).fit(s, checkpoint=tmp_path)  # other parameters: their own file
    assert _same_weights(LSTMModel(**params).fit(s, checkpoint=tmp_path), ref)
    assert len(list(tmp_path.glob("*.pt"))) == 2
    other = toy(8, seed=23)  # other data: another key, trained from the start
    assert _same_weights(LSTMModel(**params).fit(other, checkpoint=tmp_path), LSTMModel(**params).fit(other))
    for f in tmp_path.glob("*.pt"):
        f.write_bytes(f.read_bytes()[:100])  # truncated (killed without the atomic write)
    with pytest.warns(RuntimeWarning, match="unreadable training checkpoint"):
        assert _same_weights(LSTMModel(**params).fit(s, checkpoint=tmp_path), ref)
    for f in tmp_path.glob("*.pt"):  # this training's key and version, but a field short
        if f.stat().st_size > 100:  # the one the fit above wrote again (the other data's stays cut)
            state = torch.load(f, weights_only=True)
            del state["stale"]
            torch.save(state, f)
    with pytest.warns(RuntimeWarning, match="without stale"):
        assert _same_weights(LSTMModel(**params).fit(s, checkpoint=tmp_path), ref)


def test_goal_types_trained_in_processes_resume_their_checkpoints(tmp_path):
    parts = [toy(8, seed=1, gtype="exit-left", prefix="a"), toy(6, seed=2, gtype="exit-right", prefix="b")]
    s = Samples.concat(parts)
    params = {**TINY, "epochs": 3}
    one = LSTMModel(**params).fit(s)
    two = LSTMModel(**params).fit(s, jobs=2, checkpoint=tmp_path)
    assert len(list(tmp_path.glob("*.pt"))) == 2 and _same_weights(one, two)
    back = LSTMModel(**params).fit(s, jobs=2, checkpoint=tmp_path)  # both finished: nothing trains
    assert _same_weights(one, back) and all(h["resumed_after_epoch"] == 3 for h in back.history_.values())
    assert not list(tmp_path.glob("data-*"))  # the processes' data went with the finished fit


def test_the_training_processes_data_is_kept_for_a_resume_and_removed_after_the_fit(tmp_path, monkeypatch):
    """In a checkpoint folder the memory-mapped data outlives a killed fit (the resume reads it, not
    writes it again) and goes with a finished one; a fit without one leaves nothing in the temp folder."""
    from recognizer.models import lstm_net
    from recognizer.models.lstm_net import SequenceData, data_fingerprint, shared_data

    parts = [toy(8, seed=1, gtype="exit-left", prefix="a"), toy(6, seed=2, gtype="exit-right", prefix="b")]
    model = LSTMModel(**TINY)
    model.mean_, model.std_ = model._standardisation(Samples.concat(parts))
    train, valid = SequenceData.build(model, parts[0]), SequenceData.build(model, parts[1])
    key = (str(tmp_path), data_fingerprint(train, valid))
    with pytest.raises(KeyboardInterrupt):
        with shared_data(train, valid, key) as (tr, va):
            raise KeyboardInterrupt  # the fit stops: its data stays for the resume
    folder = tmp_path / f"data-{key[1][:16]}"
    assert (folder / "complete").read_text() == key[1]
    written = (folder / "train" / "x.npy").stat().st_mtime_ns

    def no_write(*a, **k):
        raise AssertionError("the resume wrote the data again")
    with monkeypatch.context() as m:
        m.setattr(SequenceData, "save", no_write)
        with shared_data(train, valid, key) as (tr, va):
            back = SequenceData.open(tr)
            np.testing.assert_array_equal(back.x, train.x)
            assert va is not None and (folder / "train" / "x.npy").stat().st_mtime_ns == written
    assert not folder.exists()  # the block ended: the fit is done with it
    (folder / "train").mkdir(parents=True)  # a write killed before it completed is written again
    with shared_data(train, None, key) as (tr, va):
        assert va is None and SequenceData.open(tr).x.shape == train.x.shape
    monkeypatch.setattr(lstm_net, "DATA_SCRATCH", "ogrit-lstm-test-")
    import tempfile
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "tmp"))
    (tmp_path / "tmp").mkdir()
    two = LSTMModel(**{**TINY, "epochs": 2}).fit(Samples.concat(parts), jobs=2)
    assert set(two.networks_) == {"exit-left", "exit-right"} and not list((tmp_path / "tmp").iterdir())


def test_bucketed_batches_take_every_sequence_once_and_pad_little():
    rng = np.random.default_rng(0)
    lengths = np.minimum(rng.geometric(0.1, size=2_345), 200)  # skewed, like the samples' sequences
    batches = bucketed_batches(lengths, 10, np.random.default_rng(1))
    flat = np.concatenate(batches)
    assert sorted(flat.tolist()) == list(range(len(lengths)))  # each position once
    assert all(len(b) == 10 for b in batches[:-1] if len(b) != len(lengths) % 10)
    padded = sum(len(b) * int(lengths[b].max()) for b in batches) / lengths.sum()
    random = sum(10 * int(lengths[p].max()) for p in np.array_split(rng.permutation(len(lengths)), 235))
    assert padded < 1.2 < random / lengths.sum()  # bucketed: ~5 % padding; random batches: about double
    # the batches are still shuffled: not in length order, and each epoch (rng draw) differs
    firsts = [int(lengths[b].max()) for b in batches]
    assert firsts != sorted(firsts)
    again = bucketed_batches(lengths, 10, np.random.default_rng(2))
    assert [b.tolist() for b in again] != [b.tolist() for b in batches]
    assert BUCKET_POOL * 10 < len(lengths)  # more than one pool was sorted


def test_validation_is_checked_every_check_every_sequences():
    s = toy(40, seed=5)  # 80 sequences (two goals a target) of one goal type
    m = LSTMModel(**{**TINY, "epochs": 3, "check_every": 20, "patience": 1000}).fit(s)
    h = m.history_["straight-on"]
    assert h["epochs"] == 3 and h["sequences_seen"] == 3 * h["n_sequences"]
    per_epoch = -(-h["n_sequences"] // 20)  # a check every 20 sequences (2 batches), the last at the epoch's end
    assert h["checks"] == 3 * per_epoch and 1 <= h["best_check"] <= h["checks"]
    once = LSTMModel(**{**TINY, "epochs": 3, "patience": 1000}).fit(s).history_["straight-on"]
    assert once["checks"] == 3  # by default once an epoch
    # patience counts checks: with patience 1 training stops at the first check that is not better
    short = LSTMModel(**{**TINY, "epochs": 50, "check_every": 10, "patience": 1}).fit(s).history_["straight-on"]
    assert short["checks"] <= short["best_check"] + 1 and short["sequences_seen"] < 50 * short["n_sequences"]


def test_same_seed_same_predictions_and_global_torch_state_untouched():
    s = toy(8, seed=11)
    threads, rng_state = torch.get_num_threads(), torch.get_rng_state()
    params = {**TINY, "epochs": 5}
    a = LSTMModel(**params).fit(s).likelihood(s)
    assert torch.get_num_threads() == threads and torch.equal(torch.get_rng_state(), rng_state)
    b = LSTMModel(**params).fit(s).likelihood(s)
    c = LSTMModel(**{**params, "seed": 4}).fit(s).likelihood(s)
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)


def test_explain_names_the_deciding_input(toy_model):
    s = toy(2, seed=9)
    row = int(np.flatnonzero((s["time"] == 3.0) & ~s["label"])[0])
    text = toy_model.explain(s, row)
    lik = toy_model.likelihood(s)[row]
    assert "not interpretable" in text and f"likelihood {lik:.4g}" in text and "4 observation(s)" in text
    assert "angle-to-goal (-" in text  # a wrong goal's large angle lowered its likelihood
    attr = toy_model.attributions(s, row, steps=256)
    x = toy_model.input_sequence(s, row)
    with torch.no_grad():
        base = float(toy_model.networks_["straight-on"](torch.zeros((1,) + x.shape))[0, -1])
    assert attr.sum() == pytest.approx(toy_model.logits(s)[row] - base, rel=0.05, abs=0.05)  # completeness


# ----------------------------------------------------------------- files
def test_save_load_round_trip(toy_model, tmp_path):
    s = toy(4, seed=5)
    path = toy_model.save(tmp_path / "sub" / "lstm.json")
    doc = json.loads(path.read_text())
    assert (doc["format"], doc["version"], doc["model"]) == ("ogrit-sim-model", 1, "lstm")
    assert doc["params"]["hidden_size"] == 8
    back = LSTMModel.load(path)
    np.testing.assert_array_equal(back.predict_proba(s), toy_model.predict_proba(s))
    assert back.history_ == toy_model.history_
    assert not list(path.parent.glob("*.tmp"))


def test_corrupt_files_are_clear_errors(toy_model, tmp_path):
    good = json.loads(toy_model.save(tmp_path / "good.json").read_text())
    (tmp_path / "trunc.json").write_text(json.dumps(good)[:500])
    with pytest.raises(ModelFileError, match="trunc.json: corrupt or truncated"):
        LSTMModel.load(tmp_path / "trunc.json")
    with pytest.raises(ModelFileError, match="no such model file"):
        LSTMModel.load(tmp_path / "absent.json")
    cases = {
        "other.json": ({**good, "model": "ogrit"}, "model 'ogrit' has no parameter"),
        "version.json": ({**good, "version": 7}, "version 7 is not supported"),
        "params.json": ({**good, "params": {**good["params"], "hidden_size": 9}}, "must have shape"),
        "unknown.json": ({**good, "params": {**good["params"], "depth": 3}}, "has no parameter.*depth"),
        "badvalue.json": ({**good, "params": {**good["params"], "lr": "fast"}}, "lr must be a number"),
        "stats.json": ({**good, "trees": {**good["trees"], "mean": [0.0]}}, "'mean'/'std' must be 19"),
    }
    net = good["trees"]["networks"]["straight-on"]["tensors"]
    cut = {**net, "fc.bias": {**net["fc.bias"], "data": net["fc.bias"]["data"][:8]}}
    bad64 = {**net, "fc.bias": {**net["fc.bias"], "data": "@@@@"}}
    for name, tensors, word in (("cut.json", cut, "'fc.bias' holds 6 bytes, expected 16"),
                                ("b64.json", bad64, "not valid base64")):
        trees = {**good["trees"], "networks": {"straight-on": {"tensors": tensors}}}
        cases[name] = ({**good, "trees": trees}, word)
    for name, (doc, word) in cases.items():
        (tmp_path / name).write_text(json.dumps(doc))
        with pytest.raises(ModelFileError, match=word):
            LSTMModel.load(tmp_path / name)


def test_training_processes_show_progress_when_the_caller_does(capfd):
    """An hours-long network trained in a worker shows its epochs, if the caller asked for progress."""
    from recognizer.models import training_progress

    parts = [toy(6, seed=1, gtype="exit-left", prefix="a"), toy(6, seed=2, gtype="exit-right", prefix="b")]
    s = Samples.concat(parts)
    LSTMModel(**{**TINY, "epochs": 2}).fit(s, jobs=2)
    assert "lstm exit-left" not in capfd.readouterr().err  # a library call prints nothing
    with training_progress(True):
        LSTMModel(**{**TINY, "epochs": 2}).fit(s, jobs=2)
    err = capfd.readouterr().err
    assert "lstm exit-left" in err and "lstm exit-right" in err
