"""The samples table's optional as-seen columns: all or none, kept through select, concat and Parquet."""

from __future__ import annotations

import numpy as np
import pytest

from model_testdata import make_samples
from recognizer.samples import Samples, SamplesError
from recognizer.schema import SEEN_FEATURES


def test_the_as_seen_columns_come_all_or_none():
    s = make_samples([{}, {}], seen=True)
    assert s.has_seen and set(SEEN_FEATURES) <= set(s.columns)
    assert not make_samples([{}]).has_seen
    cols = s.columns
    del cols[SEEN_FEATURES[0]]
    with pytest.raises(SamplesError, match="all or none"):
        Samples(cols)
    cols = s.columns
    cols["seen_vehicle_in_front_dist"] = np.array([np.nan, 1.0])
    with pytest.raises(SamplesError, match="seen_vehicle_in_front_dist"):
        Samples(cols)


def test_select_concat_and_parquet_keep_them(tmp_path):
    s = make_samples([{"seen_vehicle_in_front_dist": 7.0}, {}], seen=True)
    assert s.select(np.array([0]))["seen_vehicle_in_front_dist"].tolist() == [7.0]
    both = Samples.concat([s, s])
    assert both.has_seen and len(both) == 4
    back = Samples.read_parquet(s.write_parquet(tmp_path / "s.parquet"))
    assert back.has_seen and np.array_equal(back["seen_vehicle_in_front_dist"], s["seen_vehicle_in_front_dist"])
    with pytest.raises(SamplesError, match="with and without"):
        Samples.concat([s, make_samples([{}])])


def test_a_parquet_table_holds_each_distinct_string_once(tmp_path):
    """Read back, the string columns equal what was written, and rows with the same value share one ``str``
    object (8 bytes a row, not ~60: a paper-scale training set otherwise took 22 GB)."""
    rows = [{"ego_id": f"e{i % 3}", "target_id": f"t{i % 5}"} for i in range(40)]
    s = make_samples(rows)
    back = Samples.read_parquet(s.write_parquet(tmp_path / "s.parquet"))
    for c in ("scenario", "recording", "ego_id", "target_id", "goal_type"):
        assert back[c].dtype == object and back[c].tolist() == s[c].tolist()
        assert all(type(v) is str for v in back[c])
        assert len({id(v) for v in back[c]}) == len(set(s[c].tolist())), c
    assert len(Samples.read_parquet(Samples.empty().write_parquet(tmp_path / "empty.parquet"))) == 0
