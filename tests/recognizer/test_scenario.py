import pytest

from recognizer.scenario import PAPER_SCENARIOS, ScenarioError, load_scenario, parse_scenario, scenario_names


def test_all_paper_scenarios_load():
    assert set(PAPER_SCENARIOS) <= set(scenario_names())
    for n in PAPER_SCENARIOS:
        s = load_scenario(n)
        assert s.name == n
        assert s.goals and all(g.types for g in s.goals)
        assert not set(s.split.train) & set(s.split.test)


def test_known_values():
    s = load_scenario("heckstrasse")
    assert s.dataset == "ind" and s.frame.frame_rate == 25.0
    assert (s.goals[1].x, s.goals[1].y) == (62.1, -47.13)
    assert s.goals[1].types == ("enter-left", "straight-on", "u-turn")
    assert s.split.test == ("30",) and s.split.valid == ("31",)
    r = load_scenario("rdb1")
    assert r.frame.map_center_utm == (619301.201, 5809149.76)
    assert all(g.types == ("exit-roundabout",) for g in r.goals)


def _minimal():
    return {"name": "x", "dataset": "ind", "network": "x.net.xml", "goal_threshold": 1.5,
            "frame": {"frame_rate": 25.0}, "split": {"train": ["1"]},
            "goals": [{"x": 0.0, "y": 0.0, "types": ["straight-on"]}]}


def test_minimal_parses():
    assert parse_scenario(_minimal(), "m.toml").goals[0].types == ("straight-on",)


@pytest.mark.parametrize("mutate, words", [
    (lambda d: d.update(speling=1), ["m.toml", "speling", "unknown key"]),
    (lambda d: d["frame"].update(frame_rat=3), ["frame.frame_rat", "unknown key"]),
    (lambda d: d.pop("goal_threshold"), ["goal_threshold", "missing"]),
    (lambda d: d.update(dataset="highd"), ["dataset", "highd"]),
    (lambda d: d["goals"][0].update(types=["left"]), ["goals[0].types", "unknown goal type"]),
    (lambda d: d["goals"][0].update(x="a"), ["goals[0].x", "number"]),
    (lambda d: d["goals"][0].update(x=float("nan")), ["goals[0].x", "finite"]),
    (lambda d: d.update(demand={"insertion_rat": 3}), ["demand.insertion_rat", "unknown key"]),
    (lambda d: d.update(drivers={"speed_factor_std": 0.1}), ["drivers.speed_factor_std", "unknown key"]),
])
def test_bad_files_name_key_and_problem(mutate, words):
    d = _minimal()
    mutate(d)
    with pytest.raises(ScenarioError) as e:
        parse_scenario(d, "m.toml")
    for w in words:
        assert w in str(e.value)


def test_unknown_scenario_lists_known():
    with pytest.raises(ScenarioError, match="unknown scenario 'nowhere'.*heckstrasse"):
        load_scenario("nowhere")


def test_bad_toml_names_file(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text("name = ")
    with pytest.raises(ScenarioError, match="bad.toml: not valid TOML"):
        load_scenario(p)


def test_name_wins_over_a_folder_of_that_name(tmp_path, monkeypatch):
    (tmp_path / "heckstrasse").mkdir()  # e.g. made by `ogrit-sim simulate heckstrasse --out heckstrasse`
    monkeypatch.chdir(tmp_path)
    assert load_scenario("heckstrasse").name == "heckstrasse"
    with pytest.raises(ScenarioError, match="is a folder"):
        load_scenario("./heckstrasse")
