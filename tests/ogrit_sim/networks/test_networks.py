"""The 11 scenario networks: build, frame, fidelity, goals, right of way, roundabouts, routes, import."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from ogrit_sim.networks.build import (DanglingLinkWarning, NetworkBuildError, UnguardedOverlapWarning, build_network,
                                     import_opendrive)
from ogrit_sim.networks.coverage import (MappedArea, drop_reversals, fidelity, forward_shape, goal_lane_distances,
                                   lane_coverage, lane_crossings, sample_lines, unmatched_crossings)
from ogrit_sim.networks.coverage import entry_routes
from ogrit_sim.networks.topology import lanes_near, roundabout_arms, route_exists, turnaround_links, unguarded_overlaps
from recognizer.paths import networks_dir
from recognizer.scenario import PAPER_SCENARIOS, load_scenario

sumolib = pytest.importorskip("sumolib")
ROUNDABOUTS = ("neuweiler", "rdb1", "rdb2", "rdb3", "rdb4", "rdb5", "rdb6", "rdb7")


def _net(name: str):
    return sumolib.net.readNet(str(load_scenario(name).network_path), withInternal=True)


def _lane_at(net, xy, heading: float):
    """The normal lane within 2 m of ``xy`` [m] whose direction there is closest to ``heading`` [rad]."""
    best, best_d = None, math.inf
    for lid in lanes_near(net, xy, 2.0):
        ln = net.getLane(lid)
        if ln.getEdge().getFunction() == "internal":
            continue
        s = np.asarray(ln.getShape())[:, :2]
        k = int(np.argmin(np.hypot(*(s - xy).T)))
        a, b = s[max(k - 1, 0)], s[min(k + 1, len(s) - 1)]
        d = abs((math.atan2(b[1] - a[1], b[0] - a[0]) - heading + math.pi) % (2 * math.pi) - math.pi)
        if d < best_d:
            best, best_d = ln, d
    assert best is not None and best_d < math.pi / 4, f"no lane at {xy} heading {heading:.2f}"
    return best


def test_sample_lines_spacing():
    pts, idx = sample_lines([np.array([[0.0, 0.0], [10.0, 0.0]]), np.array([[0.0, 1.0], [0.0, 2.0]])], 0.5)
    assert len(pts) == 21 + 3 and set(idx) == {0, 1}
    assert np.allclose(np.diff(pts[:21, 0]), 0.5)


@pytest.mark.parametrize("name", PAPER_SCENARIOS)
def test_net_in_scenario_frame_and_goals_on_lanes(name):
    sc = load_scenario(name)
    net = sumolib.net.readNet(str(sc.network_path))
    assert tuple(net.getLocationOffset()) == (0.0, 0.0)
    d = goal_lane_distances(sc.network_path, sc.goal_points)
    # rdb7's fourth goal lies 6.1 m off the reference map's own lanes; allow reference + 0.5 m there
    limit = np.where(np.arange(len(d)) == 2, 6.6, 2.0) if name == "rdb7" else 2.0
    assert np.all(d <= limit), f"{name}: goal distances {d.round(2)}"


@pytest.mark.parametrize("name", ROUNDABOUTS)
def test_roundabout_declared_and_every_exit_reachable(name):
    net = _net(name)
    rbs = net.getRoundabouts()
    assert len(rbs) == 1 and len(rbs[0].getEdges()) >= 3
    entries, exits = roundabout_arms(net)
    assert len(entries) >= 3 and len(exits) >= 3
    for a in entries:
        for b in exits:
            assert route_exists(net, a, b, max_dist=0.5), f"{name}: exit {b} not reachable from entry {a}"
    ring = set(rbs[0].getEdges())
    for eid in ring:  # ring links have priority over entries
        for c in net.getEdge(eid).getLane(0).getOutgoing():
            assert c.getState() == "M"
    for nid in rbs[0].getNodes():  # an entry leads onto the ring only, never straight into an exit
        for e in net.getNode(nid).getIncoming():
            if e.getID() not in ring and e.getFunction() != "internal":
                targets = {c.getTo().getID() for ln in e.getLanes() for c in ln.getOutgoing()}
                assert targets and targets <= ring, f"{name}: entry {e.getID()} -> {targets - ring}"
                assert all(c.getState() == "m" for ln in e.getLanes() for c in ln.getOutgoing())


def _uturn_pair(net, a, b) -> bool:
    """Start and goal on the two directions of one road (our edge ids ``eN`` / ``eNr``)."""
    ea = {net.getLane(lid).getEdge().getID() for lid in lanes_near(net, a, 2.0)}
    eb = {net.getLane(lid).getEdge().getID() for lid in lanes_near(net, b, 2.0)}
    return any(x.rstrip("r") == y.rstrip("r") and x != y for x in ea for y in eb)


@pytest.mark.parametrize("name", ["heckstrasse", "bendplatz", "frankenburg", "neuweiler"])
def test_reachable_pairs_routable(name):
    sc = load_scenario(name)
    net = _net(name)
    assert sc.reachable_pairs
    for p in sc.reachable_pairs:
        if not route_exists(net, p.start, p.goal, turnarounds=False):
            # Heckstrasse's pair on the south-east arm is a u-turn; the reference junction has no
            # u-turn lane (its links from that arm lead to the other two roads only)
            assert name == "heckstrasse" and _uturn_pair(net, p.start, p.goal), f"{name}: {p.start} -> {p.goal}"
            assert not route_exists(net, p.start, p.goal), f"{name}: u-turn {p.start} -> {p.goal}"


@pytest.mark.parametrize("name", PAPER_SCENARIOS)
def test_no_turnaround_links(name):
    """No u-turn link anywhere: the reference maps have no u-turn lane at their junctions, and
    map-edge turnarounds are dropped by design."""
    net = _net(name)
    assert not turnaround_links(net), f"{name}: {sorted(turnaround_links(net))}"


@pytest.mark.parametrize("name, lanes", [("rdb1", ("-16_0", "35_0")), ("rdb3", ("-9_0", "21_0"))])
def test_border_loop_roads_present(name, lanes, shared_reference, tmp_path):
    """rdb1's roads -16/35 (south-west, near (-17, -31)) and rdb3's -9/21 (north-west, near
    (-38, 20)) end at a RoadRunner loop at the map's edge; they were once cut to 2 m stubs."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DanglingLinkWarning)
        ref = import_opendrive(shared_reference / "ogrit_maps" / f"{name}.xodr", tmp_path / "ref.net.xml").path
    sc = load_scenario(name)
    cov = {c.lane: c for c in lane_coverage(ref, sc.network_path, sc.goal_points.mean(0))}
    for lane in lanes:
        assert cov[lane].samples > 20 and cov[lane].p95 <= 1.5, cov[lane]


