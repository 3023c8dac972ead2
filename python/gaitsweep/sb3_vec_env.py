"""SB3VecEnv: gaitsweep's vectorised environment with stable-baselines3's VecEnv method set, so that
`PPO("MlpPolicy", gaitsweep.SB3VecEnv(8))` takes it unchanged where SB3 is installed (it is then a
`stable_baselines3.common.vec_env.VecEnv`; without SB3, the same methods, duck-typed).

reset() -> obs (n x d); step_async(actions) then step_wait() -> (obs, rewards, dones, infos), dones being
terminated or truncated; infos[i] of an ended episode holds "terminal_observation" (its last observation; obs
already holds the next episode's first), "TimeLimit.truncated" (ended by the time limit, not a fall) and
"episode" ({"r": return, "l": length}, the Monitor's convention). Observations and rewards are float64."""

import numpy as np

from . import _core
from .gymnasium_env import ACTION_SIZE, _actions
from .spaces import box

try:
    from stable_baselines3.common.vec_env import VecEnv as _Sb3VecEnv
except ImportError:
    _Sb3VecEnv = object


class SB3VecEnv(_Sb3VecEnv):
    """SB3VecEnv(n, task="straight", *, observation=None, action=None, seed=0, threads=0, **fields)."""

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, n, task="straight", *, observation=None, action=None, seed=0, threads=0, **fields):
        self._args = dict(task=task, observation=observation, action=action, threads=threads, **fields)
        self._seed = seed
        self._core = _core.VecEnv(n, seed=seed, **self._args)
        observation_space = box(-np.inf, np.inf, (self._core.observation_size,))
        action_space = box(-1.0, 1.0, (ACTION_SIZE,))
        if _Sb3VecEnv is not object:
            super().__init__(n, observation_space, action_space)
        else:
            self.num_envs, self.observation_space, self.action_space = n, observation_space, action_space
        self._actions = None
        self._reseed = None

    def reset(self):
        if self._reseed is not None:
            self._core = _core.VecEnv(self.num_envs, seed=self._reseed, **self._args)
            self._reseed = None
        return self._core.reset()

    def step_async(self, actions):
        self._actions = _actions(actions, (self.num_envs, ACTION_SIZE))

    def step_wait(self):
        if self._actions is None:
            raise RuntimeError("step_wait() without step_async(actions) before it")
        obs, rewards, terminated, truncated, info = self._core.step(self._actions)
        self._actions = None
        dones = terminated | truncated
        infos = [{} for _ in range(self.num_envs)]
        for e in info["episodes"]:
            i = e["env"]
            infos[i] = {"terminal_observation": info["final_observation"][i],
                        "TimeLimit.truncated": bool(truncated[i] and not terminated[i]),
                        "episode": {"r": e["reward"], "l": e["length"]},
                        "metrics": e["metrics"], "failure": e["failure"]}
        return obs, rewards, dones, infos

    def step(self, actions):
        self.step_async(actions)
        return self.step_wait()

    def close(self):
        pass

    def seed(self, seed=None):
        """The seed of the next reset(): environment i's e-th episode then has derive_seed(derive_seed(seed,
        i), e)."""
        self._reseed = self._seed if seed is None else int(seed)
        return [self._reseed] * self.num_envs

    def _indices(self, indices):
        if indices is None:
            return list(range(self.num_envs))
        return [indices] if isinstance(indices, int) else list(indices)

    def get_attr(self, attr_name, indices=None):
        value = getattr(self, attr_name)  # every environment is configured alike
        return [value for _ in self._indices(indices)]

    def set_attr(self, attr_name, value, indices=None):
        raise AttributeError(f"SB3VecEnv.set_attr({attr_name!r}): the environments' fields are set when "
                             "it is made (SB3VecEnv(n, **fields))")

    def env_method(self, method_name, *args, indices=None, **kwargs):
        raise AttributeError(f"SB3VecEnv.env_method({method_name!r}): its environments run in C++ and "
                             "offer no methods of their own")

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False for _ in self._indices(indices)]

    def get_images(self):
        return [None for _ in range(self.num_envs)]

    def render(self, mode=None):
        return None
