#!/usr/bin/python3
"""How far our trajectory is from each participant on one column: max |ours - theirs| over the
0.1 s grid up to the common end, and where. Used for the README's statements about which
participant a case tracks. With --at, the values themselves at the times given instead (ours
and each participant's, in NASA units), which docs/validation.md quotes.

Usage: scripts/participant_distance.py CASE COLUMN [--at T,T,...] [--set SECTION.KEY=VALUE ...]
                                       [--build DIR]
--set is passed to `gnomon run` (an alternative convention, for example).
"""
import argparse
import csv
import glob
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def rows(path):
    """Rows on the 0.1 s grid (files sampled at 0.01 s have nine more per grid step)."""
    out = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            t = float(r["time"])
            k = round(t * 10)
            if abs(t - k / 10) < 1e-5:
                out.setdefault(k, r)
    return out


def print_values(a, ours, parts):
    times = [float(t) for t in a.at.split(",")]
    label = f" ({', '.join(a.set)})" if a.set else ""
    print(f"{a.case} {a.column}{label}:")
    print("  t [s]  " + "".join(f"{name:>20}" for name in ["ours"] + list(parts)))
    for t in times:
        k = round(t * 10)
        cells = []
        for r in [ours] + list(parts.values()):
            value = r.get(k, {}).get(a.column)
            # As written: a participant's own digits are part of what is compared.
            cells.append(f"{value.strip():>20}" if value not in (None, "") else f"{'-':>20}")
        print(f"  {t:<6g} " + "".join(cells))
    return 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("column")
    ap.add_argument("--build", default=os.environ.get("GNOMON_BUILD_DIR", str(ROOT / "build")))
    ap.add_argument("--at", help="comma-separated times [s] on the 0.1 s grid")
    ap.add_argument("--set", action="append", default=[], help="passed to gnomon run")
    a = ap.parse_args()
    number = a.case.split("_", 1)[1]
    files = sorted(glob.glob(str(ROOT / f"validation/reference/Atmos_{number}_*/*.csv")))
    if not files:
        print(f"no participant files for {a.case}", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "ours.csv"
        overrides = [arg for v in a.set for arg in ("--set", v)]
        subprocess.run([str(Path(a.build) / "gnomon"), "run", a.case, "-q", "--output", str(out)]
                       + overrides, check=True, stdout=subprocess.DEVNULL)
        ours = rows(out)
    parts = {Path(f).stem.split("_")[-2] + "_" + Path(f).stem.split("_")[-1]: rows(f) for f in files}
    if a.at:
        return print_values(a, ours, parts)
    end = min(max(p) for p in parts.values())
    print(f"{a.case} {a.column}: max |ours - participant| on the 0.1 s grid to {end / 10:g} s")
    for name, p in parts.items():
        if a.column not in next(iter(p.values())):
            print(f"  {name}: no such column")
            continue
        worst, at = -1.0, 0
        for k in range(0, end + 1):
            if k in p and k in ours:
                d = abs(float(ours[k][a.column]) - float(p[k][a.column]))
                if d > worst:
                    worst, at = d, k
        print(f"  {name}: {worst:.3g} at t = {at / 10:g} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