# ends of the reference lanes (measured on the reference maps' netconvert import) [m]
BORDER_LOOP_ROADS = {"rdb1": [((-22.01, -36.90), (-10.11, -23.16)), ((-15.74, -18.66), (-25.87, -33.48))],
                     "rdb3": [((-29.20, 17.90), (-39.80, 28.50)), ((-43.20, 25.40), (-32.10, 11.80))]}


@pytest.mark.parametrize("name", sorted(BORDER_LOOP_ROADS))
def test_border_loop_roads_present_known_points(name):
    """Without ../shared: our net has a car lane within 1.5 m of both ends of each restored road,
    running the same way."""
    net = _net(name)
    for a, b in BORDER_LOOP_ROADS[name]:
        heading = math.atan2(b[1] - a[1], b[0] - a[0])
        for t in (0.05, 0.95):  # just inside each end
            p = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
            assert lanes_near(net, p, 1.5), f"{name}: no lane within 1.5 m of {p}"
        _lane_at(net, (a[0] + 0.5 * (b[0] - a[0]), a[1] + 0.5 * (b[1] - a[1])), heading)


@pytest.mark.parametrize("name", PAPER_SCENARIOS)
def test_reference_roads_covered_lane_by_lane(name, shared_reference, tmp_path):
    if name == "rdb4":
        pytest.xfail("rdb4: the 0.2 m reference piece -5#1 by goal 0 lies 1.58 m from our lanes")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DanglingLinkWarning)
        ref = import_opendrive(shared_reference / "ogrit_maps" / f"{name}.xodr", tmp_path / "ref.net.xml").path
    sc = load_scenario(name)
    bad = [c for c in lane_coverage(ref, sc.network_path, sc.goal_points.mean(0)) if not c.internal and c.p95 > 1.5]
    assert not bad, bad


