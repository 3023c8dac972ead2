"""How fast the module is, as ratios measured in one run (the machine is shared and noisy):

    PYTHONPATH=build/python /usr/bin/python3 -m gaitsweep.bench --cli build/gaitsweep

1. gaitsweep.evaluate of 64 points on 1 thread against 2 threads (the speed-up of the scheduler under
   Python, the GIL released);
2. a Python loop of gaitsweep.run against the same runs as `gaitsweep run` processes, per run, alternating
   A B A B so that drifts of the machine fall on both.
"""

import argparse
import os
import statistics
import subprocess
import time

import gaitsweep


def timed(f):
    t0 = time.perf_counter()
    f()
    return time.perf_counter() - t0


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", default=os.environ.get("GAITSWEEP_CLI", "gaitsweep"))
    parser.add_argument("--points", type=int, default=64)
    parser.add_argument("--duration", type=float, default=2.0)
    parser.add_argument("--pairs", type=int, default=5)
    args = parser.parse_args(argv)

    points = [{"g_c": 0.04 + 0.0005 * (k % 40), "h": 0.25 + 0.001 * (k % 20)} for k in range(args.points)]
    one, two = [], []
    for _ in range(2):
        one.append(timed(lambda: gaitsweep.evaluate(points, threads=1, duration=args.duration)))
        two.append(timed(lambda: gaitsweep.evaluate(points, threads=2, duration=args.duration)))
    print(f"evaluate {args.points} points x {args.duration} s: 1 thread {min(one):.2f} s, 2 threads "
          f"{min(two):.2f} s, speed-up {min(one) / min(two):.2f}x (best of 2 each)")

    ratios = []
    for k in range(args.pairs):
        seed = str(k)
        py = timed(lambda: gaitsweep.run(gait="trot", duration=args.duration, seed=k))
        cli = timed(lambda: subprocess.run([args.cli, "run", "--gait", "trot", "--duration", str(args.duration),
                                            "--seed", seed], check=True, capture_output=True))
        ratios.append(py / cli)
    print(f"gaitsweep.run per run / `gaitsweep run` per run: median {statistics.median(ratios):.3f} "
          f"over {args.pairs} pairs (min {min(ratios):.3f}, max {max(ratios):.3f}); below 1 is faster")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
