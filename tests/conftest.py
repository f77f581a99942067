"""Shared fixtures.

``shared_reference``: the OGRIT reference maps/configs in ``../shared/reference``;
tests that use it skip cleanly when it is absent (e.g. on a user's machine).
"""

from __future__ import annotations

import pytest

from recognizer.paths import shared_reference_dir


@pytest.fixture(scope="session")
def shared_reference():
    ref = shared_reference_dir()
    if ref is None:
        pytest.skip("../shared/reference is not present")
    return ref


def _has_sumo() -> bool:
    try:
        from ogrit_sim.sumo_home import sumo_binary

        sumo_binary("sumo")
        return True
    except Exception:
        return False


def pytest_collection_modifyitems(config, items):
    if _has_sumo():
        return
    skip = pytest.mark.skip(reason="SUMO is not installed")
    for item in items:
        if "sumo" in item.keywords:
            item.add_marker(skip)