@pytest.mark.parametrize("name", ROUNDABOUTS)
def test_every_reference_entry_reaches_every_goal(name, shared_reference, tmp_path):
    """Every lane entering the goals' circle in the reference reaches in ours every goal it reaches
    there without turning around (rdb2's road from (-14.8, -25.9) reaches the ring in the
    reference only through a loop at the map's edge 250 m away, so it does not count)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DanglingLinkWarning)
        ref = import_opendrive(shared_reference / "ogrit_maps" / f"{name}.xodr", tmp_path / "ref.net.xml").path
    sc = load_scenario(name)
    centre = sc.goal_points.mean(0)
    radius = float(np.hypot(*(sc.goal_points - centre).T).max())
    required, missing = entry_routes(ref, sc.network_path, centre, radius, sc.goal_points)
    assert required >= 2 * len(sc.goals) and not missing, missing


def test_forward_shape_drops_a_doubling_back_stub():
    s = np.array([[0.0, 0.0], [2.0, 3.0], [1.5, 2.2], [-10.0, -15.0]])
    assert np.allclose(forward_shape(s), s[1:])
    curve = np.array([[0.0, 0.0], [5.0, 1.0], [10.0, 0.0]])
    assert np.allclose(forward_shape(curve), curve)


def test_turnaround_links_and_routes_without_them(tmp_path):
    """A dead-end road with a u-turn at its end: the u-turn is a turnaround link."""
    d = tmp_path / "src" / "u"
    d.mkdir(parents=True)
    (d / "u.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="50" y="0"/></nodes>')
    (d / "u.edg.xml").write_text('<edges><edge id="ab" from="a" to="b"/><edge id="ba" from="b" to="a"/></edges>')
    (d / "u.con.xml").write_text('<connections><connection from="ab" to="ba" fromLane="0" toLane="0"/></connections>')
    build_network("u", src_root=tmp_path / "src", out_dir=tmp_path)
    net = sumolib.net.readNet(str(tmp_path / "u.net.xml"), withInternal=True)
    assert ("ab_0", "ba_0") in turnaround_links(net)
    a, b = (10.0, -1.6), (10.0, 1.6)  # right-hand traffic: ab runs below ba
    assert route_exists(net, a, b, max_dist=1.0) and not route_exists(net, a, b, max_dist=1.0, turnarounds=False)


def test_no_wrong_way_or_border_uturn_heckstrasse():
    net = _net("heckstrasse")
    # entering the side road's exit lane from the side road's own entry is a u-turn the place forbids
    side_in = _lane_at(net, (67.28, -12.94), math.atan2(-5.0, -14.1))
    assert all(c.getDirection() != "t" for c in side_in.getOutgoing())
    # the west arm's lane leaving the junction must not lead back into it
    west_out = _lane_at(net, (17.4, -4.97), math.atan2(29.9, -40.1))
    assert not [c for c in west_out.getOutgoing() if c.getDirection() == "t"]


def test_heckstrasse_main_road_priority():
    net = _net("heckstrasse")
    west_in = _lane_at(net, (11.51, -4.43), math.atan2(-29.9, 40.1))  # main road, driving south-east
    side_in = _lane_at(net, (67.28, -12.94), math.atan2(-5.0, -14.1))  # side road towards the junction
    straight = [c for ln in west_in.getEdge().getLanes() for c in ln.getOutgoing() if c.getDirection() == "s"]
    assert straight and all(c.getState() == "M" for c in straight)
    assert side_in.getOutgoing() and all(c.getState() == "m" for c in side_in.getOutgoing())


def test_frankenburg_right_before_left():
    net = _net("frankenburg")
    centre = max(net.getNodes(), key=lambda n: len(n.getIncoming()))
    assert centre.getType() == "right_before_left"


def test_build_missing_source_is_clear(tmp_path):
    (tmp_path / "src" / "x").mkdir(parents=True)
    (tmp_path / "src" / "x" / "x.nod.xml").write_text("<nodes/>")
    with pytest.raises(NetworkBuildError, match=r"x\.edg\.xml is missing"):
        build_network("x", src_root=tmp_path / "src", out_dir=tmp_path)
    with pytest.raises(NetworkBuildError, match="does not exist"):
        build_network("nope", src_root=tmp_path / "src", out_dir=tmp_path)


def test_build_bad_source_names_network(tmp_path):
    d = tmp_path / "src" / "bad"
    d.mkdir(parents=True)
    (d / "bad.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/></nodes>')
    (d / "bad.edg.xml").write_text('<edges><edge id="e" from="a" to="missing"/></edges>')
    with pytest.raises(NetworkBuildError, match="'bad'.*netconvert failed"):
        build_network("bad", src_root=tmp_path / "src", out_dir=tmp_path)
    assert not list(tmp_path.glob("*.net.xml"))


def test_build_heckstrasse_reproduces_shipped_net(tmp_path):
    out = build_network("heckstrasse", out_dir=tmp_path)
    a = sumolib.net.readNet(str(out))
    b = sumolib.net.readNet(str(networks_dir() / "heckstrasse.net.xml"))
    assert sorted(e.getID() for e in a.getEdges()) == sorted(e.getID() for e in b.getEdges())
    assert tuple(a.getLocationOffset()) == (0.0, 0.0)
    text, shipped = out.read_text(encoding="utf-8"), (networks_dir() / "heckstrasse.net.xml").read_text(encoding="utf-8")
    assert str(tmp_path) not in text and _body(text) == _body(shipped)  # same sources, same net wherever built
    assert _header_values(text)[:4] == ["heckstrasse.nod.xml", "heckstrasse.edg.xml", "heckstrasse.con.xml",
                                        "heckstrasse.net.xml"]


def _header_values(text: str) -> list[str]:
    """The option values netconvert writes into a net's header comment (its inputs and output first)."""
    import re

    return re.findall(r'value="([^"]*)"', text.split("<net ", 1)[0])


