"""Optuna's samplers on the search benchmark (`gaitsweep bench --suite search`): the same space, truth and
budget as gaitsweep's own strategies, each trial one run scored through gaitsweep.evaluate.

    python3 -m gaitsweep.optuna_bench --input bench/optuna-input.json --output bench/optuna.json

The input holds the benchmark's space (a search specification), its truth (every point's mean over 16
replicates), the seeds, the threads and the trials per study. The output has, per sampler, the same
figures as the C++ table: cost (simulated seconds, % of the 16-replicate grid's), median regret of the
pick against the true best, median true score of the pick, and the top-5 points shared by two seeds.
"""

import argparse
import json
import statistics
import sys

import gaitsweep


def _key(point):
    return json.dumps(point, sort_keys=True)


def _sampler(name, seed):
    import optuna
    if name == "optuna TPE":
        return optuna.samplers.TPESampler(seed=seed)
    if name == "optuna CMA-ES":
        return optuna.samplers.CmaEsSampler(seed=seed)
    raise ValueError(f"unknown sampler {name!r}")


def study_once(name, seed, space, truth, trials, threads):
    """One Optuna study of `trials` trials (one run each, the trial's own CPG start) under `seed`."""
    import optuna
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    dims = [(d["name"], d["values"]) for d in space["dimensions"]]
    base = dict(space["base"])
    base["seed"] = seed
    gait = space["gaits"][0]
    seconds = 0.0
    convergence = []
    picks = {}

    def objective(trial):
        nonlocal seconds
        # Numbers as floats, as the engine's records (and so the truth's keys) write them: alpha 50 is 50.0.
        point = {n: float(values[trial.suggest_int(n, 0, len(values) - 1)]) for n, values in dims}
        scored = gaitsweep.evaluate([point], replicates=1, threads=threads, gait=gait,
                                    replicate=trial.number, results=True, **base)[0]
        seconds += scored["results"][0]["steps"] * base.get("dt", 0.001)
        picks[trial.number] = point
        return scored["score"]

    study = optuna.create_study(direction="maximize", sampler=_sampler(name, seed))
    for _ in range(trials):
        study.optimize(objective, n_trials=1)
        convergence.append((seconds, truth[_key(picks[study.best_trial.number])]))
    ranked = sorted(study.trials, key=lambda t: (-t.value, t.number))
    top5 = []
    for t in ranked:
        k = _key(picks[t.number])
        if k not in top5:
            top5.append(k)
        if len(top5) == 5:
            break
    return {"strategy": name, "seed": seed, "simulated_seconds": seconds, "runs": trials,
            "true_score": convergence[-1][1], "top5": top5, "convergence": convergence}


def run_bench(space, truth_json, seeds, trials, threads, samplers=("optuna TPE", "optuna CMA-ES")):
    truth = {_key(p["point"]): p["mean"] for p in truth_json["points"]}
    best = truth_json["best"]
    grid_seconds = len(truth) * 16 * space["base"]["duration"]
    summaries, runs = [], []
    for name in samplers:
        mine = [study_once(name, seed, space, truth, trials, threads) for seed in range(seeds)]
        for r in mine:
            r["regret"] = (best - r["true_score"]) / best
        runs.extend(mine)
        overlap = len(set(mine[0]["top5"]) & set(mine[1]["top5"])) if len(mine) >= 2 else 0
        summaries.append({
            "strategy": name,
            "cost_pct_of_replicated_grid": statistics.median(
                100 * r["simulated_seconds"] / grid_seconds for r in mine),
            "median_regret": statistics.median(r["regret"] for r in mine),
            "median_true_score": statistics.median(r["true_score"] for r in mine),
            "top5_overlap_of_two_seeds": overlap,
        })
    return {"strategies": summaries, "runs": runs, "trials": trials}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--input", required=True)
    parser.add_argument("--output", required=True)
    args = parser.parse_args(argv)
    with open(args.input) as f:
        spec = json.load(f)
    out = run_bench(spec["space"], spec["truth"], spec["seeds"], spec["trials"], spec["threads"])
    with open(args.output, "w") as f:
        json.dump(out, f, indent=2)
        f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
