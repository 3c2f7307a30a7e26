"""Bad input raises a Python exception with the CLI's message, never crashes the interpreter.

The expected texts are the case reader's, the DAVE-ML loader's and the validation library's own
messages (scenario/case_file.cpp, scenario/parse_case.cpp, models/dml/, validation/)."""
import math
import os

import numpy as np
import pytest

import gnomon

CASE = gnomon.load_case("atmos_01")


def case_path():
    return CASE.path


# (what, call, exception, message pattern): each is a different kind of bad input.
BAD_CASE_INPUT = [
    ("negative rtol", lambda: CASE.replace(rtol=-1e-6), ValueError,
     r"atmos_01\.case: \[solver\]: rtol and atol must be positive"),
    ("zero atol", lambda: CASE.replace(atol=0), ValueError, r"rtol and atol must be positive"),
    ("NaN tolerance", lambda: CASE.replace(rtol=math.nan), ValueError,
     r"atmos_01\.case: solver\.rtol = nan: \"nan\" is not a finite number"),
    ("infinite altitude", lambda: CASE.replace(initial={"altitude_ft": math.inf}), ValueError,
     r"initial\.altitude_ft = inf: \"inf\" is not a finite number"),
    ("text for a number", lambda: CASE.replace(rtol="tight"), ValueError,
     r"solver\.rtol = tight: \"tight\" is not a finite number"),
    ("unknown solver", lambda: CASE.replace(solver="rk99"), ValueError,
     r"solver\.method = rk99: \"rk99\" is not one of cvode-bdf"),
    ("unknown flat keyword", lambda: CASE.replace(altitude_ft=3), ValueError,
     r"replace\(\): unknown keyword 'altitude_ft': flat keywords are the keys of \[case\]"),
    ("unknown key", lambda: CASE.replace(initial={"altitude_furlong": 3}), ValueError,
     r"atmos_01\.case: initial\.altitude_furlong = 3: \"furlong\" is not a unit of altitude"),
    ("unknown section", lambda: CASE.replace(bogus={"a": 1}), ValueError,
     r"bogus\.a = 1: \[bogus\]: unknown section"),
    ("unknown unit suffix", lambda: CASE.replace(end_time_fortnights=1), ValueError,
     r"case\.end_time_fortnights = 1: \"fortnights\" is not a unit of end_time"),
    ("wrong list length", lambda: CASE.replace(initial={"velocity_ned_ft_s": [1, 2]}),
     ValueError, r"initial\.velocity_ned_ft_s = 1 2: expected 3 numbers, got 2"),
    ("latitude out of range", lambda: CASE.replace(initial={"latitude_deg": 95}), ValueError,
     r"atmos_01\.case: \[initial\]: latitude must be within \+-90 deg"),
    ("zero end time", lambda: CASE.replace(end_time_s=0), ValueError,
     r"\[case\]: end_time must be positive"),
    ("bad mode word", lambda: gnomon.load_case("atmos_13p1").replace(
        vehicle={"autopilot_on": "maybe"}), ValueError, r"\"maybe\" is not a finite number"),
    ("mode outside allowed", lambda: gnomon.load_case("atmos_13p1").replace(
        vehicle={"autopilot_on": 0.5}), ValueError, r"outside what .*f16\.vehicle allows"),
    ("None value", lambda: CASE.replace(initial={"altitude_ft": None}), TypeError,
     r"replace\(\): initial\.altitude_ft: expected a number, string, bool or list of numbers, "
     r"got NoneType"),
    ("text in a list", lambda: CASE.replace(initial={"velocity_ned_ft_s": [1, "a", 3]}),
     TypeError, r"initial\.velocity_ned_ft_s: a list must hold numbers, got str"),
    ("non-string key", lambda: CASE.replace(initial={1: 2}), TypeError,
     r"replace\(\): initial: keys must be strings, got int"),
    ("negative output interval", lambda: CASE.replace(output_interval_s=-1), ValueError,
     r"\[case\]: output_interval must be positive"),
    ("missing vehicle model", lambda: CASE.replace(vehicle={"aero_model": "nope.dml"}),
     FileNotFoundError, r"models/data/nope\.dml: cannot open the file \(named by .*atmos_01\.case\)"),
    ("bool for a number", lambda: CASE.replace(initial={"altitude_ft": True}), ValueError,
     r"initial\.altitude_ft = on: \"on\" is not a finite number"),
]


@pytest.mark.parametrize("what,call,exc,pattern", BAD_CASE_INPUT, ids=[b[0] for b in BAD_CASE_INPUT])
def test_bad_case_input(what, call, exc, pattern):
    with pytest.raises(exc, match=pattern):
        call()


def test_missing_case_id():
    with pytest.raises(FileNotFoundError, match=r"atmos_99: no bundled case of that name") as e:
        gnomon.load_case("atmos_99")
    assert e.value.filename == "atmos_99"


