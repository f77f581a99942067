"""The paper's LSTM baseline: one binary LSTM per goal type over OGRIT's features.

As in the paper (LSTM 64 -> fully connected 725, missing feature = -1) and the
authors' dev code (BCE, Adam lr 1e-3 halved on plateau, batch 10, <= 100 epochs,
dropout 0.2, early stopping on a validation part).

One departure from the authors' loop keeps its cost down without changing the network or its loss:
**length-bucketed batches** (:func:`bucketed_batches`, standard practice for recurrent networks):
each epoch shuffles the sequences, sorts every pool of :data:`BUCKET_POOL` batches by length and
shuffles the batches, so a batch of 10 holds sequences of about one length. Random batches of these
sequences (9 steps on average, up to ~200) are padded to 3.3 times their real steps, bucketed ones
to about 1.06 times; training takes 0.4 of its former CPU time (the learning curve's 5 minutes a
scenario: 159 -> 63 s; 45 minutes: 13.4 min, where the last learning-curve run spent about 30).
Measured on that curve's 45 minutes (seed 0): the best validation loss is lower in 6 of the 7 goal
types' networks, the test recordings' true-goal probability 0.006-0.015 lower in the four scenarios.

``check_every`` (off by default) checks the monitored loss every that many training sequences instead
of once an epoch, ``patience`` and ``lr_patience`` counting checks: cheaper on large data (45 minutes:
4.7 min), but it stops earlier than the authors' protocol and the networks are worse for it (the test
true-goal probability a further 0.002-0.03 lower at ``check_every=2000``), so the experiments keep one
check an epoch.

The input of a row is its sequence: the rows with the same (scenario, recording,
ego_id, target_id, goal_index) at times <= its time, in time order
(:func:`sequence_index`). Features are standardised with the training mean/std; a
possibly-missing feature whose indicator (``schema.POSSIBLY_MISSING``) is 1 is then
set to :data:`MISSING_VALUE` (-1). The network runs once over a whole sequence and
the sigmoid of its output at step k is L(o|g) of the k-th row, so one pass trains on
(and predicts) every prefix. Network: LSTM -> dropout -> Linear(fc_size) -> ReLU ->
dropout -> Linear(1). An unseen goal type gets ``model.UNSEEN_LIKELIHOOD``. Files:
the project's versioned JSON (``"model": "lstm"``), tensors as base64 float32.
PyTorch is imported lazily (the optional ``lstm`` extra): without it the module
imports, and fit/predict/load raise :class:`LSTMError`.

>>> model = LSTMModel(epochs=20, seed=1).fit(train)        # doctest: +SKIP
>>> model.predict_proba(test)                              # doctest: +SKIP
>>> model.save("lstm.json"); LSTMModel.load("lstm.json")   # doctest: +SKIP
"""

from __future__ import annotations

import base64
import os
import time
import zlib
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from recognizer.models.base import (UNSEEN_LIKELIHOOD, GoalRecognitionModel, ModelError, ModelFileError,
                                    check_features, normalise_groups, row_priors, show_progress,
                                    training_progress)
from recognizer.models.files import load_model
from recognizer.models.registry import register_model
from recognizer.models.lstm_net import (PREDICT_CHUNK, SequenceData, bce_sum, checkpoint_key, checkpoint_path,
                                        data_fingerprint, decode_tensors, load_checkpoint, network_class,
                                        save_checkpoint, shared_data, torch_module, torch_session)
from recognizer.runtime import die_with_parent
from recognizer.models.sequences import SEQUENCE_KEY, LSTMError, SequenceIndex, pad_sequences, sequence_index  # noqa: F401
from recognizer.samples import Samples
from recognizer.schema import ALL_FEATURES, POSSIBLY_MISSING

MISSING_VALUE = -1.0  # network input of a missing feature (after standardisation)

