import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[3]


def _rollout(env, seed, n=15):
    obs, info = env.reset(seed=seed)
    out = [obs.copy()]
    for _ in range(n):
        obs, r, term, trunc, info = env.step(np.array([0.5], dtype=np.float32))
        out.append(obs.copy())
        if term or trunc:
            break
    return np.stack(out)


def test_check_env_and_same_seed_determinism():
    from gymnasium.utils.env_checker import check_env

    from ogrit_sim.env.environment import GoalRecognitionEnv

    env = GoalRecognitionEnv("heckstrasse", warmup=15.0, max_episode_seconds=5.0)
    try:
        check_env(env, skip_render_check=True)
        a = _rollout(env, 7)
        b = _rollout(env, 7)
        np.testing.assert_array_equal(a, b)
        assert a[0, 0, 0] == 1.0  # the ego row
        assert a[:, 0, 5].max() > 0  # the ego moves
    finally:
        env.close()
        env.close()  # idempotent


def test_hidden_vehicles_are_not_observed():
    from ogrit_sim.env.environment import EGO_ID, GoalRecognitionEnv

    env = GoalRecognitionEnv("bendplatz", warmup=30.0, max_episode_seconds=8.0, max_vehicles=40)
    try:
        env.reset(seed=0)
        seen_hidden = False
        for _ in range(20):
            obs, _, term, trunc, info = env.step(np.array([0.0], dtype=np.float32))
            if term or trunc:
                break
            f = env._frame
            n_visible_moving = int(np.sum(~env._occlusion.hidden & (f.ids != EGO_ID) & (f.cls != "parked")))
            assert int(obs[1:, 0].sum()) == min(n_visible_moving, 40)
            assert EGO_ID not in info["hidden_ids"]
            seen_hidden |= bool(info["hidden_ids"])
        assert seen_hidden, "bendplatz's buildings should hide some vehicle from the ego in 4 s (seed 0)"
    finally:
        env.close()


def test_occlusion_levels_hide_less_over_many_frames_and_seeds():
    """The same episodes (same seeds and actions: the level does not change SUMO) at the three levels,
    counting the vehicles within the 100 m range: "none" hides none, "buildings" hides a subset of what
    "full" hides in every frame and strictly less over all, and the levels reach the compiled pass the env
    uses (for_frame)."""
    from ogrit_sim.env.environment import GoalRecognitionEnv

    hidden: dict[str, list[set]] = {lv: [] for lv in ("none", "buildings", "full")}
    for level in hidden:
        env = GoalRecognitionEnv("bendplatz", warmup=25.0, max_episode_seconds=14.0, occlusion=level)
        assert env._detector.vehicles_occlude is (level == "full")
        assert (len(env._detector.buildings) > 0) is (level != "none")
        try:
            for seed in (2, 5, 11):
                env.reset(seed=seed)
                for _ in range(60):  # 12 s: the ego drives its approach into the junction
                    obs, _, term, trunc, info = env.step(np.zeros(1, np.float32))
                    if term or trunc:
                        break
                    f, i = env._frame, env._frame.index("ego")
                    near = np.hypot(f.x - f.x[i], f.y - f.y[i]) + np.hypot(f.length, f.width) / 2 < 100.0
                    hidden[level].append(set(info["hidden_ids"]) & {str(v) for v in f.ids[near]})
        finally:
            env.close()
    n = len(hidden["none"])
    assert n == len(hidden["buildings"]) == len(hidden["full"]) and n >= 50
    assert all(not h for h in hidden["none"])  # within range
    assert all(b <= f for b, f in zip(hidden["buildings"], hidden["full"]))  # (within range)
    total = {lv: sum(len(h) for h in hs) for lv, hs in hidden.items()}
    assert total["buildings"] < total["full"], total
    assert total["full"] > 0


