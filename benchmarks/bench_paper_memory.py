"""Memory and time of the paper preset's LSTM training at the datasets' scale, read from a run's cache.

The paper preset's cross-dataset part trains on 66 openDD recordings of 1200 s (19 M rows): the largest
training set the project builds, and the one that ran out of 24 GB (see the CHANGELOG). This reads the
extracted recordings of a run (``OUT/cross-dataset/cache/rdb*/RECORDING.parquet``, split into training and
validation by each scenario's split, as the runner does), then trains the paper's LSTM for ``--epochs``
epochs with ``--jobs`` processes, and prints: the rows, the memory the tables take once read and
concatenated, the machine's peak memory in use while the LSTM trains (``MemTotal - MemAvailable``, sampled
every 0.5 s: it counts the training processes and the memory-mapped data they share once), and the
wall and CPU time of the epochs (the CPU time of this process and its training processes).

    python benchmarks/bench_paper_memory.py --run runs/paper [--part cross-dataset] [--epochs 1] [--jobs 2]
                                            [--json-out FILE]

Nearly every openDD row is of one goal type (``exit-roundabout``), so the cross-dataset LSTM is in effect
one network that ``--jobs`` cannot split: an epoch's time times the epochs early stopping takes (at least ``patience`` + 1
= 11, at most 100) is the part's training time on any number of cores.
"""

from __future__ import annotations

import argparse
import threading
import time
from pathlib import Path

from benchjson import Figures, add_json_out


def used_gb() -> float:
    """The machine's memory in use [GB] (``MemTotal - MemAvailable`` of ``/proc/meminfo``)."""
    info = {}
    with open("/proc/meminfo", encoding="ascii") as f:
        for line in f:
            k, v = line.split(":", 1)
            info[k] = int(v.split()[0])
    return (info["MemTotal"] - info["MemAvailable"]) / 1e6


class PeakMemory:
    """The peak of :func:`used_gb` while the ``with`` block runs (sampled every ``every`` seconds)."""

    def __init__(self, every: float = 0.5) -> None:
        self.every, self.peak, self._stop = every, used_gb(), threading.Event()

    def _watch(self) -> None:
        while not self._stop.wait(self.every):
            self.peak = max(self.peak, used_gb())

    def __enter__(self) -> "PeakMemory":
        self._thread = threading.Thread(target=self._watch, daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join()
        self.peak = max(self.peak, used_gb())


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", type=Path, required=True, help="an `ogrit-sim experiment paper --out` folder")
    ap.add_argument("--part", default="cross-dataset", choices=("cross-dataset", "within"))
    ap.add_argument("--epochs", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    add_json_out(ap)
    args = ap.parse_args(argv)

    from experiments.config import CROSS_TRAIN, WITHIN_SCENARIOS
    from experiments.evaluation import cpu_with_children
    from recognizer.models.lstm import LSTMModel
    from recognizer.samples import Samples
    from recognizer.scenario import load_scenario

    cache = args.run / args.part / "cache"
    scenarios = CROSS_TRAIN if args.part == "cross-dataset" else WITHIN_SCENARIOS
    base = used_gb()
    parts: dict[str, list[Samples]] = {"train": [], "valid": []}
    for sc in scenarios:
        split = load_scenario(sc).split
        for p in parts:
            parts[p] += [Samples.read_parquet(f) for rec in split.of(p) if (f := cache / sc / f"{rec}.parquet").exists()]
    n_files = sum(map(len, parts.values()))
    if not n_files:
        raise SystemExit(f"{cache}: no extracted recordings (run `ogrit-sim experiment paper --out {args.run} "
                         f"--parts {args.part}` first)")
    train, valid = (Samples.concat(parts[p]) for p in ("train", "valid"))
    del parts
    read = used_gb() - base
    fig = Figures("paper_memory", f"the paper preset's {args.part} LSTM at the datasets' scale", clock="wall and CPU")
    fig.add("recordings read", n_files)
    fig.add("training rows", len(train))
    fig.add("validation rows", len(valid))
    fig.add("memory of the tables, read and concatenated", round(read, 2), "GB")
    model = LSTMModel(epochs=args.epochs)
    t0, w0 = cpu_with_children(), time.perf_counter()
    with PeakMemory() as peak:
        model.fit(train, valid=valid, jobs=args.jobs)
    cpu, wall = cpu_with_children() - t0, time.perf_counter() - w0
    fig.add("peak memory in use while the LSTM trains (machine)", round(peak.peak, 2), "GB")
    fig.add("goal types (networks)", len(model.networks_))
    fig.add("training sequences of the largest network", max(h["n_sequences"] for h in model.history_.values()))
    fig.add(f"wall time of {args.epochs} epoch(s)", round(wall, 1), "s")
    fig.add(f"CPU time of {args.epochs} epoch(s)", round(cpu, 1), "s")
    for row in fig.rows:
        print(f"{row['name']}: {row['value']} {row['unit']}".rstrip())
    fig.write(args.json_out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
