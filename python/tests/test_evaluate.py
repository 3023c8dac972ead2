"""gaitsweep.evaluate: many points on the scheduler, independent of threads, the GIL released, Ctrl-C."""

import os
import signal
import threading
import time

import pytest

import gaitsweep

POINTS = [{"g_c": 0.04}, {"g_c": 0.05, "h": 0.26}, {"d_step": 0.03}, {"controller": "both"}]


def test_scores_do_not_depend_on_threads():
    one = gaitsweep.evaluate(POINTS, replicates=2, threads=1, duration=1, results=True)
    two = gaitsweep.evaluate(POINTS, replicates=2, threads=2, duration=1, results=True)
    assert one == two
    assert [p["point"] for p in one] == POINTS
    assert all(p["runs"] == 2 and len(p["objectives"]) == 2 for p in one)


def test_a_point_is_the_runs_of_its_replicates():
    scored = gaitsweep.evaluate([{"g_c": 0.05}], replicates=3, duration=1, gait="pace", seed=4,
                                replicate=10)[0]
    runs = [gaitsweep.run(gait="pace", duration=1, seed=4, replicate=10 + k, params={"g_c": 0.05})
            for k in range(3)]
    assert scored["objectives"] == [r["objective"] for r in runs]
    mean = sum(r["objective"] for r in runs) / 3
    assert scored["mean"] == pytest.approx(mean, rel=1e-12)
    assert scored["score"] == scored["mean"]
    # independent CPG starts: the replicates differ
    assert len(set(scored["objectives"])) > 1


def test_score_kinds():
    p = gaitsweep.evaluate([{}], replicates=4, duration=1, score="min")[0]
    assert p["score"] == min(p["objectives"]) == p["min"]
    with pytest.raises(ValueError, match="score = 'best' is unknown; accepted: mean, median, cvar, min"):
        gaitsweep.evaluate([{}], score="best")


def test_the_gil_is_released_while_runs_go():
    # A ticker thread ticks every 5 ms: with the GIL released it ticks all through the call, with the GIL
    # held it could not tick at all until the call returned. Judged by the ticks inside the call's own
    # span, so a faster machine (a shorter call) asks for fewer ticks, not for luck.
    ticks = []
    done = threading.Event()

    def ticker():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.005)

    t = threading.Thread(target=ticker)
    t.start()
    try:
        time.sleep(0.02)
        began = time.monotonic()
        gaitsweep.evaluate([{}] * 4, replicates=1, threads=2, duration=2)
        ended = time.monotonic()
    finally:
        done.set()
        t.join()
    inside = [x for x in ticks if began < x < ended]
    # at most one 5 ms period in six is lost to scheduling; a held GIL leaves none (or one at the edge)
    assert len(inside) >= max(3, int(0.25 * (ended - began) / 0.005)), (len(inside), ended - began)


def test_ctrl_c_interrupts_a_long_evaluation():
    # 64 runs of 10 s on one thread take minutes; SIGINT after 1 s must end the call with KeyboardInterrupt
    # once the runs in flight finish (ctest's timeout fails the test if it does not).
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        gaitsweep.evaluate([{}] * 64, replicates=1, threads=1, duration=10)
    timer.cancel()
    # and the interpreter is usable afterwards
    assert gaitsweep.run(duration=0.1)["steps"] == 100
    assert time.monotonic() - started < 600
