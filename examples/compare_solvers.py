#!/usr/bin/env python3
"""NASA case 13.1 (F-16 altitude change, LQR autopilot) with three solvers: altitude against time
and each solver's difference from CVODE BDF, to a PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/compare_solvers.py -o compare_solvers.png

The three runs go in three threads at once (gnomon releases the GIL while the solver runs).
"""
import argparse
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import gnomon  # noqa: E402

SOLVERS = ["cvode-bdf", "ida", "radau5"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="compare_solvers.png", help="PNG to write")
    parser.add_argument("--case", default="atmos_13p1", help="case id or path")
    args = parser.parse_args()

    base = gnomon.load_case(args.case)
    cases = [base.replace(solver=s) for s in SOLVERS]
    with ThreadPoolExecutor(max_workers=len(cases)) as pool:
        results = list(pool.map(gnomon.run, cases))

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True,
                                      gridspec_kw={"height_ratios": [2, 1]})
    ref = results[0]
    for name, res in zip(SOLVERS, results):
        top.plot(res.time, res["altitudeMsl_ft"], label=f"{name} ({res.stats['steps']} steps)",
                 linewidth=1.2, linestyle="-" if name == SOLVERS[0] else "--")
        if res is not ref:
            diff = res["altitudeMsl_ft"] - ref["altitudeMsl_ft"]
            bottom.plot(res.time, diff, label=f"{name} - {SOLVERS[0]}", linewidth=1.0)
            print(f"{name}: max |altitude - {SOLVERS[0]}| = {abs(diff).max():.3e} ft, "
                  f"{res.stats['steps']} steps, {res.wall_time_s:.3f} s")
    print(f"{SOLVERS[0]}: {ref.stats['steps']} steps, {ref.wall_time_s:.3f} s")
    top.set_title(f"{base.title}\nrtol {base.rtol:g}, atol {base.atol:g}")
    top.set_ylabel("altitudeMsl_ft [ft]")
    top.grid(True)
    top.legend()
    bottom.set_xlabel("time [s]")
    bottom.set_ylabel("difference [ft]")
    bottom.grid(True)
    bottom.legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=100)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
