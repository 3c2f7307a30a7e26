"""The examples run, and what they write is right (run by CTest as python.examples)."""
import csv
import os
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

EXAMPLES = os.path.join(SOURCE_DIR, "examples")


def run_example(name, *args):
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *args],
                       capture_output=True, text=True, env=os.environ.copy())
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_compare_solvers_writes_a_png(tmp_path):
    png = tmp_path / "compare.png"
    out = run_example("compare_solvers.py", "-o", str(png))
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10000
    # The three solvers agree on the case to far better than the participants' spread (ft).
    for line in out.splitlines():
        if "max |altitude" in line:
            assert float(line.split("=")[1].split()[0]) < 0.1, line


def test_sweep_writes_one_row_per_altitude(tmp_path):
    path = tmp_path / "sweep.csv"
    run_example("sweep_initial_altitude.py", "--from-ft", "20000", "--to-ft", "50000",
                "--count", "4", "--threads", "2", "-o", str(path))
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    assert [float(r["initial_altitude_ft"]) for r in rows] == [20000.0, 30000.0, 40000.0, 50000.0]
    for r in rows:
        h_m = float(r["initial_altitude_ft"]) * 0.3048
        t = float(r["end_time_s"])
        assert t == 30.0
        # No drag: the fall is g t^2 / 2 with g the equatorial surface gravity (9.7803 m/s^2)
        # less the free-air gradient 3.086e-6 /s^2 per m at mid-fall; within 1 %.
        fall_m = float(r["fall_ft"]) * 0.3048
        g = 9.7803 - 3.086e-6 * (h_m - fall_m / 2)
        assert fall_m == pytest.approx(0.5 * g * t * t, rel=1e-2)


def test_monte_carlo_histogram_writes_a_png(tmp_path):
    png = tmp_path / "mc.png"
    out = run_example("monte_carlo_histogram.py", "--runs", "24", "--threads", "2",
                      "-o", str(png))
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000
    line = next(l for l in out.splitlines() if "percentiles" in l)
    assert line.startswith("24 of 24 runs ok"), line
    p1, p50, p99 = (float(x) for x in line.split(":")[1].replace("ft", "").split("/"))
    # The step command takes the F-16 from about 10 013 ft to about 10 113 ft (case 13.1).
    assert p1 <= p50 <= p99 and 9900 < p50 < 10300, line