@pytest.mark.parametrize("kwargs, words", [
    ({"step_length": 0}, "step_length"), ({"step_length": float("nan")}, "step_length"),
    ({"decision_period": float("nan")}, "decision_period"), ({"decision_period": 0.01}, "decision_period"),
    ({"warmup": float("nan")}, "warmup"), ({"warmup": -1}, "warmup"),
    ({"max_episode_seconds": float("nan")}, "max_episode_seconds"), ({"max_episode_seconds": 0}, "max_episode_seconds"),
    ({"rate": -1}, "rate"), ({"rate": float("inf")}, "rate"), ({"max_vehicles": 0}, "max_vehicles"),
    ({"max_vehicles": 2.5}, "max_vehicles"), ({"occlusion": "some"}, "occlusion"), ({"agents": "robots"}, "agents"),
    ({"render_mode": "human"}, "render_mode"), ({"case": "zz"}, "case"), ({"agents": "replay"}, "replay"),
    ({"end_after_clearing": -2}, "end_after_clearing"),
    ({"model": "ogrit.json"}, "model must be a fitted recognizer model"),  # failed only at reset() (issue 24)
])
def test_constructor_checks_every_argument(kwargs, words):
    from ogrit_sim.env.environment import EnvError, GoalRecognitionEnv
    from recognizer.errors import OgritSimError

    with pytest.raises(OgritSimError, match=words) as e:
        GoalRecognitionEnv("heckstrasse", **kwargs)
    assert isinstance(e.value, ValueError)
    assert isinstance(e.value, EnvError) or "case" in words


def test_a_scenario_of_the_wrong_type_is_a_scenario_error():
    from ogrit_sim.env.environment import GoalRecognitionEnv
    from recognizer.scenario import ScenarioError

    with pytest.raises(ScenarioError, match="expected a scenario name or a .toml path, got int 5"):  # was a TypeError
        GoalRecognitionEnv(5)


def test_bad_actions_reset_options_and_step_after_the_end():
    import gymnasium as gym

    from ogrit_sim.env.environment import ActionError, EnvError, GoalRecognitionEnv

    env = GoalRecognitionEnv("heckstrasse", warmup=5.0, max_episode_seconds=0.4)
    with pytest.raises(gym.error.ResetNeeded, match="reset"):
        env.step(np.zeros(1, np.float32))
    for bad in ("x", [1], 3):
        with pytest.raises(EnvError, match="options"):
            env.reset(seed=1, options=bad)
    with pytest.raises(EnvError, match="unknown reset option"):
        env.reset(seed=1, options={"speling": 1})
    try:
        env.reset(seed=1)
        for bad, msg in ((np.array([np.nan], np.float32), "finite"), (np.array([np.inf]), "finite"),
                         (np.zeros(2, np.float32), "shape"), (np.zeros((1, 1)), "shape"), (0.5, "shape")):
            with pytest.raises(ActionError, match=msg):
                env.step(bad)
        assert issubclass(ActionError, ValueError)
        env.step(np.array([100.0]))  # finite values outside the box are clipped, not rejected
        _, _, term, trunc, info = env.step(np.zeros(1, np.float32))
        assert trunc and "episode" in info  # 0.4 s: two decisions
        with pytest.raises(gym.error.ResetNeeded, match="ended"):
            env.step(np.zeros(1, np.float32))
        env.reset(seed=2)  # and a new episode runs
        env.step(np.zeros(1, np.float32))
    finally:
        env.close()


def test_render_rgb_array_shape_and_fps():
    from ogrit_sim.env.environment import GoalRecognitionEnv
    from ogrit_sim.env.render import DPI, FIGSIZE

    env = GoalRecognitionEnv("bendplatz", warmup=10.0, max_episode_seconds=4.0, render_mode="rgb_array",
                             decision_period=0.4)
    try:
        assert env.metadata["render_fps"] == pytest.approx(2.5)
        assert env.render() is None  # nothing before reset
        env.reset(seed=0)
        img = env.render()
        assert img.shape == (int(FIGSIZE[1] * DPI), int(FIGSIZE[0] * DPI), 3) and img.dtype == np.uint8
        assert len(np.unique(img.reshape(-1, 3), axis=0)) > 10  # a picture, not a blank canvas
    finally:
        env.close()


def test_registration_function_and_entry_point():
    import gymnasium as gym

    try:
        import tomllib
    except ModuleNotFoundError:  # Python 3.10
        import tomli as tomllib
    from ogrit_sim.env import environment as env_mod

    eps = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["entry-points"]["gymnasium.envs"]
    module, _, attr = next(iter(eps.values())).partition(":")
    assert (module, attr) == ("ogrit_sim.env", "register")
    env_mod.register()
    env_mod.register()  # safe twice
    spec = gym.spec(env_mod.ENV_ID)
    assert spec.max_episode_steps == math.ceil(env_mod.DEFAULT_EPISODE_SECONDS / env_mod.DEFAULT_DECISION_PERIOD)


