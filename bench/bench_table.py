#!/usr/bin/python3
"""One of bench/'s Google Benchmark binaries as a Markdown table of CPU time per call.

    /usr/bin/python3 bench/bench_table.py [--build DIR] [--filter REGEX] NAME

NAME is gravity_bench, dml_bench, eom_bench, sensitivity_bench or adjoint_bench. Runs build/bench/NAME with JSON output and prints
each benchmark's CPU time per call, median of five repetitions, with what it measures. README.md
and the docs quote its tables (`scripts/readme_outputs.py --kind timing --write FILE` measures
them again).
"""
import argparse
import json
import os
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
WHAT = {
    "J2CompiledIn": "J2 as compiled in before planets were data",
    "J2ThroughPlanet": "J2 through the planet's model switch",
    "Harmonics/2": "spherical harmonics, degree 2",
    "Harmonics/20": "spherical harmonics, degree 20",
    "Harmonics/70": "spherical harmonics, degree 70",
    "Harmonics/360": "spherical harmonics, degree 360",
    "HarmonicsAd13/70": "degree 70 in AD, the 13 derivative directions of the exact Jacobian",
    "F16AeroDouble": "F16_aero, one full evaluation (50 variables, 18 tables), double",
    "F16AeroAD": "F16_aero, one full evaluation with AD",
    "LargeLoadCompileCheck": "generated 1.57 MB aero database: load, compile and check",
    "LargeEvaluate": "generated 1.57 MB aero database (357 variables, 170 tables), one evaluation",
    "Rhs/sphere_atmos_06": "right-hand side, sphere (case 6)",
    "Rhs/cannonball_atmos_09": "right-hand side, cannonball (case 9)",
    "Rhs/brick_atmos_03": "right-hand side, brick (case 3)",
    "Rhs/f16_atmos_11": "right-hand side, F-16 with its control law (case 11)",
    "Rhs/f16_atmos_13p1": "right-hand side, F-16 with SAS and autopilot (case 13.1)",
    "Rhs/f16_turbulence": "right-hand side, the same with moderate turbulence (f16_turbulence)",
    "Rhs/rocket_atmos_17": "right-hand side, two-stage rocket (case 17)",
    "DrydenTerms/high_altitude": "Dryden turbulence terms alone, high-altitude form",
    "DrydenTerms/low_altitude": "Dryden turbulence terms alone, low-altitude form",
    "JacobianAD/brick_atmos_03": "Jacobian, brick, exact (AD)",
    "JacobianAD/f16_atmos_11": "Jacobian, F-16, exact (AD)",
    "JacobianColoredFD/brick_atmos_03": "Jacobian, brick, coloured finite differences",
    "JacobianColoredFD/f16_atmos_11": "Jacobian, F-16, coloured finite differences",
    "JacobianPlainFD/brick_atmos_03": "Jacobian, brick, plain finite differences",
    "JacobianPlainFD/f16_atmos_11": "Jacobian, F-16, plain finite differences",
    "PlainRun": "case 13.1, one run (20 s, 201 rows)",
    "Sensitivities10": "case 13.1, the same run with forward sensitivities for 10 parameters",
    "Sensitivities10ByAD": "case 13.1, the same with 10 parameters whose df/dp is all by AD",
    "PlainRun17": "case 17, one run (200 s, 2001 rows)",
    "Sensitivities10Initial17": "case 17, the same run with forward sensitivities for 10 initial conditions",
    "Sensitivities10Setup": "case 13.1, building those 10 parameters' 20 perturbed scenarios (trims)",
    "GradientF16Aero": "case 13.1, the gradient of the altitude at 20 s by F16_aero's 744 table points (adjoint), the trim re-solved by each",
    "GradientF16AeroHeldTrim": "the same with --hold-trim (the run from its trimmed start)",
}
# Ratios a claim rests on, both sides from the same run: (numerator, denominator) by benchmark.
RATIOS = {
    "sensitivity_bench": [("Sensitivities10", "PlainRun"), ("Sensitivities10ByAD", "PlainRun"),
                          ("Sensitivities10Initial17", "PlainRun17")],
    "adjoint_bench": [("GradientF16Aero", "PlainRun"), ("GradientF16AeroHeldTrim", "PlainRun")],
}
SCALE = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def microseconds(value, unit):
    # One unit for every row, so that the quoted table keeps its shape when a figure crosses a
    # decade (the docs test compares it with its numbers masked).
    return f"{value * SCALE[unit] / 1e3:.3g} µs"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--filter", help="Google Benchmark's --benchmark_filter")
    parser.add_argument("name", choices=["gravity_bench", "dml_bench", "eom_bench", "sensitivity_bench", "adjoint_bench"])
    args = parser.parse_args()
    command = [str(Path(args.build) / "bench" / args.name), "--benchmark_format=json",
               "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true"]
    if os.environ.get("GNOMON_TIMING_SHAPE_ONLY") == "1":
        # scripts/readme_outputs.py checking a quote's shape: the figures are masked, so a few
        # iterations of each benchmark do.
        command += ["--benchmark_min_time=0.001", "--benchmark_repetitions=2"]
    if args.filter:
        command.append(f"--benchmark_filter={args.filter}")
    out = subprocess.run(command, check=True, capture_output=True, text=True).stdout
    print("| benchmark | what | CPU time per call (median of 5) |")
    print("|---|---|---|")
    medians = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        name = b["run_name"]
        medians[name] = b["cpu_time"] * SCALE[b["time_unit"]]
        print(f"| `{name}` | {WHAT.get(name, name)} | {microseconds(b['cpu_time'], b['time_unit'])} |")
    for num, den in RATIOS.get(args.name, []):
        if num in medians and den in medians:
            print(f"| `{num}` / `{den}` | cost over the plain run, same bench run | "
                  f"{medians[num] / medians[den]:.3g}x |")


if __name__ == "__main__":
    main()
