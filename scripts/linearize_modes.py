#!/usr/bin/python3
"""The README's table of the F-16's modes at the case 11 trim, computed two ways.

  exact: `gnomon linearize atmos_11` (eigenvalues of A from the AD Jacobian);
  fit:   a least-squares discrete-time model x[k+1] = Phi x[k] fitted to nonlinear runs only:
         one small perturbation of each of the 10 states u, v, w, p, q, r, phi, theta, psi,
         altitude, flown for DURATION s by the nonlinear simulation (the `_nonlinear` columns of
         `gnomon linearize atmos_11 --response ...`: perturbed run minus unperturbed run,
         sampled every 0.1 s), eigenvalues lambda = log(mu) / 0.1 s. Nothing of A enters it.

By default the table between the `<!-- linearize-modes -->` markers of README.md is replaced;
--print writes it to stdout (the CTest test readme.linearize_modes compares the two).

usage: scripts/linearize_modes.py [--print] [--bin GNOMON] [--readme FILE] [--case CASE]
"""
import argparse
import cmath
import csv
import io
import json
import math
import os
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIT_STATES = ["u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "altitude"]
# Perturbations: small enough that the nonlinear terms bias the fit by well under 1e-3, large
# enough that the runs' differences stand far above the integrator's rtol = 1e-12.
DELTAS = {"u": 0.01, "v": 0.01, "w": 0.01, "p": 1e-4, "q": 1e-4, "r": 1e-4,
          "phi": 1e-4, "theta": 1e-4, "psi": 1e-4, "altitude": 0.1}
DURATION_S = 120.0
DT_S = 0.1
BEGIN, END = "<!-- linearize-modes -->", "<!-- /linearize-modes -->"


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"linearize_modes.py: {' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()}")
    return p.stdout


def fitted_eigenvalues(gnomon, case):
    before, after = [], []
    for name, delta in DELTAS.items():
        text = run([gnomon, "linearize", case, "--response", f"{name}={delta!r}",
                    "--duration", repr(DURATION_S)])
        rows = list(csv.DictReader(io.StringIO(text)))
        data = np.array([[float(r[s + "_nonlinear"]) for s in FIT_STATES] for r in rows])
        before.append(data[:-1])
        after.append(data[1:])
    x0 = np.vstack(before)
    x1 = np.vstack(after)
    # Scale each state so the least squares weighs them alike.
    scale = np.abs(x0).max(axis=0)
    phi_t, *_ = np.linalg.lstsq(x0 / scale, x1 / scale, rcond=None)
    mu = np.linalg.eigvals(phi_t.T)
    return [cmath.log(m) / DT_S for m in mu]


def figures(lam):
    w = abs(lam)
    damping = -lam.real / w if w > 0 else None
    period = 2 * math.pi / lam.imag if lam.imag > 1e-12 else None
    t2 = math.log(2) / abs(lam.real) if lam.real != 0 else None
    return damping, w, period, t2


def num(x, fmt="%.4g"):
    return "-" if x is None else fmt % x


def eig_text(lam):
    if abs(lam.imag) < 1e-12:
        return "%.4g" % lam.real
    return "%.4g ± %.4gi" % (lam.real, abs(lam.imag))


def table(gnomon, case):
    exact = json.loads(run([gnomon, "linearize", case, "--format", "json"]))
    fit = fitted_eigenvalues(gnomon, case)
    lines = [
        "| mode | eigenvalue [1/s] | fit | damping | fit | ω_n [rad/s] | fit | period [s] | fit "
        "| t½ or t×2 [s] | fit |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for mode in exact["modes"]:
        if mode["name"].startswith("mode ("):
            continue  # position states: integrators, not fitted
        lam = complex(*mode["eigenvalue"])
        best = min(fit, key=lambda f: abs(f - lam))
        if lam.imag > 0:
            best = complex(best.real, abs(best.imag))
        d, w, p, t2 = figures(lam)
        fd, fw, fp, ft2 = figures(best)
        lines.append(
            f"| {mode['name']} | {eig_text(lam)} | {eig_text(best)} | {num(d, '%.4f')} | "
            f"{num(fd, '%.4f')} | {num(w)} | {num(fw)} | {num(p)} | {num(fp)} | {num(t2)} | "
            f"{num(ft2)} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--print", action="store_true")
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "gnomon"))
    ap.add_argument("--readme", default=os.path.join(ROOT, "README.md"))
    ap.add_argument("--case", default="atmos_11")
    a = ap.parse_args()
    if not os.access(a.bin, os.X_OK):
        sys.exit(f"linearize_modes.py: {a.bin}: no gnomon executable (build first, or --bin)")
    t = table(a.bin, a.case)
    if a.print:
        sys.stdout.write(t)
        return
    with open(a.readme, encoding="utf-8") as f:
        text = f.read()
    if BEGIN not in text or END not in text:
        sys.exit(f"linearize_modes.py: {a.readme} has no {BEGIN} ... {END} markers")
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    with open(a.readme, "w", encoding="utf-8") as f:
        f.write(head + BEGIN + "\n" + t + END + tail)


if __name__ == "__main__":
    main()
