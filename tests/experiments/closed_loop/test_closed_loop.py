"""The closed-loop experiment: statistics on known numbers, the document on hand-made episodes, and a
small SUMO run that is deterministic, executor-independent and resumable."""

import json

import numpy as np
import pytest


def test_wilson_mcnemar_and_bootstrap_on_known_numbers():
    from experiments.closed_loop.stats import mcnemar, paired_bootstrap, wilson

    lo, hi = wilson(3, 10)
    assert lo == pytest.approx(0.1078, abs=1e-3) and hi == pytest.approx(0.6032, abs=1e-3)
    assert wilson(0, 0) is None
    # 8 discordant pairs all one way: exact binomial p = 2 * 0.5**8
    d, p = mcnemar([True] * 8 + [False] * 12, [False] * 20)
    assert d == pytest.approx(0.4) and p == pytest.approx(2 * 0.5 ** 8)
    assert mcnemar([True, False], [True, False]) == (0.0, 1.0)
    rng = np.random.default_rng(0)
    a = rng.normal(10.0, 1.0, 60)
    diff, p, ci = paired_bootstrap(a + 2.0 + rng.normal(0, 0.1, 60), a, seed=1)
    assert diff == pytest.approx(2.0, abs=0.05) and p < 0.001 and ci[0] < diff < ci[1]
    diff, p, _ = paired_bootstrap(a, a + rng.normal(0, 0.5, 60), seed=1)
    assert p > 0.05  # no difference
    assert paired_bootstrap([1.0, 2.0], [1.0, 2.0])[:2] == (0.0, 1.0)


def _rec(seed, *, unsafe=False, collision=False, fault=False, t=10.0, conflict=True, hidden=0.5, deciding=10,
         go=0, yld=0, cleared=True, seen="both"):
    sumo = [{"time": t, "other": "1"}] if collision and seen in ("both", "sumo") else []
    body = {"time": t, "other": "1", "at_fault": fault} if collision and seen in ("both", "cross") else None
    return {"seed": seed, "unsafe": unsafe or collision, "collision": collision, "at_fault_collision": fault,
            "collisions": sumo, "box_collision": body,
            "time_to_clear_s": t, "cleared": cleared, "min_ttc_s": 1.2 if unsafe else None, "min_pet_s": None,
            "priority_braking_mps2": -1.0, "scripted": {"conflict": conflict, "hidden_share": hidden},
            "decisions": {"total": deciding + 5, "deciding": deciding, "false_go": go, "false_yield": yld}}


def test_summarize_known_records():
    from experiments.closed_loop.stats import summarize

    m = summarize([_rec(0, t=4.0), _rec(1, unsafe=True, t=6.0), _rec(2, t=8.0, cleared=False),
                   _rec(3, collision=True, fault=True, t=1.0, go=2)])
    assert (m["episodes"], m["unsafe"], m["collisions"], m["at_fault_collisions"], m["cleared"]) == (4, 2, 1, 1, 3)
    assert m["collisions_seen_only_by"] == {"sumo": 0, "cross_check": 0}  # seen by both
    seen = summarize([_rec(k, collision=True, seen=w) for k, w in enumerate(("both", "sumo", "cross", "cross"))])
    assert seen["collisions"] == 4 and seen["collisions_seen_only_by"] == {"sumo": 1, "cross_check": 2}
    assert m["unsafe_rate"] == 0.5 and m["time_to_clear_s"] == 6.0  # the collision is left out of the time
    assert m["time_to_clear_se_s"] == pytest.approx(2.0 / 3 ** 0.5)
    assert m["false_go_rate"] == pytest.approx(2 / 40) and m["false_yield_rate"] == 0.0
    assert m["hidden_share"] == 0.5 and m["min_ttc_s"] == 1.2


