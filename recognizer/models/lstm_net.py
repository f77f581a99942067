"""The LSTM baseline's network and data plumbing (PyTorch, imported lazily).

:func:`torch_module` imports torch or raises :class:`~recognizer.models.sequences.LSTMError`
naming the extra to install; :func:`torch_session` seeds and limits torch inside a block
without touching the global state; :func:`network_class` is the paper's network (LSTM, then a
fully connected layer); :class:`SequenceData` holds a samples table as padded sequences.
"""

from __future__ import annotations

import base64
import binascii
import hashlib
import json
import warnings
from contextlib import contextmanager
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterator, Mapping

import numpy as np

from recognizer.atomic import atomic_path
from recognizer.models.base import ModelFileError
from recognizer.models.sequences import LSTMError, SequenceIndex, pad_sequences, sequence_index
from recognizer.samples import Samples

if TYPE_CHECKING:  # pragma: no cover
    from recognizer.models.lstm import LSTMModel

PREDICT_CHUNK = 256
"""Sequences per inference batch."""
CHECKPOINT_VERSION = 1
"""Format of a training checkpoint (:func:`save_checkpoint`); a checkpoint of another one is not resumed."""
CHECKPOINT_FIELDS = ("net", "opt", "sched", "rng", "torch_rng", "best", "best_check", "best_state", "stale",
                     "checks", "seen", "epoch", "done", "cpu_s")
"""What a training checkpoint holds besides its version and key (the state an epoch ends with)."""


def torch_module():
    try:
        import torch
    except ImportError:
        raise LSTMError("the lstm model needs PyTorch: pip install 'ogrit-sim[lstm]' (torch==2.13.0)") from None
    return torch


@contextmanager
def torch_session(seed: int, num_threads: int | None) -> Iterator[Any]:
    """torch with a private RNG seeded by ``seed`` and ``num_threads`` intra-op
    threads; the global RNG state and thread count are restored afterwards."""
    torch = torch_module()
    previous = torch.get_num_threads()
    if num_threads is not None:
        torch.set_num_threads(num_threads)
    try:
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(seed)
            yield torch
    finally:
        torch.set_num_threads(previous)


@lru_cache(maxsize=1)
def network_class():
    nn = torch_module().nn

    class GoalLSTM(nn.Module):
        """(batch, steps, n_in) standardised inputs -> (batch, steps) logits."""

        def __init__(self, n_in: int, hidden: int, fc: int, dropout: float):
            super().__init__()
            self.lstm = nn.LSTM(n_in, hidden, num_layers=1, batch_first=True)
            self.drop = nn.Dropout(dropout)
            self.fc = nn.Linear(hidden, fc)
            self.out = nn.Linear(fc, 1)

        def forward(self, x):
            h, _ = self.lstm(x)
            h = self.drop(self.fc(self.drop(h)).relu())
            return self.out(h).squeeze(-1)

    return GoalLSTM


# ------------------------------------------------------------------ the model


def bce_sum(torch, logits, y, m):
    """Sum over the steps where ``m`` of the BCE of ``logits`` against ``y``."""
    loss = torch.nn.functional.binary_cross_entropy_with_logits(logits, y, reduction="none")
    return (loss * m).sum()


def decode_tensors(torch, net, d: Any, where: str) -> dict[str, Any]:
    """State dict of ``net`` from ``d["tensors"]`` (base64 float32), checked name by name."""
    tensors = d.get("tensors") if isinstance(d, Mapping) else None
    expected, out = net.state_dict(), {}
    if not isinstance(tensors, Mapping) or set(tensors) != set(expected):
        got = sorted(tensors) if isinstance(tensors, Mapping) else tensors
        raise ModelFileError(f"{where}: tensors must be {sorted(expected)}, got {got!r}")
    for k, ref in expected.items():
        item, shape = tensors[k], list(ref.shape)
        if not isinstance(item, Mapping) or item.get("shape") != shape or not isinstance(item.get("data"), str):
            raise ModelFileError(f"{where}: tensor {k!r} must have shape {shape} and base64 'data' "
                                 "(do the file's params match its tensors?)")
        try:
            raw = base64.b64decode(item["data"], validate=True)
        except (binascii.Error, ValueError):
            raise ModelFileError(f"{where}: tensor {k!r} is not valid base64") from None
        a = np.frombuffer(raw, dtype="<f4") if len(raw) == 4 * ref.numel() else None
        if a is None or not np.all(np.isfinite(a)):
            raise ModelFileError(f"{where}: tensor {k!r} holds {len(raw)} bytes, expected {ref.numel()} finite "
                                 "float32 values (truncated or corrupt)")
        out[k] = torch.from_numpy(a.astype(np.float32).reshape(shape))
    return out


