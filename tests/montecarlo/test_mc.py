"""gnomon mc end to end, read back with h5py (run: GNOMON=build/gnomon pytest test_mc.py)."""
import csv
import math
import os
import re
import signal
import subprocess
import time

import h5py
import numpy as np
import pytest

GNOMON = os.environ.get("GNOMON", "build/gnomon")
MPIRUN = os.environ.get("MPIRUN", "")

SPHERE = """[dispersion]
initial.altitude_ft = normal 100
initial.longitude_deg = normal 0.01
initial.latitude_deg = uniform 10 20
[correlation]
initial.altitude_ft initial.longitude_deg = 0.5
"""


def gnomon(*args, cwd, check=True):
    p = subprocess.run([GNOMON, *args], cwd=cwd, capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"gnomon {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p


@pytest.fixture
def work(tmp_path):
    (tmp_path / "sphere.ini").write_text(SPHERE)
    return tmp_path


def summary(path):
    with h5py.File(path, "r") as f:
        return f["summary"][()], dict(f.attrs)


def same_except_wall_time(a, b):
    assert a.dtype == b.dtype
    for name in a.dtype.names:
        if name == "wall_time_s":
            continue
        x, y = a[name], b[name]
        if x.dtype.kind == "f":
            assert np.array_equal(x, y, equal_nan=True), name
        else:
            assert np.array_equal(x, y), name


def last_csv_row(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], [float(v) for v in rows[-1]], rows


def test_one_and_two_threads_give_identical_datasets(work):
    for t in ("1", "2"):
        gnomon("mc", "atmos_01", "--runs", "24", "--seed", "9", "--dispersions", "sphere.ini",
               "--end", "3", "--threads", t, "--out", f"t{t}.h5", "-q", cwd=work)
    a, attrs_a = summary(work / "t1.h5")
    b, attrs_b = summary(work / "t2.h5")
    same_except_wall_time(a, b)
    assert attrs_a == attrs_b
    assert list(a["run"]) == list(range(24))
    assert len(set(a["seed"])) == 24
    assert attrs_a["n_failed"] == 0
    # The CSV beside it holds the same rows.
    with open(work / "t1.csv") as f:
        rows = list(csv.DictReader(f))
    assert [float(r["altitudeMsl_ft"]) for r in rows] == list(a["altitudeMsl_ft"])


def test_run_zero_is_the_nominal_run_and_mc_run_reproduces_a_row(work):
    gnomon("mc", "atmos_01", "--runs", "8", "--seed", "5", "--dispersions", "sphere.ini",
           "--end", "3", "--out", "b.h5", "-q", cwd=work)
    s, _ = summary(work / "b.h5")
    gnomon("run", "atmos_01", "--end", "3", "-q", "-o", "nominal.csv", cwd=work)
    names, last, _ = last_csv_row(work / "nominal.csv")
    for name, value in zip(names, last):
        assert s[name][0] == value, name
    assert s["initial.altitude_ft"][0] == 30000.0
    for k in (3, 7):
        gnomon("run", "atmos_01", "--end", "3", "-q", "-o", f"run{k}.csv", "--mc-seed", "5",
               "--mc-run", str(k), "--dispersions", "sphere.ini", cwd=work)
        names, last, rows = last_csv_row(work / f"run{k}.csv")
        for name, value in zip(names, last):
            assert s[name][k] == value, (k, name)
        # The dispersed altitude is where the run started (ft -> m -> ft round trip).
        first = dict(zip(names, (float(v) for v in rows[1])))
        assert first["altitudeMsl_ft"] == pytest.approx(s["initial.altitude_ft"][k], abs=1e-6)
        assert first["latitude_deg"] == pytest.approx(s["initial.latitude_deg"][k], abs=1e-9)


def test_samples_have_the_requested_moments(work):
    n = 400
    gnomon("mc", "atmos_01", "--runs", str(n), "--dispersions", "sphere.ini", "--end", "0.5",
           "--out", "stats.h5", "-q", cwd=work)
    s, _ = summary(work / "stats.h5")
    assert np.all(s["status"] == b"ok")
    h = s["initial.altitude_ft"][1:]
    lon = s["initial.longitude_deg"][1:]
    lat = s["initial.latitude_deg"][1:]
    m = len(h)
    # Bounds of 5 standard errors: mean sigma/sqrt(m), sd sigma/sqrt(2m) (normal),
    # uniform sd error sigma*sqrt(0.8/m)/2, correlation (1 - rho^2)/sqrt(m).
    assert abs(h.mean() - 30000) < 5 * 100 / math.sqrt(m)
    assert abs(h.std(ddof=1) - 100) < 5 * 100 / math.sqrt(2 * m)
    assert abs(lon.mean()) < 5 * 0.01 / math.sqrt(m)
    sd_u = 10 / math.sqrt(12)
    assert abs(lat.mean() - 15) < 5 * sd_u / math.sqrt(m)
    assert abs(lat.std(ddof=1) - sd_u) < 5 * sd_u * math.sqrt(0.8 / m) / 2
    assert lat.min() >= 10 and lat.max() <= 20
    rho = np.corrcoef(h, lon)[0, 1]
    assert abs(rho - 0.5) < 5 * (1 - 0.25) / math.sqrt(m)
    # Each run started at its own altitude: a drop from rest without drag falls g t^2 / 2 in
    # 0.5 s. Effective gravity at 10-20 deg latitude is 9.780-9.786 m/s^2 at sea level, less the
    # free-air 3.09e-6 /s^2 per m over 9144 m: 9.752-9.758 m/s^2, 31.99-32.01 ft/s^2.
    fall = s["initial.altitude_ft"] - s["altitudeMsl_ft"]
    assert np.all((fall > 0.5 * 31.95 * 0.25) & (fall < 0.5 * 32.05 * 0.25))


def test_the_case_files_own_sections_and_a_file_that_replaces_them(work, tmp_path):
    root = os.environ.get("GNOMON_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))
    text = open(os.path.join(root, "cases", "atmos_01.case")).read()
    (work / "drop.case").write_text(text + "\n" + SPHERE)
    gnomon("mc", "drop.case", "--runs", "6", "--end", "1", "--out", "own.h5", "-q", cwd=work)
    gnomon("mc", "atmos_01", "--runs", "6", "--end", "1", "--dispersions", "sphere.ini",
           "--out", "file.h5", "-q", cwd=work)
    a, _ = summary(work / "own.h5")
    b, _ = summary(work / "file.h5")
    same_except_wall_time(a, b)
    # --dispersions replaces the case's sections.
    (work / "one.ini").write_text("[dispersion]\ninitial.altitude_ft = normal 1\n")
    gnomon("mc", "drop.case", "--runs", "2", "--end", "1", "--dispersions", "one.ini",
           "--out", "one.h5", "-q", cwd=work)
    c, _ = summary(work / "one.h5")
    assert "initial.latitude_deg" not in c.dtype.names
    # A single run ignores both sections.
    gnomon("run", "drop.case", "--end", "1", "-q", "-o", "single.csv", cwd=work)


def test_a_failed_trim_fails_only_its_run(work):
    # At this airspeed the F-16 trims at 40 000 ft and cannot at 50 000 ft (the trim needs more
    # than full throttle: `gnomon run atmos_13p1 --set initial.altitude_ft=50000`).
    (work / "high.ini").write_text("[dispersion]\ninitial.altitude_ft = uniform 10000 70000\n")
    p = gnomon("mc", "atmos_13p1", "--runs", "12", "--dispersions", "high.ini", "--end", "1",
               "--rtol", "1e-6", "--atol", "1e-6", "--out", "trim.h5", "-q", cwd=work, check=False)
    s, attrs = summary(work / "trim.h5")
    failed = s["status"] == b"trim_failed"
    assert p.returncode == (1 if failed.any() else 0)
    assert attrs["n_failed"] == failed.sum()
    assert np.all(s["initial.altitude_ft"][failed] > 40000)
    assert np.all(s["initial.altitude_ft"][~failed] < 50000)
    assert all(b"[trim]: trim: " in m for m in s["message"][failed])
    assert np.all(s["status"][~failed] == b"ok")
    assert failed.any()


def test_failed_runs_are_recorded_and_the_batch_goes_on(work):
    (work / "bad.ini").write_text("[dispersion]\ninitial.latitude_deg = uniform 80 100\n")
    p = gnomon("mc", "atmos_01", "--runs", "30", "--dispersions", "bad.ini", "--end", "0.5",
               "--out", "f.h5", cwd=work, check=False)
    assert p.returncode == 1
    s, attrs = summary(work / "f.h5")
    over = s["initial.latitude_deg"] > 90
    assert over.sum() > 0 and (~over).sum() > 1
    assert attrs["n_failed"] == over.sum()
    assert np.all(s["status"][over] == b"input_rejected")
    assert all(b"latitude must be within +-90 deg" in m for m in s["message"][over])
    assert np.all(np.isnan(s["altitudeMsl_ft"][over]))
    assert np.all(s["status"][~over] == b"ok")
    assert f"{over.sum()} failed" in p.stdout


def test_trajectories_all_keeps_every_row(work):
    gnomon("mc", "atmos_01", "--runs", "3", "--dispersions", "sphere.ini", "--end", "1",
           "--trajectories", "all", "--out", "tr.h5", "-q", cwd=work)
    gnomon("run", "atmos_01", "--end", "1", "-q", "-o", "n.csv", cwd=work)
    names, _, rows = last_csv_row(work / "n.csv")
    want = np.array([[float(v) for v in r] for r in rows[1:]])
    with h5py.File(work / "tr.h5", "r") as f:
        assert [c.decode() for c in f["trajectories"].attrs["columns"]] == names
        assert np.array_equal(f["trajectories/run_0"][()], want)
        assert sorted(f["trajectories"].keys()) == ["run_0", "run_1", "run_2"]


def test_report_percentiles_agree_with_numpy_and_its_plots_exist(work):
    gnomon("mc", "atmos_01", "--runs", "40", "--dispersions", "sphere.ini", "--end", "1",
           "--trajectories", "all", "--report", "rep", "--out", "r.h5", "-q", cwd=work)
    s, _ = summary(work / "r.h5")
    with open(work / "rep" / "percentiles.csv") as f:
        rows = {r["quantity"]: r for r in csv.DictReader(f)}
    for name in ("initial.altitude_ft", "initial.latitude_deg", "altitudeMsl_ft",
                 "longitude_deg"):
        for p in (1, 50, 99):
            # numpy's default percentile is the same linear interpolation between order
            # statistics, computed independently here.
            assert float(rows[name][f"p{p}"]) == pytest.approx(np.percentile(s[name], p),
                                                               rel=1e-12), (name, p)
        assert int(rows[name]["runs"]) == 40
    page = (work / "rep" / "index.html").read_text()
    for png in ("hist_initial_altitude_ft.png", "footprint.png",
                "envelope_altitudeMsl_ft.png"):
        assert f'src="{png}"' in page
        assert (work / "rep" / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    p = gnomon("mc", "atmos_01", "--runs", "3", "--dispersions", "sphere.ini",
               "--report-outputs", "bogus_ft", "--report", "rep2", cwd=work, check=False)
    assert p.returncode == 2 and "--report-outputs: \"bogus_ft\"" in p.stderr


def test_a_killed_batch_resumes_to_the_uninterrupted_result(work):
    # A batch long enough to kill part of the way (each F-16 run re-trims).
    (work / "f16.ini").write_text("[dispersion]\ninitial.altitude_ft = normal 50\n"
                                  "event.altitude_step.time_s = uniform 4 6\n")
    args = ["mc", "atmos_13p1", "--runs", "60", "--dispersions", "f16.ini", "--rtol", "1e-6",
            "--atol", "1e-6", "--threads", "2", "-q"]
    gnomon(*args, "--out", "full.h5", cwd=work)
    journal = work / "part.h5.journal"
    proc = subprocess.Popen([GNOMON, *args, "--out", "part.h5"], cwd=work)
    full_size = (work / "full.h5.journal").stat().st_size
    deadline = time.time() + 60
    while time.time() < deadline and proc.poll() is None:
        if journal.exists() and journal.stat().st_size > full_size // 4:
            break
        time.sleep(0.01)
    assert proc.poll() is None, "the batch finished before it could be killed"
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert not (work / "part.h5").exists()
    # A different setting is refused, and the journal is left as it was.
    before = journal.stat().st_size
    p = gnomon(*args, "--out", "part.h5", "--seed", "2", "--resume", cwd=work, check=False)
    assert p.returncode == 2 and p.stderr.count("\n") == 1 and "other settings" in p.stderr
    assert journal.stat().st_size == before
    p = gnomon(*args[:-1], "--out", "part.h5", "--resume", cwd=work)
    m = re.search(r"\((\d+) computed, (\d+) from the journal\)", p.stdout)
    computed, resumed = int(m.group(1)), int(m.group(2))
    assert resumed > 0 and computed > 0 and computed + resumed == 60
    a, attrs_a = summary(work / "full.h5")
    b, attrs_b = summary(work / "part.h5")
    same_except_wall_time(a, b)
    assert attrs_a == attrs_b


@pytest.mark.skipif(not MPIRUN or MPIRUN.endswith("NOTFOUND"), reason="built without MPI")
def test_two_mpi_ranks_give_the_threaded_result(work):
    # atmos_13p1 re-trims every run, so the two ranks really share the work between them.
    (work / "f16.ini").write_text("[dispersion]\ninitial.altitude_ft = normal 50\n")
    args = ["mc", "atmos_13p1", "--runs", "16", "--dispersions", "f16.ini", "--end", "2",
            "--rtol", "1e-6", "--atol", "1e-6", "--threads", "1"]
    gnomon(*args, "--out", "threads.h5", "-q", cwd=work)
    p = subprocess.run([MPIRUN, "--allow-run-as-root", "--oversubscribe", "-np", "2", GNOMON,
                        *args, "--out", "mpi.h5"], cwd=work, capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 0, p.stderr
    assert "and 1 more MPI ranks" in p.stdout
    assert p.stdout.count("wrote") == 1  # rank 0 alone reports and writes
    a, attrs_a = summary(work / "threads.h5")
    b, attrs_b = summary(work / "mpi.h5")
    same_except_wall_time(a, b)
    assert attrs_a == attrs_b


@pytest.mark.parametrize("args, message", [
    (["--dispersions", "none.ini"], "none.ini: cannot open the dispersion file"),
    (["--dispersions", "syntax.ini"], "syntax.ini:2: initial.altitude_ft: expected 'normal SIGMA'"),
    (["--dispersions", "list.ini"], "list.ini:2: initial.velocity_ned_ft_s: the case's value"),
    (["--dispersions", "unknown.ini"], "initial.bogus_ft: the case .* does not give this key"),
    (["--dispersions", "pd.ini"], "pd.ini: \\[correlation\\]: the correlation matrix is not "
                                  "positive definite"),
    ([], "nothing to disperse"),
    (["--dispersions", "sphere.ini", "--trajectories", "some"], "--trajectories: \"some\""),
    (["--dispersions", "sphere.ini", "--runs", "0"], "--runs must be between"),
    (["--dispersions", "sphere.ini", "--resume"], "no journal to resume from"),
])
def test_bad_input_is_one_line_and_exit_2(work, args, message):
    (work / "syntax.ini").write_text("[dispersion]\ninitial.altitude_ft = normal\n")
    (work / "list.ini").write_text("[dispersion]\ninitial.velocity_ned_ft_s = normal 1\n")
    (work / "unknown.ini").write_text("[dispersion]\ninitial.bogus_ft = normal 1\n")
    (work / "pd.ini").write_text("[dispersion]\ninitial.altitude_ft = normal 1\n"
                                 "initial.latitude_deg = normal 1\n[correlation]\n"
                                 "initial.altitude_ft initial.latitude_deg = 1\n")
    full = ["mc", "atmos_01", "--runs", "3"]
    if "--runs" in args:
        full = ["mc", "atmos_01"]
    p = gnomon(*full, *args, cwd=work, check=False)
    assert p.returncode == 2, p.stderr
    assert p.stderr.count("\n") == 1, p.stderr
    assert re.search(message, p.stderr), p.stderr
    assert not (work / "out").exists() or not any((work / "out").iterdir())
