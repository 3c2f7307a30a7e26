"""gnomon.mc against `gnomon mc`: the same batch gives the same summary, field for field."""
import os
import subprocess

import h5py
import numpy as np
import pytest

import gnomon

CLI = os.environ.get("GNOMON_CLI", "build/gnomon")

DISPERSIONS = """[dispersion]
initial.altitude_ft = normal 200
initial.latitude_deg = uniform -1 1
[correlation]
initial.altitude_ft initial.latitude_deg = 0.3
"""


@pytest.fixture
def batch(tmp_path):
    spec = tmp_path / "drop.ini"
    spec.write_text(DISPERSIONS)
    case = gnomon.load_case("atmos_01").replace(end_time_s=3)
    return case, spec, tmp_path


def test_mc_equals_the_cli_batch(batch):
    case, spec, work = batch
    ours = gnomon.mc(case, runs=40, seed=7, threads=2, dispersions=spec)
    subprocess.run([CLI, "mc", "atmos_01", "--runs", "40", "--seed", "7", "--threads", "1",
                    "--dispersions", str(spec), "--set", "case.end_time_s=3",
                    "--out", str(work / "b.h5")], check=True, capture_output=True, cwd=work)
    with h5py.File(work / "b.h5") as f:
        theirs = f["summary"][()]
    assert ours.shape == (40,)
    assert list(ours.dtype.names) == list(theirs.dtype.names)
    for name in ours.dtype.names:
        if name == "wall_time_s":
            continue
        a, b = ours[name], theirs[name]
        if b.dtype.kind in "SO":
            b = np.array([x.decode() if isinstance(x, bytes) else x for x in b])
            assert list(a) == list(b), name
        else:
            np.testing.assert_array_equal(a, b, err_msg=name)
    assert (ours["status"] == "ok").all()
    # Run 0 is the nominal run: the case's own initial altitude, 30 000 ft.
    assert ours["initial.altitude_ft"][0] == 30000.0
    assert ours["initial.altitude_ft"][1:].std() > 50.0


def test_mc_writes_the_files_gnomon_mc_writes(batch):
    case, spec, work = batch
    ours = gnomon.mc(case, runs=10, seed=4, threads=2, dispersions=spec, out=work / "py.h5")
    subprocess.run([CLI, "mc", "atmos_01", "--runs", "10", "--seed", "4", "--threads", "2",
                    "--dispersions", str(spec), "--set", "case.end_time_s=3",
                    "--out", str(work / "cli.h5")], check=True, capture_output=True, cwd=work)
    with h5py.File(work / "py.h5") as p, h5py.File(work / "cli.h5") as c:
        a, b = p["summary"][()], c["summary"][()]
        assert a.dtype == b.dtype
        for name in a.dtype.names:
            if name != "wall_time_s":
                assert (a[name] == b[name]).all(), name
        for attr in ("case_id", "dispersion_spec", "seed", "n_runs", "n_failed"):
            assert p.attrs[attr] == c.attrs[attr], attr
    np.testing.assert_array_equal(ours["altitudeMsl_ft"], a["altitudeMsl_ft"])
    assert (work / "py.csv").read_text().splitlines()[0] == (work / "cli.csv").read_text().splitlines()[0]


def test_mc_threads_do_not_change_the_result(batch):
    case, spec, _ = batch
    one = gnomon.mc(case, runs=12, seed=2, threads=1, dispersions=spec)
    two = gnomon.mc(case, runs=12, seed=2, threads=2, dispersions=spec)
    for name in one.dtype.names:
        if name != "wall_time_s":
            np.testing.assert_array_equal(one[name], two[name], err_msg=name)


def test_mc_bad_input(batch):
    case, spec, work = batch
    with pytest.raises(ValueError, match="nothing to disperse"):
        gnomon.mc(case, runs=3)
    with pytest.raises(FileNotFoundError, match="no such dispersions file"):
        gnomon.mc(case, runs=3, dispersions=work / "missing.ini")
    bad = work / "bad.ini"
    bad.write_text("[dispersion]\ninitial.altitude_ft = gaussian 3\n")
    with pytest.raises(ValueError, match=r"bad\.ini:2"):
        gnomon.mc(case, runs=3, dispersions=bad)
    with pytest.raises(ValueError, match="runs must be at least 1"):
        gnomon.mc(case, runs=0, dispersions=spec)
    with pytest.raises(TypeError):
        gnomon.mc(case, runs=2.5, dispersions=spec)


def test_mc_takes_the_dave_ml_and_list_dispersions_of_the_cli(tmp_path):
    # The same spec as gnomon mc: DAVE-ML <uncertainty> sampling, MODEL:ID offsets and list
    # components give the CLI's summary field for field.
    spec = tmp_path / "u.ini"
    spec.write_text("[dispersion]\ndml_uncertainty = cannonball_uncertain_aero:CD_scale\n"
                    "cannonball_uncertain_aero:CD_table = normal 0.01\n"
                    "initial.velocity_ned_ft_s[1] = normal 5\n")
    root = os.path.join(os.path.dirname(__file__), "..", "..")
    path = os.path.abspath(os.path.join(root, "cases", "examples", "cannonball_uncertain.case"))
    case = gnomon.load_case(path).replace(end_time_s=2)
    ours = gnomon.mc(case, runs=12, seed=3, threads=2, dispersions=spec)
    subprocess.run([CLI, "mc", path, "--runs", "12", "--seed", "3", "--dispersions", str(spec),
                    "--set", "case.end_time_s=2", "--out", str(tmp_path / "u.h5")], check=True,
                   capture_output=True, cwd=tmp_path)
    with h5py.File(tmp_path / "u.h5") as f:
        theirs = f["summary"][()]
    assert list(ours.dtype.names) == list(theirs.dtype.names)
    for name in ("cannonball_uncertain_aero:CD_scale", "cannonball_uncertain_aero:CD_table",
                 "initial.velocity_ned_ft_s[1]", "altitudeMsl_ft", "longitude_deg"):
        np.testing.assert_array_equal(ours[name], theirs[name], err_msg=name)
    assert ours["cannonball_uncertain_aero:CD_scale"][0] == 1.0
