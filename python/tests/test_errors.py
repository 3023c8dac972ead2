"""Bad input raises ValueError with the message the CLI prints (exit 2)."""

import re

import pytest

import gaitsweep


@pytest.mark.parametrize("cli_args,kwargs", [
    (["--gait", "hop"], dict(gait="hop")),
    (["--duration", "-1"], dict(duration=-1)),
    (["--terrain", "ice"], dict(terrain="ice")),
    (["--set", "g_c=9"], dict(params={"g_c": 9})),
    (["--controller", "fuzzy"], dict(controller="fuzzy")),
])
def test_value_error_carries_the_cli_message(cli, cli_args, kwargs):
    p = cli("run", *cli_args, check=False)
    assert p.returncode == 2
    with pytest.raises(ValueError) as e:
        gaitsweep.run(**kwargs)
    message = str(e.value)
    # the CLI prints "gaitsweep: error: [--flag: ]MESSAGE"; the module's message holds the same MESSAGE, where
    # it names the keyword instead of the flag (and a scenario given as keywords may add the keys it accepts)
    cli_message = p.stderr.strip().splitlines()[-1]
    for prefix in ("gaitsweep: ", "error: "):
        cli_message = cli_message.removeprefix(prefix)
    cli_message = re.sub(r"^--[\w-]+: ", "", cli_message)
    assert len(cli_message) > 20 and cli_message in message, (message, p.stderr)


def test_errors_name_what_is_wrong():
    with pytest.raises(ValueError, match="nope"):
        gaitsweep.run(nope=1)
    with pytest.raises(ValueError, match=r"points\[1\]"):
        gaitsweep.evaluate([{}, {"g_c": "x"}])
    with pytest.raises(ValueError, match="replicates = 0 is out of range"):
        gaitsweep.evaluate([{}], replicates=0)
    with pytest.raises(ValueError, match="threads = -1"):
        gaitsweep.evaluate([{}], threads=-1)
    with pytest.raises(ValueError, match="no JSON form"):
        gaitsweep.run(params={"g_c": object()})
    with pytest.raises(ValueError, match="neither a file nor a shipped preset"):
        gaitsweep.search("no-such-spec", out="/tmp/gaitsweep-never-written")


def test_a_value_nested_past_the_limit_is_a_value_error_not_a_crash():
    # a 100 000-deep list once overflowed the stack of the conversion (a segfault of the interpreter)
    deep = []
    inner = deep
    for _ in range(100_000):
        inner.append([])
        inner = inner[0]
    for call in (lambda: gaitsweep.run("trot", duration=0.1, params={"h": deep}),
                 lambda: gaitsweep.evaluate([{"h": deep}], gait="trot", duration=0.1)):
        with pytest.raises(ValueError, match="nested deeper than 64 levels"):
            call()


def test_numpy_scalars_are_numbers_and_nan_is_refused():
    np = pytest.importorskip("numpy")
    plain = gaitsweep.run("trot", duration=0.2, params={"h": 0.26}, seed=3)
    scalars = gaitsweep.run("trot", duration=0.2, params={"h": np.float64(0.26)}, seed=np.int64(3))
    assert scalars["objective"] == plain["objective"]
    with pytest.raises(ValueError, match="params.h: nan is not a finite number"):
        gaitsweep.run("trot", duration=0.2, params={"h": float("nan")})
