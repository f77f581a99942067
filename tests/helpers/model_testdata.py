"""Hand-made samples tables for the model and verification tests.

``make_samples(rows)`` builds a valid :class:`Samples` from a list of row dicts that
name only what matters; every other column gets a constant default, so a tree
trained on the table can only split on the columns a test varies.
"""

from __future__ import annotations

from typing import Any, Iterable, Mapping

from recognizer.samples import COLUMNS, SEEN_COLUMNS, Samples
from recognizer.schema import ALL_FEATURES, NO_VEHICLE_DIST, NO_VEHICLE_SPEED, SEEN_PREFIX

FEATURE_DEFAULTS: dict[str, float] = {f: 0.0 for f in ALL_FEATURES} | {
    "speed": 8.0, "path_to_goal_length": 40.0,
    "vehicle_in_front_dist": NO_VEHICLE_DIST, "vehicle_in_front_speed": NO_VEHICLE_SPEED,
    "oncoming_vehicle_dist": NO_VEHICLE_DIST, "oncoming_vehicle_speed": NO_VEHICLE_SPEED,
}


def make_samples(rows: Iterable[Mapping[str, Any]], *, seen: bool = False) -> Samples:
    """A Samples table; each row defaults to its own query (``sample_id`` = row number). With
    ``seen`` it has the as-seen columns too, each ``seen_f`` defaulting to the row's ``f``."""
    layout = {**COLUMNS, **SEEN_COLUMNS} if seen else COLUMNS
    cols: dict[str, list] = {c: [] for c in layout}
    for i, r in enumerate(rows):
        unknown = set(r) - set(layout)
        assert not unknown, f"unknown columns {unknown}"
        full = {"sample_id": i, "scenario": "testville", "recording": "00", "ego_id": "ego",
                "target_id": f"t{i}", "time": 0.0, "fraction": 0.5, "goal_index": 0,
                "goal_type": "straight-on", "goal_x": 0.0, "goal_y": 0.0, "label": False,
                **FEATURE_DEFAULTS, **r}
        for c in layout:
            cols[c].append(full[c] if c in full else full[c[len(SEEN_PREFIX):]])
    return Samples(cols, source="<test samples>")


def cells(goal_type: str, spec: Iterable[tuple[Mapping[str, Any], int, int]], **common) -> list[dict]:
    """Rows of one goal type: for each (feature values, n_true, n_false), that many
    rows labelled True and False."""
    out = []
    for values, n_true, n_false in spec:
        for k in range(n_true + n_false):
            out.append({"goal_type": goal_type, "label": k < n_true, **common, **values})
    return out


def two_scenario_table(n_queries: int, seed: int = 0, scenarios=("heckstrasse", "bendplatz")) -> Samples:
    """Two-goal queries in two scenarios whose true goal has angle_to_goal near 0 (noisy), the other near
    +-1 rad; speed is noise."""
    import numpy as np

    rng = np.random.default_rng(seed)
    rows = 2 * n_queries
    cols = {c: np.zeros(rows) for c, k in COLUMNS.items() if k == "float64"}
    label = np.tile([True, False], n_queries)
    swap = rng.random(n_queries) < 0.5
    label = np.where(np.repeat(swap, 2), ~label, label)
    angle = np.where(label, rng.normal(0, 0.3, rows), rng.choice([-1.0, 1.0], rows) + rng.normal(0, 0.3, rows))
    cols.update(sample_id=np.repeat(np.arange(n_queries), 2), label=label,
                fraction=np.repeat(rng.random(n_queries), 2), goal_index=np.tile([0, 1], n_queries),
                scenario=np.repeat(np.array(scenarios)[np.arange(n_queries) % len(scenarios)], 2),
                recording=["r"] * rows, ego_id=["e"] * rows, target_id=["t"] * rows,
                goal_type=np.where(np.tile([True, False], n_queries), "straight-on", "exit-left"))
    cols["angle_to_goal"] = angle
    cols["speed"] = rng.normal(8, 1, rows)
    return Samples(cols)
