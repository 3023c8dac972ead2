"""The checks Gymnasium's environment checker makes, and SB3's VecEnv method set, in our own pytest: for
Env, the Gymnasium-style VecEnv and SB3VecEnv. Nothing of Gymnasium or SB3 need be installed."""

import numpy as np
import pytest

import gaitsweep


def test_env_spaces_reset_and_step_keep_the_contract():
    env = gaitsweep.Env("straight", seed=4, episode_length=0.3)
    assert env.unwrapped is env and env.render_mode is None and isinstance(env.metadata, dict)
    assert env.observation_space.shape == (37,) and env.observation_space.dtype == np.float64
    assert env.action_space.shape == (12,) and env.action_space.dtype == np.float64
    assert np.all(env.action_space.low == -1) and np.all(env.action_space.high == 1)
    obs, info = env.reset(seed=11)
    assert isinstance(info, dict)
    assert obs.dtype == np.float64 and env.observation_space.contains(obs)
    again, _ = env.reset(seed=11)
    np.testing.assert_array_equal(obs, again)  # reset(seed=s) is reproducible
    other, _ = env.reset(seed=12)
    assert not np.array_equal(obs, other)
    env.reset(seed=11)
    env.action_space.seed(0)
    for n in range(1, 100):
        a = env.action_space.sample()
        assert env.action_space.contains(a)
        obs, reward, terminated, truncated, info = env.step(a)
        assert env.observation_space.contains(obs) and obs.dtype == np.float64
        assert isinstance(reward, float) and isinstance(terminated, bool) and isinstance(truncated, bool)
        assert isinstance(info, dict)
        if terminated or truncated:
            break
    # 0.3 s of 10 ms steps: the time limit truncates, it does not terminate
    assert (n, truncated, terminated) == (30, True, False)
    assert "metrics" in info
    env.close()


def test_actions_outside_the_box_are_clipped_as_documented():
    big, clipped = gaitsweep.Env(seed=2), gaitsweep.Env(seed=2)
    big.reset(seed=5)
    clipped.reset(seed=5)
    a = np.linspace(-3, 3, 12)
    for _ in range(5):
        o1, r1, *_ = big.step(a)
        o2, r2, *_ = clipped.step(np.clip(a, -1, 1))
        np.testing.assert_array_equal(o1, o2)
        assert r1 == r2


def test_render_modes_and_options_not_offered_are_refused():
    with pytest.raises(ValueError, match="render_mode = 'human' is not offered; accepted: None"):
        gaitsweep.Env(render_mode="human")
    env = gaitsweep.Env()
    with pytest.raises(ValueError, match="options"):
        env.reset(options={"start": 1})
    with pytest.raises(ValueError, match="seed = -1 is invalid"):
        env.reset(seed=-1)
    assert env.render() is None


def test_box_samples_inside_itself_and_refuses_what_is_not():
    box = gaitsweep.Box(-1.0, 1.0, (12,))
    box.seed(3)
    x = box.sample()
    assert x.shape == (12,) and x.dtype == np.float64 and box.contains(x)
    assert not box.contains(np.full(12, 1.5))
    assert not box.contains(np.zeros(11))
    assert not box.contains(np.zeros(12, dtype=complex))
    box.seed(3)
    np.testing.assert_array_equal(box.sample(), x)
    unbounded = gaitsweep.Box(-np.inf, np.inf, (4,))
    assert unbounded.contains(unbounded.sample())


def test_vector_env_has_gymnasium_vector_semantics():
    vec = gaitsweep.VecEnv(3, "straight", seed=8, threads=2, episode_length=0.2)
    assert vec.num_envs == 3 and vec.metadata["autoreset_mode"] == "SameStep"
    assert vec.single_observation_space.shape == (37,) and vec.observation_space.shape == (3, 37)
    assert vec.single_action_space.shape == (12,) and vec.action_space.shape == (3, 12)
    obs, infos = vec.reset(seed=21)
    assert obs.shape == (3, 37) and obs.dtype == np.float64 and isinstance(infos, dict)
    again, _ = vec.reset(seed=21)
    np.testing.assert_array_equal(obs, again)
    rng = np.random.default_rng(0)
    ended = 0
    for _ in range(25):  # past the 20-step episodes
        obs, rewards, terminations, truncations, infos = vec.step(rng.uniform(-1, 1, (3, 12)))
        assert rewards.shape == (3,) and terminations.dtype == bool and truncations.dtype == bool
        done = terminations | truncations
        np.testing.assert_array_equal(infos["_final_obs"], done)
        for i in np.flatnonzero(done):
            # same-step autoreset: obs holds the next episode's first observation, final_obs the last one
            assert not np.array_equal(infos["final_obs"][i], obs[i])
            ended += 1
        assert len(infos["episodes"]) == int(done.sum())
    assert ended >= 3


def test_sb3_vec_env_has_the_method_set_and_marks_time_limits():
    vec = gaitsweep.SB3VecEnv(2, "straight", seed=8, threads=1, episode_length=0.2)
    assert vec.num_envs == 2 and vec.observation_space.shape == (37,) and vec.action_space.shape == (12,)
    assert vec.get_attr("render_mode") == [None, None] and vec.env_is_wrapped(object) == [False, False]
    assert vec.seed(21) == [21, 21]
    obs = vec.reset()
    gym = gaitsweep.VecEnv(2, "straight", seed=21, threads=1, episode_length=0.2)
    np.testing.assert_array_equal(obs, gym.reset()[0])  # seed() took effect at the reset
    with pytest.raises(RuntimeError, match="step_async"):
        vec.step_wait()
    for t in range(1, 26):
        a = np.zeros((2, 12))
        vec.step_async(a)
        obs, rewards, dones, infos = vec.step_wait()
        gobs, *_ = gym.step(a)
        np.testing.assert_array_equal(obs, gobs)
        assert len(infos) == 2 and dones.dtype == bool
        for i in range(2):
            if dones[i]:
                assert t == 20
                assert infos[i]["TimeLimit.truncated"] is True  # a zero action stands: the limit ended it
                assert infos[i]["episode"]["l"] == 20
                assert infos[i]["terminal_observation"].shape == (37,)
            else:
                assert infos[i] == {}
    with pytest.raises(AttributeError, match="set when it is made"):
        vec.set_attr("w_e", 0.1)
    vec.close()
