"""Closed-loop cases: the catalogue fits its networks, the scripted vehicle is timed to meet the ego,
the agents' behaviour (SUMO for the last two)."""

import numpy as np
import pytest

from recognizer.map.road_map import RoadMap
from recognizer.scenario import load_scenario, scenario_names

WITH_CASES = [n for n in scenario_names() if load_scenario(n).cases]


def test_the_paper_scenarios_have_cases_a_to_d():
    from recognizer.scenario import CASE_KINDS

    kinds = {c.kind for n in WITH_CASES for c in load_scenario(n).cases}
    assert set(WITH_CASES) >= {"bendplatz", "heckstrasse", "frankenburg", "neuweiler"}
    assert kinds == set(CASE_KINDS)


@pytest.mark.parametrize("name", WITH_CASES)
def test_every_case_fits_its_network(name):
    """Conflicting routes conflict with the ego's path by SUMO's foe matrix, the others do not, and the
    approaches are long enough that the ego and the scripted vehicle exist >= 8 s before the conflict point."""
    from ogrit_sim.env.cases import CasePlan

    sc = load_scenario(name)
    m = RoadMap.from_scenario(sc)
    for case in sc.cases:
        p = CasePlan(sc, case, m)
        assert m.conflicts(p.ego.via, p.conflicting.via) and not m.conflicts(p.ego.via, p.other.via)
        assert p.ego.travel_time(0.0, p.ego_to_conflict) >= 8.0, (name, case.name)
        assert p.scripted_time(p.conflicting) >= 8.0 and p.scripted_time(p.other) >= 8.0, (name, case.name)
        assert sc.recorded_area is not None


@pytest.mark.parametrize("name", ["bendplatz", "heckstrasse", "frankenburg", "neuweiler"])
def test_straight_on_is_the_conservative_guess_wherever_the_ego_yields(name):
    """Why ``naive`` is slow, not unsafe, on these networks (the closed-loop guide's "naive"): by
    SUMO's foe and response matrices, no vehicle with right of way over a yielding ego conflicts
    with it by turning while its straight path would not. The same search without the right-of-way
    condition finds the oncoming left-turners (which yield to the ego), so it is not blind."""
    from ogrit_sim.env.cases import CasePlan, naive_exposures

    sc = load_scenario(name)
    m = RoadMap.from_scenario(sc)
    junction = CasePlan(sc, sc.cases[0], m).junction
    assert naive_exposures(m, junction) == []
    loose = naive_exposures(m, junction, require_priority=False)
    if name in ("bendplatz", "frankenburg"):  # four-arm junctions: an oncoming left-turner, which yields
        assert loose and all(x.turn == "l" and not x.priority for x in loose)
    if name == "bendplatz":
        assert any(x.ego == ("e1", "e2r") and x.road == "e3" and x.to == "e2r" for x in loose)
    from recognizer.map import MapError

    with pytest.raises(MapError, match="unknown junction"):
        naive_exposures(m, "nosuch")


def test_case_errors_name_the_problem():
    import dataclasses

    from ogrit_sim.env.cases import CaseError, CasePlan
    from recognizer.scenario import ScriptedVehicle

    sc = load_scenario("bendplatz")
    case = sc.case("a")
    swapped = dataclasses.replace(case, scripted=ScriptedVehicle(case.scripted.other, case.scripted.conflicting))
    with pytest.raises(CaseError, match="does not conflict"):
        CasePlan(sc, swapped)
    with pytest.raises(CaseError, match="not on the network"):
        CasePlan(sc, dataclasses.replace(case, ego=("e1", "nowhere")))
    with pytest.raises(CaseError, match="does not lead into"):
        CasePlan(sc, dataclasses.replace(case, ego=("e1", "e0")))
    from recognizer.scenario import ScenarioError

    with pytest.raises(ScenarioError, match="no closed-loop case 'z'"):
        sc.case("z")


def test_schedule_is_seeded_and_within_the_window():
    from ogrit_sim.env.cases import MEET_WINDOW, SCRIPTED_ID, CasePlan

    sc = load_scenario("bendplatz")
    p = CasePlan(sc, "a")
    draws = [p.schedule(np.random.default_rng(s), 20.0, 11.0) for s in range(200)]
    again = [p.schedule(np.random.default_rng(s), 20.0, 11.0) for s in range(200)]
    assert draws == again
    assert 0.4 < np.mean([d.conflict for d in draws]) < 0.6
    assert all(abs(d.offset) <= MEET_WINDOW for d in draws)
    for d in draws[:20]:
        t, pos, edges = d.departures[SCRIPTED_ID]
        plan = p.conflicting if d.conflict else p.other
        assert edges == plan.edges
        # driving its speed limits from there, it reaches the conflict point when it is due
        arrive = t + p.scripted_time(plan, pos)
        assert arrive == pytest.approx(d.meet_time, abs=1e-3)


def _run(scenario, case, agents, policy, seed, conflict):
    from ogrit_sim.env import GoalRecognitionEnv, parse_policy

    env = GoalRecognitionEnv(scenario, case=case, agents=agents, warmup=20.0, max_episode_seconds=40.0,
                             end_after_clearing=2.0)
    pol = parse_policy(policy)
    try:
        env.reset(seed=seed, options={"conflict": conflict})
        params = {}
        done, info = False, {}
        while not done:
            scene = env.scene(privileged=True)
            for vid in env._frame.ids[:8]:
                if str(vid) not in ("ego",) and not str(vid).startswith("parked"):
                    params[str(vid)] = (env._has_priority(str(vid)),
                                        env._sim.traci.vehicle.getParameter(str(vid), "junctionModel.ignoreIDs"))
            _, _, term, trunc, info = env.step(pol.act(scene))
            done = term or trunc
        return info["episode"], params
    finally:
        env.close()


@pytest.mark.sumo
def test_the_scripted_vehicle_meets_an_unimpeded_ego_within_the_window():
    """A blind ego drives its go profile unimpeded (its approach is cleared): the conflicting scripted
    vehicle reaches the conflict point at the drawn offset (+- 0.5 s), or they collide there."""
    from ogrit_sim.env.cases import MEET_WINDOW

    met = 0
    for seed in (1, 3, 6, 8):
        ep, _ = _run("bendplatz", "a", "reactive", "blind", seed, True)
        s = ep["scripted"]
        assert s["conflict"] is True and abs(s["offset_s"]) <= MEET_WINDOW
        assert s["depart_pos_m"] == 0.0  # inserted at the start of its long approach, during the warm-up
        assert s["scripted_at_s"] is None or s["scripted_at_s"] - s["depart_s"] >= 8.0  # it existed >= 8 s before
        met += int(ep["collision"] or (s["meet_s"] is not None and abs(s["meet_s"] - s["offset_s"]) < 0.5))
    assert met >= 3
    ep, _ = _run("bendplatz", "a", "reactive", "blind", 2, False)
    assert ep["scripted"]["conflict"] is False and not ep["collision"]


@pytest.mark.sumo
def test_reactive_agents_with_right_of_way_do_not_give_way_to_the_ego_yielding_ones_do():
    _, reactive = _run("bendplatz", "a", "reactive", "oracle", 5, True)
    _, yielding = _run("bendplatz", "a", "yielding", "oracle", 5, True)
    assert {p for p, _ in reactive.values()} == {True, False}  # major-road and other vehicles both seen
    assert all(ignore == ("ego" if prio else "") for prio, ignore in reactive.values())
    assert yielding and {ignore for _, ignore in yielding.values()} == {""}
