"""Where gymnasium and stable-baselines3 are importable, gaitsweep's classes are theirs: Env a gymnasium.Env with
gymnasium.spaces.Box spaces and both tasks registered, SB3VecEnv an SB3 VecEnv built through its constructor.
Neither package is a Debian package, so these tests stand in a minimal package of each name, with the names and
signatures gaitsweep uses (gymnasium 1.x: Env, spaces.Box, registry, register; SB3 2.x: VecEnv(num_envs,
observation_space, action_space)), and run a fresh interpreter that finds them first."""

import json
import os
import subprocess
import sys
import textwrap

import pytest

GYMNASIUM = {
    "gymnasium/__init__.py": """
        from . import spaces
        registry = {}
        class Env:
            metadata = {}
        class _Spec:
            def __init__(self, id, entry_point, kwargs):
                self.id, self.entry_point, self.kwargs = id, entry_point, kwargs
        def register(id, entry_point, kwargs=None):
            registry[id] = _Spec(id, entry_point, dict(kwargs or {}))
        def make(id, **kwargs):
            spec = registry[id]
            return spec.entry_point(**{**spec.kwargs, **kwargs})
    """,
    "gymnasium/spaces.py": """
        import numpy as np
        class Box:
            def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
                self.shape, self.dtype = tuple(shape), np.dtype(dtype)
                self.low = np.full(self.shape, low, dtype=self.dtype)
                self.high = np.full(self.shape, high, dtype=self.dtype)
                self._rng = np.random.default_rng(seed)
            def sample(self):
                return self._rng.uniform(np.maximum(self.low, -1), np.minimum(self.high, 1)).astype(self.dtype)
            def contains(self, x):
                x = np.asarray(x)
                return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))
    """,
}

SB3 = {
    "stable_baselines3/__init__.py": "",
    "stable_baselines3/common/__init__.py": "",
    "stable_baselines3/common/vec_env/__init__.py": """
        class VecEnv:
            def __init__(self, num_envs, observation_space, action_space):
                self.num_envs, self.observation_space, self.action_space = num_envs, observation_space, action_space
                self.constructed_by_sb3 = True
            def step(self, actions):
                self.step_async(actions)
                return self.step_wait()
    """,
}


def run_with(tmp_path, packages, code):
    for name, text in packages.items():
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tmp_path), os.environ.get("PYTHONPATH", "")]))
    p = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, env=env)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


def test_with_gymnasium_env_is_a_gymnasium_env_and_both_tasks_are_registered(tmp_path):
    got = run_with(tmp_path, GYMNASIUM, """
        import json, gymnasium, numpy as np, gaitsweep
        env = gymnasium.make("gaitsweep/A1Straight-v0", seed=3)
        obs, info = env.reset(seed=5)
        obs2, reward, terminated, truncated, info = env.step(env.action_space.sample())
        print(json.dumps({
            "is_env": isinstance(env, gymnasium.Env),
            "boxes": [type(s).__module__ + "." + type(s).__name__ for s in (env.observation_space, env.action_space)],
            "registered": {k: [v.entry_point.__name__, v.kwargs] for k, v in gymnasium.registry.items()},
            "obs": [list(obs.shape), str(obs.dtype), bool(env.observation_space.contains(obs))],
            "reward": float(reward), "flags": [bool(terminated), bool(truncated)]}))
    """)
    assert got["is_env"]
    assert got["boxes"] == ["gymnasium.spaces.Box", "gymnasium.spaces.Box"]
    assert got["registered"] == {"gaitsweep/A1Straight-v0": ["Env", {"task": "straight"}],
                                 "gaitsweep/A1Rough-v0": ["Env", {"task": "rough"}]}
    assert got["obs"] == [[37], "float64", True]
    assert got["flags"] == [False, False]  # one step from the start neither falls nor reaches the time limit


def test_with_sb3_the_vec_env_is_an_sb3_vec_env_built_through_its_constructor(tmp_path):
    got = run_with(tmp_path, SB3, """
        import json, numpy as np, gaitsweep
        from stable_baselines3.common.vec_env import VecEnv
        vec = gaitsweep.SB3VecEnv(2, "straight", seed=1)
        obs = vec.reset()
        obs, rewards, dones, infos = vec.step(np.zeros((2, 12)))  # SB3's step: step_async then step_wait
        print(json.dumps({"is_vec_env": isinstance(vec, VecEnv), "by_sb3": getattr(vec, "constructed_by_sb3", False),
                          "num_envs": vec.num_envs, "obs": list(obs.shape), "rewards": list(rewards.shape),
                          "dones": [bool(d) for d in dones], "infos": len(infos)}))
    """)
    assert got == {"is_vec_env": True, "by_sb3": True, "num_envs": 2, "obs": [2, 37], "rewards": [2],
                   "dones": [False, False], "infos": 2}


def test_without_either_package_the_classes_are_gaitsweeps_own(tmp_path):
    got = run_with(tmp_path, {}, """
        import json, gaitsweep
        env = gaitsweep.Env("straight")
        print(json.dumps({"bases": sorted({b.__module__.split(".")[0] for b in type(env).__mro__}),
                          "box": type(env.observation_space).__module__,
                          "sb3": sorted({b.__module__.split(".")[0] for b in gaitsweep.SB3VecEnv.__mro__})}))
    """)
    assert got["bases"] == ["builtins", "gaitsweep"]
    assert got["box"] == "gaitsweep.spaces"
    assert got["sb3"] == ["builtins", "gaitsweep"]