def test_document_on_hand_made_episodes(tmp_path):
    """Rows per conflict, paired tests, checks that can fail, DESIGN.md's keys and provenance."""
    from experiments.closed_loop.jobs import EpisodeJob, Settings
    from experiments.closed_loop.report import FORMAT, checks, document, table
    from recognizer.atomic import write_json

    jobs = []
    for pol in ("blind", "oracle_visible", "oracle"):
        for k in range(20):
            j = EpisodeJob(str(tmp_path), "bendplatz", "a", "reactive", "full", pol, k, Settings())
            conflict = k % 2 == 0
            unsafe = pol == "blind" and conflict  # blind: unsafe in every conflicting episode
            j.path.parent.mkdir(parents=True, exist_ok=True)
            write_json(j.path, _rec(k, unsafe=unsafe, t=9.0 if pol == "blind" else 12.0 + (k % 3), conflict=conflict))
            jobs.append(j)
    doc = document(jobs, command="test", seed=0)
    assert doc["format"] == FORMAT
    keys = {"scenario", "case", "level", "agents", "conflict", "policy", "episodes", "unsafe", "unsafe_rate",
            "collisions", "at_fault_collisions", "time_to_clear_s", "time_to_clear_se_s", "hidden_share",
            "false_go_rate", "false_yield_rate"}
    assert all(keys <= set(r) for r in doc["rows"])
    by = {(r["policy"], r["conflict"]): r for r in doc["rows"]}
    assert by[("blind", "yes")]["unsafe_rate"] == 1.0 and by[("blind", "no")]["unsafe_rate"] == 0.0
    assert by[("blind", "all")]["episodes"] == 20 and by[("blind", "yes")]["episodes"] == 10
    expect = 9.0 - np.mean([12.0 + k % 3 for k in range(20)])  # 9 s against 12.95 s
    assert by[("blind", "all")]["time_to_clear_diff_s"]["diff"] == pytest.approx(expect)
    t = [x for x in doc["tests"] if {x["a"], x["b"]} == {"blind", "oracle"} and x["metric"] == "unsafe"][0]
    assert t["p_value"] == pytest.approx(2 * 0.5 ** 10) and abs(t["diff"]) == 0.5
    assert {"command", "seed", "version", "commit", "machine"} == set(doc["provenance"])
    lines = checks(doc)
    assert any(line.startswith("PASS") and "blind" in line for line in lines)  # 50 % >= 40 %
    assert any(line.startswith("PASS") and "oracle (full) <= 0.03" in line for line in lines)
    assert "blind" in table(doc)
    json.dumps(doc)  # JSON-ready


def test_figures_one_per_case_and_all_side_by_side(tmp_path):
    """A PNG per (scenario, case, agents) and ``closed_loop.png`` with every panel; one legend entry per
    policy and level."""
    from PIL import Image

    from experiments.closed_loop.figure import legend_handles, save_figures

    def row(case, level, policy, t, u):
        return {"scenario": "bendplatz", "case": case, "agents": "reactive", "level": level, "conflict": "all",
                "policy": policy, "time_to_clear_s": t, "time_to_clear_ci_s": [t - 1.0, t + 1.0], "unsafe_rate": u,
                "unsafe_ci": [max(u - 0.1, 0.0), u + 0.1]}

    rows = [row(c, lv, p, t, u) for c in ("a", "b", "all") for lv in ("none", "full")
            for p, t, u in (("blind", 8.0, 0.5), ("oracle", 12.0, 0.0))]
    rows.append({**row("a", "full", "oracle", 12.0, 0.0), "conflict": "yes"})  # only conflict == all is drawn
    paths = save_figures({"rows": rows}, tmp_path)
    assert [p.name for p in paths] == ["closed_loop_bendplatz_a_reactive.png", "closed_loop_bendplatz_b_reactive.png",
                                       "closed_loop_bendplatz_all_reactive.png", "closed_loop.png"]
    w_one, _ = Image.open(paths[0]).size
    w_all, _ = Image.open(paths[-1]).size
    assert w_all > 2 * w_one  # three panels side by side
    assert [h.get_label() for h in legend_handles(["blind", "oracle"], ["none", "full"])] == [
        "blind", "oracle", "level none", "level full"]
    assert save_figures({"rows": []}, tmp_path / "empty") == []


