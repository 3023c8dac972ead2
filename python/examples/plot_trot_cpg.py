"""A trot's CPG, as the seed's Figure 7 shows it: the four oscillators' amplitudes r and phases theta
over time, from the trace of one run.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/plot_trot_cpg.py --out trot_cpg.png
"""

import argparse

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import gaitsweep  # noqa: E402

LEGS = ["FR", "FL", "RR", "RL"]  # the seed's order: L0 .. L3


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gait", default="trot")
    parser.add_argument("--duration", type=float, default=2.0)
    parser.add_argument("--out", default="trot_cpg.png")
    args = parser.parse_args()

    r = gaitsweep.run(gait=args.gait, duration=args.duration, trace=True)
    t = r["trace"]["t"]
    fig, (amp, phase) = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
    for leg in LEGS:
        amp.plot(t, r["trace"][f"r_{leg}"], label=leg)
        phase.plot(t, np.mod(r["trace"][f"theta_{leg}"], 2 * np.pi), label=leg)
    amp.set_ylabel("r [-]")
    phase.set_ylabel("theta mod 2 pi [rad]")
    phase.set_xlabel("t [s]")
    amp.legend(ncol=4, loc="lower right")
    amp.set_title(f"{args.gait}: v_base {r['v_base']:.2f} m/s, CoT {r['cot']:.2f}")
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