# bounds of the parameters that size memory or threads (checked on fit and when a file is loaded, before
# anything is allocated): a network of the largest sizes holds 51 M float32 weights (202 MB)
LIMITS = {"hidden_size": (1, 2048), "fc_size": (1, 16384), "num_threads": (1, 256), "epochs": (1, 100_000),
          "batch_size": (1, 1_000_000), "patience": (1, 100_000), "lr_patience": (1, 100_000),
          "check_every": (1, 10 ** 9),
          "seed": (0, 2 ** 64 - 1)}
"""Integer parameter -> (lowest, highest) accepted (the paper: hidden 64, fc 725; torch seeds are < 2**64)."""
ROW_CHUNK = 1 << 18
"""Rows standardised at a time (:meth:`LSTMModel.inputs`, :meth:`LSTMModel._standardisation`): a
paper-scale training table (15 M rows) needs no float64 copy of its feature matrix."""
BUCKET_POOL = 50
"""Batches per pool sorted by length in :func:`bucketed_batches`."""
MAX_NETWORKS = 64
"""Most networks (goal types) a model file may hold."""


def bucketed_batches(lengths: np.ndarray, batch_size: int, rng: np.random.Generator) -> list[np.ndarray]:
    """One epoch's batches of positions into ``lengths`` (every position once): the positions
    shuffled, each pool of :data:`BUCKET_POOL` batches sorted by length (stable) and cut into
    batches of ``batch_size``, the batches shuffled. A batch holds sequences of about one length,
    so padding them costs little; which sequences meet in a batch is still random."""
    perm = rng.permutation(len(lengths))
    pool = BUCKET_POOL * batch_size
    for a in range(0, len(perm), pool):
        chunk = perm[a:a + pool]
        perm[a:a + pool] = chunk[np.argsort(lengths[chunk], kind="stable")]
    batches = [perm[b:b + batch_size] for b in range(0, len(perm), batch_size)]
    return [batches[i] for i in rng.permutation(len(batches))]


_FIT_WORKER: dict[str, Any] = {}  # the model and data of a training process (LSTMModel.fit with jobs > 1)


def _init_fit_worker(parent_pid: int, progress: bool, model: "LSTMModel", train_dir: str,
                     valid_dir: str | None) -> None:
    die_with_parent(parent_pid)  # a killed fit leaves no network training for nobody
    _FIT_WORKER.update(progress=progress, model=model, train=SequenceData.open(train_dir),
                       valid=SequenceData.open(valid_dir) if valid_dir else None)


def _fit_goal_type_in_worker(gtype: str) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """One goal type's network, trained in a worker process: (weights as arrays, history)."""
    w = _FIT_WORKER
    with training_progress(w["progress"]):  # the parent's setting: an hours-long network shows its epochs
        net, history = w["model"]._fit_goal_type(gtype, w["train"], w["valid"])
    return {k: v.detach().cpu().numpy().copy() for k, v in net.state_dict().items()}, history


