"""An Optuna study over the seed's ranges (Table I's search space), each trial scored by gaitsweep over
replicates, and its best re-scored on fresh CPG starts no trial used.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/optuna_study.py --gait trot --trials 40

Every trial is `gaitsweep.evaluate` of one point over --replicates independent CPG starts (the mean of
eq. 16's objective, a fall scoring 0), so Optuna ranks points by a replicated score rather than one run.
"""

import argparse

import optuna

import gaitsweep

# The seed's grid-search ranges (report §IV-B), as continuous intervals.
RANGES = {
    "g_c": (0.03, 0.07),     # foot clearance [m]
    "g_p": (0.0, 0.02),      # foot penetration [m]
    "h": (0.24, 0.30),       # robot height [m]
    "d_step": (0.01, 0.06),  # step length [m]
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gait", default="trot")
    parser.add_argument("--trials", type=int, default=40)
    parser.add_argument("--replicates", type=int, default=4)
    parser.add_argument("--duration", type=float, default=5.0)
    parser.add_argument("--validate", type=int, default=16, help="fresh replicates for the best")
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    def objective(trial):
        point = {name: trial.suggest_float(name, lo, hi) for name, (lo, hi) in RANGES.items()}
        scored = gaitsweep.evaluate([point], replicates=args.replicates, threads=args.threads, gait=args.gait,
                                    duration=args.duration, seed=args.seed)[0]
        trial.set_user_attr("std_error", scored["std_error"])
        trial.set_user_attr("fall_rate", scored["fall_rate"])
        return scored["score"]

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.create_study(direction="maximize", sampler=optuna.samplers.TPESampler(seed=args.seed))
    study.optimize(objective, n_trials=args.trials)
    best = study.best_trial
    print(f"best of {args.trials} trials: {best.value:.2f} +- {best.user_attrs['std_error']:.2f} "
          f"({args.replicates} replicates) at " + ", ".join(f"{k}={v:.4f}" for k, v in best.params.items()))

    # The winner's score is biased upwards (it is the maximum of noisy estimates): re-score it and the
    # hand-tuned preset on replicates no trial used.
    fresh = dict(replicates=args.validate, threads=args.threads, gait=args.gait, duration=args.duration,
                 seed=args.seed, replicate=1000)
    pick, preset = gaitsweep.evaluate([best.params, {}], **fresh)
    for name, s in (("best trial", pick), (f"{args.gait} preset", preset)):
        print(f"{name:>14}: {s['score']:.2f} +- {s['std_error']:.2f} on {args.validate} fresh replicates, "
              f"{100 * s['fall_rate']:.0f} % fell")


if __name__ == "__main__":
    main()
