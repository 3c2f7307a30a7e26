source "$(dirname "$0")/lib.sh"

expect_fail 2 'no bundled case of that name' -- run atmos_99
expect_fail 2 'nope.case: no such case file' -- run ./nope.case
expect_fail 2 'unrecognised option|unrecognized option' -- run atmos_01 --frobnicate
expect_fail 2 'unknown command' -- frobnicate
expect_fail 2 '--units' -- run atmos_01 --units imperial
expect_fail 2 '--rtol must be a positive number' -- run atmos_01 --rtol 0
expect_fail 2 '--rtol must be a positive number' -- run atmos_01 --rtol nan
expect_fail 2 'more than 1e9 steps' -- run atmos_01 --solver arkode-erk --dt 1e-12
expect_fail 2 '^gnomon run: --dt: cvode-bdf chooses its own steps; a fixed step needs --solver arkode-erk or arkode-esdirk or radau5 or erk-compensated$' -- run atmos_01 --dt 0.1
# A Butcher table is checked as an option, before ARKODE could print its own complaint.
expect_fail 2 '^gnomon run: --table: "ARKODE_NOPE" is not a table of arkode-erk \(valid: ARKODE_HEUN_EULER_2_1_2, .*ARKODE_FEHLBERG_13_7_8, .*\)$' -- run atmos_01 --solver arkode-erk --table ARKODE_NOPE
expect_fail 2 '^gnomon run: --table: "ARKODE_DORMAND_PRINCE_7_4_5" is not a table of arkode-esdirk \(valid: ARKODE_SDIRK_2_1_2, ' -- run atmos_01 --solver arkode-esdirk --table ARKODE_DORMAND_PRINCE_7_4_5
expect_fail 2 '^gnomon run: --table: cvode-bdf takes no Butcher table' -- run atmos_01 --table ARKODE_FEHLBERG_13_7_8
expect_fail 2 '^gnomon run: --table: ARKODE_KNOTH_WOLKE_3_3 has no embedded method: erk-compensated takes it with --dt only$' -- run atmos_01 --solver erk-compensated --table ARKODE_KNOTH_WOLKE_3_3

# The sphere dropped past the ground falls through the planet's centre at t = 897 s, where
# gravity has no limit: CVODE either collapses its step ("t + h = t", its warnings counted into
# the one error line, never printed raw) or runs out of steps, by how the position's error
# weights round there; either way one line, exit 1, and the rows so far kept aside.
err=$("$GNOMON" run atmos_01 --end 1000 -o out/past.csv 2>&1 >/dev/null)
rc=$?
if [ "$rc" -ne 1 ] || [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ] || [ ! -s out/past.csv.partial ] ||
   ! printf '%s' "$err" | grep -q -E 'cvode-bdf: (CVode failed at t = 897\.[0-9]+: .*; [0-9]+ solver warnings before it, the first: CVode: Internal t = 897\.[0-9]+ and h = .* are such that t \+ h = t|more than max_steps = [0-9]+ steps without reaching the next output time, at t = 897\.[0-9]+; [0-9]+ rows so far kept in out/past\.csv\.partial, out/past\.csv not replaced)'; then
  echo "FAIL: past the ground (exit $rc): $err"; fails=$((fails + 1))
else
  echo "ok: past the ground -> $rc: $err"
fi
rm -rf out

printf '[case]\ntitle = broken\nend_time_s = 30\n[initial]\nlatitude_deg = 0\nlongitude_deg = 0\naltitude_ft = 1x\n' > bad_value.case
expect_fail 2 'bad_value.case:7: altitude_ft: "1x" is not a finite number' -- run bad_value.case

printf '[case]\ntitle = t\nend_time_s = 30\nfrobs = 2\n[initial]\nlatitude_deg = 0\nlongitude_deg = 0\naltitude_ft = 1\n[vehicle]\nfile = vehicles/brick.vehicle\naero_model = none\ninertia_model = brick_inertia.dml\n' > unknown_key.case
expect_fail 2 'unknown_key.case:4: frobs: unknown key in \[case\]' -- run unknown_key.case

printf '[case]\ntitle = t\nend_time_s = 30\n' > missing.case
expect_fail 2 'missing.case: \[initial\]: missing required key latitude_deg' -- run missing.case

printf '[case]\ntitle = t\nend_time_s = 30\n[initial]\nlatitude_deg = 0\nlongitude_deg = 0\naltitude_ft = 1\n[vehicle]\nfile = vehicles/brick.vehicle\naero_model = none\ninertia_model = nothere.dml\n' > missing_model.case
expect_fail 2 'nothere.dml' -- run missing_model.case

touch blocker
expect_fail 2 'blocker is not a directory' -- run atmos_01 --output blocker/x.csv
# Output is renamed into place, so it must never be pointed at something that is not a regular
# file: a symbolic link to a device stands in for /dev/null here, which a test must not touch.
ln -s /dev/zero devlink
expect_fail 2 'not a regular file' -- run atmos_01 --output devlink
[ -L devlink ] || { echo "FAIL: the link was replaced"; fails=$((fails + 1)); }
finish
