#!/usr/bin/env python3
"""A Monte Carlo batch of NASA case 13.1 (the F-16 holding altitude through a step command)
under the dispersions of cases/dispersions/atmos_13p1.ini, and a histogram of its final
altitude to a PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/monte_carlo_histogram.py \
        --runs 200 -o mc_altitude.png

Each run re-trims at its own dispersed initial altitude; run 0 is the nominal run. The batch is
the same as `gnomon mc atmos_13p1 --runs N --dispersions cases/dispersions/atmos_13p1.ini`.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import gnomon  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=200)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--rtol", type=float, default=1e-6)
    parser.add_argument("-o", "--output", default="mc_altitude.png")
    args = parser.parse_args()

    case = gnomon.load_case("atmos_13p1").replace(rtol=args.rtol, atol=args.rtol)
    spec = os.path.join(ROOT, "cases", "dispersions", "atmos_13p1.ini")
    s = gnomon.mc(case, runs=args.runs, seed=args.seed, threads=args.threads, dispersions=spec)
    ok = s[s["status"] == "ok"]
    final = ok["altitudeMsl_ft"]
    p1, p50, p99 = np.percentile(final, [1, 50, 99])
    print(f"{len(ok)} of {len(s)} runs ok; final altitude percentiles 1/50/99: "
          f"{p1:.1f} / {p50:.1f} / {p99:.1f} ft")

    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.hist(final, bins=30, color="0.6", edgecolor="black")
    for p, style in ((p1, ":"), (p50, "-"), (p99, ":")):
        ax.axvline(p, color="black", linestyle=style)
    ax.set_xlabel("final altitudeMsl_ft")
    ax.set_ylabel("runs")
    ax.set_title(f"atmos_13p1, {len(s)} runs (seed {args.seed}): percentiles 1, 50, 99")
    fig.tight_layout()
    fig.savefig(args.output, dpi=100)


if __name__ == "__main__":
    main()
