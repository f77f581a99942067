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
