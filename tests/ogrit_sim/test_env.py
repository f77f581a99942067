import numpy as np
import pytest

pytestmark = pytest.mark.sumo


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

    from ogrit_sim.env import GoalRecognitionEnv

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
    from ogrit_sim.env import EGO_ID, GoalRecognitionEnv

    env = GoalRecognitionEnv("bendplatz", warmup=30.0, max_episode_seconds=8.0, max_vehicles=40)
    try:
        env.reset(seed=0)
        seen_hidden = False
        for _ in range(20):
            obs, _, term, trunc, info = env.step(np.array([0.0], dtype=np.float32))
            if term or trunc:
                break
            f = env._frame
            n_visible_moving = int(np.sum(~env._occlusion.hidden & (f.cls[env._others] != "parked")))
            assert int(obs[1:, 0].sum()) == min(n_visible_moving, 40)
            assert EGO_ID not in info["hidden_ids"]
            seen_hidden |= bool(info["hidden_ids"])
        assert seen_hidden, "bendplatz's buildings should hide some vehicle from the ego in 4 s (seed 0)"
    finally:
        env.close()


def test_bad_arguments():
    from ogrit_sim.env import GoalRecognitionEnv

    with pytest.raises(ValueError, match="render_mode"):
        GoalRecognitionEnv("heckstrasse", render_mode="human")
    env = GoalRecognitionEnv("heckstrasse")
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(1, np.float32))
