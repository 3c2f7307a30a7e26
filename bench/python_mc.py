#!/usr/bin/env python3
"""A 1000-run Monte Carlo batch of case 13.1 from Python against the same batch from the CLI,
side by side in one run (the issue asks the Python one to be within 5 % of the CLI's time).

    PYTHONPATH=build/python GNOMON_CLI=build/gnomon /usr/bin/python3 bench/python_mc.py -n 1000

Both use rtol = atol = 1e-6, 2 threads and cases/dispersions/atmos_13p1.ini; the CLI also writes
its HDF5 and CSV files and journal, which the Python call does not. Each is timed `--repeat`
times alternately and the medians are printed.
"""
import argparse
import os
import statistics
import subprocess
import tempfile
import time

import gnomon

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", "--runs", type=int, default=1000)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    cli = os.environ.get("GNOMON_CLI", os.path.join(ROOT, "build", "gnomon"))
    spec = os.path.join(ROOT, "cases", "dispersions", "atmos_13p1.ini")
    case = gnomon.load_case("atmos_13p1").replace(rtol=1e-6, atol=1e-6)
    py_times, cli_times = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(args.repeat):
            t0 = time.perf_counter()
            gnomon.mc(case, runs=args.runs, seed=1, threads=args.threads, dispersions=spec)
            py_times.append(time.perf_counter() - t0)
            out = os.path.join(tmp, f"b{k}.h5")
            t0 = time.perf_counter()
            subprocess.run([cli, "mc", "atmos_13p1", "--runs", str(args.runs), "--threads",
                            str(args.threads), "--rtol", "1e-6", "--atol", "1e-6",
                            "--dispersions", spec, "--out", out], check=True,
                           capture_output=True)
            cli_times.append(time.perf_counter() - t0)
    p, c = statistics.median(py_times), statistics.median(cli_times)
    print(f"{args.runs} runs, {args.threads} threads: gnomon.mc {p:.2f} s, gnomon mc {c:.2f} s "
          f"(Python / CLI = {p / c:.3f})")


if __name__ == "__main__":
    main()
