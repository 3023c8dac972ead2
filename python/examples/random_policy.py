"""A random policy in the learning environment: what an episode of `gaitsweep train` looks like before
any learning, stepped from Python as a Gymnasium user would.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/random_policy.py --episodes 2
"""

import argparse

import numpy as np

import gaitsweep


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", default="straight", choices=["straight", "rough"])
    parser.add_argument("--episodes", type=int, default=2)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    env = gaitsweep.Env(task=args.task, seed=args.seed)
    rng = np.random.default_rng(args.seed)
    for episode in range(args.episodes):
        obs, info = env.reset()
        total, steps = 0.0, 0
        while True:
            obs, reward, terminated, truncated, info = env.step(rng.uniform(-1, 1, size=env.action_size))
            total += reward
            steps += 1
            if terminated or truncated:
                break
        m = info["metrics"]
        print(f"episode {episode}: {steps} steps, return {total:.2f}, "
              f"{'fell' if terminated else 'ran its length'}, v_base {m['v_base']:.3f} m/s")


if __name__ == "__main__":
    main()
