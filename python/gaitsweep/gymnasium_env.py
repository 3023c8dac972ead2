"""Gymnasium's API contract on gaitsweep's learning environments, duck-typed so that nothing new must be
installed: `Env` (reset -> (obs, info), step -> (obs, reward, terminated, truncated, info), spaces, metadata,
render_mode, close, unwrapped) and `VecEnv`, Gymnasium's vector semantics with the same-step autoreset. Where
the `gymnasium` package is importable, Env is a `gymnasium.Env`, the spaces are `gymnasium.spaces.Box`, and
"gaitsweep/A1Straight-v0" and "gaitsweep/A1Rough-v0" are registered.

Observations and rewards are float64; actions are 12 values in [-1, 1] (float64), clipped to that box as the
C++ environment does; an action of another shape is refused (ValueError)."""

import numpy as np

from . import _core
from .spaces import box

try:
    import gymnasium as _gymnasium
    _EnvBase = _gymnasium.Env
except ImportError:
    _gymnasium = None
    _EnvBase = object

ACTION_SIZE = 12


def _no_render(render_mode):
    if render_mode is not None:
        raise ValueError(f"render_mode = {render_mode!r} is not offered; accepted: None (gaitsweep is "
                         "headless: `gaitsweep run --trace` and `gaitsweep plot` draw a run)")


def _no_options(options):
    if options:
        raise ValueError(f"options = {options!r}: reset takes none; accepted: None or {{}}")


def _seed(seed):
    if seed is not None and (not isinstance(seed, (int, np.integer)) or seed < 0):
        raise ValueError(f"seed = {seed!r} is invalid; accepted: a whole number >= 0, or None")
    return None if seed is None else int(seed)


class _Headless:
    """What Gymnasium asks of an environment that draws nothing and holds nothing to release."""

    def render(self):
        return None

    def close(self):
        pass

    @property
    def unwrapped(self):
        return self


def _actions(action, shape):
    a = np.asarray(action, dtype=np.float64)
    if a.shape != shape:
        raise ValueError(f"action has shape {a.shape}; accepted: {shape} (values in [-1, 1], clipped)")
    return a


class Env(_Headless, _EnvBase):
    """One A1 learning environment, as `gaitsweep train` steps it (Gymnasium's Env contract).

    Env(task="straight" | "rough", *, observation=None, action=None, seed=0, render_mode=None, **fields):
    `fields` set the environment by name (w_e=0.008, episode_length=5, ...; `gaitsweep train --help`).
    reset(*, seed=None, options=None) -> (obs, info): with a seed, the episode of that seed (reproducible);
    without, the environment's next own episode (Env(seed=s) plays environment 0 of VecEnv(n, seed=s)).
    step(action) -> (obs, reward, terminated, truncated, info): terminated when the robot fell, truncated at
    the episode's length; info holds the reward's terms, "failure" and, at the end, "metrics"."""

    metadata = {"render_modes": [], "render_fps": 100}

    def __init__(self, task="straight", *, observation=None, action=None, seed=0, render_mode=None, **fields):
        _no_render(render_mode)
        self.render_mode = None
        self.task = task
        self._core = _core.Env(task, observation=observation, action=action, seed=seed, **fields)
        self.observation_space = box(-np.inf, np.inf, (self._core.observation_size,))
        self.action_space = box(-1.0, 1.0, (ACTION_SIZE,))

    def reset(self, *, seed=None, options=None):
        _no_options(options)
        return self._core.reset(_seed(seed)), {}

    def step(self, action):
        obs, reward, terminated, truncated, info = self._core.step(_actions(action, (ACTION_SIZE,)))
        return obs, float(reward), bool(terminated), bool(truncated), info


    def metrics(self):
        """The episode so far measured as a run (v_base, cot, ...)."""
        return self._core.metrics()

    @property
    def observation_names(self):
        return self._core.observation_names

    @property
    def observation_size(self):
        return self._core.observation_size

    @property
    def action_size(self):
        return ACTION_SIZE


class VecEnv(_Headless):
    """n environments stepped together on gaitsweep's threads, with Gymnasium's vector semantics.

    VecEnv(n, task="straight", *, observation=None, action=None, seed=0, threads=0, **fields).
    reset(*, seed=None, options=None) -> (obs (n x d), infos); with a seed, environment i's e-th episode has
    the seed derive_seed(derive_seed(seed, i), e), as for a VecEnv made with it. step(actions (n x 12)) ->
    (obs, rewards, terminations, truncations, infos). Autoreset is same-step (metadata["autoreset_mode"]): an
    environment whose episode ended returns its next episode's first observation in obs at once; the ended
    episode's last observation is infos["final_obs"][i] (rows valid where infos["_final_obs"] is True), and
    infos["episodes"] lists the ended episodes (env, reward, length, fell, failure, metrics). What it returns
    does not depend on threads."""

    metadata = {"autoreset_mode": "SameStep", "render_modes": []}

    def __init__(self, n, task="straight", *, observation=None, action=None, seed=0, threads=0,
                 render_mode=None, **fields):
        _no_render(render_mode)
        self.render_mode = None
        self._args = dict(task=task, observation=observation, action=action, threads=threads, **fields)
        self._core = _core.VecEnv(n, seed=seed, **self._args)
        self.num_envs = n
        d = self._core.observation_size
        self.single_observation_space = box(-np.inf, np.inf, (d,))
        self.single_action_space = box(-1.0, 1.0, (ACTION_SIZE,))
        self.observation_space = box(-np.inf, np.inf, (n, d))
        self.action_space = box(-1.0, 1.0, (n, ACTION_SIZE))

    def reset(self, *, seed=None, options=None):
        _no_options(options)
        if _seed(seed) is not None:
            self._core = _core.VecEnv(self.num_envs, seed=_seed(seed), **self._args)
        return self._core.reset(), {}

    def step(self, actions):
        obs, rewards, terminations, truncations, info = self._core.step(
            _actions(actions, (self.num_envs, ACTION_SIZE)))
        ended = terminations | truncations
        infos = {"final_obs": info["final_observation"], "_final_obs": ended, "episodes": info["episodes"]}
        return obs, rewards, terminations, truncations, infos



if _gymnasium is not None:
    for _name, _task in (("A1Straight-v0", "straight"), ("A1Rough-v0", "rough")):
        if f"gaitsweep/{_name}" not in _gymnasium.registry:
            _gymnasium.register(id=f"gaitsweep/{_name}", entry_point=Env, kwargs={"task": _task})
