"""gaitsweep.load_policy: a training folder's policy, played in Env, gives `gaitsweep eval`'s episodes."""

import numpy as np
import pytest

import gaitsweep
from conftest import read_json

SMALL = ["--steps", "2048", "--envs", "2", "--set", "n_steps=128", "--set", "batch_size=64", "--set",
         "n_epochs=2", "--set", "episode_length=0.5", "--quiet", "--no-eval", "--seed", "5"]


@pytest.fixture(scope="module")
def trained(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("train") / "ppo"
    p = cli("train", "--out", out, *SMALL, check=False)
    if p.returncode == 2 and "without LibTorch" in p.stderr:
        pytest.skip("built without LibTorch")
    assert p.returncode == 0, p.stderr
    return out


def test_playing_the_policy_in_env_gives_evals_episodes(cli, trained, tmp_path):
    evaluation = tmp_path / "eval.json"
    cli("eval", trained, "--episodes", "2", "--json", evaluation)
    expected = read_json(evaluation)["per_episode"]
    policy = gaitsweep.load_policy(trained)
    assert (policy.algorithm, policy.task, policy.observation) == ("ppo", "straight", "base37")
    env = gaitsweep.Env(task="straight", episode_length=0.5)
    for episode in expected:
        obs, _ = env.reset(seed=episode["episode_seed"])
        total, length = 0.0, 0
        while True:
            obs, reward, terminated, truncated, info = env.step(policy(obs))
            total += reward
            length += 1
            if terminated or truncated:
                break
        assert length == episode["length"]
        assert total == pytest.approx(episode["reward"], rel=1e-12, abs=1e-12)
        assert info["metrics"]["v_base"] == episode["run"]["v_base"]


def test_a_batch_of_observations(trained):
    policy = gaitsweep.load_policy(trained)
    env = gaitsweep.Env(seed=3)
    rows = np.stack([env.reset(seed=s)[0] for s in (1, 2, 3)])
    batch = policy(rows)
    assert batch.shape == (3, 12)
    for i in range(3):
        np.testing.assert_array_equal(batch[i], policy(rows[i]))
    assert np.all(np.isfinite(batch))
    with pytest.raises(ValueError, match="expects 37"):
        policy(np.zeros(73))


def test_a_folder_that_is_no_training(tmp_path):
    with pytest.raises(ValueError, match="train.json"):
        gaitsweep.load_policy(tmp_path)
