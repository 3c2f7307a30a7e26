#!/usr/bin/env python3
"""Identifies NESC sim_06's atmosphere from its own case-17 columns.

Prints, for each US 1976 layer (7 = the isothermal continuation above 84.852 km geopotential),
the factors on the base pressure and on the exponent that make the 1976 layer formula give
sim_06's ambientPressure_lbf_ft2 at its altitudeMsl_ft, and the largest residual in ln p.
These are the constants of AtmosphereModel::sim06 in models/environment/atmosphere.hpp.

Usage: python3 scripts/fit_sim06_atmosphere.py [path/to/Atmos_17_sim_06.csv]
Plain Python (no numpy): a straight-line least-squares fit per layer.
"""
import csv
import glob
import math
import sys

FT = 0.3048
LBF = 4.4482216152605
SLUG = 14.5939029372
# The constants of models/environment/atmosphere.hpp (us1976_data).
P0 = 2116.22 * LBF / FT**2
RHO0 = 0.0023769 * SLUG / FT**3
T0 = 288.15
R = P0 / (RHO0 * T0)
G0 = 32.17405 * FT
R0 = 6356766.0
TOP = 84852.0
BASES = [0.0, 11e3, 20e3, 32e3, 47e3, 51e3, 71e3, TOP]
LAPSE = [-6.5e-3, 0.0, 1e-3, 2.8e-3, 0.0, -2.8e-3, -2e-3, 0.0]
# sim_06's temperature runs from 214.65 K at 71 km to a rounded 336.5 degR at the top.
TOP_T_SIM06 = 336.5 / 1.8


def exponent_term(i, tb, lapse, h):
    """The 1976 layer's ln(p / p_base) at geopotential h."""
    if lapse == 0.0:
        return -G0 * (h - BASES[i]) / (R * tb)
    return -G0 / (R * lapse) * math.log((tb + lapse * (h - BASES[i])) / tb)


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else glob.glob(
        "validation/reference/Atmos_17*/Atmos_17_sim_06.csv")[0]
    with open(path) as f:
        rows = list(csv.reader(f))
    head = [h.strip() for h in rows[0]]
    col = {name: head.index(name) for name in
           ("altitudeMsl_ft", "ambientPressure_lbf_ft2", "ambientTemperature_dgR")}

    # Standard base temperatures and pressures, chained through the layers.
    tb_std, pb_std = [T0], [P0]
    for i in range(7):
        tb_std.append(tb_std[i] + LAPSE[i] * (BASES[i + 1] - BASES[i]))
        pb_std.append(pb_std[i] * math.exp(exponent_term(i, tb_std[i], LAPSE[i], BASES[i + 1])))
    tb = tb_std[:7] + [TOP_T_SIM06]
    lapse = LAPSE[:6] + [(TOP_T_SIM06 - tb_std[6]) / (TOP - BASES[6]), 0.0]

    points = {i: [] for i in range(8)}
    worst_dt = 0.0
    for row in rows[1:]:
        if not row:
            continue
        z = float(row[col["altitudeMsl_ft"]]) * FT
        h = R0 * z / (R0 + z)
        i = max(j for j in range(8) if BASES[j] <= h) if h >= 0 else 0
        p = float(row[col["ambientPressure_lbf_ft2"]]) * LBF / FT**2
        t = float(row[col["ambientTemperature_dgR"]]) / 1.8
        worst_dt = max(worst_dt, abs(t - (tb[i] + lapse[i] * (h - BASES[i]))))
        points[i].append((exponent_term(i, tb[i], lapse[i], h), math.log(p / pb_std[i])))

    print(f"largest temperature residual {worst_dt:.1e} K")
    for i, pts in points.items():
        n = len(pts)
        if n < 3:
            continue
        sx = sum(x for x, _ in pts)
        sy = sum(y for _, y in pts)
        sxx = sum(x * x for x, _ in pts)
        sxy = sum(x * y for x, y in pts)
        k = (n * sxy - sx * sy) / (n * sxx - sx * sx)
        c = (sy - k * sx) / n
        resid = max(abs(y - (c + k * x)) for x, y in pts)
        print(f"layer {i}: {n:4d} rows  pressure_factor {math.exp(c):.9f}  "
              f"exponent_factor {k:.9f}  largest ln p residual {resid:.1e}")


if __name__ == "__main__":
    main()