@register_model("lstm")
class LSTMModel(GoalRecognitionModel):
    """The LSTM baseline (see the module docstring).

    Args:
        features: input features (default ``schema.ALL_FEATURES``, as OGRIT).
        hidden_size: LSTM cell size (paper: 64).
        fc_size: hidden units of the fully connected layer (paper: 725).
        dropout: dropout probability before and after the fully connected layer.
        epochs: most epochs (passes over the training sequences) per goal type.
        check_every: training sequences between two checks of the monitored loss (and at
            each epoch's end); None: once an epoch, at its end (the authors' protocol).
            ``patience`` checks without a better monitored loss stop training and the best
            check's weights are kept.
        batch_size: sequences per Adam step (length-bucketed); ``lr`` Adam's learning rate,
            halved when the monitored loss has not improved for ``lr_patience`` checks.
        valid_fraction: fraction of the target trajectories (scenario, recording,
            target) held out to monitor (validation BCE); 0, or too few
            trajectories, monitors the training loss instead.
        seed: seeds weights, dropout, shuffling and the validation split.
        num_threads: torch intra-op threads inside fit/predict (None: leave as is).
        priors: per-scenario goal priors, as for every model.
    """

    supports = frozenset({"explain"})

    def __init__(self, *, features: Sequence[str] | None = None, hidden_size: int = 64, fc_size: int = 725,
                 dropout: float = 0.2, epochs: int = 100, batch_size: int = 10, lr: float = 1e-3,
                 patience: int = 10, lr_patience: int = 5, check_every: int | None = None,
                 valid_fraction: float = 0.1, seed: int = 0,
                 num_threads: int | None = 1, priors: Mapping[str, Sequence[float]] | None = None):
        super().__init__(priors=priors)
        self._keep_params(locals())

    @property
    def feature_list(self) -> list[str]:
        """The input features (``features`` or ``schema.ALL_FEATURES``), checked."""
        try:
            return check_features(self.name, self.features, ALL_FEATURES)
        except ModelError as e:
            raise LSTMError(str(e)) from None

    def validate_params(self) -> None:
        """Check every parameter (LSTMError naming the bad one)."""
        super().validate_params()
        _ = self.feature_list
        for pname, (lo, hi) in LIMITS.items():
            v = getattr(self, pname)
            if pname in ("num_threads", "check_every") and v is None:
                continue
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not lo <= v <= hi:
                raise LSTMError(f"lstm: {pname} must be an integer {lo} <= {pname} <= {hi}, got {v!r}")
        for pname, lo, hi in (("dropout", 0.0, 1.0), ("valid_fraction", 0.0, 1.0), ("lr", 1e-12, 1e3)):
            v = getattr(self, pname)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not lo <= v < hi:
                raise LSTMError(f"lstm: {pname} must be a number in [{lo:g}, {hi:g}), got {v!r}")

    def is_fitted(self) -> bool:
        return bool(getattr(self, "networks_", None)) and getattr(self, "mean_", None) is not None

    # ------------------------------------------------------------ inputs
    def missing_mask(self, samples: Samples) -> np.ndarray:
        """(n_rows, n_features) bool: the feature is possibly missing and its indicator is 1."""
        out = np.zeros((len(samples), len(self.feature_list)), dtype=bool)
        for j, f in enumerate(self.feature_list):
            if f in POSSIBLY_MISSING:
                out[:, j] = samples[POSSIBLY_MISSING[f]] > 0.5
        return out

    def inputs(self, samples: Samples) -> np.ndarray:
        """Network input of every row (n_rows, n_features) float32: standardised, missing = -1.

        Computed :data:`ROW_CHUNK` rows at a time into the float32 result (elementwise, so the same
        values as on the whole table), so a paper-scale training table needs no float64 copies of it."""
        if getattr(self, "mean_", None) is None:
            raise LSTMError("lstm: the model is not fitted (call fit or load first)")
        out = np.empty((len(samples), len(self.feature_list)), dtype=np.float32)
        for a in range(0, len(samples), ROW_CHUNK):
            part = samples.select(slice(a, a + ROW_CHUNK))
            z = (part.matrix(self.feature_list) - self.mean_) / self.std_
            z[self.missing_mask(part)] = MISSING_VALUE
            out[a:a + ROW_CHUNK] = z
        return out

    def input_sequence(self, samples: Samples, row: int) -> np.ndarray:
        """The input sequence (steps, n_features) the network reads for row ``row``:
        that row's sequence up to and including it, in time order."""
        self._check_row(samples, row)
        idx = sequence_index(samples)
        p = int(np.flatnonzero(idx.order == row)[0])
        return self.inputs(samples)[idx.order[idx.starts[idx.sequence[p]]:p + 1]]

    def _standardisation(self, samples: Samples) -> tuple[np.ndarray, np.ndarray]:
        """(mean, std) of each feature over the rows where it is present, in two passes of
        :data:`ROW_CHUNK` rows (each pass's sum carried into the next chunk's, in row order)."""
        def column_sums(values) -> np.ndarray:
            acc = np.zeros(len(self.feature_list))
            for a in range(0, len(samples), ROW_CHUNK):
                part = samples.select(slice(a, a + ROW_CHUNK))
                acc = np.concatenate([acc[None], values(part.matrix(self.feature_list),
                                                        ~self.missing_mask(part))]).sum(0)
            return acc

        n = np.maximum(column_sums(lambda X, present: present.astype(float)), 1)
        mean = column_sums(lambda X, present: np.where(present, X, 0.0)) / n
        std = np.sqrt(column_sums(lambda X, present: np.where(present, (X - mean) ** 2, 0.0)) / n)
        return mean, np.where(std > 1e-9, std, 1.0)

    # ------------------------------------------------------------ training
    def fit(self, samples: Samples, *, valid: Samples | None = None, jobs: int = 1,
            checkpoint: str | Path | None = None) -> "LSTMModel":
        """Train one network per goal type on ``samples``; early stopping monitors ``valid``
        when given, else a held-out ``valid_fraction`` of the training trajectories.

        ``jobs``: processes that train the goal types' networks side by side (the largest
        first). Each network has its own seed and ``num_threads``, so the weights are the same
        for every ``jobs`` (tested); above 1 it pays off on large data (each process starts
        torch, about 2 s).

        ``checkpoint``: a folder where each network's whole training state (weights, Adam,
        learning-rate schedule, both random generators, early stopping's counters, the best
        weights so far) is written atomically at the end of every epoch. A fit killed part way
        resumes there from its last finished epoch, and ends with the weights an uninterrupted
        fit gives (tested); a checkpoint of other parameters or data is ignored with a warning.
        The folder is left for the caller to delete (a paper-scale network trains for hours)."""
        self.validate_params()
        if isinstance(jobs, bool) or not isinstance(jobs, (int, np.integer)) or not 1 <= jobs <= LIMITS["num_threads"][1]:
            raise LSTMError(f"lstm: jobs must be an integer 1 <= jobs <= {LIMITS['num_threads'][1]}, got {jobs!r}")
        if not len(samples):
            raise LSTMError(f"lstm: cannot fit on an empty samples table ({samples.source})")
        if valid is not None and not len(valid):
            valid = None
        if valid is None:
            samples, valid = self._split(samples)
        self.mean_, self.std_ = self._standardisation(samples)
        train_data = SequenceData.build(self, samples)
        valid_data = SequenceData.build(self, valid) if valid is not None else None
        self._checkpoint = None if checkpoint is None else (str(checkpoint), data_fingerprint(train_data, valid_data))
        types = sorted(set(train_data.types.tolist()))
        if jobs > 1 and len(types) > 1:
            fitted = self._fit_in_processes(types, train_data, valid_data, jobs)
        else:
            fitted = {g: self._fit_goal_type(g, train_data, valid_data) for g in types}
        self.networks_ = {g: fitted[g][0] for g in types}
        self.history_ = {g: fitted[g][1] for g in types}
        return self

    @property
    def earlier_cpu_s(self) -> float:
        """CPU time [s] that earlier, interrupted processes spent on the networks a checkpointed fit
        resumed (0 for a fit that ran in one go)."""
        return float(sum(h.get("earlier_cpu_s", 0.0) for h in getattr(self, "history_", {}).values()))

    def _fit_goal_type(self, gtype: str, train_data: SequenceData, valid_data: SequenceData | None):
        """(network, history) of one goal type, seeded by the model's seed and the goal type."""
        seed = int(np.random.SeedSequence([self.seed, zlib.crc32(gtype.encode())]).generate_state(1)[0])
        ckpt = getattr(self, "_checkpoint", None)
        if ckpt is not None:
            key = checkpoint_key(self.get_params(), gtype, self.mean_, self.std_, ckpt[1])
            ckpt = (checkpoint_path(ckpt[0], gtype, key), key)
        with torch_session(seed, self.num_threads) as torch:
            net = network_class()(len(self.feature_list), self.hidden_size, self.fc_size, self.dropout)
            history = self._train_one(torch, net, train_data, valid_data, gtype, np.random.default_rng(seed), ckpt)
        return net.eval(), history

    def _fit_in_processes(self, types: list[str], train_data: SequenceData, valid_data: SequenceData | None,
                          jobs: int) -> dict[str, tuple[Any, dict]]:
        """:meth:`_fit_goal_type` of every goal type in ``jobs`` spawned processes, the goal types
        with the most training rows first; the weights come back as arrays. The processes read the
        data memory-mapped from one folder (:func:`~recognizer.models.lstm_net.shared_data`; in the
        checkpoint folder when there is one, so that a resumed fit need not write it again)."""
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        rows = {g: int((train_data.types == g).sum()) for g in types}
        order = sorted(types, key=lambda g: -rows[g])
        with shared_data(train_data, valid_data, getattr(self, "_checkpoint", None)) as dirs:
            with ProcessPoolExecutor(max_workers=min(jobs, len(types)),
                                     mp_context=multiprocessing.get_context("spawn"),
                                     initializer=_init_fit_worker,
                                     initargs=(os.getpid(), show_progress(), self, *dirs)) as pool:
                done = {g: pool.submit(_fit_goal_type_in_worker, g) for g in order}
                results = {g: f.result() for g, f in done.items()}
        torch = torch_module()
        out = {}
        for g, (state, history) in results.items():
            net = network_class()(len(self.feature_list), self.hidden_size, self.fc_size, self.dropout)
            net.load_state_dict({k: torch.from_numpy(v) for k, v in state.items()})
            out[g] = (net.eval(), history)
        return out

    def _split(self, samples: Samples) -> tuple[Samples, Samples | None]:
        """Hold out ``valid_fraction`` of the (scenario, recording, target) trajectories."""
        traj = [samples[c].astype(str).astype(object) for c in ("scenario", "recording", "target_id")]
        names, inv = np.unique(traj[0] + "\x1f" + traj[1] + "\x1f" + traj[2], return_inverse=True)
        if self.valid_fraction == 0 or len(names) < 2:
            return samples, None
        n_valid = min(max(int(round(self.valid_fraction * len(names))), 1), len(names) - 1)
        held = np.zeros(len(names), dtype=bool)
        held[np.random.default_rng(self.seed).choice(len(names), n_valid, replace=False)] = True
        return samples.select(~held[inv.ravel()]), samples.select(held[inv.ravel()])

    def _train_one(self, torch, net, train: "SequenceData", valid: "SequenceData | None", gtype: str,
                   rng: np.random.Generator, ckpt: tuple[Path, str] | None = None) -> dict[str, Any]:
        """Adam on masked per-step BCE over length-bucketed batches, the monitored loss checked every
        ``check_every`` sequences and at each epoch's end; returns the training history of ``gtype``.
        ``ckpt``: (file, key) of the checkpoint resumed from and written at each epoch's end."""
        seqs = train.sequences_of(gtype)
        vseqs = valid.sequences_of(gtype) if valid is not None else np.zeros(0, dtype=np.int64)
        monitor = "valid" if len(vseqs) else "train"
        opt = torch.optim.Adam(net.parameters(), lr=self.lr)
        sched = torch.optim.lr_scheduler.ReduceLROnPlateau(opt, mode="min", factor=0.5, patience=self.lr_patience)
        best, best_check, best_state, stale, checks, seen, epoch = np.inf, 0, None, 0, 0, 0, 0
        start, stop, cpu0, earlier_cpu = 0, False, time.process_time(), 0.0
        saved = load_checkpoint(torch, *ckpt) if ckpt is not None else None
        if saved is not None:  # resume after the last finished epoch, in the state it ended with
            net.load_state_dict(saved["net"])
            opt.load_state_dict(saved["opt"])
            sched.load_state_dict(saved["sched"])
            rng.bit_generator.state = saved["rng"]
            torch.set_rng_state(saved["torch_rng"])
            best, best_check, best_state, stale = saved["best"], saved["best_check"], saved["best_state"], saved["stale"]
            checks, seen, start, stop, earlier_cpu = (saved["checks"], saved["seen"], saved["epoch"], saved["done"],
                                                     saved["cpu_s"])
            epoch = start
        from tqdm import tqdm

        bar = tqdm(total=self.epochs, initial=start, desc=f"lstm {gtype}", unit="epoch", leave=False,
                   disable=not show_progress())
        total, count, since = 0.0, 0, 0
        for epoch in range(start + 1, self.epochs + 1) if not stop else ():
            net.train()
            batches = bucketed_batches(train.index.lengths[seqs], self.batch_size, rng)
            for i, b in enumerate(batches):
                x, y, m = train.batch(torch, seqs[b], gtype)
                opt.zero_grad()
                loss_sum = bce_sum(torch, net(x), y, m)
                (loss_sum / m.sum()).backward()
                opt.step()
                total, count = total + float(loss_sum.detach()), count + int(m.sum())
                seen, since = seen + len(b), since + len(b)
                if i + 1 < len(batches) and (self.check_every is None or since < self.check_every):
                    continue
                loss = valid.loss(torch, net, vseqs, gtype) if monitor == "valid" else total / max(count, 1)
                net.train()
                total, count, since, checks = 0.0, 0, 0, checks + 1
                sched.step(loss)
                bar.set_postfix_str(f"{monitor} loss {loss:.4f}", refresh=False)
                if loss < best - 1e-7:
                    best, best_check, stale = loss, checks, 0
                    best_state = {k: v.detach().clone() for k, v in net.state_dict().items()}
                else:
                    stale += 1
                    if stale >= self.patience:
                        stop = True
                        break
            bar.update(1)
            if ckpt is not None:  # total, count and since are 0 here: an epoch ends with a check
                save_checkpoint(torch, *ckpt, {
                    "net": net.state_dict(), "opt": opt.state_dict(), "sched": sched.state_dict(),
                    "rng": rng.bit_generator.state, "torch_rng": torch.get_rng_state(), "best": float(best),
                    "best_check": best_check, "best_state": best_state, "stale": stale, "checks": checks,
                    "seen": int(seen), "epoch": epoch, "done": stop or epoch == self.epochs,
                    "cpu_s": earlier_cpu + time.process_time() - cpu0})
            if stop:
                break
        bar.close()
        if best_state is not None:
            net.load_state_dict(best_state)
        if not all(bool(torch.isfinite(w).all()) for w in net.parameters()):
            raise LSTMError(f"lstm: training the network of goal type {gtype!r} diverged (non-finite weights); "
                            f"use a smaller lr than {self.lr:g}")
        history = {"resumed_after_epoch": start, "earlier_cpu_s": round(earlier_cpu, 3)} if saved is not None else {}
        return {**history, "epochs": epoch, "checks": checks, "best_check": best_check, "sequences_seen": int(seen),
                "best_loss": float(best) if np.isfinite(best) else None,
                "monitor": monitor, "n_sequences": int(len(seqs)), "n_valid_sequences": int(len(vseqs))}

    # ------------------------------------------------------------ prediction
    def _check_fitted(self) -> None:
        if not self.is_fitted():
            raise LSTMError("lstm: the model is not fitted (call fit or load first)")

    def _check_row(self, samples: Samples, row: int) -> None:
        if not isinstance(row, (int, np.integer)) or isinstance(row, bool) or not 0 <= row < len(samples):
            raise LSTMError(f"row {row!r} is not a row of {samples.source} ({len(samples)} rows)")

    def logits(self, samples: Samples) -> np.ndarray:
        """Network output (logit) of every row (n_rows,) float64; NaN for unseen goal types."""
        self._check_fitted()
        if not len(samples):
            return np.zeros(0)
        data, sorted_out, out = SequenceData.build(self, samples), np.full(len(samples), np.nan), np.empty(len(samples))
        with torch_session(self.seed, self.num_threads) as torch, torch.no_grad():
            for gtype, net in self.networks_.items():
                seqs = data.sequences_of(gtype)
                seqs = seqs[np.argsort(data.index.lengths[seqs], kind="stable")]  # less padding
                for b in range(0, len(seqs), PREDICT_CHUNK):
                    chunk = seqs[b:b + PREDICT_CHUNK]
                    x, _, m = data.batch(torch, chunk, gtype)
                    pos, _ = pad_sequences(np.arange(len(samples)), data.index.starts[chunk], data.index.lengths[chunk])
                    sel = m.numpy()
                    sorted_out[pos[sel]] = net.eval()(x).double().numpy()[sel]
        out[data.index.order] = sorted_out
        return out

    def learned(self, goal_type: str, scenario: str | None = None, goal_index: int | None = None) -> bool:
        """Whether the goal type has a network (see :meth:`GoalRecognitionModel.learned`)."""
        self._check_fitted()
        return str(goal_type) in self.networks_

    def likelihood(self, samples: Samples, context=None) -> np.ndarray:
        """L(o|g) of every row (n_rows,): sigmoid of the network output at the row's step."""
        z = self.logits(samples)
        with np.errstate(over="ignore"):
            lik = 1.0 / (1.0 + np.exp(-z))
        return np.where(np.isnan(z), UNSEEN_LIKELIHOOD, lik)

    # ------------------------------------------------------------ explanation
    def attributions(self, samples: Samples, row: int, *, steps: int = 32) -> np.ndarray:
        """Integrated gradients of row ``row``'s logit per input feature, summed over the
        steps of its sequence (n_features,). The baseline is the all-zero input (every
        feature at its training mean, none missing), so the attributions add up to
        logit(row) - logit(baseline) (up to the ``steps``-point quadrature)."""
        x = self.input_sequence(samples, row)
        net = self.networks_[str(samples["goal_type"][row])]
        with torch_session(self.seed, self.num_threads) as torch:
            alphas = (torch.arange(steps, dtype=torch.float32) + 0.5) / steps
            path = (alphas[:, None, None] * torch.from_numpy(x)[None]).requires_grad_(True)
            net.eval()(path)[:, -1].sum().backward()
            grad = path.grad.mean(dim=0).double().numpy()
        return (grad * x).sum(axis=0)

    def explain(self, samples: Samples, row: int, context=None, *, top: int = 3) -> str:
        """Likelihood and posterior of row ``row`` and the inputs that moved the logit most."""
        self._check_fitted()
        self._check_row(samples, row)
        row, sid, t, gtype = int(row), samples["sample_id"][row], samples["time"][row], str(samples["goal_type"][row])
        keep = samples["sample_id"] == sid  # the query, plus the history its sequences read
        same = samples["time"] <= t
        for c in SEQUENCE_KEY[:-1]:
            same &= samples[c] == samples[c][row]
        sub = samples.select(keep | same)  # rows stay in table order
        r = int(np.flatnonzero(np.flatnonzero(keep | same) == row)[0])
        in_query = sub["sample_id"] == sid
        query = sub.select(in_query)
        prior = row_priors(query, self.priors)
        lik = self.likelihood(sub)[in_query]
        prob, fallback = normalise_groups(lik * prior, np.zeros(len(query), dtype=np.int64))
        q = int(np.flatnonzero(np.flatnonzero(keep) == row)[0])
        goal = f"{gtype} (goal {samples['goal_index'][row]}) has likelihood {lik[q]:.4g}"
        if gtype not in self.networks_:
            head = f"{goal} because no LSTM was trained for goal type {gtype}"
        else:
            attr = self.attributions(sub, r)
            order = [j for j in np.argsort(-np.abs(attr), kind="stable")[:top] if abs(attr[j]) > 5e-4]
            parts = ", ".join(f"{self.feature_list[j].replace('_', '-')} ({attr[j]:+.3g})" for j in order)
            head = (f"{goal} from the LSTM of goal type {gtype} over {len(self.input_sequence(sub, r))} "
                    f"observation(s) up to t = {t:.4g} s; an LSTM is not interpretable: " +
                    (f"the inputs that moved its logit most from the training-mean input (integrated gradients) "
                     f"are {parts}" if parts else "no input moved its logit from the training-mean input"))
        tail = (f"posterior probability {prob[q]:.4g} among the {len(query)} goals of sample {sid} "
                f"(prior weight {prior[q]:.4g})")
        if fallback[q]:
            tail += "; every goal of this sample has likelihood x prior 0, so the posterior is uniform"
        return f"{head}; {tail}."

    # ------------------------------------------------------------ files
    def _state(self) -> dict[str, Any]:
        self._check_fitted()
        nets = {}
        for gtype, net in self.networks_.items():
            tensors = {k: {"shape": list(v.shape), "data": base64.b64encode(
                v.detach().numpy().astype("<f4").tobytes()).decode("ascii")} for k, v in net.state_dict().items()}
            nets[gtype] = {"tensors": tensors, "history": self.history_.get(gtype, {})}
        return {"mean": self.mean_.tolist(), "std": self.std_.tolist(), "networks": nets}

    def _set_state(self, state: Mapping[str, Any], source: str) -> None:
        if not isinstance(state, Mapping) or not {"mean", "std", "networks"} <= set(state):
            raise ModelFileError(f"{source}: the lstm state must be an object with 'mean', 'std' and 'networks'")
        n = len(self.feature_list)
        try:
            mean, std = np.asarray(state["mean"], dtype=float), np.asarray(state["std"], dtype=float)
        except (TypeError, ValueError):
            raise ModelFileError(f"{source}: lstm 'mean'/'std' are not lists of numbers") from None
        if mean.shape != (n,) or std.shape != (n,) or not np.all(np.isfinite(mean)) or not np.all(std > 0):
            raise ModelFileError(f"{source}: lstm 'mean'/'std' must be {n} finite numbers (std > 0), one per "
                                 "feature")
        nets = state["networks"]
        if not isinstance(nets, Mapping) or not nets or len(nets) > MAX_NETWORKS:
            raise ModelFileError(f"{source}: lstm 'networks' must be an object of 1 to {MAX_NETWORKS} networks "
                                 f"(one a goal type), got {len(nets) if isinstance(nets, Mapping) else nets!r}")
        networks, history = {}, {}
        with torch_session(self.seed, self.num_threads) as torch:
            for gtype, d in nets.items():
                with torch.device("meta"):  # the shapes, allocating nothing: the file's tensors are checked first
                    shapes = network_class()(n, self.hidden_size, self.fc_size, self.dropout)
                tensors = decode_tensors(torch, shapes, d, f"{source}: network {gtype!r}")
                net = network_class()(n, self.hidden_size, self.fc_size, self.dropout)
                net.load_state_dict(tensors)
                networks[str(gtype)] = net.eval()
                history[str(gtype)] = dict(d["history"]) if isinstance(d.get("history"), Mapping) else {}
        self.mean_, self.std_, self.networks_, self.history_ = mean, std, networks, history

    @classmethod
    def load(cls, path: str | Path) -> "LSTMModel":
        """Read an LSTM written by :meth:`save` (ModelFileError for any other model's file)."""
        model = load_model(path)
        if not isinstance(model, cls):
            raise ModelFileError(f"{path}: a {model.name!r} model file, not an lstm one")
        return model