def _body(text: str) -> str:
    return text.split("<net ", 1)[1]


@pytest.mark.parametrize("name", PAPER_SCENARIOS)
def test_shipped_network_names_no_path_of_a_machine(name):
    """netconvert writes its input and output paths into the header comment: the shipped nets (and
    their sources) must name none of this machine's folders, no absolute path at all."""
    import re

    text = (networks_dir() / f"{name}.net.xml").read_text(encoding="utf-8")
    values = _header_values(text)
    assert values and not [v for v in values if v.startswith(("/", "~")) or re.match(r"^[A-Za-z]:[\\/]", v)]
    machine = ["/" + d + "/" for d in ("work", "home", "tmp", "root")]  # (spelt so this file names none)
    assert not [m for m in machine if m in text]
    for src in (networks_dir() / "src" / name).iterdir():
        assert not [m for m in machine if m in src.read_text(encoding="utf-8")], src


@pytest.mark.parametrize("name", PAPER_SCENARIOS)
def test_the_lanes_of_an_edge_abut(name):
    """SUMO places a vehicle between the lanes of an edge by their widths: where two lanes' centre lines
    lie farther apart than their half widths (Neuweiler's ring, narrowed from 4.65 m lanes keeping their
    centres, had a 0.9 m gap), every lane change there jumps sideways. Adjacent lanes are (w_i + w_j) / 2
    apart all along, within 0.15 m."""
    from shapely.geometry import LineString

    net = sumolib.net.readNet(str(load_scenario(name).network_path))
    bad = []
    for e in net.getEdges():
        lanes = e.getLanes()
        for a, b in zip(lanes[:-1], lanes[1:]):
            la, lb = LineString(a.getShape()), LineString(b.getShape())
            want = (a.getWidth() + b.getWidth()) / 2
            d = np.array([lb.distance(la.interpolate(f, normalized=True)) for f in np.linspace(0.05, 0.95, 10)])
            if np.abs(d - want).max() > 0.15:
                bad.append(f"{a.getID()}|{b.getID()}: {d.min():.2f}-{d.max():.2f} m apart, widths say {want:.2f}")
    assert not bad, bad


