"""The benchmarks' JSON output: ``--json-out FILE`` writes the figures a benchmark prints, with provenance.

A benchmark collects its figures in a :class:`Figures` and writes them when ``--json-out`` is given::

    {"benchmark": "bench_tree", "description": "...", "command": "python benchmarks/bench_tree.py --rows 100000",
     "clock": "wall" | "cpu" | null,
     "figures": [{"name": "fit, 100000 rows", "value": 1.4, "unit": "s", "target": "<= 30 s"}, ...],
     "provenance": {"command": ..., "seed": ..., "version": ..., "commit": ..., "machine": {...}}}

The docs' performance page (``tools/render_docs.py``) renders these files from ``docs/data/bench/``;
``--json-out`` itself is left out of the recorded command.
"""

from __future__ import annotations

import argparse
import os
import shlex
import sys
from pathlib import Path
from typing import Any


def add_json_out(parser: argparse.ArgumentParser) -> None:
    """Add ``--json-out FILE``."""
    parser.add_argument("--json-out", metavar="FILE", default=None,
                        help="also write the figures, with their command and provenance, as JSON to FILE")


def command() -> str:
    """``python benchmarks/NAME.py ARGS`` of this process, without ``--json-out FILE``."""
    args, skip = [], False
    for a in sys.argv[1:]:
        if skip:
            skip = False
            continue
        if a == "--json-out":
            skip = True
            continue
        if a.startswith("--json-out="):
            continue
        args.append(a)
    return " ".join(["python", f"benchmarks/{Path(sys.argv[0]).name}"] + [shlex.quote(a) for a in args])


class Figures:
    """The figures of one benchmark run, in the order printed."""

    def __init__(self, benchmark: str, description: str, *, clock: str | None = None, seed: Any = None) -> None:
        self.benchmark, self.description, self.clock, self.seed = benchmark, description, clock, seed
        self.load_average = round(os.getloadavg()[0], 2)  # when the figures are begun (the docs: "at the start"), not written
        self.rows: list[dict[str, Any]] = []

    def add(self, name: str, value: float | int | str | None, unit: str = "", target: str | None = None) -> None:
        """One figure: what it is, its value and unit, and its target when it has one."""
        if isinstance(value, float) and value != value:  # NaN: not measured
            value = None
        row = {"name": name, "value": value, "unit": unit}
        if target is not None:
            row["target"] = target
        self.rows.append(row)

    def document(self) -> dict[str, Any]:
        from experiments.provenance import provenance

        cmd = command()
        return {"benchmark": self.benchmark, "description": self.description, "command": cmd, "clock": self.clock,
                "load_average": self.load_average, "figures": self.rows,
                "provenance": provenance(self.seed, cmd)}

    def write(self, path: str | os.PathLike | None) -> None:
        """Write the document to ``path`` atomically (nothing when ``path`` is None)."""
        if path is None:
            return
        from recognizer.atomic import write_json

        write_json(Path(path), self.document())
        print(f"wrote {path}")
