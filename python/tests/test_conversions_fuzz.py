"""The Python conversions under random input: every value a caller can pass where the module takes a JSON-like
value (parameters, scenario keywords, evaluate's points, an environment's fields) either works or raises
ValueError or TypeError naming it. Never another exception, never a crash of the interpreter (the sanitizer
build leaves the module out, so this is its fuzzing: seeded, so a failure replays)."""

import math
import random
import sys

import pytest

import gaitsweep

np = pytest.importorskip("numpy")


def random_value(rng, depth=0):
    """A value of any kind the conversions meet: scalars at their edges, NumPy scalars and arrays,
    containers nested up to 70 levels (past the 64-level limit), and objects with no JSON form."""
    kinds = ["int", "float", "str", "bool", "none", "numpy", "bytes", "object", "list", "dict", "tuple", "set"]
    kind = rng.choice(kinds if depth < 70 else kinds[:8])
    if kind == "int":
        return rng.choice([0, 1, -1, 2**31, 2**63 - 1, 2**63, 2**64, -(2**64), 10**400, rng.randint(-9, 9)])
    if kind == "float":
        return rng.choice([0.0, -0.0, 0.26, 1e-400, 5e-324, 1e308, -1e308, math.inf, -math.inf, math.nan,
                           rng.uniform(-1, 1)])
    if kind == "str":
        return rng.choice(["", "trot", "16pi", "nan", "1e-400", "\x00", "é", "0x10", "x" * 1000, "20pi"])
    if kind == "bool":
        return rng.random() < 0.5
    if kind == "none":
        return None
    if kind == "numpy":
        return rng.choice([np.float32(0.25), np.float64(math.nan), np.int64(-3), np.uint64(2**64 - 1),
                           np.bool_(True), np.array([0.1, 0.2]), np.zeros((2, 2)), np.array("s")])
    if kind == "bytes":
        return b"\x00\xff"
    if kind == "object":
        return rng.choice([object(), 1j, range(3), sys])
    n = rng.randint(0, 3)
    if kind == "list":
        return [random_value(rng, depth + 1) for _ in range(n)]
    if kind == "tuple":
        return tuple(random_value(rng, depth + 1) for _ in range(n))
    if kind == "set":
        return {rng.randint(0, 9) for _ in range(n)}
    keys = ["h", "g_c", "d_step", "omega_swing", "duration", "seed", "params", "x", "", "\x00", 3, None]
    return {rng.choice(keys): random_value(rng, depth + 1) for _ in range(n)}


def deep(rng):
    """A chain of containers nested past the limit (the 100 000-deep list once segfaulted)."""
    v = random_value(rng, 70)
    for _ in range(rng.choice([10, 63, 64, 65, 200])):
        v = [v] if rng.random() < 0.5 else {"h": v}
    return v


PARAM_NAMES = ["h", "g_c", "d_step", "omega_swing", "alpha", "nope"]
SCENARIO_KEYS = ["duration", "seed", "replicate", "terrain", "payload", "friction", "controller", "params",
                 "push", "schedule", "dt", "nope"]


def calls(rng):
    """One call of each entry point with random values where they take JSON-like ones."""
    value = deep(rng) if rng.random() < 0.15 else random_value(rng)
    yield "run params", lambda: gaitsweep.run("trot", duration=0.01, params={rng.choice(PARAM_NAMES): value})
    yield "run params whole", lambda: gaitsweep.run("trot", duration=0.01, params=value)
    key = rng.choice(SCENARIO_KEYS)
    yield f"run {key}", lambda: gaitsweep.run("trot", **{"duration": 0.01, key: value}) if key != "duration" \
        else gaitsweep.run("trot", duration=value)
    yield "evaluate points", lambda: gaitsweep.evaluate([value], gait="trot", duration=0.01, threads=1)
    yield "evaluate point", lambda: gaitsweep.evaluate([{rng.choice(PARAM_NAMES): value}], gait="trot",
                                                       duration=0.01, threads=1)


@pytest.mark.parametrize("seed", range(8))
def test_random_values_work_or_raise_value_or_type_error(seed):
    rng = random.Random(seed)
    outcomes = {"worked": 0, "refused": 0}
    for _ in range(60):
        for name, call in calls(rng):
            try:
                result = call()
            except (ValueError, TypeError) as e:
                assert str(e), name  # a refusal says why
                outcomes["refused"] += 1
                continue
            # What works is a measurement: finite numbers or None where a metric is undefined, never NaN.
            for r in result if isinstance(result, list) else [result]:
                for k, v in r.items():
                    if isinstance(v, float):
                        assert math.isfinite(v), (name, k, v)
            outcomes["worked"] += 1
    assert outcomes["refused"] > 0 and outcomes["worked"] > 0, outcomes


def test_random_environment_fields_work_or_raise_value_or_type_error():
    rng = random.Random(99)
    for _ in range(200):
        key = rng.choice(["w_e", "episode_length", "friction_min", "reward_energy", "nope", "seed"])
        value = random_value(rng)
        try:
            env = gaitsweep.Env("straight", **{key: value})
        except (ValueError, TypeError) as e:
            assert str(e)
            continue
        obs, info = env.reset(seed=1)
        assert obs.shape == env.observation_space.shape and np.all(np.isfinite(obs))
        env.close()
