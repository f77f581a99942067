"""The feature schema: the paper's sets M (possibly missing), B (never missing) and C (indicators)."""

from recognizer.schema import (BASE_FEATURES, INDICATOR_FEATURES, NEVER_MISSING, POSSIBLY_MISSING,
                               POSSIBLY_MISSING_DEV, indicator_of)

PAPER_M = {  # the paper's list, Sec. "Handling Missing Features", with its indicator
    "exit_number": "exit_number_missing",
    "speed": "target_1s_occluded",
    "acceleration": "target_1s_occluded",
    "heading_change_1s": "target_1s_occluded",
    "vehicle_in_front_dist": "vehicle_in_front_missing",
    "vehicle_in_front_speed": "vehicle_in_front_missing",
    "oncoming_vehicle_dist": "oncoming_vehicle_missing",
    "oncoming_vehicle_speed": "oncoming_vehicle_missing",
}


def test_possibly_missing_is_the_papers_set_m():
    assert dict(POSSIBLY_MISSING) == PAPER_M


def test_roundabout_binaries_are_never_missing_so_grit_keeps_them():
    for f in ("roundabout_uturn", "roundabout_slip_road"):
        assert f in NEVER_MISSING and indicator_of(f) is None
    assert set(NEVER_MISSING) | set(POSSIBLY_MISSING) == set(BASE_FEATURES)
    assert not set(NEVER_MISSING) & set(POSSIBLY_MISSING)
    assert set(POSSIBLY_MISSING.values()) <= set(INDICATOR_FEATURES)


def test_dev_variant_adds_only_the_roundabout_binaries():
    extra = set(POSSIBLY_MISSING_DEV) - set(POSSIBLY_MISSING)
    assert extra == {"roundabout_uturn", "roundabout_slip_road"}
    assert all(POSSIBLY_MISSING_DEV[f] == "exit_number_missing" for f in extra)
