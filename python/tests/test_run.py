"""gaitsweep.run is `gaitsweep run`: the same metrics, field by field, and the same trace."""

import csv
import math

import numpy as np
import pytest

import gaitsweep
from conftest import read_json


def same(a, b):
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


@pytest.mark.parametrize("args,kwargs", [
    (["--gait", "trot", "--duration", "2"], dict(gait="trot", duration=2)),
    (["--gait", "walk", "--duration", "1.5", "--controller", "both", "--set", "g_c=0.05", "--seed", "3",
      "--replicate", "2"],
     dict(gait="walk", duration=1.5, controller="both", params={"g_c": 0.05}, seed=3, replicate=2)),
    (["--gait", "bound", "--duration", "1", "--terrain", "boxes", "--payload", "2", "--friction", "0.7"],
     dict(gait="bound", duration=1, terrain="boxes", payload=2, friction=0.7)),
])
def test_run_equals_the_cli_run_json_field_by_field(cli, tmp_path, args, kwargs):
    out = tmp_path / "run.json"
    cli("run", *args, "--json", out)
    expected = read_json(out)["result"]
    got = gaitsweep.run(**kwargs)
    assert set(got) == set(expected)
    for key in expected:
        assert same(got[key], expected[key]), key
    assert got["steps"] > 0 and got["status"] in ("finished", "fallen")


def test_trace_arrays_equal_the_cli_trace(cli, tmp_path):
    out = tmp_path / "trace.csv"
    cli("run", "--gait", "trot", "--duration", "0.5", "--trace", out, "--trace-every", "5")
    with open(out) as f:
        rows = list(csv.reader(f))
    header, body = rows[0], np.array(rows[1:], dtype=float)
    r = gaitsweep.run(gait="trot", duration=0.5, trace=True, trace_every=5)
    assert list(r["trace"]) == header
    for i, name in enumerate(header):
        np.testing.assert_array_equal(r["trace"][name], body[:, i], err_msg=name)
    # the trace measures the run: 0.5 s at dt 1 ms, every 5th step; the base moved as the metrics say
    assert len(r["trace"]["t"]) == r["steps"] // 5
    assert np.all(np.diff(r["trace"]["t"]) > 0)


def test_a_trot_walks_forward():
    r = gaitsweep.run(gait="trot", duration=2)
    assert r["status"] == "finished"
    assert 0.1 < r["v_base"] < 2.0  # m/s: the hand-tuned trot moves forward
    assert r["cot"] is not None and r["cot"] > 0


def test_a_schedule_and_a_push_are_scenario_keys_like_any_other(cli, tmp_path):
    schedule = {"blend": 0.5, "segments": [{"t": 0, "preset": "trot"}, {"t": 1.5, "preset": "pace"}]}
    r = gaitsweep.run(schedule=schedule, duration=3)
    assert [s["label"] for s in r["segments"]] == ["trot", "pace"]
    assert [s["nearest_gait"] for s in r["segments"]] == ["trot", "pace"]
    # the same as the CLI's --schedule FILE
    path = tmp_path / "schedule.json"
    path.write_text(__import__("json").dumps(schedule))
    out = tmp_path / "run.json"
    cli("run", "--schedule", path, "--duration", "3", "--json", out)
    assert read_json(out)["result"]["segments"] == r["segments"]
    pushed = gaitsweep.run(gait="trot", duration=3, push={"impulse": 40, "time": 1})
    assert pushed["status"] == "fallen" and pushed["fall_time"] > 1.0
    with pytest.raises(ValueError, match="schedule.segments\\[1\\].t"):
        gaitsweep.run(schedule={"segments": [{"t": 0, "preset": "trot"}, {"t": 0, "preset": "pace"}]})
