"""gaitsweep: headless Unitree A1 simulations from Python, on every core.

    import gaitsweep
    r = gaitsweep.run(gait="trot", duration=2)            # one run: a dict of every metric
    s = gaitsweep.evaluate([{"g_c": 0.05}, {"g_c": 0.06}], replicates=4, duration=5)
    summary = gaitsweep.search("smoke", out="out/smoke")  # the CLI's search folder, resumable
    env = gaitsweep.Env(task="straight", seed=1)          # the learning environment (Gymnasium's contract)
    obs, info = env.reset(seed=3)
    policy = gaitsweep.load_policy("out/train")           # a trained policy, callable on observations

The work is done by the C++ engine (gaitsweep._core); bad input raises ValueError with the message the CLI
prints. See docs/python.md.
"""

from ._core import evaluate, presets, run, scenario_keys, search, search_presets
from .gymnasium_env import Env, VecEnv
from .sb3_vec_env import SB3VecEnv
from .spaces import Box

__all__ = ["Box", "Env", "SB3VecEnv", "VecEnv", "evaluate", "load_policy", "presets", "run", "scenario_keys",
           "search", "search_presets"]


def load_policy(folder):
    """The deterministic policy of a `gaitsweep train` folder: policy(obs) -> action, for one observation
    (d values) or a batch (n x d). Loads LibTorch on first use (gaitsweep._learn)."""
    try:
        from . import _learn
    except ImportError as e:  # built without LibTorch
        raise ImportError("gaitsweep.load_policy: this gaitsweep was built without LibTorch "
                          "(apt-get install libtorch-dev, rebuild)") from e
    return _learn.Policy(folder)
