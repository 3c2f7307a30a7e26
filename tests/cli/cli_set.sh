# --set SECTION.KEY=VALUE as a user meets it: the value replaces the file's (in any unit) and is
# checked as the file's own; bad settings are one-line errors naming the setting, exit 2.
source "$(dirname "$0")/lib.sh"

# The run ends where the override says, and the starting altitude is the overridden one.
if "$GNOMON" run atmos_01 -q --set case.end_time_s=2 --set initial.altitude_m=1000 \
    --units si -o short.csv; then
  last_t=$(tail -1 short.csv | cut -d, -f1)
  first_h=$(sed -n 2p short.csv | awk -F, -v col="$(head -1 short.csv | tr , '\n' |
    grep -n '^altitudeMsl_m$' | cut -d: -f1)" '{print $col}')
  if [ "$last_t" != "2" ] && [ "$last_t" != "2.0" ] && [ "$(printf '%.6f' "$last_t")" != "2.000000" ]; then
    echo "FAIL: --set case.end_time_s=2 ended at t = $last_t"; fails=$((fails + 1))
  elif [ "$(printf '%.6f' "$first_h")" != "1000.000000" ]; then
    echo "FAIL: --set initial.altitude_m=1000 started at altitude $first_h m"; fails=$((fails + 1))
  else
    echo "ok: --set end time and altitude (t_end $last_t, h0 $first_h m)"
  fi
else
  echo "FAIL: gnomon run with --set exited $?"; fails=$((fails + 1))
fi

expect_fail 2 'atmos_01.case: initial.altitude_ft = high: "high" is not a finite number' -- \
  run atmos_01 --set initial.altitude_ft=high
expect_fail 2 'atmos_01.case: initial.bogus_ft = 1: unknown key in \[initial\]' -- \
  run atmos_01 --set initial.bogus_ft=1
expect_fail 2 '--set: "initial.altitude_ft" is not SECTION.KEY=VALUE' -- \
  run atmos_01 --set initial.altitude_ft
expect_fail 2 'is not SECTION.KEY' -- run atmos_01 --set altitude_ft=3
expect_fail 2 'case.end_time_s = -1: .*end_time must be positive|end_time must be positive' -- \
  run atmos_01 --set case.end_time_s=-1

finish