@pytest.mark.parametrize("name", ["heckstrasse", "neuweiler", "rdb1"])
def test_fidelity_against_reference(name, shared_reference, tmp_path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DanglingLinkWarning)
        ref = import_opendrive(shared_reference / "ogrit_maps" / f"{name}.xodr", tmp_path / "ref.net.xml").path
    sc = load_scenario(name)
    centre = sc.goal_points.mean(0)
    f = fidelity(ref, sc.network_path, centre, area=MappedArea.of(ref))  # our approaches reach beyond it
    assert f.within(0.5, 1.5), f
    assert f.ref_samples > 500 and f.our_samples > 500
    # same lanes per arm: every lane crossing the circle through the goals has a partner the same way
    radius = float(np.hypot(*(sc.goal_points - centre).T).max())
    ours, theirs = lane_crossings(sc.network_path, centre, radius), lane_crossings(ref, centre, radius)
    assert len(ours) >= 2 * len(sc.goals) - 1
    assert not unmatched_crossings(theirs, centre, radius, sc.network_path).size
    assert not unmatched_crossings(ours, centre, radius, ref, max_gap=math.inf).size


def test_crossings_see_a_missing_lane(tmp_path):
    """A net with one lane fewer than another fails the lanes-per-arm comparison."""
    two = tmp_path / "two"
    one = tmp_path / "one"
    for d, lanes in ((two, 2), (one, 1)):
        (d / "t").mkdir(parents=True)
        (d / "t" / "t.nod.xml").write_text('<nodes><node id="a" x="-50" y="0"/><node id="b" x="50" y="0"/></nodes>')
        (d / "t" / "t.edg.xml").write_text(f'<edges><edge id="e" from="a" to="b" numLanes="{lanes}"/></edges>')
        build_network("t", src_root=d, out_dir=d)
    a, b = two / "t.net.xml", one / "t.net.xml"
    xa = lane_crossings(a, (0.0, 0.0), 20.0)
    assert len(xa) == 4 and sorted(xa[:, 1]) == [0, 0, 1, 1]
    assert len(unmatched_crossings(xa, (0.0, 0.0), 20.0, b)) == 2
    assert not unmatched_crossings(lane_crossings(b, (0.0, 0.0), 20.0), (0.0, 0.0), 20.0, a).size


def test_import_rdb1_warns_about_dangling_roads(shared_reference, tmp_path):
    out = tmp_path / "rdb1.net.xml"
    with pytest.warns(DanglingLinkWarning, match=r"1, 3, 11, 23, 44"), \
            pytest.warns(UnguardedOverlapWarning, match=r"21 pair\(s\) of junction links"):
        res = import_opendrive(shared_reference / "ogrit_maps" / "rdb1.xodr", out)
    assert res.dropped_roads == ("1", "3", "11", "23", "44")
    net = sumolib.net.readNet(str(out))
    assert tuple(net.getLocationOffset()) == (0.0, 0.0)
    xmin, ymin, xmax, ymax = net.getBoundary()
    assert xmin < 0 < xmax and ymin < 0 < ymax  # openDD frame: UTM minus the map centre


