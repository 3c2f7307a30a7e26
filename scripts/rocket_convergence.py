#!/usr/bin/python3
"""How far case 17's 200 s state moves with the integrator and the tolerance, and why.

Runs atmos_17 with the six integrators of SUNDIALS and Radau IIA (not erk-compensated, an
explicit method for the sensitivity checks' fixed-step references) at rtol 1e-9 to 1e-12 and prints, for each run, the 200 s
altitude, speed and pitch minus the reference (the median of the six integrators at rtol 1e-12),
and the pitch-rate error in the coast (t = 120 s, after the air has thinned out and before
stage 2 lights). No participant is involved.

The same sweep is repeated for a variant whose drag table is made flat (CD = 0.21 at every
alphaT, the file's value at 0): the file's table is V-shaped in total angle of attack, and alpha
oscillates through zero about twenty times during the stage-1 burn, so the drag has a kink at
each crossing that every integrator steps over.

Usage: scripts/rocket_convergence.py [--build DIR]
vehicles/twostage.md quotes its output; `ctest -R docs.rocket_convergence` fails when the
quote is stale (scripts/readme_outputs.py --write vehicles/twostage.md refreshes it).
"""
import argparse
import csv
import math
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
METHODS = ["cvode-bdf", "cvode-adams", "arkode-erk", "arkode-esdirk", "ida", "radau5"]
RTOLS = ["1e-9", "1e-10", "1e-11", "1e-12"]
FINAL_S, COAST_S = 200.0, 120.0
CD_ROW = "0.48, 0.38, 0.31, 0.25, 0.23, 0.21, 0.23, 0.25, 0.31, 0.38, 0.48"
CD_FLAT = ", ".join(["0.21"] * 11)


def run(gnomon, method, rtol, out, extra):
    subprocess.run([gnomon, "run", "atmos_17", "--solver", method, "--rtol", rtol, "--units",
                    "si", "-q", "-o", str(out)] + extra, check=True)
    with open(out, newline="") as f:
        rows = list(csv.DictReader(f))

    def at(t):
        row = min(rows, key=lambda r: abs(float(r["time"]) - t))
        if abs(float(row["time"]) - t) > 1e-6:
            sys.exit(f"rocket_convergence: {method} rtol {rtol} has no row at t = {t} s")
        return row

    end, coast = at(FINAL_S), at(COAST_S)
    return {
        "altitude_m": float(end["altitudeMsl_m"]),
        "speed_m_s": float(end["trueAirspeed_m_s"]),
        "pitch_deg": math.degrees(float(end["eulerAngle_rad_Pitch"])),
        "coast_q_rad_s": float(coast["bodyAngularRateWrtEi_rad_s_Pitch"]),
    }


def sweep(gnomon, workdir, tag, extra):
    results = {}
    for method in METHODS:
        for rtol in RTOLS:
            results[(method, rtol)] = run(gnomon, method, rtol, workdir / f"{tag}-{method}-{rtol}.csv",
                                          extra)
    reference = {k: statistics.median(results[(m, "1e-12")][k] for m in METHODS)
                 for k in results[(METHODS[0], "1e-12")]}
    return results, reference


def spread(results, key, rtols):
    values = [r[key] for (m, t), r in results.items() if t in rtols]
    return max(values) - min(values)


def print_sweep(title, results, reference):
    print(title)
    print("| integrator | rtol | Δ altitude (m) | Δ speed (m/s) | Δ pitch (deg) | Δ q at 120 s (rad/s) | Δ altitude / Δ q (m per rad/s) |")
    print("|---|---|---|---|---|---|---|")
    for (method, rtol), r in results.items():
        d = {k: r[k] - reference[k] for k in r}
        print(f"| {method} | {rtol} | {d['altitude_m']:+.3f} | {d['speed_m_s']:+.1e} | "
              f"{d['pitch_deg']:+.1e} | {d['coast_q_rad_s']:+.1e} | "
              f"{d['altitude_m'] / d['coast_q_rad_s']:.1e} |")
    for rtols in (RTOLS, RTOLS[1:]):
        print(f"\nSpread (max - min) over the six integrators at rtol {rtols[0]} to {rtols[-1]}: "
              f"altitude {spread(results, 'altitude_m', rtols):.3f} m, "
              f"speed {spread(results, 'speed_m_s', rtols):.1e} m/s, "
              f"pitch {spread(results, 'pitch_deg', rtols):.1e} deg")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(ROOT / "build"))
    args = parser.parse_args()
    gnomon = str(Path(args.build) / "gnomon")
    with tempfile.TemporaryDirectory(prefix="gnomon-rocket-convergence-") as tmp:
        workdir = Path(tmp)
        aero = (ROOT / "models/data/twostage_aero.dml").read_text()
        if aero.count(CD_ROW) != 1:
            sys.exit("rocket_convergence: the drag table of twostage_aero.dml is not the expected one")
        flat = workdir / "twostage_aero_flat_cd.dml"
        flat.write_text(aero.replace(CD_ROW, CD_FLAT))

        results, reference = sweep(gnomon, workdir, "file", [])
        print_sweep("atmos_17 as the DAVE-ML files define it; reference: the median of the six "
                    "integrators at rtol 1e-12\n", results, reference)
        flat_results, flat_reference = sweep(gnomon, workdir, "flat",
                                             ["--set", f"vehicle.aero_model={flat}"])
        print("\nThe same rocket with a flat drag table (CD = 0.21), against its own rtol 1e-12 "
              "median: at rtol 1e-9")
        print("| integrator | Δ altitude (m), file's table | Δ altitude (m), flat CD |")
        print("|---|---|---|")
        for method in METHODS:
            a = results[(method, "1e-9")]["altitude_m"] - reference["altitude_m"]
            b = flat_results[(method, "1e-9")]["altitude_m"] - flat_reference["altitude_m"]
            print(f"| {method} | {a:+.3f} | {b:+.3f} |")
        print(f"\nSpread over the six integrators at rtol 1e-9 to 1e-12 with the flat table: altitude "
              f"{spread(flat_results, 'altitude_m', RTOLS):.3f} m")


if __name__ == "__main__":
    main()