def test_make_in_a_fresh_process_without_importing():
    """gymnasium >= 1 no longer reads entry points: ``module:id`` imports the module for it."""
    import gymnasium as gym

    env_id = "ogrit_sim/GoalRecognition-v0"
    if int(gym.__version__.split(".")[0]) >= 1:
        env_id = "ogrit_sim.env:" + env_id
    code = ("import sys, gymnasium as gym\n"
            f"env = gym.make({env_id!r}, scenario='heckstrasse', warmup=5.0, max_episode_seconds=2.0)\n"
            "obs, info = env.reset(seed=0)\n"
            "print(type(env.unwrapped).__name__, obs.shape, env.spec.max_episode_steps)\n"
            "env.close()\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120,
                         env={**__import__("os").environ, "PYTHONPATH": str(ROOT)})
    assert res.returncode == 0, res.stderr[-2000:]
    assert res.stdout.split()[:3] == ["GoalRecognitionEnv", "(11,", "6)"]


def test_async_vector_env_with_two():
    import functools

    import gymnasium as gym

    from ogrit_sim.env.environment import GoalRecognitionEnv

    make = functools.partial(GoalRecognitionEnv, "heckstrasse", warmup=5.0, max_episode_seconds=3.0)
    venv = gym.vector.AsyncVectorEnv([make, make], context="spawn")
    try:
        obs, info = venv.reset(seed=[3, 3])
        assert obs.shape == (2, 11, 6)
        np.testing.assert_array_equal(obs[0], obs[1])  # same seed, same start, in two processes
        obs, rew, term, trunc, info = venv.step(np.array([[1.0], [-1.0]], np.float32))
        assert obs.shape == (2, 11, 6) and rew.shape == (2,)
        assert obs[0, 0, 5] > obs[1, 0, 5]  # the accelerating ego is faster
    finally:
        venv.close()


def test_full_throttle_from_the_minor_road_can_crash():
    """The ego ignores right of way: flooring it across bendplatz's major road ends in a collision
    (seed 3), which terminates the episode with the collision reward."""
    from ogrit_sim.env.environment import GoalRecognitionEnv

    env = GoalRecognitionEnv("bendplatz", ego_route="minor", warmup=30.0, max_episode_seconds=15.0)
    try:
        env.reset(seed=3)
        assert env.scene().ego_via and env.scene().stop_distance > 10.0
        for _ in range(150):
            obs, reward, term, trunc, info = env.step(np.array([2.0], np.float32))
            if term or trunc:
                break
        assert term and info["crashed"] and info["rewards"]["collision"] == -1.0
        ep = info["episode"]
        assert ep["collision"] and ep["at_fault_collision"] and ep["unsafe"]
        assert ep["collisions"] or ep["box_collision"]  # SUMO's check, or the box cross-check
    finally:
        env.close()


def test_recognizer_in_the_loop_restricted_to_the_junction():
    from recognizer.synthetic.samples import synthetic_model

    from ogrit_sim.env.environment import GoalRecognitionEnv

    model = synthetic_model(n_queries=200, seed=0)
    seen = {}
    for recognize in ("visible", "junction"):
        env = GoalRecognitionEnv("bendplatz", ego_route="minor", warmup=30.0, max_episode_seconds=5.0, model=model,
                                 recognize=recognize)
        try:
            env.reset(seed=1)
            obs, _, _, _, info = env.step(np.zeros(1, np.float32))
            seen[recognize] = set(info["goals"])
            for t, goals in info["goals"].items():
                assert t not in info["hidden_ids"] and abs(sum(g["p"] for g in goals) - 1.0) < 1e-6
            junction = {t.id for t in env.scene().targets
                        if t.lane in env.road_map and env.road_map.lane(t.lane).to_junction == env.junction}
            if recognize == "junction":
                assert seen[recognize] <= junction
        finally:
            env.close()
    assert seen["junction"] <= seen["visible"] and seen["visible"]