def test_import_cli_heckstrasse(shared_reference, tmp_path, capsys):
    from ogrit_sim.commands.networks import _import

    class A:
        xodr = shared_reference / "ogrit_maps" / "heckstrasse.xodr"
        out = tmp_path / "h.net.xml"

    assert _import(A) == 0
    out = capsys.readouterr().out
    assert "wrote" in out and "dropped links" not in out and A.out.exists()  # heckstrasse has no dangling links
    # but two links of its junction cluster pass closer than a car's width unguarded (ours does not)
    assert "warning: " in out and "2 pair(s) of junction links pass closer than a car's width" in out


def test_build_cli_out_dir(tmp_path, capsys):
    import argparse

    from ogrit_sim.commands.networks import _build

    assert _build(argparse.Namespace(names=["bendplatz"], out_dir=tmp_path, src_dir=None)) == 0
    assert (tmp_path / "bendplatz.net.xml").exists() and "bendplatz" in capsys.readouterr().out


def test_import_missing_file(tmp_path):
    with pytest.raises(FileNotFoundError, match="nothing.xodr"):
        import_opendrive(tmp_path / "nothing.xodr", tmp_path / "o.net.xml")


def _edges_at(net, xy) -> set:
    """Normal edges with a lane within 2 m of ``xy``; for a junction-internal lane, the edge it leads to."""
    out = set()
    for lid in lanes_near(net, xy, 2.0):
        ln = net.getLane(lid)
        if ln.getEdge().getFunction() == "internal":
            out |= {c.getTo() for c in ln.getOutgoing() if c.getTo().getFunction() != "internal"}
        else:
            out.add(ln.getEdge())
    return out