@dataclass(frozen=True)
class SequenceData:
    """A samples table as network inputs, ordered by :func:`sequence_index`."""

    index: SequenceIndex
    x: np.ndarray  # (n_rows, n_features) float32, sorted positions
    y: np.ndarray  # (n_rows,) float32 labels
    types: np.ndarray  # (n_rows,) goal type (str)

    @classmethod
    def build(cls, model: "LSTMModel", samples: Samples) -> "SequenceData":
        idx = sequence_index(samples)
        o = idx.order
        return cls(idx, model.inputs(samples)[o], samples["label"][o].astype(np.float32),
                   samples["goal_type"].astype(str)[o])

    FIELDS = ("x", "y", "types", "order", "starts", "lengths", "sequence")

    def save(self, folder: str | Path) -> Path:
        """Write the arrays to ``folder`` (one ``.npy`` each) for :meth:`open` in another process."""
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        for k in self.FIELDS:
            np.save(folder / f"{k}.npy", getattr(self.index if k in SequenceIndex.__dataclass_fields__ else self, k))
        return folder

    @classmethod
    def open(cls, folder: str | Path) -> "SequenceData":
        """The data :meth:`save` wrote, memory-mapped read-only: processes that open the same folder
        share one copy in the page cache (a paper-scale training set is 2.3 GB; pickled to each
        training process it was a copy each)."""
        a = {k: np.load(Path(folder) / f"{k}.npy", mmap_mode="r") for k in cls.FIELDS}
        return cls(SequenceIndex(a["order"], a["starts"], a["lengths"], a["sequence"]), a["x"], a["y"], a["types"])

    def sequences_of(self, gtype: str) -> np.ndarray:
        """Sequences with at least one row of goal type ``gtype`` (sorted ids)."""
        return np.unique(self.index.sequence[self.types == gtype])

    def batch(self, torch, seqs: np.ndarray, gtype: str):
        """(x (b, L, F), y (b, L), mask (b, L)) tensors; the mask selects ``gtype``'s rows."""
        starts, lengths = self.index.starts[seqs], self.index.lengths[seqs]
        x, valid = pad_sequences(self.x, starts, lengths)
        y, _ = pad_sequences(self.y, starts, lengths)
        t, _ = pad_sequences(self.types, starts, lengths)
        m = valid & (t == gtype)
        return torch.from_numpy(x), torch.from_numpy(y), torch.from_numpy(m)

    def loss(self, torch, net, seqs: np.ndarray, gtype: str) -> float:
        """Mean per-step BCE of ``net`` over ``seqs`` (evaluation mode, no gradient)."""
        total, count = 0.0, 0
        seqs = seqs[np.argsort(self.index.lengths[seqs], kind="stable")]  # less padding; the sum is the same
        with torch.no_grad():
            for b in range(0, len(seqs), PREDICT_CHUNK):
                x, y, m = self.batch(torch, seqs[b:b + PREDICT_CHUNK], gtype)
                total, count = total + float(bce_sum(torch, net.eval()(x), y, m)), count + int(m.sum())
        return total / max(count, 1)


# ------------------------------------------------------------ training checkpoints


def data_fingerprint(*datas: "SequenceData | None") -> str:
    """sha256 of every array of the given data (None counts as absent): a checkpoint of training on
    other data is never resumed. A paper-scale training set (1.7 GB) hashes in a few seconds."""
    h = hashlib.sha256()
    for data in datas:
        h.update(b"none" if data is None else b"data")
        if data is None:
            continue
        for k in SequenceData.FIELDS:
            a = getattr(data.index if k in SequenceIndex.__dataclass_fields__ else data, k)
            a = np.asarray(a)
            a = a.astype(str) if a.dtype == object else a
            h.update(f"{k}:{a.dtype.str}:{a.shape}".encode())
            h.update(memoryview(np.ascontiguousarray(a)).cast("B"))
    return h.hexdigest()


