"""Augmented Random Search (Mania, Guy and Recht, 2018: "Simple random search provides a competitive approach
to reinforcement learning", V2-t: a linear policy on normalised observations, the best b of N directions) on
gaitsweep's vectorised environment, in NumPy alone: a learner of the user's own, trained on the straight task.

Each iteration perturbs the policy's matrix M along N random directions d_k, plays M + nu d_k and M - nu d_k
for one episode each (2N environments of one VecEnv, stepped together on gaitsweep's threads), and moves M
along the b directions whose better side returned the most: M += alpha / (b sigma_R) sum (r+ - r-) d_k.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/ars_straight.py --iterations 60 --out ars.csv
"""

import argparse
import csv
import time

import numpy as np

import gaitsweep


class RunningStats:
    """Mean and spread of every observation seen (Welford), for the V2 normalisation."""

    def __init__(self, d):
        self.n, self.mean, self.m2 = 0, np.zeros(d), np.zeros(d)

    def add(self, rows):
        for x in rows:
            self.n += 1
            delta = x - self.mean
            self.mean += delta / self.n
            self.m2 += delta * (x - self.mean)

    def std(self):
        return np.sqrt(self.m2 / max(self.n - 1, 1)) + 1e-8 if self.n > 1 else np.ones_like(self.mean)


def play(vec, matrices, mean, std, stats=None):
    """One episode per environment, environment i acting with matrices[i]: their returns and, per
    environment, the metrics of the episode (the first one each played; later ones are ignored)."""
    n = vec.num_envs
    obs, _ = vec.reset()
    returns, done, metrics = np.zeros(n), np.zeros(n, dtype=bool), [None] * n
    while not done.all():
        if stats is not None:
            stats.add(obs[~done])
        z = (obs - mean) / std
        actions = np.clip(np.einsum("kad,kd->ka", matrices, z), -1, 1)
        obs, rewards, terminated, truncated, infos = vec.step(actions)
        returns += np.where(done, 0.0, rewards)
        for e in infos["episodes"]:
            if not done[e["env"]]:
                done[e["env"]] = True
                metrics[e["env"]] = e["metrics"]
    return returns, metrics


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iterations", type=int, default=60)
    parser.add_argument("--directions", type=int, default=8, help="N")
    parser.add_argument("--top", type=int, default=4, help="b: directions used per update")
    parser.add_argument("--step", type=float, default=0.02, help="alpha")
    parser.add_argument("--noise", type=float, default=0.03, help="nu")
    parser.add_argument("--episode-length", type=float, default=10.0, help="[s]")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--out", help="the learning curve as CSV")
    args = parser.parse_args()

    n = args.directions
    vec = gaitsweep.VecEnv(2 * n, "straight", seed=args.seed, threads=args.threads,
                           episode_length=args.episode_length)
    d, a = vec.single_observation_space.shape[0], vec.single_action_space.shape[0]
    rng = np.random.default_rng(args.seed)
    M = np.zeros((a, d))
    stats = RunningStats(d)
    rows, env_steps, start = [], 0, time.time()
    for it in range(1, args.iterations + 1):
        mean, std = stats.mean.copy(), stats.std()
        deltas = rng.standard_normal((n, a, d))
        matrices = np.concatenate([M + args.noise * deltas, M - args.noise * deltas])
        returns, metrics = play(vec, matrices, mean, std, stats)
        env_steps += sum(m["steps"] for m in metrics) // 10  # policy steps (10 simulation steps each)
        plus, minus = returns[:n], returns[n:]
        best = np.argsort(-np.maximum(plus, minus))[: args.top]
        sigma = np.concatenate([plus[best], minus[best]]).std() + 1e-8
        M += args.step / (args.top * sigma) * np.einsum("k,kad->ad", plus[best] - minus[best], deltas[best])
        speed = np.mean([m["v_base"] for m in metrics])
        rows.append({"iteration": it, "env_steps": env_steps, "mean_return": float(returns.mean()),
                     "max_return": float(returns.max()), "mean_v_base": float(speed),
                     "seconds": round(time.time() - start, 1)})
        print(f"iteration {it}: {env_steps} env steps, return {returns.mean():.1f} (best {returns.max():.1f}), "
              f"v_base {speed:.3f} m/s", flush=True)
    # The final policy, unperturbed, over every environment's next episode.
    returns, metrics = play(vec, np.repeat(M[None], 2 * n, axis=0), stats.mean, stats.std())
    speeds = [m["v_base"] for m in metrics]
    falls = sum(1 for m in metrics if m["steps"] < args.episode_length * 1000 - 1)
    print(f"final policy: return {returns.mean():.1f} +- {returns.std():.1f}, v_base {np.mean(speeds):.3f} +- "
          f"{np.std(speeds):.3f} m/s over {len(speeds)} episodes, {falls} fell")
    if args.out:
        with open(args.out, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)


if __name__ == "__main__":
    main()
