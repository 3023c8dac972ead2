"""gaitsweep.search writes the CLI's folder: the same files, byte for byte; it resumes; threads do not matter."""

import json

import gaitsweep

SPEC = {
    "gaits": ["trot", "pace"],
    "base": {"duration": 1.0},
    "replicates": 2,
    "dimensions": [{"name": "g_c", "values": [0.04, 0.06]}, {"name": "h", "values": [0.25, 0.27]}],
    "validate": {"top": 1, "replicates": 2, "max_replicates": 2},
}


def test_search_writes_what_the_cli_writes(cli, tmp_path):
    spec_file = tmp_path / "spec.json"
    spec_file.write_text(json.dumps(SPEC))
    cli("search", "--spec", spec_file, "--out", tmp_path / "cli", "--quiet", "--threads", "2")
    summary = gaitsweep.search(SPEC, out=tmp_path / "py", threads=1)
    for name in ("results.jsonl", "results.csv", "candidates.csv", "summary.json"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert summary["runs"] == 16 + 2 * 2 * 2  # the search, then the best and the incumbent of each gait
    best = summary["by_gait"][0]["best_candidate"]
    assert best["runs"] == 2 and "std_error" in best
    validation = summary["by_gait"][0]["validation"]
    assert validation["fresh_replicates"] == 2 and validation["incumbent"]["label"] == "trot/hand (incumbent)"
    assert summary["ignored_lines"] == [] and summary["torn_lines"] == 0


def test_search_resumes_without_running_again(tmp_path):
    first = gaitsweep.search(SPEC, out=tmp_path / "s")
    log = (tmp_path / "s" / "results.jsonl").read_bytes()
    again = gaitsweep.search(SPEC, out=tmp_path / "s")
    assert (tmp_path / "s" / "results.jsonl").read_bytes() == log
    assert again["by_gait"] == first["by_gait"]


def test_search_from_a_preset_and_a_path(tmp_path):
    spec_file = tmp_path / "spec.json"
    spec_file.write_text(json.dumps(SPEC))
    by_path = gaitsweep.search(spec_file, out=tmp_path / "a")
    assert by_path["runs"] == 24
    assert "smoke" in gaitsweep.search_presets()


def test_search_refuses_another_specification_in_its_folder(tmp_path):
    gaitsweep.search(SPEC, out=tmp_path / "s")
    other = dict(SPEC, replicates=3)
    try:
        gaitsweep.search(other, out=tmp_path / "s")
    except ValueError as e:
        assert "search.json" in str(e) or "specification" in str(e)
    else:
        raise AssertionError("a different specification was accepted into the folder")


FRONT_SPEC = {
    "gaits": ["trot/hand"],
    "base": {"duration": 1.0, "stop_on_fall": True},
    "dimensions": [{"name": "omega_swing", "min": 12.566, "max": 188.5, "log": True},
                   {"name": "d_step", "min": 0.02, "max": 0.04}],
    "sampler": "nsga2", "nsga2": {"generations": 1, "popsize": 4}, "replicates": 2, "starts": "per_point",
    "objectives": [{"metric": "v_forward", "goal": "max", "reference": 0}, {"metric": "cot", "goal": "min", "reference": 3}],
    "constraints": [{"metric": "fall_rate", "max": 0.05}],
    "front": {"holdout": 3, "max_points": 3},
}


def test_a_multi_objective_search_returns_its_front_as_the_cli_writes_it(cli, tmp_path):
    spec_file = tmp_path / "front.json"
    spec_file.write_text(json.dumps(FRONT_SPEC))
    cli("search", "--spec", spec_file, "--out", tmp_path / "cli", "--quiet")
    front = gaitsweep.search(FRONT_SPEC, out=tmp_path / "py", threads=1)
    for name in ("results.jsonl", "results.csv", "front.csv", "front.json", "front.md"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert [o["metric"] for o in front["objectives"]] == ["v_forward", "cot"]
    points = front["gaits"][0]["points"]
    assert 1 <= len(points) <= 3
    for p in points:
        assert p["status"] in ("front", "tied", "dominated", "infeasible")
        assert p["fresh"]["runs"] == 3
    assert front["gaits"][0]["hypervolume"] >= 0
