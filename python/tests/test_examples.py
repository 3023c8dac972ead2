"""Each example runs as documented (small arguments) and produces what it says."""

import os
import subprocess
import sys

import pytest

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "examples")


def run_example(name, *args, cwd=None):
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *args], capture_output=True, text=True,
                       cwd=cwd, env=dict(os.environ, MPLBACKEND="Agg"))
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_plot_trot_cpg(tmp_path):
    out = run_example("plot_trot_cpg.py", "--duration", "1", "--out", str(tmp_path / "cpg.png"))
    png = (tmp_path / "cpg.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10000
    assert "wrote" in out


def test_random_policy():
    out = run_example("random_policy.py", "--episodes", "1")
    assert out.startswith("episode 0: ")
    steps = int(out.split(": ")[1].split(" steps")[0])
    assert 1 <= steps <= 1000


def test_optuna_study():
    pytest.importorskip("optuna")
    out = run_example("optuna_study.py", "--trials", "4", "--replicates", "2", "--duration", "1",
                      "--validate", "2")
    lines = out.strip().splitlines()
    assert lines[0].startswith("best of 4 trials: ")
    assert "fresh replicates" in lines[1] and "trot preset" in lines[2]


def test_ars_straight(tmp_path):
    out = run_example("ars_straight.py", "--iterations", "3", "--directions", "2", "--top", "1",
                      "--episode-length", "0.5", "--out", str(tmp_path / "ars.csv"))
    lines = out.strip().splitlines()
    assert [l.split(":")[0] for l in lines[:3]] == ["iteration 1", "iteration 2", "iteration 3"]
    assert lines[-1].startswith("final policy: ") and "over 4 episodes" in lines[-1]
    rows = (tmp_path / "ars.csv").read_text().splitlines()
    assert rows[0] == "iteration,env_steps,mean_return,max_return,mean_v_base,seconds" and len(rows) == 4
    steps = [int(r.split(",")[1]) for r in rows[1:]]
    assert steps == sorted(steps) and 0 < steps[0] <= 4 * 50  # 4 episodes of at most 50 policy steps