@pytest.mark.sumo
def test_small_sweep_is_deterministic_executor_independent_and_resumable(tmp_path):
    from experiments.closed_loop import run_closed_loop
    from experiments.closed_loop.jobs import episode_path

    kw = dict(cases=("a",), episodes=2, seed=5, policies=("blind", "oracle"), levels=("full",), warmup=15.0,
              max_episode_seconds=25.0, log=lambda *a: None)
    doc = run_closed_loop(tmp_path / "a", **kw)
    rows = {(r["policy"], r["conflict"]): r for r in doc["rows"]}
    assert rows[("blind", "all")]["episodes"] == 2 and rows[("oracle", "all")]["episodes"] == 2
    assert (tmp_path / "a" / "closed_loop_bendplatz_a_reactive.png").stat().st_size > 1000
    # same seeds, same file byte for byte, with two worker processes
    run_closed_loop(tmp_path / "b", jobs=2, **kw)
    a, b = (json.loads((tmp_path / d / "closed_loop.json").read_text()) for d in ("a", "b"))
    a.pop("provenance"), b.pop("provenance")
    assert a == b
    # resumable: a removed episode is the only one run again
    gone = episode_path(tmp_path / "a", "bendplatz", "a", "reactive", "full", "oracle", 6)
    kept = episode_path(tmp_path / "a", "bendplatz", "a", "reactive", "full", "oracle", 5)
    gone.unlink()
    before = kept.stat().st_mtime_ns
    again = run_closed_loop(tmp_path / "a", **kw)
    assert gone.is_file() and kept.stat().st_mtime_ns == before
    assert again["rows"] == doc["rows"]
    # an episode made with other settings is stale and runs again
    rec = json.loads(kept.read_text())
    rec["key"]["settings"]["warmup"] = 1.0
    rec["time_to_clear_s"] = -1
    kept.write_text(json.dumps(rec))
    run_closed_loop(tmp_path / "a", **kw)
    assert json.loads(kept.read_text())["time_to_clear_s"] > 0


@pytest.mark.sumo
def test_recognizer_policy_with_a_model_file(tmp_path):
    from experiments.closed_loop import ClosedLoopError, run_closed_loop
    from recognizer.synthetic.samples import synthetic_model

    models = tmp_path / "models"
    models.mkdir()
    synthetic_model(n_queries=200, seed=0).save(models / "synth.json")
    doc = run_closed_loop(tmp_path / "out", cases=("a",), episodes=1, policies=("recognizer:synth@0.4",),
                          levels=("buildings",), models_dir=models, warmup=15.0, max_episode_seconds=25.0,
                          log=lambda *a: None)
    m = [r for r in doc["rows"] if r["conflict"] == "all"][0]
    assert m["policy"] == "recognizer:synth@0.4" and m["episodes"] == 1
    with pytest.raises(ClosedLoopError, match="not a registered model"):
        run_closed_loop(tmp_path / "out", episodes=1, policies=("recognizer:missing",), models_dir=models)


@pytest.mark.sumo
@pytest.mark.slow
def test_replay_agents_on_a_recording(tmp_path):
    """--agents replay: the ego takes a recorded vehicle's place on a recording of Heckstrasse."""
    from experiments.closed_loop import run_closed_loop
    from experiments.data import SimulatedSource
    from ogrit_sim.recordings import Recording, write_recording
    from recognizer.scenario import load_scenario

    sc = load_scenario("heckstrasse")
    rec = Recording.from_frames(SimulatedSource("heckstrasse", "30", 3, duration=150.0, warmup=20.0).frames(), sc, "30")
    write_recording(rec, tmp_path / "recs" / "heckstrasse", scenario=sc)
    doc = run_closed_loop(tmp_path / "out", scenarios=("heckstrasse",), cases=("a",), agents="replay",
                          recordings=tmp_path / "recs", episodes=2, policies=("blind", "oracle"), levels=("full",),
                          max_episode_seconds=25.0, log=lambda *a: None)
    rows = [r for r in doc["rows"] if r["conflict"] == "all"]
    assert {r["agents"] for r in rows} == {"replay"} and all(r["episodes"] == 2 for r in rows)
    assert all(r["time_to_clear_s"] is None or 0 < r["time_to_clear_s"] <= 25.0 for r in rows)
    # a slot late in the recording: the episode's clock is SUMO's (it was the recording's, so the ego's
    # time since entry started at the slot's recorded time and the episode ended at its first step)
    import numpy as np

    from experiments.closed_loop.jobs import EpisodeJob, Settings, episode_env
    from experiments.closed_loop.replay import slots

    found = slots(str((tmp_path / "recs").resolve()), "heckstrasse", "a")
    late = max(range(len(found)), key=lambda k: found[k][1].frame)
    assert found[late][1].frame / rec.frame_rate > 60.0
    job = EpisodeJob(str(tmp_path / "late"), "heckstrasse", "a", "replay", "full", "blind", late,
                     Settings(max_episode_seconds=25.0, recordings=str((tmp_path / "recs").resolve())))
    env = episode_env(job, None, found[late])
    try:
        env.reset(seed=late)
        assert env.time_since_start == 0.0
        for k in range(1, 4):
            _, _, term, trunc, info = env.step(np.array([0.0], np.float32))
            assert not (term or trunc) and env.time_since_start == pytest.approx(0.2 * k)
            assert info["time"] < 60.0  # SUMO's clock: the replay started a few seconds before the slot
    finally:
        env.close()
