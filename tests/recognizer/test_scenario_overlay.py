"""Scenario overlays: read, checked (unknown keys, other scenarios, ranges), applied, activated for the
processes a command starts; the demand follows their entry rates and turning shares."""

from __future__ import annotations

import pytest

from recognizer.scenario import (OVERLAY_ENV, ScenarioError, activate_overlays, active_overlays, apply_overlay,
                                 load_scenario, read_overlay)


def _write(tmp_path, text: str, name: str = "o.toml"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


@pytest.fixture(autouse=True)
def _no_active(monkeypatch):
    monkeypatch.delenv(OVERLAY_ENV, raising=False)


def test_overlay_replaces_values_and_keeps_the_rest(tmp_path):
    p = _write(tmp_path, 'scenario = "heckstrasse"\n[drivers]\ntau = 1.4\ndecel = 2\n[demand]\ncar_length = 4.8\n'
                         '[entry_rates]\ne0 = 100.0\ne1 = 50\n[turning.e0]\n0 = 0.6\n1 = 0.4\n')
    base = load_scenario("heckstrasse")
    sc = apply_overlay(base, p)
    assert (sc.drivers.tau, sc.drivers.decel, sc.demand.car_length) == (1.4, 2.0, 4.8)
    assert sc.drivers.accel == base.drivers.accel and sc.demand.truck_share == base.demand.truck_share
    assert sc.entry_rates == (("e0", 100.0), ("e1", 50.0))
    assert sc.turning == (("e0", (0.6, 0.4, 0.0)),)
    assert sc.overlays == (str(p),) and base.overlays == ()


@pytest.mark.parametrize("text, match", [
    ('scenario = "heckstrasse"\n[drivers]\nfoo = 1\n', "drivers.foo': unknown key"),
    ('scenario = "heckstrasse"\n[weather]\nrain = 1\n', "'weather': unknown key"),
    ('[drivers]\ntau = 1\n', "'scenario': missing"),
    ('scenario = "heckstrasse"\n[drivers]\ntau = "slow"\n', "expected a number"),
    ('scenario = "heckstrasse"\n[demand]\ninsertion_rate = 5\n', "moved: use demand.rate_veh_h"),
    ('scenario = "heckstrasse"\n[turning.e0]\nleft = 0.5\n', "not a goal index"),
])
def test_bad_overlays_are_one_line_errors(tmp_path, text, match):
    with pytest.raises(ScenarioError, match=match):
        read_overlay(_write(tmp_path, text))


def test_overlay_values_are_checked_against_the_scenario(tmp_path):
    base = load_scenario("heckstrasse")
    with pytest.raises(ScenarioError, match="for 'bendplatz', not 'heckstrasse'"):
        apply_overlay(base, _write(tmp_path, 'scenario = "bendplatz"\n'))
    with pytest.raises(ScenarioError, match=r"drivers.tau.*outside"):
        apply_overlay(base, _write(tmp_path, 'scenario = "heckstrasse"\n[drivers]\ntau = -1\n'))
    with pytest.raises(ScenarioError, match="not a goal index"):
        apply_overlay(base, _write(tmp_path, 'scenario = "heckstrasse"\n[turning.e0]\n7 = 1.0\n'))
    with pytest.raises(ScenarioError, match="overlay file does not exist"):
        read_overlay(tmp_path / "missing.toml")


def test_activated_overlays_apply_to_their_scenario_only(tmp_path):
    p = _write(tmp_path, 'scenario = "heckstrasse"\n[drivers]\ntau = 1.7\n')
    activate_overlays([p])
    try:
        assert active_overlays() == (str(p.resolve()),)
        assert load_scenario("heckstrasse").drivers.tau == 1.7
        assert load_scenario("heckstrasse", overlays=False).drivers.tau == 1.0
        assert load_scenario("bendplatz").overlays == ()
    finally:
        activate_overlays([])
    assert active_overlays() == () and load_scenario("heckstrasse").drivers.tau == 1.0


def test_demand_follows_turning_shares_and_entry_rates(tmp_path):
    from ogrit_sim.demand import DemandError, per_entry_rates, sample_vehicles, scenario_routes

    p = _write(tmp_path, 'scenario = "heckstrasse"\n[entry_rates]\ne0 = 600.0\ne1 = 0\ne2 = 0\n'
                         '[turning.e0]\n0 = 0.9\n1 = 0.1\n')
    sc = apply_overlay(load_scenario("heckstrasse"), p)
    shares = {r.goal: r.share for r in scenario_routes(sc)["e0"]}
    assert shares == pytest.approx({0: 0.9, 1: 0.1})
    assert per_entry_rates(sc) == {"e0": 600.0, "e1": 0.0, "e2": 0.0}
    assert per_entry_rates(sc, 300.0)["e0"] == pytest.approx(300.0)
    flat, vehicles = sample_vehicles(sc, duration=3600.0, seed=3)
    assert {flat[v.route].entry for v in vehicles} == {"e0"}
    assert 540 <= len(vehicles) <= 660  # Poisson(600)
    to_goal0 = sum(flat[v.route].goal == 0 for v in vehicles) / len(vehicles)
    assert to_goal0 == pytest.approx(0.9, abs=0.04)
    bad = apply_overlay(load_scenario("heckstrasse"), _write(tmp_path, 'scenario = "heckstrasse"\n[turning.e7]\n0 = 1\n',
                                                             "bad.toml"))
    with pytest.raises(DemandError, match="'e7', which is not an entry"):
        scenario_routes(bad)


def test_car_sizes_follow_the_demand_table(tmp_path):
    from ogrit_sim.demand import sample_vehicles

    sc = apply_overlay(load_scenario("heckstrasse"),
                       _write(tmp_path, 'scenario = "heckstrasse"\n[demand]\ncar_length = 4.0\ncar_length_dev = 0.1\n'
                                        'truck_share = 0.0\n'))
    _, vehicles = sample_vehicles(sc, duration=1800.0, seed=1)
    lengths = [dict(v.vtype)["length"] for v in vehicles]
    assert min(lengths) >= 4.0 - 0.1 * 5 / 3 - 1e-9 and max(lengths) <= 4.0 + 0.1 * 5 / 3 + 1e-9
    assert sum(lengths) / len(lengths) == pytest.approx(4.0, abs=0.02)


@pytest.mark.parametrize("index", ["10000000", "99999999999999999999", "\u00b2", "1000"])
def test_a_turning_goal_index_is_bounded_before_its_scenario_is_known(tmp_path, index):
    """An overlay is read before its scenario: a huge goal index made a tuple of that many shares (1e20: a
    hang until memory ran out; 1e7: 80 MB accepted), a superscript digit passed str.isdigit and broke
    int() (issue 24)."""
    with pytest.raises(ScenarioError, match=r"not a goal index \(0\.\.999\)"):
        read_overlay(_write(tmp_path, f'scenario = "heckstrasse"\n[turning.e0]\n"{index}" = 1.0\n'))


def test_an_overlay_folder_is_named_a_folder(tmp_path):
    (tmp_path / "o.toml").mkdir()
    with pytest.raises(ScenarioError, match="is a folder, not an overlay file"):
        read_overlay(tmp_path / "o.toml")


def test_an_overlay_for_no_scenario_the_command_runs_is_refused(tmp_path, capsys):
    """It applied to nothing, silently (issue 24): an unknown scenario, or another than the command's."""
    from ogrit_sim.cli import main
    from recognizer.scenario import check_overlay_targets

    atl = read_overlay(_write(tmp_path, 'scenario = "atlantis"\n', "a.toml"))
    bend = read_overlay(_write(tmp_path, 'scenario = "bendplatz"\n', "b.toml"))
    with pytest.raises(ScenarioError, match="the overlay is for 'atlantis': not a shipped scenario"):
        check_overlay_targets([atl])
    with pytest.raises(ScenarioError, match="the overlay is for 'bendplatz': this command runs heckstrasse"):
        check_overlay_targets([bend], ["heckstrasse"])
    check_overlay_targets([bend], ["heckstrasse", "bendplatz"])
    check_overlay_targets([bend])
    out = tmp_path / "out"
    for argv in (["simulate", "heckstrasse", "--duration", "5", "--seed", "0", "--overlay", atl.source],
                 ["experiment", "closed-loop", "--overlay", bend.source, "--scenarios", "heckstrasse"],
                 ["experiment", "within", "--overlay", atl.source]):
        assert main([*argv, "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "the overlay is for" in err, err
    assert not out.exists() and OVERLAY_ENV not in __import__("os").environ


# ----------------------------------------------------------------------------- generated overlays

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


def _toml_value(v) -> str:
    import json
    import math

    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float) and not math.isfinite(v):
        return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf")
    return json.dumps(v) if isinstance(v, str) else repr(v)


_VALUES = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-(10 ** 20), 10 ** 20),
                    st.booleans(), st.text(max_size=5), st.sampled_from([0, 1, 0.5, -1, 1e5, 1e300, 2]))
