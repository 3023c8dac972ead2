"""gaitsweep.Env and VecEnv: the C++ environment on NumPy arrays, Gymnasium's API contract."""

import re

import numpy as np
import pytest

import gaitsweep


def test_env_steps_equal_the_vectorised_environment():
    # Env(seed) plays environment 0 of VecEnv(n, seed): the same episode seeds, observations and rewards
    env = gaitsweep.Env(task="straight", seed=7, episode_length=0.3)
    vec = gaitsweep.VecEnv(2, task="straight", seed=7, threads=2, episode_length=0.3)
    rng = np.random.default_rng(1)
    obs, info = env.reset()
    vobs, vinfos = vec.reset()
    assert info == {} and vinfos == {}
    np.testing.assert_array_equal(obs, vobs[0])
    assert obs.shape == (env.observation_size,) == (37,)
    for step in range(40):  # past the end of the first episode (30 steps): both reset the same way
        a = rng.uniform(-1, 1, size=(2, 12))
        obs, reward, terminated, truncated, info = env.step(a[0])
        vobs, vreward, vterm, vtrunc, vinfo = vec.step(a)
        if terminated or truncated:
            assert vinfo["_final_obs"][0]
            np.testing.assert_array_equal(obs, vinfo["final_obs"][0])
            obs, _ = env.reset()
        np.testing.assert_array_equal(obs, vobs[0])
        assert reward == vreward[0] and terminated == vterm[0] and truncated == vtrunc[0]


def test_an_episode_ends_truncated_at_its_length():
    env = gaitsweep.Env(task="straight", seed=1, episode_length=0.5)
    env.reset()
    for n in range(1, 100):
        obs, reward, terminated, truncated, info = env.step(np.zeros(12))
        assert set(info) >= {"r_b", "r_e", "r_f", "failure"}
        if terminated or truncated:
            break
    assert truncated and not terminated and n == 50  # 0.5 s of 10 ms policy steps
    assert info["failure"] is None
    assert info["metrics"]["steps"] == 500
    assert abs(info["metrics"]["v_base"]) < 0.5  # a zero action stands


def test_the_energy_term_is_sampled_by_default_or_integrated_by_name():
    # the same episode and actions: the dynamics agree, the integrated energy is ~10 policy-step samples
    sampled = gaitsweep.Env(seed=3)
    integral = gaitsweep.Env(seed=3, reward_energy="integral")
    sampled.reset()
    integral.reset()
    rng = np.random.default_rng(2)
    e_s = e_i = 0.0
    for _ in range(50):
        a = rng.uniform(-1, 1, size=12)
        obs_s, _, _, _, info_s = sampled.step(a)
        obs_i, _, _, _, info_i = integral.step(a)
        np.testing.assert_array_equal(obs_s, obs_i)
        e_s += info_s["r_e"]
        e_i += info_i["r_e"]
    assert e_s < 0 and e_i < 0
    assert 5 < e_i / e_s < 20
    expected = "reward_energy = 'joules' is not accepted; accepted: sampled | integral"
    with pytest.raises(ValueError, match=re.escape(expected)):
        gaitsweep.Env(reward_energy="joules")


def test_rough_task_and_spaces():
    env = gaitsweep.Env(task="rough", seed=2, action="joint")
    assert env.observation_size == 73 == len(env.observation_names)
    assert env.reset()[0].shape == (73,)


def test_bad_input_raises_value_error():
    with pytest.raises(ValueError, match="task = 'swim' is unknown; accepted: straight, rough"):
        gaitsweep.Env(task="swim")
    with pytest.raises(ValueError, match="w_e"):
        gaitsweep.Env(w_e=-1)
    env = gaitsweep.Env(seed=1)
    with pytest.raises(RuntimeError):
        env.step(np.zeros(12))  # before reset
    env.reset()
    with pytest.raises(ValueError, match=re.escape("action has shape (11,); accepted: (12,)")):
        env.step(np.zeros(11))
    with pytest.raises(ValueError, match=re.escape("action has shape (12, 1); accepted: (12,)")):
        env.step(np.zeros((12, 1)))
    a = np.zeros(12)
    a[4] = np.nan
    with pytest.raises(ValueError, match=r"action\[4\]"):
        env.step(a)
    vec = gaitsweep.VecEnv(2, seed=1)
    vec.reset()
    with pytest.raises(ValueError, match=re.escape("action has shape (3, 12); accepted: (2, 12)")):
        vec.step(np.zeros((3, 12)))


def test_one_environment_from_two_threads_raises_instead_of_crashing():
    # its calls release the GIL while they simulate; two threads stepping one Env once crashed the
    # interpreter (a segfault or "double free")
    import threading
    for env, action in ((gaitsweep.Env("straight", seed=1), [0.0] * 12),
                        (gaitsweep.VecEnv(2, "straight", seed=1, threads=1), [[0.0] * 12] * 2)):
        env.reset()
        errors = []

        def steps():
            for _ in range(300):
                try:
                    env.step(action)
                except RuntimeError as e:
                    errors.append(str(e))

        threads = [threading.Thread(target=steps) for _ in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        assert all("is in use by another thread" in e for e in errors), errors[:1]
        env.step(action)  # and it goes on stepping afterwards
