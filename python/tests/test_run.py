"""gnomon.run against `gnomon run`: the same rows bit for bit, and the shapes, dtypes and units."""
import csv
import json
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import gnomon


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


# Every bundled check case (about 2 s for all of them, CLI and Python).
COMPARED = [case_id for case_id, _ in gnomon.cases() if case_id.startswith("atmos_")]


def test_the_compared_cases_include_1_13p1_and_17():
    assert {"atmos_01", "atmos_13p1", "atmos_17"} <= set(COMPARED) and len(COMPARED) >= 17


@pytest.mark.parametrize("case_id", COMPARED)
def test_run_matches_the_cli_bit_for_bit(case_id, cli, tmp_path):
    cli_csv = tmp_path / "cli.csv"
    cli("run", case_id, "--units", "nasa", "-q", "-o", str(cli_csv))
    case = gnomon.load_case(case_id)
    res = gnomon.run(case)
    names, rows = read_csv(cli_csv)
    assert names == res.columns
    assert rows.shape == res.data.shape
    # The CLI writes the shortest text that reads back to the same double, so the parsed
    # values are the doubles it computed: equality is bit for bit.
    assert np.array_equal(rows[-1], res.data[-1])
    assert np.array_equal(rows, res.data)
    py_csv = tmp_path / "py.csv"
    res.write_csv(str(py_csv))
    assert py_csv.read_bytes() == cli_csv.read_bytes()


@pytest.mark.parametrize("case_id", ["atmos_01", "atmos_13p1"])
def test_validate_matches_the_cli(case_id, cli, tmp_path):
    cli_csv = tmp_path / "cli.csv"
    cli("run", case_id, "-q", "-o", str(cli_csv))
    printed = cli("validate", case_id, "--input", str(cli_csv), check=False)
    case = gnomon.load_case(case_id)
    v = gnomon.validate(gnomon.run(case), case)
    assert str(v) == printed.stdout
    assert v.inside == (printed.returncode == 0)
    # The same report from the CLI's file as from the in-memory result.
    from_file = gnomon.validate(str(cli_csv), case)
    assert [(c.column, c.r, c.r_w, c.inside_fraction) for c in from_file.columns] == [
        (c.column, c.r, c.r_w, c.inside_fraction) for c in v.columns
    ]
    assert v.verdict in ("inside", "outside", "not_decided", "incomplete")
    for row in v.table:
        assert set(row) == {"column", "key", "judged", "r", "r_w", "inside_fraction", "participants"}


def test_stats_are_the_cli_stats(cli, tmp_path):
    printed = cli("run", "atmos_01", "-q", "--stats", "-o", str(tmp_path / "x.csv"))
    expected = json.loads(printed.stdout)
    stats = gnomon.run(gnomon.load_case("atmos_01")).stats
    for key, value in expected.items():
        if key in ("case", "wall_time_s"):
            continue
        assert stats[key] == value, key
    assert stats["wall_time_s"] > 0


def test_shapes_dtypes_and_units():
    case = gnomon.load_case("atmos_01")
    res = gnomon.run(case)
    # 30 s at 0.1 s: rows at 0, 0.1, ..., 30.
    assert len(res) == 301
    assert res.time.dtype == np.float64 and res.time.shape == (301,)
    assert res.data.shape == (301, len(res.columns))
    assert res.time[0] == 0.0 and res.time[-1] == 30.0
    assert np.allclose(np.diff(res.time), 0.1, rtol=0, atol=1e-12)
    alt = res["altitudeMsl_ft"]
    assert alt.dtype == np.float64 and alt.shape == (301,)
    assert alt[0] == pytest.approx(30000.0, abs=1e-8)
    assert not alt.flags.writeable
    assert res.columns[0] == "time" and isinstance(res.columns, list)
    units = res.units
    assert set(units) == set(res.columns)
    assert units["time"] == "s"
    assert units["altitudeMsl_ft"] == "ft"
    assert units["feVelocity_ft_s_X"] == "ft_s"
    assert units["eulerAngle_deg_Yaw"] == "deg"
    assert units["bodyAngularRateWrtEi_deg_s_Roll"] == "deg_s"
    assert units["trueAirspeed_nmi_h"] == "nmi_h"
    assert units["aero_bodyMoment_ftlbf_N"] == "ftlbf"
    assert units["ambientTemperature_dgR"] == "dgR"
    assert units["mach"] == ""
    assert "altitudeMsl_ft" in res and "nope" not in res
    assert res.complete and not res.stopped


def test_free_fall_in_the_first_second_is_g_t2_over_2():
    # Closed form, independent of the engine: from rest, the drop in the first second is
    # g t^2 / 2 with g = 9.78 m/s^2 near the equator at 30 000 ft (9.7803 at the surface,
    # less 3.1e-6 per metre of height: about 9.752); 1 s -> 15.99 ft within 0.2 %.
    res = gnomon.run(gnomon.load_case("atmos_01"))
    i = int(np.searchsorted(res.time, 1.0))
    drop_ft = res["altitudeMsl_ft"][0] - res["altitudeMsl_ft"][i]
    g = 9.7803 - 3.086e-6 * 30000 * 0.3048
    assert drop_ft == pytest.approx(0.5 * g / 0.3048, rel=2e-3)


def test_events_are_the_case_files():
    res = gnomon.run(gnomon.load_case("atmos_13p1"))
    names = [(t, name) for t, name, _ in res.events]
    assert (5.0, "altitude_step") in names  # [event altitude_step] time_s = 5
    for t, name, note in res.events:
        assert isinstance(t, float) and isinstance(name, str) and isinstance(note, str)


