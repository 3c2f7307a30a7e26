#!/usr/bin/python3
"""Before/after table of every bundled case's final state and its validation r.

  final_state_table.py snapshot BIN OUT.json [--solver M] [--rtol R] [--output-interval S] [CASE ...]
      runs `BIN run CASE --units si` and `BIN validate CASE` for each case (default: every case
      of `BIN list`) and stores the last CSV row and the max key r.
  final_state_table.py compare BEFORE.json AFTER.json
      prints a Markdown table: per case, the change of the final altitude, position, velocity
      (Earth-relative, NED) and Euler angles (as a vector; no case crosses +-180 deg at its
      end), and the max key r before and after.

docs/step_selection.md was made with these two commands around the step-selection commit.
"""
import csv
import json
import math
import re
import subprocess
import sys
import tempfile


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def last_row(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, last = rows[0], rows[-1]
    return {name.strip(): float(value) for name, value in zip(header, last)}


def max_key_r(text):
    m = re.search(r"max key r = (\S+) on (\S+)\)", text)
    return (float(m.group(1)), m.group(2)) if m else (None, None)


def snapshot(argv):
    binary, out = argv[0], argv[1]
    extra, cases, i = [], [], 2
    while i < len(argv):
        if argv[i] in ("--solver", "--output-interval", "--rtol"):
            extra += [argv[i], argv[i + 1]]
            i += 2
        else:
            cases.append(argv[i])
            i += 1
    if not cases:
        # The check cases: `list` prints them first, then a blank line and the examples.
        listing = run([binary, "list"]).stdout.split("\n\n")[0]
        cases = [line.split()[0] for line in listing.splitlines() if line]
    table = {}
    with tempfile.TemporaryDirectory() as tmp:
        for case in cases:
            csv_path = f"{tmp}/{case}.csv"
            r = run([binary, "run", case, "--units", "si", "-q", "-o", csv_path] + extra)
            if r.returncode != 0:
                sys.exit(f"{case}: gnomon run failed: {r.stderr.strip()}")
            v = run([binary, "validate", case] + extra)
            r_max, column = max_key_r(v.stdout)
            table[case] = {"final": last_row(csv_path), "r": r_max, "r_column": column}
    with open(out, "w") as f:
        json.dump({"binary": binary, "options": extra, "cases": table}, f, indent=1)


def vector_change(a, b, prefix):
    names = [n for n in a if n.startswith(prefix)]
    return math.sqrt(sum((a[n] - b[n]) ** 2 for n in names)) if names else float("nan")


def compare(argv):
    with open(argv[0]) as f:
        before = json.load(f)["cases"]
    with open(argv[1]) as f:
        after = json.load(f)["cases"]
    print("| case | final altitude change [m] | final position change [m] "
          "| final velocity change [m/s] | final attitude change [rad] "
          "| max key r before | after |")
    print("|---|---|---|---|---|---|---|")
    fmt_r = lambda r: "-" if r is None else f"{r:.3g}"
    for case in before:
        if case not in after:
            continue
        a, b = before[case]["final"], after[case]["final"]
        print(f"| {case} | {b['altitudeMsl_m'] - a['altitudeMsl_m']:+.2e} "
              f"| {vector_change(a, b, 'eiPosition_m_'):.2e} "
              f"| {vector_change(a, b, 'feVelocity_m_s_'):.2e} "
              f"| {vector_change(a, b, 'eulerAngle_rad_'):.2e} "
              f"| {fmt_r(before[case]['r'])} | {fmt_r(after[case]['r'])} |")


if __name__ == "__main__":
    if len(sys.argv) >= 4 and sys.argv[1] == "snapshot":
        snapshot(sys.argv[2:])
    elif len(sys.argv) == 4 and sys.argv[1] == "compare":
        compare(sys.argv[2:])
    else:
        sys.exit(__doc__)