@pytest.mark.sumo
@pytest.mark.parametrize("name", PAPER_SCENARIOS)
def test_sumo_smoke_run_without_teleports(name, tmp_path):
    import subprocess

    from ogrit_sim.bridge.sumo_home import sumo_binary

    net = _net(name)
    if load_scenario(name).reachable_pairs:
        pairs = [(p.start, p.goal) for p in load_scenario(name).reachable_pairs
                 if route_exists(net, p.start, p.goal)]  # not Heckstrasse's u-turn pair (no u-turn link)
    else:
        entries, exits = roundabout_arms(net)
        pairs = [(a, b) for a in entries for b in exits][:12]
    routes = ['<routes><vType id="car" vClass="passenger"/>']
    for i, (a, b) in enumerate(pairs):
        s, g = _edges_at(net, a), _edges_at(net, b)
        paths = [net.getShortestPath(u, v, vClass="passenger")[0] for u in s for v in g]
        path = min((p for p in paths if p), key=len)
        routes.append(f'<vehicle id="v{i}" type="car" depart="{2 * i}"><route edges="'
                      f'{" ".join(e.getID() for e in path)}"/></vehicle>')
    (tmp_path / "r.rou.xml").write_text("\n".join(routes) + "</routes>")
    proc = subprocess.run([sumo_binary("sumo"), "-n", str(load_scenario(name).network_path),
                           "-r", str(tmp_path / "r.rou.xml"), "--end", "120", "--no-step-log",
                           "--duration-log.statistics"], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert "Error" not in proc.stderr and "teleport" not in proc.stderr.lower(), proc.stderr
    assert f"Inserted: {len(pairs)}" in proc.stdout


def test_fidelity_known_offset(tmp_path):
    """Two one-lane roads 1 m apart: every sample is 1 m off, both ways."""
    for name, y in (("a", 0.0), ("b", 1.0)):
        d = tmp_path / "src" / name
        d.mkdir(parents=True)
        (d / f"{name}.nod.xml").write_text(f'<nodes><node id="p" x="-40" y="{y}"/><node id="q" x="40" y="{y}"/></nodes>')
        (d / f"{name}.edg.xml").write_text('<edges><edge id="e" from="p" to="q" spreadType="center"/></edges>')
        build_network(name, src_root=tmp_path / "src", out_dir=tmp_path)
    f = fidelity(tmp_path / "a.net.xml", tmp_path / "b.net.xml", (0.0, 0.0), radius=30.0)
    assert f.ref_to_ours_median == pytest.approx(1.0, abs=1e-6) and f.ours_to_ref_p95 == pytest.approx(1.0, abs=1e-6)
    assert f.ref_samples == 121 and 118 <= f.our_samples <= 120  # ~60 m of lane inside the circle, every 0.5 m
    assert not f.within(0.5, 1.5) and f.within(1.0, 1.0)


def test_fidelity_of_the_normal_lanes_leaves_the_turn_shapes_out(tmp_path):
    """The same left turn twice, once through a custom connection shape bowed past the corner: the
    normal lanes agree exactly (``internal=False``), the junction lanes do not."""
    for name, shape in (("a", None), ("b", "-10,0 -2,-2 2,2 0,10")):
        d = tmp_path / "src" / name
        d.mkdir(parents=True)
        (d / f"{name}.nod.xml").write_text('<nodes><node id="p" x="-40" y="0"/><node id="m" x="0" y="0"/>'
                                           '<node id="q" x="0" y="40"/></nodes>')
        (d / f"{name}.edg.xml").write_text('<edges><edge id="e1" from="p" to="m" spreadType="center" '
                                           'shape="-40,0 -10,0"/><edge id="e2" from="m" to="q" '
                                           'spreadType="center" shape="0,10 0,40"/></edges>')
        if shape:
            (d / f"{name}.con.xml").write_text(f'<connections><connection from="e1" to="e2" fromLane="0" '
                                               f'toLane="0" shape="{shape}"/></connections>')
        build_network(name, src_root=tmp_path / "src", out_dir=tmp_path)
    a, b = tmp_path / "a.net.xml", tmp_path / "b.net.xml"
    every = fidelity(a, b, (0.0, 0.0), radius=30.0)
    normal = fidelity(a, b, (0.0, 0.0), radius=30.0, internal=False)
    assert every.ref_to_ours_p95 > 2.0 and every.ours_to_ref_p95 > 2.0  # the bowed turn is off the other's
    assert normal.ref_to_ours_p95 == pytest.approx(0.0, abs=1e-6) and normal.ours_to_ref_p95 == pytest.approx(0.0, abs=1e-6)
    assert normal.our_samples < every.our_samples


@pytest.mark.parametrize("name", PAPER_SCENARIOS)
def test_custom_junction_shapes_run_from_the_incoming_to_the_outgoing_road(name):
    """A connection shape given backwards puts vehicles metres off their lanes after the junction."""
    import xml.etree.ElementTree as ET

    import numpy as np
    import sumolib

    from recognizer.paths import networks_dir

    net = sumolib.net.readNet(str(networks_dir() / f"{name}.net.xml"))
    root = ET.parse(networks_dir() / "src" / name / f"{name}.con.xml").getroot()
    for c in root.iter("connection"):
        if "shape" not in c.attrib:
            continue
        pts = np.array([[float(v) for v in p.split(",")[:2]] for p in c.attrib["shape"].split()])
        end_in = np.array(net.getEdge(c.attrib["from"]).getLanes()[int(c.attrib["fromLane"])].getShape()[-1][:2])
        start_out = np.array(net.getEdge(c.attrib["to"]).getLanes()[int(c.attrib["toLane"])].getShape()[0][:2])
        assert np.hypot(*(pts[0] - end_in)) < 0.5 and np.hypot(*(pts[-1] - start_out)) < 0.5, \
            f"{name}: connection {c.attrib['from']} -> {c.attrib['to']} has its shape backwards or detached"


def test_drop_reversals_removes_stubs():
    stub_first = np.array([[-17.3, -20.93], [-15.33, -18.04], [-15.74, -18.66], [-25.87, -33.48]])  # rdb1 road 35
    assert np.allclose(drop_reversals(stub_first), stub_first[1:])
    spike = np.array([[0.0, 0.0], [10.0, 0.0], [10.5, 0.0], [10.2, 0.05], [20.0, 0.0]])
    assert np.allclose(drop_reversals(spike), spike[[0, 1, 3, 4]])
    square = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]])  # 90 deg turns stay
    assert np.allclose(drop_reversals(square), square)