DATA_SCRATCH = "ogrit-lstm-"
"""Prefix of the temporary folder of a fit's memory-mapped data (:func:`shared_data`)."""


@contextmanager
def shared_data(train: "SequenceData", valid: "SequenceData | None",
                checkpoint: tuple[str, str] | None = None) -> Iterator[tuple[str, str | None]]:
    """Folders (train, valid or None) of the data saved for :meth:`SequenceData.open` in training
    processes, for the block.

    Without a checkpoint, a scratch folder of this process (removed after the block, or by the next
    fit when this process was killed: :func:`recognizer.runtime.scratch_folder`). With one
    (``checkpoint``: its folder and :func:`data_fingerprint`), ``FOLDER/data-FINGERPRINT``: kept when
    the fit is killed, so that the resumed fit reads it instead of writing it again, and removed when
    the block ends without an error.
    """
    import shutil

    from recognizer.runtime import scratch_folder

    def write(folder: Path) -> tuple[str, str | None]:
        return (str(train.save(folder / "train")),
                str(valid.save(folder / "valid")) if valid is not None else None)

    if checkpoint is None:
        with scratch_folder(DATA_SCRATCH) as tmp:
            yield write(tmp)
        return
    folder = Path(checkpoint[0]) / f"data-{checkpoint[1][:16]}"
    done = folder / "complete"
    if not (done.is_file() and done.read_text() == checkpoint[1]):  # absent, or a write was killed
        shutil.rmtree(folder, ignore_errors=True)
        write(folder)
        done.write_text(checkpoint[1])
    yield str(folder / "train"), (str(folder / "valid") if valid is not None else None)
    shutil.rmtree(folder, ignore_errors=True)


def checkpoint_key(params: Mapping[str, Any], gtype: str, mean: np.ndarray, std: np.ndarray, data: str) -> str:
    """The identity of one network's training: the model's parameters, the goal type, the
    standardisation and the data's fingerprint (:func:`data_fingerprint`)."""
    blob = json.dumps({"v": CHECKPOINT_VERSION, "params": {k: v for k, v in params.items() if k != "priors"},
                       "gtype": gtype, "mean": np.asarray(mean, float).tolist(),
                       "std": np.asarray(std, float).tolist(), "data": data}, sort_keys=True, default=str)
    return hashlib.sha256(blob.encode()).hexdigest()


def checkpoint_path(folder: str | Path, gtype: str, key: str) -> Path:
    """The checkpoint file in ``folder`` of the training ``key`` (:func:`checkpoint_key`) of goal type
    ``gtype``'s network: trainings of other parameters (a grid search) have their own files."""
    safe = "".join(c if c.isalnum() or c in "-_" else "_" for c in gtype)
    return Path(folder) / f"{safe}-{key[:16]}.pt"


def save_checkpoint(torch, path: Path, key: str, state: Mapping[str, Any]) -> None:
    """Write a training state atomically (a kill while writing leaves the previous checkpoint)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        torch.save({"version": CHECKPOINT_VERSION, "key": key, **state}, tmp)


def load_checkpoint(torch, path: Path, key: str) -> dict[str, Any] | None:
    """The training state at ``path`` when it is this training's (``key``), else None. A missing
    file is None; an unreadable one or one of other training is None with a warning (training starts
    over: a checkpoint only saves time, it is never needed for a correct result)."""
    if not path.is_file():
        return None
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # noqa: BLE001 - torch raises many types for a truncated or foreign file
        warnings.warn(f"{path}: unreadable training checkpoint ({type(e).__name__}), training from the start",
                      RuntimeWarning, stacklevel=2)
        return None
    if not isinstance(state, dict) or state.get("version") != CHECKPOINT_VERSION or state.get("key") != key:
        warnings.warn(f"{path}: a checkpoint of other training (parameters, data or version), training from "
                      "the start", RuntimeWarning, stacklevel=2)
        return None
    missing = [k for k in CHECKPOINT_FIELDS if k not in state]
    if missing:
        warnings.warn(f"{path}: a training checkpoint without {', '.join(missing)}, training from the start",
                      RuntimeWarning, stacklevel=2)
        return None
    return state
