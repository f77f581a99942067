"""Validated reading of one CSV table (pyarrow.csv) and atomic writing of tables.

Rows are numbered as a spreadsheet shows them: the header is row 1, the first data
row is row 2. Every problem raises :class:`RecordingError` naming the file, the row
(or the header) and the column.
"""

from __future__ import annotations

import csv
import difflib
from pathlib import Path
from typing import Mapping

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv

from recognizer.atomic import atomic_path
from ogrit_sim.recordings.model import RecordingError

_ARROW = {"int": pa.int64(), "float": pa.float64(), "str": pa.string()}


def header_check(path: Path, header: list[str], spec: Mapping[str, str]) -> None:
    """Raise for a missing column, naming a close (misspelt) column of the file when there is one."""
    missing = [c for c in spec if c not in header]
    if not missing:
        return
    extra = [c for c in header if c not in spec]
    parts = []
    for m in missing:
        close = difflib.get_close_matches(m, extra, n=1, cutoff=0.6)
        parts.append(f"missing column {m!r}" + (f" (found {close[0]!r}: misspelt?)" if close else ""))
    raise RecordingError(f"{path}: row 1 (header): {'; '.join(parts)}")


def _read_header(path: Path) -> list[str]:
    try:
        with open(path, newline="", encoding="utf-8") as f:
            header = next(csv.reader(f), None)
    except FileNotFoundError:
        raise RecordingError(f"{path}: file does not exist") from None
    except UnicodeDecodeError as e:
        raise RecordingError(f"{path}: not a UTF-8 text file ({e})") from None
    if not header:
        raise RecordingError(f"{path}: empty file (no header row)")
    return [h.strip() for h in header]


def _locate_bad(path: Path, col: str, kind: str) -> str | None:
    """Find the first cell of ``col`` that does not parse as ``kind`` (slow path, errors only)."""
    conv = int if kind == "int" else float
    with open(path, newline="", encoding="utf-8") as f:
        for row, rec in enumerate(csv.DictReader(f), start=2):
            v = (rec.get(col) or "").strip()
            if v.lower() in ("", "nan", "null", "na", "n/a", "none", "-nan"):
                continue  # reported later as empty/NaN
            try:
                conv(v)
            except ValueError:
                return f"{path}: row {row}: column {col!r}: {v!r} is not {'an integer' if kind == 'int' else 'a number'}"
    return None


def read_table(path: Path, spec: Mapping[str, str], *, allow_nan: tuple[str, ...] = ()) -> dict[str, np.ndarray]:
    """Read the columns of ``spec`` (name -> 'int' | 'float' | 'str') as numpy arrays.

    Empty cells and NaN in numeric columns are errors unless the column is in ``allow_nan``.
    """
    path = Path(path)
    header_check(path, _read_header(path), spec)
    opts = pacsv.ConvertOptions(column_types={c: _ARROW[k] for c, k in spec.items()},
                                include_columns=list(spec), strings_can_be_null=False)
    try:
        table = pacsv.read_csv(path, convert_options=opts)
    except pa.ArrowInvalid as e:
        for c, k in spec.items():
            if k != "str":
                where = _locate_bad(path, c, k)
                if where:
                    raise RecordingError(where) from None
        raise RecordingError(f"{path}: {e}") from None
    out: dict[str, np.ndarray] = {}
    for c, k in spec.items():
        col = table.column(c)
        if k == "str":
            out[c] = np.asarray(col.to_pylist(), dtype=object)
            continue
        if col.null_count and c not in allow_nan:
            first = int(np.flatnonzero(np.asarray(col.is_null().to_numpy(zero_copy_only=False)))[0])
            raise RecordingError(f"{path}: row {first + 2}: column {c!r} is empty or NaN")
        a = col.to_numpy(zero_copy_only=False)
        if k == "float":
            a = np.asarray(a, dtype=float)
            bad = ~np.isfinite(a)
            if bad.any() and c not in allow_nan:
                first = int(np.flatnonzero(bad)[0])
                raise RecordingError(f"{path}: row {first + 2}: column {c!r} is {a[first]} (not finite)")
        out[c] = a
    return out


def write_csv_atomic(path: Path, columns: Mapping[str, np.ndarray | list]) -> Path:
    """Write columns (in order) as a CSV file: tmp file in the same folder + ``os.replace``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    table = pa.table({k: pa.array(v) for k, v in columns.items()})
    with atomic_path(path) as tmp:
        pacsv.write_csv(table, str(tmp), write_options=pacsv.WriteOptions(quoting_style="none",
                                                                          quoting_header="none"))
    return path
