"""The samples table: one row per (query, goal), columnar, shared by the dataset
extractor, every model and the metrics.

A *query* is one (scenario, recording, ego, target, time); its rows are the goals
generated for the target, and they share a ``sample_id``. ``predict_proba`` of every
model returns one probability per row, normalised within each ``sample_id``.

Columns (numpy arrays of equal length):

==================  =======  ===================================================
sample_id           int64    query id; rows of one query are contiguous
scenario            str      scenario name
recording           str      recording id
ego_id, target_id   str      vehicle ids
time                float64  [s] time in the recording
fraction            float64  fraction of the target's trajectory completed [0, 1]
goal_index          int64    index of this goal among the scenario's goals
goal_type           str      goal type of this goal for this target
goal_x, goal_y      float64  [m] goal point
label               bool     this goal is the target's true goal
<feature>           float64  every name in ``recognizer.schema.ALL_FEATURES``
seen_<feature>      float64  optional (all or none): the as-seen value of each
                             possibly-missing feature, ``recognizer.schema.SEEN_FEATURES``
==================  =======  ===================================================

Binary features are stored as 0.0 / 1.0. Base features hold their ground-truth
value even when the ego cannot see it; the indicators say when that is the case.
A table made by the query builder (extraction, the online recognizer) also holds the
*as-seen* columns :data:`~recognizer.schema.SEEN_FEATURES` (:attr:`Samples.has_seen`): each
possibly-missing feature as the ego sees it, a vehicle it does not see being absent (their
definitions are in :mod:`recognizer.schema`); a hand-made table may leave them out, and a
model that reads them (``grit_unaware``) then refuses it. Tables with and without them cannot
be concatenated.
No feature is NaN, except in a table built online for one model
(``not_computed``: columns of :data:`~recognizer.schema.OPTIONAL_FEATURES` the model does
not read for some goals, NaN there); such a table cannot be written to a file.
Stored as Parquet (pyarrow) so that a data person can open it with pandas/polars.
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterable, Mapping, Sequence

import numpy as np

from recognizer.atomic import atomic_path
from recognizer.schema import ALL_FEATURES, OPTIONAL_FEATURES, SEEN_FEATURES
from recognizer.errors import OgritSimError

META_COLUMNS: dict[str, str] = {
    "sample_id": "int64",
    "scenario": "str",
    "recording": "str",
    "ego_id": "str",
    "target_id": "str",
    "time": "float64",
    "fraction": "float64",
    "goal_index": "int64",
    "goal_type": "str",
    "goal_x": "float64",
    "goal_y": "float64",
    "label": "bool",
}
COLUMNS: dict[str, str] = {**META_COLUMNS, **{f: "float64" for f in ALL_FEATURES}}
SEEN_COLUMNS: dict[str, str] = {f: "float64" for f in SEEN_FEATURES}
"""The optional as-seen columns: a table has all of them or none."""


_FINITE = ALL_FEATURES + ("time", "fraction", "goal_x", "goal_y")  # columns that must be finite


class SamplesError(OgritSimError, ValueError):
    """A samples table is malformed (missing column, NaN where not allowed, ...)."""


def _as(col: str, kind: str, v) -> np.ndarray:
    if kind == "str":
        if isinstance(v, np.ndarray) and v.dtype == object and v.ndim == 1 and \
                all(type(x) is str for x in v.tolist()):
            return v  # already an object array of str (the common case; the conversion costs more)
        return np.asarray(v, dtype=object).astype(str).astype(object)
    return np.asarray(v, dtype=kind)


def _shared_strings(col) -> np.ndarray:
    """An Arrow string column as an object array whose equal strings are one ``str`` object.

    Arrow's own conversion makes a ``str`` object per row (about 60 bytes each, so the five string
    columns cost ~900 bytes a row, three times the numeric ones: a paper-scale training set of 19 M
    rows took 22 GB); dictionary-encoded, a row costs its 8-byte reference (a column holds a few
    hundred distinct values: scenario, recording, vehicle ids, goal type)."""
    import pyarrow as pa

    if not len(col):
        return np.zeros(0, dtype=object)
    enc = col.combine_chunks().dictionary_encode() if isinstance(col, pa.ChunkedArray) else col.dictionary_encode()
    if enc.null_count:  # a null is no string: left for the validation to name
        return col.to_numpy(zero_copy_only=False)
    values = np.array(enc.dictionary.to_pylist() + [None], dtype=object)[:-1]  # (an object array, even of one)
    return values[enc.indices.to_numpy(zero_copy_only=False)]


class Samples:
    """A validated, immutable-by-convention columnar table (see module docstring)."""

    def __init__(self, columns: Mapping[str, Sequence], *, source: str = "<samples>",
                 not_computed: Iterable[str] = ()):
        not_computed = frozenset(not_computed)
        bad_nc = sorted(not_computed - set(OPTIONAL_FEATURES))
        if bad_nc:
            raise SamplesError(f"{source}: only {', '.join(OPTIONAL_FEATURES)} may be left not computed, "
                               f"got {', '.join(bad_nc)}")
        missing = [c for c in COLUMNS if c not in columns]
        if missing:
            raise SamplesError(f"{source}: missing column(s): {', '.join(missing)}")
        seen = [c for c in SEEN_COLUMNS if c in columns]
        if seen and len(seen) != len(SEEN_COLUMNS):
            raise SamplesError(f"{source}: the as-seen columns come all or none; missing "
                               f"{', '.join(c for c in SEEN_COLUMNS if c not in columns)}")
        layout = {**COLUMNS, **SEEN_COLUMNS} if seen else COLUMNS
        cols = {}
        n = None
        for c, kind in layout.items():
            try:
                a = _as(c, kind, columns[c])
            except (TypeError, ValueError) as e:
                raise SamplesError(f"{source}: column {c!r} cannot be read as {kind}: {e}") from None
            if a.ndim != 1:
                raise SamplesError(f"{source}: column {c!r} must be one-dimensional")
            if n is None:
                n = len(a)
            elif len(a) != n:
                raise SamplesError(f"{source}: column {c!r} has {len(a)} rows, expected {n}")
            cols[c] = a
        finite = _FINITE + tuple(seen)
        checked = [c for c in finite if c not in not_computed]
        if n and not np.isfinite(np.concatenate([cols[c] for c in checked])).all() or \
                any(np.isinf(cols[c]).any() for c in not_computed):  # one pass; find the column on failure
            for c in finite:
                bad = np.isinf(cols[c]) if c in not_computed else ~np.isfinite(cols[c])
                if bad.any():
                    raise SamplesError(f"{source}: column {c!r} has a NaN/inf at row {int(np.flatnonzero(bad)[0])}")
        self._cols = cols
        self.source = source
        self.not_computed = not_computed

    # ----------------------------------------------------------------- access
    def __len__(self) -> int:
        return len(self._cols["sample_id"])

    def __getitem__(self, col: str) -> np.ndarray:
        return self._cols[col]

    def __contains__(self, col: str) -> bool:
        return col in self._cols

    @property
    def has_seen(self) -> bool:
        """Whether the table holds the as-seen columns :data:`SEEN_COLUMNS`."""
        return SEEN_FEATURES[0] in self._cols

    @property
    def columns(self) -> dict[str, np.ndarray]:
        return dict(self._cols)

    def matrix(self, features: Sequence[str]) -> np.ndarray:
        """Feature matrix of shape (n_rows, len(features)), float64."""
        return np.column_stack([self._cols[f] for f in features]) if features else np.zeros((len(self), 0))

    def select(self, mask) -> "Samples":
        """Rows where ``mask`` (bool array or indices) holds."""
        return Samples({c: a[mask] for c, a in self._cols.items()}, source=self.source,
                       not_computed=self.not_computed)

    def group_index(self) -> tuple[np.ndarray, np.ndarray]:
        """(unique sample ids, inverse index mapping each row to its group)."""
        return np.unique(self._cols["sample_id"], return_inverse=True)

    @classmethod
    def concat(cls, parts: Iterable["Samples"], *, renumber: bool = True) -> "Samples":
        """Concatenate tables; with ``renumber`` sample ids are made unique across parts."""
        parts = [p for p in parts if len(p)]
        if not parts:
            return cls.empty()
        seen = {p.has_seen for p in parts}
        if len(seen) > 1:
            raise SamplesError("cannot concatenate tables with and without the as-seen columns: "
                               + ", ".join(f"{p.source} ({'with' if p.has_seen else 'without'})" for p in parts[:4]))
        layout = {**COLUMNS, **SEEN_COLUMNS} if seen.pop() else COLUMNS
        cols = {c: [] for c in layout}
        not_computed = frozenset().union(*(p.not_computed for p in parts))
        offset = 0
        for p in parts:
            for c in layout:
                a = p[c]
                if c == "sample_id" and renumber:
                    _, inv = np.unique(a, return_inverse=True)
                    a = inv.astype(np.int64) + offset
                    offset = int(a.max()) + 1
                cols[c].append(a)
        return cls({c: np.concatenate(v) for c, v in cols.items()}, not_computed=not_computed)

    @classmethod
    def empty(cls) -> "Samples":
        return cls({c: np.zeros(0, dtype=object if k == "str" else k) for c, k in COLUMNS.items()})

    # ----------------------------------------------------------------- files
    def to_arrow(self):
        import pyarrow as pa

        return pa.table({c: pa.array(list(a) if COLUMNS.get(c) == "str" else a) for c, a in self._cols.items()})

    def write_parquet(self, path: str | Path) -> Path:
        """Write atomically (temporary file + rename) to ``path``."""
        import pyarrow.parquet as pq

        path = Path(path)
        if self.not_computed:
            raise SamplesError(f"{self.source}: features {', '.join(sorted(self.not_computed))} were not computed "
                               f"(an online table for one model); it cannot be stored as a dataset")
        with atomic_path(path) as tmp:
            pq.write_table(self.to_arrow(), str(tmp), compression="zstd")
        return path

    @classmethod
    def read_parquet(cls, path: str | Path) -> "Samples":
        """Read a table written by :meth:`write_parquet` (clear error if it is not one)."""
        import pyarrow.parquet as pq
        import pyarrow as pa

        path = Path(path)
        if not path.exists():
            raise SamplesError(f"{path}: no such samples file")
        try:
            t = pq.read_table(path)
        except (pa.ArrowInvalid, OSError) as e:
            raise SamplesError(f"{path}: not a readable Parquet samples file: {e}") from None
        return cls({c: _shared_strings(t.column(c)) if COLUMNS.get(c) == "str"
                    else t.column(c).to_numpy(zero_copy_only=False) for c in t.column_names}, source=str(path))
