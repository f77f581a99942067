"""The maintainer tools that write the network sources (``tools/author_turns.py``), on copies of the
committed sources: rerunning a step leaves the sources as they are, and junction links that pass too close
without being foes are handed back to netconvert, which keeps them apart."""

from __future__ import annotations

import re
import shutil
import sys

import numpy as np
import pytest

from ogrit_sim.networks.build import build_network
from ogrit_sim.networks.topology import unguarded_overlaps
from recognizer.paths import networks_dir
from scripts import ROOT

sumolib = pytest.importorskip("sumolib")


@pytest.fixture()
def author_turns(monkeypatch):
    monkeypatch.syspath_prepend(str(ROOT / "tools"))  # the tools import each other as scripts
    import author_turns

    yield author_turns
    for name in ("author_turns", "author_plain"):
        sys.modules.pop(name, None)


def _copy(name: str, tmp_path):
    src = tmp_path / "src"
    shutil.copytree(networks_dir() / "src" / name, src / name)
    (tmp_path / "build").mkdir()
    return src


def _net(name: str, src, tmp_path):
    return sumolib.net.readNet(str(build_network(name, src_root=src, out_dir=tmp_path / "build")),
                               withInternal=True, withFoes=True)


@pytest.mark.parametrize("name", ["frankenburg", "bendplatz"])
def test_turn_speeds_rerun_on_the_committed_sources_change_nothing(author_turns, name, tmp_path):
    """A rerun used to build with the speeds it had written, read each capped internal lane's speed as its
    limit and so dropped every cap; now the committed sources are its fixed point."""
    src = _copy(name, tmp_path)
    before = (src / name / f"{name}.con.xml").read_text(encoding="utf-8")
    assert ' speed="' in before
    author_turns.write_turn_speeds(src, name, tmp_path / "build")
    assert (src / name / f"{name}.con.xml").read_text(encoding="utf-8") == before


def test_separate_unguarded_hands_a_crossing_shape_back_to_netconvert(author_turns, tmp_path):
    """Frankenburg's southbound through link given the reference's kind of shape, 0.75 m beside the
    northbound one (as the sources had it until 0.2): the step finds the pair, drops that custom shape,
    and the rebuilt link runs a car's width clear of the other; a second run has nothing to drop."""
    src = _copy("frankenburg", tmp_path)
    net = _net("frankenburg", src, tmp_path)
    assert unguarded_overlaps(net) == []
    north = np.asarray(net.getLane(":j0_4_0").getShape())[:, :2]  # e1r -> e3
    start = np.asarray(net.getEdge("e3r").getLanes()[0].getShape())[-1, :2]
    end = np.asarray(net.getEdge("e1").getLanes()[0].getShape())[0, :2]
    mid = north[::-1][3:-3] + np.array([-0.75, 0.0])  # westwards of the northbound centre line
    shape = " ".join(f"{x:.2f},{y:.2f}" for x, y in np.vstack([start, mid, end]))
    con = src / "frankenburg" / "frankenburg.con.xml"
    text, n = re.subn(r'(<connection from="e3r" to="e1" fromLane="0" toLane="0")', rf'\1 shape="{shape}"',
                      con.read_text(encoding="utf-8"))
    assert n == 1
    con.write_text(text, encoding="utf-8")
    crossing = unguarded_overlaps(_net("frankenburg", src, tmp_path))
    assert {frozenset((r["a"], r["b"])) for r in crossing} >= {frozenset((":j0_4_0", ":j0_10_0"))}

    assert author_turns.separate_unguarded(src, "frankenburg", tmp_path / "build") == [("e3r", "e1")]
    net = _net("frankenburg", src, tmp_path)
    assert unguarded_overlaps(net) == []
    a = np.asarray(net.getLane(":j0_4_0").getShape())[:, :2]
    b = np.asarray(net.getLane(":j0_10_0").getShape())[:, :2]
    gap = min(float(np.hypot(*(b - p).T).min()) for p in a)
    assert gap > 2.5, gap  # centre lines a car's width and more apart
    assert 'from="e3r" to="e1" fromLane="0" toLane="0" shape=' not in con.read_text(encoding="utf-8")
    assert author_turns.separate_unguarded(src, "frankenburg", tmp_path / "build") == []
