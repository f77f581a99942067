"""grit_unaware: trained on the true values, applied to what the ego sees, no indicators."""

from __future__ import annotations

import numpy as np
import pytest

from model_testdata import cells, make_samples
from recognizer.models import ModelError, load_model, make_model
from recognizer.schema import INDICATOR_FEATURES, NO_VEHICLE_DIST

# straight-on is the true goal when the vehicle in front is far (it drives on), not when it is near
TRAIN = cells("straight-on", [({"vehicle_in_front_dist": 8.0}, 5, 45), ({"vehicle_in_front_dist": 80.0}, 45, 5)])


@pytest.fixture(scope="module")
def unaware():
    return make_model("grit_unaware").fit(make_samples(TRAIN))


def test_it_reads_every_base_feature_and_no_indicator(unaware):
    assert not set(unaware.feature_list) & set(INDICATOR_FEATURES)
    assert "vehicle_in_front_dist" in unaware.trees_["straight-on"].features_tested()
    with pytest.raises(ModelError, match="no indicators"):
        make_model("grit_unaware", features=["speed", "vehicle_in_front_missing"]).fit(make_samples(TRAIN))


def test_it_sees_the_default_value_where_the_true_one_was_hidden(unaware):
    near = {"vehicle_in_front_dist": 8.0, "goal_type": "straight-on"}
    visible = make_samples([near], seen=True)  # seen_vehicle_in_front_dist = 8 m: the ego sees it
    hidden = make_samples([{**near, "seen_vehicle_in_front_dist": NO_VEHICLE_DIST,
                            "vehicle_in_front_missing": 1.0}], seen=True)  # the ego does not see it
    lv, lh = unaware.likelihood(visible)[0], unaware.likelihood(hidden)[0]
    assert lv < 0.2 < 0.8 < lh  # the absent vehicle reads as a free road: "drives on"
    oracle = make_model("ogrit_oracle").fit(make_samples(TRAIN))
    assert oracle.likelihood(hidden)[0] == pytest.approx(lv)  # the oracle keeps the true 8 m
    ogrit = make_model("ogrit").fit(make_samples(TRAIN))
    assert ogrit.likelihood(visible)[0] == pytest.approx(lv)  # OGRIT: the same tree where nothing is missing


def test_it_refuses_a_table_without_the_as_seen_columns(unaware):
    with pytest.raises(ModelError, match="seen_"):
        unaware.predict_proba(make_samples([{"goal_type": "straight-on"}]))


def test_the_file_loads_back_to_identical_predictions(unaware, tmp_path):
    rows = make_samples([{"vehicle_in_front_dist": d, "seen_vehicle_in_front_dist": s}
                         for d, s in ((8.0, 8.0), (8.0, 100.0), (80.0, 80.0))], seen=True)
    again = load_model(unaware.save(tmp_path / "u.json"))
    assert again.name == "grit_unaware" and np.array_equal(again.likelihood(rows), unaware.likelihood(rows))
    assert "because" in again.explain(rows, 1)


def test_its_true_value_twin_reads_the_hidden_values_and_leaves_the_model_as_it_was(unaware):
    near = {"vehicle_in_front_dist": 8.0, "goal_type": "straight-on"}
    hidden = make_samples([{**near, "seen_vehicle_in_front_dist": NO_VEHICLE_DIST,
                            "vehicle_in_front_missing": 1.0}], seen=True)
    twin = unaware.reading_true_values()
    assert twin.reads_true_values and not unaware.reads_true_values and twin.trees_ is unaware.trees_
    visible = make_samples([near], seen=True)
    assert twin.likelihood(hidden)[0] == pytest.approx(unaware.likelihood(visible)[0])  # reads the true 8 m
    assert unaware.likelihood(hidden)[0] > 0.8  # the model itself still reads the free road
