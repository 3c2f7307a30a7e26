# `gnomon help` and the case-file schema as a user meets them: the topics, the reference text,
# and a misspelt key or value refused with the schema's one-line message, exit 2.
source "$(dirname "$0")/lib.sh"

check_output() {  # DESCRIPTION PATTERN ARGS...: exits 0 and stdout matches PATTERN
  local what=$1 pattern=$2 out rc
  shift 2
  out=$("$GNOMON" "$@" 2>&1)
  rc=$?
  if [ "$rc" -ne 0 ]; then echo "FAIL: gnomon $* exited $rc"; fails=$((fails + 1)); return; fi
  if ! printf '%s\n' "$out" | grep -q -E -- "$pattern"; then
    echo "FAIL: gnomon $*: $what: no line matches '$pattern'"; fails=$((fails + 1)); return
  fi
  echo "ok: gnomon $*: $what"
}

check_output "lists the case-file topic" '^  case-file ' help
check_output "still lists the commands" '^  run CASE ' help
check_output "prints the [vehicle] section" '^\[vehicle\]  \(required\)$' help case-file
check_output "prints a quantity with its units" \
  '^  altitude_UNIT +number; UNIT ft, m, km, nmi +required$' help case-file
check_output "prints a vehicle-type key" '^  file .*\(only with type = file\)' \
  help case-file
check_output "prints markdown tables" '^\| `body_rate_frame` \| `eci`, `ecef`, `ned`, `wander_azimuth` \|' \
  help case-file --markdown
expect_fail 2 '^gnomon help: unknown topic "cases" \(topics: case-file\)$' -- help cases
expect_fail 2 '^gnomon help: unknown option "--html"' -- help case-file --html

good='[case]\ntitle = t\nend_time_s = 1\n[initial]\nlatitude_deg = 0\nlongitude_deg = 0\naltitude_ft = 1000\n[vehicle]\nfile = vehicles/brick.vehicle\naero_model = none\ninertia_model = brick_inertia.dml\n'
printf "$good" | sed 's/^altitude_ft/altitud_ft/' > misspelt.case
expect_fail 2 'misspelt.case:7: altitud_ft: unknown key in \[initial\]; did you mean altitude_ft\?$' \
  -- run misspelt.case
printf "$good" | sed 's/^altitude_ft/altitude_yd/' > unit.case
expect_fail 2 'unit.case:7: altitude_yd: "yd" is not a unit of altitude \(altitude_ft, altitude_m, altitude_km or altitude_nmi\)$' \
  -- run unit.case
printf "${good}coast_time_s = 3\n" > other_type.case
expect_fail 2 'other_type.case:12: coast_time_s: not a key for .*vehicles/brick.vehicle \(name, MODEL_model, MODEL_override\)$' \
  -- run other_type.case
printf "${good}[solver]\nmethod = rk4\n" > method.case
expect_fail 2 'method.case:13: method: "rk4" is not one of cvode-bdf, cvode-adams, arkode-erk, arkode-esdirk, ida, radau5, erk-compensated$' \
  -- run method.case
printf "${good}[solvers]\n" > section.case
expect_fail 2 'section.case:12: \[solvers\]: unknown section \(known: \[case\], \[initial\],' \
  -- run section.case
printf "$good" > good.case
expect_fail 2 'good.case: initial.latitude_dg = 1: "dg" is not a unit of latitude' \
  -- run good.case --set initial.latitude_dg=1
finish
