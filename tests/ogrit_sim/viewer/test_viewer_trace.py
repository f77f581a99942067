"""The view's data: shadows named by obstacle vertices reproduce the detector's, quantisation, packing."""

from __future__ import annotations

import base64
import json
import re

import numpy as np
import pytest

import handmade
from ogrit_sim.viewer import Trace, ViewerError, pack, recognize, render, unpack
from ogrit_sim.viewer.geometry import map_arrays, map_origin
from ogrit_sim.viewer.trace import NO_PROB, PROB_LEVELS, QUANTUM
from recognizer.goals import Goal
from recognizer.occlusion import OcclusionDetector


@pytest.fixture(scope="module")
def heck():
    sc, m = handmade.heck_map()
    return sc, m, handmade.traffic((sc, m))


def _vertex(arr, frame, origin, k_obstacle, vi):
    """The vertex [m] the page draws: a frame row's box corner or a building's vertex (stored
    relative to the map's centre)."""
    if k_obstacle >= 0:
        return frame.corners()[k_obstacle][vi]
    s = arr["building_start"][-k_obstacle - 1]
    return arr["building_xy"][2 * (s + vi): 2 * (s + vi) + 2] * QUANTUM + np.asarray(origin)


def test_shadows_are_the_detectors(heck):
    """Every shadow of every ego's view is stored as (obstacle, two vertices) that are exactly the
    detector's chord ends: buildings and vehicles (the parked car) alike."""
    sc, m, frames = heck
    det = OcclusionDetector.from_scenario(sc)
    trace = Trace(sc, map_origin(m))
    results = []
    for f in frames[::40]:
        egos = [v for v, c in zip(f.ids.tolist(), f.cls.tolist()) if c == "car"]
        views = {e: det.for_frame(f, e) for e in egos}
        results.append((f, views))
        trace.add_frame(f, views)
    arr, meta = trace.arrays()
    marr, _ = map_arrays(m, sc, trace.origin)
    arr.update(marr)
    names = meta["vehicles"]
    n_building = n_vehicle = 0
    for k in range(len(arr["view_ego"])):
        f, views = results[arr["view_frame"][k]]
        res = views[names[arr["view_ego"][k]]]
        a, b = arr["view_shadow_start"][k], arr["view_shadow_start"][k + 1]
        assert b - a == len(res.shadows)
        ego = np.asarray(res.ego_xy)
        for j in range(a, b):
            o = int(arr["shadow_obstacle"][j])
            p1 = _vertex(arr, f, trace.origin, o, arr["shadow_a"][j])
            p2 = _vertex(arr, f, trace.origin, o, arr["shadow_b"][j])
            n_building, n_vehicle = n_building + (o < 0), n_vehicle + (o >= 0)
            assert np.allclose(p1 - ego, res.shadows.v1[j - a], atol=QUANTUM)
            assert np.allclose(p2 - ego, res.shadows.v2[j - a], atol=QUANTUM)
        hid = arr["hidden_row"][arr["view_hidden_start"][k]:arr["view_hidden_start"][k + 1]]
        assert hid.tolist() == np.flatnonzero(res.hidden).tolist()
    assert n_building and n_vehicle


def test_positions_quantised_to_a_centimetre(heck):
    sc, m, frames = heck
    trace = Trace(sc, map_origin(m))
    for f in frames[:50]:
        trace.add_frame(f)
    arr, meta = trace.arrays()
    x = np.concatenate([f.x for f in frames[:50]])
    assert np.abs(arr["row_x"] * QUANTUM + trace.origin[0] - x).max() <= QUANTUM / 2 + 1e-9
    assert arr["frame_start"][-1] == len(x) and len(arr["frame_time"]) == 50
    assert meta["vehicles"][:3] == [str(v) for v in frames[0].ids]


def test_posteriors_quantised_with_gaps(heck):
    """A pair's samples hold every goal it ever had; a goal missing from a sample is NO_PROB."""
    sc, m, frames = heck
    trace = Trace(sc, map_origin(m), models=["a"])
    g0, g1 = Goal(1.0, 2.0, "straight-on", ("l",), 0), Goal(3.0, 4.0, "exit-left", ("l",), 2)
    f0, f1 = frames[40], frames[41]
    ego, target = str(f0.ids[2]), str(f0.ids[3])
    trace.add_frame(f0, posteriors={"a": {ego: {target: [(g0, 0.25), (g1, 0.75)]}}})
    trace.add_frame(f1, posteriors={"a": {ego: {target: [(g1, 1.0)]}}})
    arr, meta = trace.arrays()
    (mi, e, t, s0, ns, k0, nk), = meta["pairs"]
    assert (meta["vehicles"][e], meta["vehicles"][t], ns, nk) == (ego, target, 2, 2)
    keys = [meta["goal_keys"][k] for k in arr["post_key"][k0:k0 + nk]]
    assert [(k["goal"], k["type"]) for k in keys] == [(0, "straight-on"), (2, "exit-left")]
    block = arr["post_prob"].reshape(ns, nk)
    assert np.allclose(block[0] / PROB_LEVELS, [0.25, 0.75], atol=0.5 / PROB_LEVELS)
    assert block[1].tolist() == [NO_PROB, PROB_LEVELS]
    assert arr["post_frame"].tolist() == [0, 1]
    with pytest.raises(ViewerError, match="not among"):
        trace.add_frame(frames[42], posteriors={"b": {}})


def test_frames_in_time_order(heck):
    sc, m, frames = heck
    trace = Trace(sc, map_origin(m))
    trace.add_frame(frames[5])
    with pytest.raises(ViewerError, match="time order"):
        trace.add_frame(frames[4])
    with pytest.raises(ViewerError, match="no frames"):
        Trace(sc, map_origin(m)).arrays()


def test_pack_round_trip_aligned():
    arrays = {"a": np.arange(5, dtype=np.uint8), "b": np.array([-1.5, 2.25]), "c": np.array([-3, 7], np.int16),
              "d": np.array([2 ** 31 - 1], np.int32)}
    blob, manifest = pack(arrays)
    back = unpack(blob, manifest)
    for k, v in arrays.items():
        assert back[k].dtype == v.dtype and back[k].tolist() == v.tolist()
        assert manifest[k][1] % 8 == 0
    with pytest.raises(TypeError, match="cannot be embedded"):
        pack({"x": np.array([1], np.int64)})


def test_page_embeds_everything(heck):
    """The page is self-contained: its script, its JSON and its data inline, nothing fetched."""
    sc, m, frames = heck
    trace = recognize(frames[:30], sc, m, {}, period=5)
    from ogrit_sim.viewer import document

    meta, arrays = document(trace, m, title="t </script><b>", source={"source": "test"})
    html = render(meta, arrays)
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:|//)""", html)
    doc = json.loads(re.search(r'<script type="application/json" id="viewer-meta">(.*?)</script>', html, re.S)
                     .group(1).replace("<\\/", "</"))
    assert doc["title"] == "t </script><b>" and doc["format"] == "ogrit-sim/view/1"
    data = re.search(r'id="viewer-data">(.*?)</script>', html, re.S).group(1)
    back = unpack(base64.b64decode(data), doc["arrays"])
    assert back["frame_start"][-1] == sum(len(f) for f in frames[:30])
    assert set(doc["egos"]) == {str(v) for f in frames[:30] for v, c in zip(f.ids, f.cls) if c == "car"}
