#!/usr/bin/env python3
"""Per-call overhead of gnomon.run from Python over the C++ run itself (issue 18's < 1 ms).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--case atmos_01] [-n 50]

For each call, the time Python spends in gnomon.run (time.perf_counter around the call) less
the wall time simulator::run measured inside C++ (Result.wall_time_s): what the binding adds
(argument conversion, the GIL hand-off, the Result object, the first NumPy view). Also prints
timeit's best per-call time beside the CLI's own wall time (`gnomon run CASE --stats`) when
GNOMON_CLI or build/gnomon is there.
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time
import timeit

import gnomon


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", default="atmos_01")
    parser.add_argument("-n", type=int, default=50, help="calls to time")
    args = parser.parse_args()

    case = gnomon.load_case(args.case)
    gnomon.run(case)  # warm up (first-touch of the model data)
    overheads, calls, cxx = [], [], []
    for _ in range(args.n):
        t0 = time.perf_counter()
        res = gnomon.run(case)
        _ = res["altitudeMsl_ft"]
        t1 = time.perf_counter()
        calls.append(t1 - t0)
        cxx.append(res.wall_time_s)
        overheads.append((t1 - t0) - res.wall_time_s)
    best = min(timeit.repeat(lambda: gnomon.run(case), number=1, repeat=args.n))
    print(f"{case.id}: {len(res)} rows x {len(res.columns)} columns, {args.n} calls")
    print(f"  gnomon.run from Python: median {statistics.median(calls) * 1e3:.3f} ms, "
          f"timeit best {best * 1e3:.3f} ms")
    print(f"  C++ run (Result.wall_time_s): median {statistics.median(cxx) * 1e3:.3f} ms")
    # On a shared machine a call is now and then preempted: the median and the 90th percentile
    # say what a call costs, the maximum only says how busy the machine was.
    p90 = statistics.quantiles(overheads, n=10)[-1]
    print(f"  overhead per call: median {statistics.median(overheads) * 1e3:.3f} ms, "
          f"90th percentile {p90 * 1e3:.3f} ms, max {max(overheads) * 1e3:.3f} ms")
    cli = os.environ.get("GNOMON_CLI", "build/gnomon")
    if os.access(cli, os.X_OK):
        walls = []
        with tempfile.TemporaryDirectory() as tmp:
            for _ in range(5):
                p = subprocess.run([cli, "run", case.id, "-q", "--stats", "-o",
                                    os.path.join(tmp, "run.csv")],
                                   capture_output=True, text=True, check=True)
                walls.append(json.loads(p.stdout)["wall_time_s"])
        print(f"  CLI `gnomon run {case.id} --stats` wall_time_s: median "
              f"{statistics.median(walls) * 1e3:.3f} ms (the run only, no process start)")


if __name__ == "__main__":
    main()
