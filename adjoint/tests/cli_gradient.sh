# gnomon gradient as a user meets it: a result file, and bad input as one line, exit 2, no file.
source "$(dirname "$0")/../../tests/cli/lib.sh"

expect_fail 2 '^gnomon gradient: --objective frob_ft@1: no column .frob_ft. in gnomon run.s output of atmos_09$' -- \
  gradient atmos_09 --objective frob_ft@1 --params initial.altitude_ft
expect_fail 2 '^gnomon gradient: --objective altitudeMsl_ft@31: t = 31 s is outside the run \(0 to 30' -- \
  gradient atmos_09 --objective altitudeMsl_ft@31 --params initial.altitude_ft
expect_fail 2 '^gnomon gradient: --objective altitudeMsl_ft@-2: t = -2 s is outside the run' -- \
  gradient atmos_09 --objective altitudeMsl_ft@-2 --params initial.altitude_ft
expect_fail 2 '^gnomon gradient: --params .*frob' -- \
  gradient atmos_09 --objective altitudeMsl_ft@1 --params initial.frob_ft
expect_fail 2 '^gnomon gradient: --params cannonball_aero:nope: .*no variable .nope.' -- \
  gradient atmos_09 --objective altitudeMsl_ft@1 --params cannonball_aero:nope
expect_fail 2 '^gnomon gradient: --objective: give COLUMN@TIME$' -- \
  gradient atmos_09 --params initial.altitude_ft
expect_fail 2 '^gnomon gradient: --objective longitude_deg@stop: the run of atmos_09 does not stop' -- \
  gradient atmos_09 --objective longitude_deg@stop --params cannonball_aero:CD
expect_fail 2 '^gnomon gradient: --solver radau5: the adjoint is CVODES' -- \
  gradient atmos_09 --objective altitudeMsl_ft@1 --params initial.altitude_ft --solver radau5

# A result: one line per parameter after the header, the cannonball's drag lowering its apex.
mkdir -p out
if "$GNOMON" gradient atmos_09 --objective altitudeMsl_ft@12 \
     --params 'cannonball_aero:CD,initial.altitude_ft' -o out/g.csv > out/summary.txt &&
   [ "$(wc -l < out/g.csv)" -eq 3 ] &&
   awk -F, 'NR == 2 && $1 == "cannonball_aero:CD" && $2 < 0 {ok = 1} END {exit !ok}' out/g.csv; then
  echo "ok: gradient of case 9"
else
  echo "FAIL: gradient of case 9: $(cat out/summary.txt out/g.csv 2>&1)"; fails=$((fails + 1))
fi
# Case 13.1 re-trims by a DAVE-ML parameter without --hold-trim, and holds the trim with it:
# CZ0's point at the trim lowers the held altitude at 20 s by tens of metres (less lift, no
# re-trim), while the re-trimmed aircraft flies nearly the same path.
if "$GNOMON" gradient atmos_13p1 --objective altitudeMsl_m@20 --units si \
     --params 'F16_aero:CZ0_table_def[3]' -o out/r.csv > /dev/null &&
   "$GNOMON" gradient atmos_13p1 --objective altitudeMsl_m@20 --units si --hold-trim \
     --params 'F16_aero:CZ0_table_def[3]' -o out/h.csv > /dev/null &&
   awk -F, 'NR == 2 {r = $2} END {exit !(r * r < 100)}' out/r.csv &&
   awk -F, 'NR == 2 {h = $2} END {exit !(h < -10)}' out/h.csv; then
  echo "ok: gradient of case 13.1, re-trimmed and held"
else
  echo "FAIL: gradient of case 13.1: $(cat out/r.csv out/h.csv 2>&1)"; fails=$((fails + 1))
fi
# Case 17 by DAVE-ML parameters across burnout and staging: more stage-1 thrust, higher at
# 190 s; more drag, lower.
if "$GNOMON" gradient atmos_17 --objective altitudeMsl_m@190 --units si \
     --params 'twostage_prop:stg1maxThrust,twostage_aero:CD_table_def[5]' -o out/r17.csv \
     > out/summary17.txt &&
   grep -q '3 segment(s)' out/summary17.txt &&
   awk -F, 'NR == 2 && $2 > 0 {a = 1} NR == 3 && $2 < 0 {b = 1} END {exit !(a && b)}' out/r17.csv
then
  echo "ok: gradient of case 17 by DAVE-ML parameters across its events"
else
  echo "FAIL: gradient of case 17: $(cat out/summary17.txt out/r17.csv 2>&1)"; fails=$((fails + 1))
fi
rm -rf out
finish
