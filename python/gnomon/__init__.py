"""Gnomon from Python: load, change, run, trim and validate the flight-dynamics cases.

    import gnomon
    case = gnomon.load_case("atmos_11").replace(solver="ida", initial={"altitude_ft": 31000})
    res = gnomon.run(case)
    res.time, res["altitudeMsl_ft"], res.units["altitudeMsl_ft"], res.events, res.stats
    print(gnomon.validate(res, case))
    m = gnomon.dml.load("models/data/F16_aero.dml"); m.eval(angleOfAttack=5.0)

Every value goes through the same case-file reader as `gnomon run --set`, so a bad value raises
ValueError with the reader's one-line message; missing files raise FileNotFoundError, solver
failures gnomon.SolverError (a RuntimeError) with the rows so far as .partial. The C++ work
runs with the GIL released, so threads can run cases at once. docs/python.md has the details.
"""
from ._gnomon import (  # noqa: F401  (re-exported)
    Case,
    ColumnScore,
    Result,
    SolverError,
    TrimError,
    TrimResult,
    Validation,
    cases,
    dml,
    load_case,
    run,
    trim,
    validate,
)

import sys as _sys

# `import gnomon.dml` and `from gnomon.dml import load` work as for a real submodule.
_sys.modules[__name__ + ".dml"] = dml

__all__ = [
    "Case",
    "ColumnScore",
    "Result",
    "SolverError",
    "TrimError",
    "TrimResult",
    "Validation",
    "cases",
    "dml",
    "load_case",
    "run",
    "trim",
    "validate",
]