_KEYS = {"demand": ["rate_veh_h", "truck_share", "speed", "car_length_mean"],
         "drivers": ["tau", "speed_factor_mean", "accel", "reaction"], "entry_rates": ["e0", "e1", "zz", ""],
         "weather": ["rain"]}
_GOALS = st.one_of(st.integers(0, 5).map(str), st.sampled_from(["99999999999999999999", "\u00b2", "-1", "a", ""]))


@settings(max_examples=int(__import__("os").environ.get("HYPOTHESIS_EXAMPLES", 80)), deadline=None,
          derandomize=not __import__("os").environ.get("HYPOTHESIS_EXAMPLES"),
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(scenario=st.sampled_from(["heckstrasse", "heckstrasse", "bendplatz", ""]),
       tables=st.dictionaries(st.sampled_from(sorted(_KEYS)),
                              st.dictionaries(st.sampled_from(sum(_KEYS.values(), [])), _VALUES, max_size=3),
                              max_size=3),
       turning=st.dictionaries(st.sampled_from(["e0", "e1", "zz"]), st.dictionaries(_GOALS, _VALUES, max_size=3),
                               max_size=2))
def test_generated_overlays_apply_or_give_one_line(tmp_path, scenario, tables, turning):
    """Any overlay of the scenario's tables with any values: a one-line ScenarioError naming the overlay,
    or a scenario whose every checked value is in range (found the unbounded turning goal index)."""
    lines = [f"scenario = {_toml_value(scenario)}"]
    for t, kv in tables.items():
        lines += [f"[{t}]"] + [f"{_toml_value(k)} = {_toml_value(v)}" for k, v in kv.items()]
    for e, kv in turning.items():
        lines += [f"[turning.{_toml_value(e)}]"] + [f"{_toml_value(k)} = {_toml_value(v)}" for k, v in kv.items()]
    path = _write(tmp_path, "\n".join(lines) + "\n")
    try:
        sc = apply_overlay(load_scenario("heckstrasse"), read_overlay(path))
    except ScenarioError as e:
        assert "\n" not in str(e) and str(path) in str(e), str(e)
    else:
        assert 0 <= sc.demand.rate_veh_h <= 1e5 and 0 < sc.drivers.tau <= 10
        assert all(len(s) == len(sc.goals) and 0 <= min(s) and max(s) <= 1 for _, s in sc.turning)