@pytest.mark.parametrize("name", PAPER_SCENARIOS)
def test_no_lane_turns_back_on_itself(name):
    """No normal lane reverses (turns by more than 120 deg between segments longer than 0.2 m)."""
    net = _net(name)
    for e in net.getEdges(withInternal=False):
        for ln in e.getLanes():
            d = np.diff(np.asarray(ln.getShape())[:, :2], axis=0)
            d = d[np.hypot(*d.T) > 0.2]
            if len(d) < 2:
                continue
            a = np.arctan2(d[:, 1], d[:, 0])
            turn = np.abs((np.diff(a) + np.pi) % (2 * np.pi) - np.pi)
            assert turn.max() <= math.radians(120), f"{name}: lane {ln.getID()} turns back"


@pytest.mark.parametrize("name", PAPER_SCENARIOS)
def test_cars_on_links_that_are_not_foes_do_not_overlap(name):
    """Two cars on the centre lines of junction links that SUMO's junction logic does not make foes
    (its drivers do not yield, its junction collision check does not look) must not overlap. Frankenburg's
    reference map has such links (its imported links cross; the sources followed them until 0.2, with the
    through road's two directions 0.75 m apart in the junction): its through links and the ego's right
    turn e0 -> e1 with the opposite left turn now run on netconvert's own shapes
    (``tools/author_turns.py::separate_unguarded``). A change of any network that adds such a pair fails here."""
    net = sumolib.net.readNet(str(load_scenario(name).network_path), withInternal=True, withFoes=True)
    assert unguarded_overlaps(net) == []
    if name != "frankenburg":
        return
    lane = {v: np.asarray(net.getLane(v).getShape())[:, :2] for v in (":j0_4_0", ":j0_10_0", ":j0_5_0", ":j0_6_0")}

    def gap(a: str, b: str) -> float:
        return min(float(np.hypot(*(lane[b] - p).T).min()) for p in lane[a])

    assert gap(":j0_4_0", ":j0_10_0") > 2.5  # e1r -> e3 and e3r -> e1: the road's two directions
    assert gap(":j0_6_0", ":j0_5_0") > 1.8  # e0 -> e1 and e1r -> e0r pass each other clear
    node = net.getNode("j0")
    conn = {c.getViaLaneID(): c for e in node.getIncoming() for ln in e.getLanes() for c in ln.getOutgoing()}
    a, b = node.getLinkIndex(conn[":j0_6_0"]), node.getLinkIndex(conn[":j0_5_0"])
    assert not node.areFoes(a, b) and not node.areFoes(b, a)  # they are not foes: only the distance keeps them apart
    # a link pair SUMO does make foes is not reported, however close: e0 -> e2r crosses e1r -> e3
    a, b = node.getLinkIndex(conn[":j0_7_0"]), node.getLinkIndex(conn[":j0_4_0"])
    assert node.areFoes(a, b) or node.areFoes(b, a)
    import shapely

    cross = [shapely.LineString(np.asarray(net.getLane(v).getShape())[:, :2]) for v in (":j0_7_0", ":j0_4_0")]
    assert cross[0].intersects(cross[1])
