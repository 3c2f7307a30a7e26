#!/usr/bin/env bash
# The table of docs/conventions.md: the max key r of every F-16 case (11-16) under the conventions
# Gnomon uses, and under each alternative taken alone. Each alternative is made by editing a copy
# of the bundled case file and of the F-16 vehicle files it flies (vehicles/f16*.vehicle, which
# the copied case finds beside itself); nothing else changes.
#
# Usage: scripts/conventions_sensitivity.sh [BUILD_DIR]   (default build)
#        --write   replace the table between the markers in docs/conventions.md
set -euo pipefail
cd "$(dirname "$0")/.."
write=0
build=build
for a in "$@"; do
  case "$a" in
    --write) write=1 ;;
    *) build="$a" ;;
  esac
done
gnomon="$build/gnomon"
[ -x "$gnomon" ] || { echo "no $gnomon: build first" >&2; exit 2; }

cases=(11 12 13p1 13p2 13p3 13p4 15 16)
closed_loop="13p1 13p2 13p3 13p4 15 16"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# One alternative: "label|cases it applies to (all, loop or a list)|sed program for the case|sed
# program for the vehicle files".
alternatives=(
  "Gnomon's conventions (as bundled)|all||"
  "1. initial rates at rest in NED (sim_05)|all|s/^body_rate_frame = wander_azimuth/body_rate_frame = ned/|"
  "1. initial rates at rest in ECEF (sim_04)|all|s/^body_rate_frame = wander_azimuth/body_rate_frame = ecef/|"
  "1. initial rates at rest in ECI (sim_02)|all|s/^body_rate_frame = wander_azimuth/body_rate_frame = eci/|"
  "2. control law fed rates relative to NED|loop||s/^input\\.\\([pqr]b\\) = bodyAngularRateWrtEcef_/input.\\1 = bodyAngularRateWrtNed_/"
  "2. control law fed inertial rates (gyros)|loop||s/^input\\.\\([pqr]b\\) = bodyAngularRateWrtEcef_/input.\\1 = bodyAngularRate_/"
  "3. aero damping fed rates relative to NED|all||s/^input\\.\\([pqr]\\) = bodyAngularRateWrtEcef_/input.\\1 = bodyAngularRateWrtNed_/"
  "3. aero damping fed inertial rates|all||s/^input\\.\\([pqr]\\) = bodyAngularRateWrtEcef_/input.\\1 = bodyAngularRate_/"
  "4. LQR about the file's design point|loop|s/^autopilot_on = 1/autopilot_on = 1\\ntrimmed_alpha_deg = 2.653813535191715\\ntrimmed_pitch_deg = 2.653813535191715\\ntrimmed_keas_kt = 287.8088596053291/|"
  "5. 13.4 cross-track loop only from the side-step|13p4|s/^autopilot_on = 1/autopilot_on = 1\\ncross_track_feedback = 0/;s/^lateral_offset_ft = 2000/lateral_offset_ft = 2000\\ncross_track_feedback = 1/|"
  "6. 13.x command 287.98 KEAS instead of the trim KEAS|13p1 13p2 13p3 13p4|s/^altitude_command_ft = 10013/keas_command_kt = 287.98\\naltitude_command_ft = 10013/|"
)

score() {  # case file -> "r verdict"
  local out r
  out=$("$gnomon" validate "$1" 2>&1 || true)
  r=$(printf '%s\n' "$out" | sed -n 's/.*max key r = \([^ )]*\).*/\1/p' | tail -1)
  if printf '%s\n' "$out" | grep -q "INSIDE the envelope"; then echo "${r:-?} in"
  elif printf '%s\n' "$out" | grep -q "INCOMPLETE"; then echo "${r:-?} incomplete"
  else echo "${r:-?} out"; fi
}

table() {
  printf '| convention |'
  for c in "${cases[@]}"; do printf ' %s |' "$c"; done
  printf '\n|---|'
  for _ in "${cases[@]}"; do printf -- '---|'; done
  printf '\n'
  for alt in "${alternatives[@]}"; do
    IFS='|' read -r label applies program vehicle_program <<<"$alt"
    printf '| %s |' "$label"
    for c in "${cases[@]}"; do
      case "$applies" in
        all) ;;
        loop) [[ " $closed_loop " == *" $c "* ]] || { printf ' – |'; continue; } ;;
        *) [[ " $applies " == *" $c "* ]] || { printf ' – |'; continue; } ;;
      esac
      f="$tmp/atmos_$c.case"
      mkdir -p "$tmp/vehicles"
      for v in vehicles/f16*.vehicle; do
        if [ -n "$vehicle_program" ]; then sed "$vehicle_program" "$v" >"$tmp/$v"; else cp "$v" "$tmp/$v"; fi
      done
      if [ -n "$program" ]; then sed "$program" "cases/atmos_$c.case" >"$f"; else cp "cases/atmos_$c.case" "$f"; fi
      read -r r verdict <<<"$(score "$f")"
      r=$(printf '%.3g' "$r" 2>/dev/null || echo "$r")
      if [ "$verdict" = in ]; then printf ' %s |' "$r"; else printf ' **%s** |' "$r"; fi
    done
    printf '\n'
  done
}

if [ "$write" = 1 ]; then
  t="$tmp/table.md"
  table >"$t"
  /usr/bin/python3 - "$t" docs/conventions.md <<'EOF'
import sys
table = open(sys.argv[1]).read()
path = sys.argv[2]
doc = open(path).read()
a, b = "<!-- sensitivity -->", "<!-- /sensitivity -->"
i, j = doc.index(a) + len(a), doc.index(b)
open(path, "w").write(doc[:i] + "\n" + table + doc[j:])
EOF
  echo "wrote the table in docs/conventions.md"
else
  table
fi
