"""Validated reading of one CSV table (pyarrow.csv) and atomic writing of tables.

Rows are numbered as a spreadsheet shows them: the header is row 1, the first data
row is row 2. Every problem raises :class:`RecordingError` naming the file, the row
(or the header) and the column.
"""

from __future__ import annotations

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


MAX_HEADER_BYTES = 64 * 1024  # [bytes] a real header is under 300 bytes
BLOCK_SIZE = 1 << 20  # [bytes] pyarrow block; a row longer than this is an error (real rows: < 300 bytes)
# the datasets write plain unquoted CSV: a '"' is an ordinary (bad) character, not a quote
_READ = pacsv.ReadOptions(block_size=BLOCK_SIZE)
_PARSE = pacsv.ParseOptions(quote_char=False)
_NAN_WORDS = ("", "nan", "null", "na", "n/a", "none", "-nan")


def _read_header(path: Path) -> list[str]:
    """Row 1, read with a length limit (a huge first line fails at once, in bounded memory)."""
    try:
        with open(path, "rb") as f:
            raw = f.readline(MAX_HEADER_BYTES + 1)
    except FileNotFoundError:
        raise RecordingError(f"{path}: file does not exist") from None
    except IsADirectoryError:
        raise RecordingError(f"{path}: is a folder, not a CSV file") from None
    if len(raw) > MAX_HEADER_BYTES:
        raise RecordingError(f"{path}: row 1 (header) is longer than {MAX_HEADER_BYTES} bytes: "
                             "not an inD/rounD CSV file")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise RecordingError(f"{path}: not a UTF-8 text file ({e})") from None
    if "\x00" in text:
        raise RecordingError(f"{path}: row 1 (header) holds NUL bytes: not a CSV text file")
    text = text.rstrip("\r\n")
    if not text.strip():
        raise RecordingError(f"{path}: empty file (no header row)")
    return [h.strip() for h in text.split(",")]


def _locate_bad(path: Path, col: str, kind: str, allow_nan: bool = False) -> str | None:
    """Find the first cell of ``col`` that does not parse as ``kind`` (slow path, errors only)."""
    try:
        table = pacsv.read_csv(path, read_options=_READ, parse_options=_PARSE,
                               convert_options=pacsv.ConvertOptions(column_types={col: pa.string()},
                                                                    include_columns=[col]))
    except pa.ArrowInvalid:
        return None
    conv = int if kind == "int" else float
    for row, cell in enumerate(table.column(col).to_pylist(), start=2):
        v = (cell or "").strip()
        if v.lower() in _NAN_WORDS:
            if allow_nan:
                continue
            return f"{path}: row {row}: column {col!r} is empty or NaN"
        try:
            num = conv(v)
        except ValueError:
            what = "an integer" if kind == "int" else "a number"
            return f"{path}: row {row}: column {col!r}: {v[:40]!r} is not {what}"
        if kind == "int" and not -(2 ** 63) <= num < 2 ** 63:
            return f"{path}: row {row}: column {col!r}: {v[:40]!r} is out of the 64-bit integer range"
    return None


def _locate_row(path: Path, n_header: int) -> str | None:
    """The first row with another number of cells than the header, or longer than BLOCK_SIZE
    (unquoted CSV as the datasets write it; reads one bounded line at a time)."""
    with open(path, "rb") as f:
        f.readline(MAX_HEADER_BYTES + 1)
        for row, line in enumerate(iter(lambda: f.readline(BLOCK_SIZE + 1), b""), start=2):
            if len(line) > BLOCK_SIZE:
                return f"{path}: row {row}: longer than {BLOCK_SIZE} bytes: not an inD/rounD CSV file"
            cells = line.rstrip(b"\r\n").count(b",") + 1
            if line.strip() and cells != n_header:
                return f"{path}: row {row}: {cells} cells, the header has {n_header} (truncated or extra cells?)"
    return None


def read_table(path: Path, spec: Mapping[str, str], *, allow_nan: tuple[str, ...] = (),
               limits: Mapping[str, tuple[float, float]] | None = None) -> dict[str, np.ndarray]:
    """Read the columns of ``spec`` (name -> 'int' | 'float' | 'str') as numpy arrays.

    Empty cells and NaN in numeric columns are errors unless the column is in ``allow_nan``;
    ``limits`` (column -> (lo, hi), inclusive) rejects values outside the range.
    """
    path = Path(path)
    header_check(path, _read_header(path), spec)
    opts = pacsv.ConvertOptions(column_types={c: _ARROW[k] for c, k in spec.items()},
                                include_columns=list(spec), strings_can_be_null=False)
    try:
        table = pacsv.read_csv(path, read_options=_READ, parse_options=_PARSE, convert_options=opts)
    except (pa.ArrowInvalid, pa.ArrowNotImplementedError) as e:
        where = _locate_row(path, len(_read_header(path)))
        if where:
            raise RecordingError(where) from None
        for c, k in spec.items():
            if k != "str":
                where = _locate_bad(path, c, k, c in allow_nan)
                if where:
                    raise RecordingError(where) from None
        raise RecordingError(f"{path}: {' '.join(str(e).split())[:200]}") from None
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
        if limits and c in limits:
            check_range(path, c, a, *limits[c])
        out[c] = a
    return out


def check_range(path: Path | str, col: str, a: np.ndarray, lo: float, hi: float, first_row: int = 2) -> None:
    """Raise naming the first row whose ``col`` is outside [lo, hi] (NaN passes: checked elsewhere)."""
    bad = (a < lo) | (a > hi)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise RecordingError(f"{path}: row {i + first_row}: column {col!r} is {a[i]:.6g}, "
                             f"outside [{lo:g}, {hi:g}]")


def write_csv_atomic(path: Path, columns: Mapping[str, np.ndarray | list]) -> Path:
    """Write columns (in order) as a CSV file: tmp file in the same folder + ``os.replace``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    table = pa.table({k: pa.array(v) for k, v in columns.items()})
    with atomic_path(path) as tmp:
        pacsv.write_csv(table, str(tmp), write_options=pacsv.WriteOptions(quoting_style="none",
                                                                          quoting_header="none"))
    return path
