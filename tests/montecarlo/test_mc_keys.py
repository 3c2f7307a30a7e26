"""gnomon mc on list-key components, turbulence.seed = per_run, the wind table's scale and event
times, read back with h5py. Expected values come from the case's physics at t = 0 (the run's
first output row), not from the engine."""
import csv
import math
import os
import re
import subprocess

import h5py
import numpy as np
import pytest

GNOMON = os.environ.get("GNOMON", "build/gnomon")
ROOT = os.environ.get("GNOMON_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))


def gnomon(*args, cwd, check=True):
    p = subprocess.run([GNOMON, *args], cwd=cwd, capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"gnomon {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p


def first_rows(path):
    """The summary and every run's first trajectory row as a dict of columns."""
    with h5py.File(path, "r") as f:
        s = f["summary"][()]
        cols = [c.decode() for c in f["trajectories"].attrs["columns"]]
        first = {int(k[4:]): dict(zip(cols, f["trajectories"][k][0])) for k in f["trajectories"]}
    return s, first


def test_list_components_are_dispersed_one_by_one(tmp_path):
    (tmp_path / "v.ini").write_text(
        "[dispersion]\ninitial.velocity_ned_ft_s[0] = normal 10\n"
        "initial.velocity_ned_ft_s[2] = uniform -5 5\n")
    n = 301
    gnomon("mc", "atmos_01", "--runs", str(n), "--dispersions", "v.ini", "--end", "0.1",
           "--trajectories", "all", "--out", "v.h5", "-q", cwd=tmp_path)
    s, first = first_rows(tmp_path / "v.h5")
    north, down = s["initial.velocity_ned_ft_s[0]"], s["initial.velocity_ned_ft_s[2]"]
    assert north[0] == 0.0 and down[0] == 0.0  # the case's "0 0 0"
    for k in range(n):
        # The sphere starts with exactly its sampled velocity over the ground; the middle
        # component keeps the case's 0.
        assert first[k]["feVelocity_ft_s_X"] == pytest.approx(north[k], abs=1e-9)
        assert first[k]["feVelocity_ft_s_Y"] == pytest.approx(0.0, abs=1e-9)
        assert first[k]["feVelocity_ft_s_Z"] == pytest.approx(down[k], abs=1e-9)
    m = n - 1
    assert abs(north[1:].mean()) < 5 * 10 / math.sqrt(m)
    assert abs(north[1:].std(ddof=1) - 10) < 5 * 10 / math.sqrt(2 * m)
    assert down.min() >= -5 and down.max() <= 5
    sd_u = 10 / math.sqrt(12)
    assert abs(down[1:].std(ddof=1) - sd_u) < 5 * sd_u * math.sqrt(0.8 / m) / 2


def test_turbulence_seed_per_run_is_the_runs_own_seed(tmp_path):
    (tmp_path / "t.ini").write_text("[dispersion]\nturbulence.seed = per_run\n")
    args = ["--dispersions", "t.ini", "--end", "2"]
    gnomon("mc", "f16_turbulence", "--runs", "4", "--seed", "11", *args, "--out", "t.h5", "-q",
           cwd=tmp_path)
    with h5py.File(tmp_path / "t.h5", "r") as f:
        s = f["summary"][()]
    assert s["turbulence.seed"][0] == 1.0  # the case's own seed
    assert list(s["turbulence.seed"][1:]) == [float(int(x) >> 11) for x in s["seed"][1:]]
    assert len(set(s["altitudeMsl_ft"])) == 4  # four different gust histories
    # Run 2 is the case run alone with that seed, bit for bit.
    seed2 = str(int(s["turbulence.seed"][2]))
    gnomon("run", "f16_turbulence", "--end", "2", "--set", "turbulence.seed=" + seed2, "-q",
           "-o", "alone.csv", cwd=tmp_path)
    with open(tmp_path / "alone.csv") as f:
        rows = list(csv.reader(f))
    for name, value in zip(rows[0], rows[-1]):
        assert s[name][2] == float(value), name


def test_wind_table_scale_scales_the_profile(tmp_path):
    # A sphere at rest over the ground in a 10 kt easterly-blowing table wind: its true
    # airspeed at t = 0 is the wind's, 10 kt times the run's scale.
    (tmp_path / "wind.csv").write_text(
        "altitude_ft,wind_north_kt,wind_east_kt,wind_down_kt\n0,0,10,0\n40000,0,10,0\n")
    case = open(os.path.join(ROOT, "cases", "atmos_06.case")).read()
    case += "\n[environment]\nwind_table = wind.csv\nwind_table_scale = 1\n"
    (tmp_path / "w.case").write_text(case)
    (tmp_path / "w.ini").write_text("[dispersion]\nenvironment.wind_table_scale = normal 0.2\n")
    gnomon("mc", str(tmp_path / "w.case"), "--runs", "6", "--dispersions", "w.ini", "--end",
           "0.1", "--trajectories", "all", "--out", "w.h5", "-q", cwd=tmp_path)
    s, first = first_rows(tmp_path / "w.h5")
    assert s["environment.wind_table_scale"][0] == 1.0
    for k in range(6):
        scale = s["environment.wind_table_scale"][k]
        assert first[k]["trueAirspeed_nmi_h"] == pytest.approx(10 * abs(scale), rel=1e-9)
    assert len(set(s["environment.wind_table_scale"])) == 6


def test_event_time_dispersion_moves_the_event(tmp_path):
    (tmp_path / "e.ini").write_text("[dispersion]\nevent.altitude_step.time_s = uniform 1 2\n")
    gnomon("mc", "atmos_13p1", "--runs", "4", "--dispersions", "e.ini", "--end", "2.5",
           "--rtol", "1e-6", "--atol", "1e-6", "--out", "e.h5", "-q", cwd=tmp_path)
    with h5py.File(tmp_path / "e.h5", "r") as f:
        s = f["summary"][()]
    # Run 0 keeps the case's 5 s, beyond the end: the step never fires.
    assert s["event.altitude_step.time_s"][0] == 5.0
    assert math.isnan(s["event.altitude_step.fired_at_s"][0])
    t = s["event.altitude_step.time_s"][1:]
    assert np.all((t >= 1) & (t <= 2))
    assert np.array_equal(s["event.altitude_step.fired_at_s"][1:], t)


@pytest.mark.parametrize("case, text, message", [
    ("atmos_01", "initial.velocity_ned_ft_s[3] = normal 1",
     r"v.ini:2: initial.velocity_ned_ft_s\[3\]: the case's list \"0 0 0\" has 3 component"),
    ("atmos_01", "initial.velocity_ned_ft_s[x] = normal 1", r"v.ini:2: .*not a parameter name"),
    ("atmos_01", "initial.altitude_ft = per_run", r"v.ini:2: initial.altitude_ft: per_run"),
    ("f16_turbulence", "turbulence.seed = normal 3", r"v.ini:2: turbulence.seed: an integer key.*per_run"),
])
def test_bad_key_dispersions_are_one_line_and_exit_2(tmp_path, case, text, message):
    (tmp_path / "v.ini").write_text("[dispersion]\n" + text + "\n")
    p = gnomon("mc", case, "--runs", "3", "--dispersions", "v.ini", "--end", "0.1", cwd=tmp_path,
               check=False)
    assert p.returncode == 2, p.stderr
    assert p.stderr.count("\n") == 1, p.stderr
    assert re.search(message, p.stderr), p.stderr


def test_trajectories_of_chosen_runs_and_their_exports(tmp_path):
    (tmp_path / "s.ini").write_text("[dispersion]\ninitial.altitude_ft = normal 100\n")
    gnomon("mc", "atmos_01", "--runs", "5", "--dispersions", "s.ini", "--end", "1",
           "--trajectories", "3,1", "--export", "kml", "kml", "--export", "acmi", "tacview",
           "--out", "c.h5", "-q", cwd=tmp_path)
    with h5py.File(tmp_path / "c.h5", "r") as f:
        assert sorted(f["trajectories"].keys()) == ["run_1", "run_3"]
        rows = f["trajectories/run_3"][()]
        cols = [c.decode() for c in f["trajectories"].attrs["columns"]]
    assert sorted(os.listdir(tmp_path / "kml")) == ["atmos_01_run_1.kml", "atmos_01_run_3.kml"]
    assert sorted(os.listdir(tmp_path / "tacview")) == ["atmos_01_run_1.acmi",
                                                        "atmos_01_run_3.acmi"]
    # Run 3 alone, exported by gnomon run, is the same document.
    gnomon("run", "atmos_01", "--end", "1", "--mc-run", "3", "--dispersions", "s.ini", "-q",
           "-o", "r3.csv", "--export", "kml", "r3.kml", cwd=tmp_path)
    ours = (tmp_path / "kml" / "atmos_01_run_3.kml").read_text()
    theirs = (tmp_path / "r3.kml").read_text()
    # The placemark's name carries the run number; the track itself must be identical.
    def coords(text):
        return re.findall(r"<gx:coord>[^<]*</gx:coord>|<coordinates>[^<]*</coordinates>", text)
    assert coords(ours) and coords(ours) == coords(theirs)
    assert len(rows) == 11 and cols[0] == "time"


@pytest.mark.parametrize("args, message", [
    (["--trajectories", "7"], r"--trajectories: \"7\" is not none, all or a run number"),
    (["--trajectories", "x"], r"--trajectories: \"x\""),
    (["--export", "kml", "d"], r"--export needs the runs' rows"),
    (["--trajectories", "all", "--export", "svg", "d"], r"--export: "),
])
def test_bad_trajectory_and_export_options_exit_2(tmp_path, args, message):
    (tmp_path / "s.ini").write_text("[dispersion]\ninitial.altitude_ft = normal 100\n")
    p = gnomon("mc", "atmos_01", "--runs", "3", "--dispersions", "s.ini", "--end", "0.1", *args,
               cwd=tmp_path, check=False)
    assert p.returncode == 2, p.stderr
    assert p.stderr.count("\n") == 1, p.stderr
    assert re.search(message, p.stderr), p.stderr
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())