def test_missing_case_file(tmp_path):
    path = str(tmp_path / "none.case")
    with pytest.raises(FileNotFoundError, match=r"none\.case: no such case file"):
        gnomon.load_case(path)


def test_case_id_of_the_wrong_type():
    with pytest.raises(TypeError, match=r"load_case\(\): expected a case id or a path, got int"):
        gnomon.load_case(42)


def test_malformed_case_file_names_file_and_line(tmp_path):
    text = open(CASE.path).read().replace("end_time_s = 30", "end_time_s = 30 s")
    path = tmp_path / "bad.case"
    path.write_text(text)
    line = text.splitlines().index("end_time_s = 30 s") + 1
    # The unit comes from the key, so "30 s" is not a number.
    with pytest.raises(ValueError, match=rf"bad\.case:{line}: end_time_s: \"30 s\" is not a finite"):
        gnomon.load_case(path)


def test_run_of_something_else():
    with pytest.raises(TypeError):
        gnomon.run("atmos_01")


def test_unknown_column():
    res = gnomon.run(CASE.replace(end_time_s=0.2))
    with pytest.raises(KeyError, match="no column 'altitude_m'"):
        res["altitude_m"]


def test_unwritable_csv(tmp_path):
    res = gnomon.run(CASE.replace(end_time_s=0.2))
    # A missing folder is created (as the CLI does), but never through a regular file.
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    with pytest.raises(OSError, match=r"a_file/x\.csv: "):
        res.write_csv(str(blocker / "x.csv"))
    assert blocker.read_text() == ""
    with pytest.raises(OSError, match=r"is a directory"):
        res.write_csv(str(tmp_path))


def test_trim_of_a_vehicle_without_trim():
    with pytest.raises(ValueError, match=r"atmos_01\.case: vehicle .* has no trim"):
        gnomon.trim(CASE)


def test_unknown_reference_set():
    res = gnomon.run(CASE.replace(end_time_s=0.2))
    with pytest.raises(ValueError, match=r"atmos_99"):
        gnomon.validate(res, CASE, reference="atmos_99")


def test_missing_and_corrupt_validation_input(tmp_path):
    with pytest.raises(FileNotFoundError, match=r"gone\.csv: no such file"):
        gnomon.validate(str(tmp_path / "gone.csv"), CASE)
    bad = tmp_path / "bad.csv"
    bad.write_text("time,altitudeMsl_ft\n0,30000\n0.1,abc\n")
    with pytest.raises(ValueError, match=r"bad\.csv:3: "):
        gnomon.validate(str(bad), CASE)
    with pytest.raises(TypeError, match=r"expected a Result or the path of a CSV, got int"):
        gnomon.validate(3, CASE)


@pytest.fixture(scope="module")
def aero(request):
    from conftest import SOURCE_DIR
    return gnomon.dml.load(os.path.join(SOURCE_DIR, "models", "data", "F16_aero.dml"))


def test_dml_missing_file(tmp_path):
    with pytest.raises(FileNotFoundError, match=r"nope\.dml: no such file"):
        gnomon.dml.load(str(tmp_path / "nope.dml"))


def test_dml_malformed_xml(tmp_path):
    path = tmp_path / "broken.dml"
    path.write_text('<?xml version="1.0"?>\n<DAVEfunc>\n  <fileHeader>\n</DAVEfunc>\n')
    with pytest.raises(ValueError, match=r"broken\.dml:\d+: malformed XML"):
        gnomon.dml.load(str(path))


def test_dml_not_a_dave_ml_document(tmp_path):
    path = tmp_path / "other.dml"
    path.write_text('<?xml version="1.0"?>\n<html/>\n')
    with pytest.raises(ValueError, match=r"other\.dml"):
        gnomon.dml.load(str(path))


def test_dml_unknown_input(aero):
    with pytest.raises(ValueError, match=r"F16_aero\.dml has no variable 'alpha_deg'"):
        aero.eval(alpha_deg=5.0)


def test_dml_computed_variable(aero):
    # cx (the X-force coefficient) is computed from the tables; cbar, a constant, is not.
    out = "cx"
    assert out in [v["name"] for v in aero.outputs]
    with pytest.raises(ValueError, match=rf"'{out}' is computed by .*F16_aero\.dml and cannot be set"):
        aero.eval(**{out: 1.0})


def test_dml_non_finite_and_wrong_type(aero):
    with pytest.raises(ValueError, match=r"value of 'angleOfAttack' is not a finite number: nan"):
        aero.eval(angleOfAttack=math.nan)
    with pytest.raises(TypeError, match=r"value of 'angleOfAttack' is not a number: str"):
        aero.eval(angleOfAttack="5")
    assert aero.eval(angleOfAttack=np.float64(5.0)) == aero.eval(angleOfAttack=5.0)
