# gnomon linearize as a user meets it: the JSON keys the docs promise, the CSV layout, and a
# one-line error with exit status 2 for each kind of bad input.
set -u
fail=0
check_error() {  # EXPECTED-TEXT ARGS...
  local want=$1; shift
  local err; err=$("$GNOMON" linearize "$@" 2>&1 >/dev/null); local rc=$?
  local lines; lines=$(printf '%s\n' "$err" | wc -l)
  if [ $rc -ne 2 ] || [ "$lines" -ne 1 ] || [[ "$err" != *"$want"* ]]; then
    echo "FAIL: linearize $* -> rc $rc, $lines lines: $err"; fail=1
  fi
}
check_error '--states: unknown state "nope"' atmos_11 --states nope
check_error '--inputs: unknown input "flaps"' atmos_11 --inputs flaps
check_error '--outputs: unknown output "bogus"' atmos_11 --outputs altitudeMsl_ft,bogus
check_error '--at: 200' atmos_11 --at 200
check_error '--at: nan' atmos_11 --at nan
check_error '--at: -1' atmos_11 --at -1
check_error '--format: "xml"' atmos_11 --format xml
check_error '--response: "zz=1"' atmos_11 --response zz=1
check_error '--response: "x" in "u=x"' atmos_11 --response u=x
check_error '--states: empty name' atmos_11 --states u,,w
check_error 'no_such_case' no_such_case
json=$("$GNOMON" linearize atmos_11 --format json) || { echo "FAIL: json run"; fail=1; }
printf '%s' "$json" | /usr/bin/python3 -c '
import json, sys
d = json.load(sys.stdin)
for k in ("states", "inputs", "outputs", "A", "B", "C", "D", "modes"):
    assert k in d, k
n, m, p = len(d["states"]), len(d["inputs"]), len(d["outputs"])
assert n == 12 and m == 4 and p == 12, (n, m, p)
assert len(d["A"]) == n and all(len(r) == n for r in d["A"])
assert len(d["B"]) == n and all(len(r) == m for r in d["B"])
names = [x["name"] for x in d["modes"]]
for want in ("short period", "phugoid", "Dutch roll", "roll subsidence", "spiral"):
    assert want in names, (want, names)
for mode in d["modes"]:
    assert set(mode) == {"name", "eigenvalue", "damping", "frequency_rad_s", "period_s",
                         "time_to_half_or_double_s"}, mode
' || { echo "FAIL: JSON layout"; fail=1; }
head=$("$GNOMON" linearize atmos_11 --format csv | head -1)
[ "$head" = "matrix,row,row_unit,column,column_unit,value" ] || { echo "FAIL: CSV header $head"; fail=1; }
out=$(mktemp -d)
"$GNOMON" linearize atmos_11 --states nope --output "$out/lin.json" 2>/dev/null
[ -z "$(ls -A "$out")" ] || { echo "FAIL: a failed linearize left files in $out"; fail=1; }
rm -rf "$out"
[ $fail -eq 0 ] && echo "ok: gnomon linearize"
exit $fail
