"""The Optuna rows of `gaitsweep bench --suite search`: computed against the truth they are given."""

import pytest

optuna = pytest.importorskip("optuna")

from gaitsweep import optuna_bench  # noqa: E402

SPACE = {
    "base": {"controller": "both", "duration": 1.0, "stop_on_fall": True},
    "gaits": ["pace"],
    "dimensions": [{"name": "g_c", "values": [0.04, 0.06]}, {"name": "h", "values": [0.25, 0.27]}],
}


def test_regret_and_cost_follow_the_truth():
    # A made-up truth: its best point is known, so the regret of every pick can be checked.
    points = [{"g_c": g, "h": h} for g in (0.04, 0.06) for h in (0.25, 0.27)]
    means = [10.0, 20.0, 30.0, 40.0]
    truth = {"points": [{"point": p, "mean": m} for p, m in zip(points, means)], "best": 40.0}
    out = optuna_bench.run_bench(SPACE, truth, seeds=2, trials=4, threads=1)
    assert [s["strategy"] for s in out["strategies"]] == ["optuna TPE", "optuna CMA-ES"]
    for run in out["runs"]:
        assert run["true_score"] in means
        assert run["regret"] == pytest.approx((40.0 - run["true_score"]) / 40.0)
        assert 0 < run["simulated_seconds"] <= 4 * 1.0 + 1e-9
        assert len(run["top5"]) <= 4
    for s in out["strategies"]:
        assert 0 < s["cost_pct_of_replicated_grid"] <= 100 * 4 / (4 * 16)
        assert 0 <= s["median_regret"] <= 0.75