def test_replace_goes_through_the_case_reader(cli, tmp_path):
    base = gnomon.load_case("atmos_01")
    case = base.replace(end_time_s=2, initial={"altitude_ft": 31000.5})
    assert base.end_time_s == 30  # the original is unchanged
    assert case.overrides == [("case.end_time_s", "2"), ("initial.altitude_ft", "31000.5")]
    res = gnomon.run(case)
    assert len(res) == 21 and res.time[-1] == 2.0
    # ft -> m -> geodetic -> ECEF and back: a few 1e-10 ft of round-off.
    assert res["altitudeMsl_ft"][0] == pytest.approx(31000.5, abs=1e-8)
    # Exactly the CLI's --set path.
    cli_csv = tmp_path / "cli.csv"
    cli("run", "atmos_01", "-q", "-o", str(cli_csv), "--set", "case.end_time_s=2",
        "--set", "initial.altitude_ft=31000.5")
    py_csv = tmp_path / "py.csv"
    res.write_csv(str(py_csv))
    assert py_csv.read_bytes() == cli_csv.read_bytes()


def test_replace_solver_alias_and_float_text():
    case = gnomon.load_case("atmos_01").replace(solver="ida", rtol=1e-10, atol=0.1 + 0.2)
    assert case.solver == "ida" and case.rtol == 1e-10
    assert case.atol == 0.1 + 0.2  # repr is exact: the double comes back unchanged
    assert ("solver.method", "ida") in case.overrides
    other = gnomon.load_case("atmos_01").replace(method="radau5")
    assert other.solver == "radau5"
    lists = gnomon.load_case("atmos_01").replace(
        initial={"velocity_ned_ft_s": (10, 0, np.float64(0.0))}, end_time_s=1)
    assert gnomon.run(lists)["feVelocity_ft_s_X"][0] == pytest.approx(10.0, rel=1e-14)


def test_named_sections_are_nested_dicts():
    case = gnomon.load_case("atmos_13p1").replace(
        event={"altitude_step": {"time_s": 2}}, end_time_s=3)
    res = gnomon.run(case)
    assert (2.0, "altitude_step") in [(t, n) for t, n, _ in res.events]


def test_eight_threads_give_the_same_result():
    case = gnomon.load_case("atmos_13p1").replace(end_time_s=5)
    reference = gnomon.run(case).data
    with ThreadPoolExecutor(max_workers=8) as pool:
        results = list(pool.map(lambda _: gnomon.run(case), range(8)))
    for r in results:
        assert np.array_equal(r.data, reference)


def test_to_pandas_without_pandas(monkeypatch):
    res = gnomon.run(gnomon.load_case("atmos_01").replace(end_time_s=1))
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas now raises ImportError
    with pytest.raises(ImportError, match=r"needs pandas \(Debian: apt install python3-pandas\)"):
        res.to_pandas()


def test_to_pandas():
    pytest.importorskip("pandas")
    res = gnomon.run(gnomon.load_case("atmos_01").replace(end_time_s=1))
    df = res.to_pandas()
    assert list(df.columns) == res.columns and len(df) == len(res)
    assert np.array_equal(df["altitudeMsl_ft"].to_numpy(), res["altitudeMsl_ft"])


def test_cases_lists_the_bundled_cases():
    listed = dict(gnomon.cases())
    assert "atmos_01" in listed and "atmos_13p1" in listed
    assert listed["atmos_01"] == gnomon.load_case("atmos_01").title


def test_solver_error_carries_the_partial_result():
    # Below the unit roundoff no method can meet the tolerance.
    case = gnomon.load_case("atmos_01").replace(rtol=1e-30, atol=1e-30)
    with pytest.raises(gnomon.SolverError) as info:
        gnomon.run(case)
    assert isinstance(info.value, RuntimeError)
    assert str(info.value).startswith("atmos_01: cvode-bdf: ")
    assert "too much accuracy requested" in str(info.value)
    # The t = 0 row is handed over before the first step fails.
    partial = info.value.partial
    assert isinstance(partial, gnomon.Result) and not partial.complete
    assert len(partial) == 1 and partial.time[0] == 0.0


def test_trim_residuals_are_below_the_trim_tolerance(cli):
    t = gnomon.trim(gnomon.load_case("atmos_11"))
    # TrimOptions::tolerance: max |residual| <= 1e-10 (SI).
    assert all(abs(v) <= 1e-10 for v in t.residuals.values())
    assert 0.0 <= t.unknowns["throttle_trim"] <= 1.0
    # vehicles/f16.vehicle's level trim: pitch and its two controls by parameter name.
    assert set(t.unknowns) == {"pitch_deg", "long_stick_trim", "throttle_trim"}
    assert "thrust_lbf" in t.controls
    printed = cli("trim", "atmos_11").stdout
    pitch = float(printed.split("unknowns     pitch ")[1].split()[0])
    assert round(t.unknowns["pitch_deg"], 6) == pitch
    assert t.iterations > 0


def test_every_public_name_has_a_docstring():
    names = [gnomon, gnomon.dml] + [getattr(gnomon, n) for n in gnomon.__all__]
    names += [gnomon.dml.load, gnomon.dml.Model]
    for obj in names:
        assert obj.__doc__ and obj.__doc__.strip(), obj
    for cls in (gnomon.Case, gnomon.Result, gnomon.TrimResult, gnomon.Validation,
                gnomon.ColumnScore, gnomon.dml.Model):
        for name, member in vars(cls).items():
            if name.startswith("_"):
                continue
            assert member.__doc__ and member.__doc__.strip(), f"{cls.__name__}.{name}"
