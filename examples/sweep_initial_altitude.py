#!/usr/bin/env python3
"""A sweep of the initial altitude of NASA case 1 (the dropped sphere) written to CSV: for each
start altitude, the fall over the case's 30 s, the final speed and Mach number.

    PYTHONPATH=build/python /usr/bin/python3 examples/sweep_initial_altitude.py \
        --from-ft 20000 --to-ft 50000 --count 7 -o sweep.csv

Every point is the case file with one value changed (initial.altitude_ft), checked by the case
reader; the points run in parallel threads.
"""
import argparse
import csv
import os
from concurrent.futures import ThreadPoolExecutor

import gnomon


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", default="atmos_01", help="case id or path")
    parser.add_argument("--from-ft", type=float, default=20000.0)
    parser.add_argument("--to-ft", type=float, default=50000.0)
    parser.add_argument("--count", type=int, default=7)
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    parser.add_argument("-o", "--output", default="sweep_initial_altitude.csv")
    args = parser.parse_args()
    if args.count < 1:
        parser.error("--count must be at least 1")

    base = gnomon.load_case(args.case)
    step = (args.to_ft - args.from_ft) / (args.count - 1) if args.count > 1 else 0.0
    altitudes = [args.from_ft + k * step for k in range(args.count)]
    cases = [base.replace(initial={"altitude_ft": h}) for h in altitudes]
    with ThreadPoolExecutor(max_workers=args.threads) as pool:
        results = list(pool.map(gnomon.run, cases))

    with open(args.output, "w", newline="") as f:
        out = csv.writer(f)
        out.writerow(["initial_altitude_ft", "end_time_s", "final_altitude_ft", "fall_ft",
                      "final_true_airspeed_nmi_h", "final_mach", "steps"])
        for h, res in zip(altitudes, results):
            alt = res["altitudeMsl_ft"]
            out.writerow([repr(h), repr(res.time[-1]), repr(alt[-1]), repr(alt[0] - alt[-1]),
                          repr(res["trueAirspeed_nmi_h"][-1]), repr(res["mach"][-1]),
                          res.stats["steps"]])
    print(f"wrote {args.output} ({len(results)} runs of {base.id})")


if __name__ == "__main__":
    main()
