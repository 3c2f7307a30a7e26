# One malformed input of each kind Gnomon reads, and what it answers: one line on stderr, the
# documented exit status, no output file. `--markdown` prints the rows of the table in
# docs/reliability.md instead of ok lines, so the table is regenerated, not retyped;
# `--check-doc FILE` runs the checks and also fails when FILE's table differs from those rows.
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$(dirname "$0")/lib.sh"
markdown=0
doc=
[ "${1:-}" = "--markdown" ] && markdown=1
if [ "${1:-}" = "--check-doc" ]; then doc=${2:?--check-doc needs a file}; fi
rows=

# try AREA KIND STATUS PATTERN ARGS...: like expect_error, and a table row.
try() {
  local area=$1 kind=$2 want=$3 pattern=$4 err rc
  shift 4
  err=$("$GNOMON" "$@" 2>&1 >/dev/null)
  rc=$?
  if [ "$rc" -ne "$want" ]; then fail "$kind: gnomon $* exited $rc, expected $want: $err"; return; fi
  if [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ]; then fail "$kind: more than one line: $err"; return; fi
  if ! printf '%s' "$err" | grep -q -E -- "$pattern"; then
    fail "$kind: '$err' does not match '$pattern'"; return
  fi
  if [ -n "$(ls -A out 2>/dev/null | grep -v "\.partial$")" ]; then
    fail "$kind: left output: $(ls out)"; return
  fi
  # Double backticks: some answers quote `gnomon list` themselves. The source folder the binary
  # names (a model path) is written <source>, so the table does not depend on the checkout.
  local row
  row=$(printf '| %s | %s | ``gnomon %s`` | ``%s`` | %s |' "$area" "$kind" "$*" "${err//"$root"/<source>}" "$rc")
  rows+="$row"$'\n'
  if [ "$markdown" -eq 1 ]; then
    printf '%s\n' "$row"
  else
    ok "$kind -> $rc: $err"
  fi
}

# A DAVE-ML file: one variable, one calculation; `sed` below breaks it in one way each.
dml() {
  cat <<'XML'
<?xml version="1.0"?>
<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">
  <fileHeader name="t"/>
  <variableDef name="x" varID="x" units="nd" initialValue="1"/>
  <variableDef name="y" varID="y" units="nd">
    <calculation><math><apply><times/><ci>x</ci><cn>2</cn></apply></math></calculation>
  </variableDef>
  <breakpointDef bpID="bp"><bpVals>0 1 2</bpVals></breakpointDef>
  <variableDef name="z" varID="z" units="nd"/>
  <function name="f">
    <independentVarRef varID="x"/>
    <dependentVarRef varID="z"/>
    <functionDefn><griddedTableDef><breakpointRefs><bpRef bpID="bp"/></breakpointRefs>
      <dataTable>1, 2, 3</dataTable></griddedTableDef></functionDefn>
  </function>
</DAVEfunc>
XML
}
dml > good.dml
"$GNOMON" dml check good.dml > /dev/null || fail "the unbroken DAVE-ML file does not load"
dml | head -7 > truncated.dml
dml | sed 's/<ci>x</<ci>w</' > undefined.dml
dml | sed 's/1, 2, 3/1, 2, three/' > nonnumeric.dml
dml | sed 's/1, 2, 3/1, 2/' > count.dml
dml | sed 's/0 1 2/0 2 1/' > order.dml
dml | sed 's/<ci>x</<ci>y</' > cycle.dml
dml | sed 's/<ci>x</<ci>w\&#10;w</' > linebreak.dml
dml | sed 's/DAVEfunc/Model/g' > root.dml
truncate -s 65M huge.dml
bp=$(seq -s ' ' 0 3999)
dml | sed "s/0 1 2/$bp/; s/<bpRef bpID=\"bp\"\/>/&&/" > points.dml
try DAVE-ML "not well-formed XML (cut short)" 2 'truncated.dml:[0-9]+: malformed XML' dml check truncated.dml
try DAVE-ML "root element is not DAVEfunc" 2 'root.dml:2: the root element must be <DAVEfunc>' dml check root.dml
try DAVE-ML "undefined variable in MathML" 2 "undefined.dml:6: variable 'y' uses undefined variable 'w'" dml check undefined.dml
try DAVE-ML "non-numeric table value" 2 "nonnumeric.dml:14: non-numeric value 'three' in <dataTable>" dml check nonnumeric.dml
try DAVE-ML "table size does not match its breakpoints" 2 "count.dml:14: table 'f' has 2 values but its breakpoints need 3" dml check count.dml
try DAVE-ML "breakpoints not increasing" 2 "order.dml:8: breakpoints of 'bp' must increase strictly" dml check order.dml
try DAVE-ML "dependency cycle" 2 "cycle.dml:5: dependency cycle" dml check cycle.dml
try DAVE-ML "line break inside a quoted name" 2 "linebreak.dml:6: variable 'y' uses undefined variable 'w\\\\nw'" dml check linebreak.dml
# The DAVE-ML 2.0 constructs: ungridded tables, uncertainty, root.
dml2() {  # $1: body after the header, from line 4
  printf '<?xml version="1.0"?>\n<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">\n<fileHeader name="t"/>\n%s\n</DAVEfunc>\n' "$1"
}
ung() {  # $1: dataPoints, from line 7
  dml2 "<variableDef name=\"x\" varID=\"x\" units=\"nd\"/>
<variableDef name=\"w\" varID=\"w\" units=\"nd\"/>
<variableDef name=\"y\" varID=\"y\" units=\"nd\"/>
<ungriddedTableDef utID=\"U\">$1</ungriddedTableDef>
<function name=\"f\"><independentVarRef varID=\"x\"/><independentVarRef varID=\"w\"/><dependentVarRef varID=\"y\"/><functionDefn><ungriddedTableRef utID=\"U\"/></functionDefn></function>"
}
ung "<dataPoint>0 0 1</dataPoint><dataPoint>1 0 2</dataPoint>" > fewpoints.dml
ung "<dataPoint>0 0 1</dataPoint><dataPoint>1 0 2</dataPoint><dataPoint>0 1 3</dataPoint><dataPoint>1 0 4</dataPoint>" > duplicate.dml
unc() {  # a, b, c with normal uncertainties; $1 $2 inside a's and b's normalPDF
  dml2 "<variableDef name=\"a\" varID=\"a\" units=\"nd\" initialValue=\"1\"><uncertainty><normalPDF numSigmas=\"1\"><bounds>0.1</bounds>$1</normalPDF></uncertainty></variableDef>
<variableDef name=\"b\" varID=\"b\" units=\"nd\" initialValue=\"1\"><uncertainty><normalPDF numSigmas=\"1\"><bounds>0.1</bounds>$2</normalPDF></uncertainty></variableDef>
<variableDef name=\"c\" varID=\"c\" units=\"nd\" initialValue=\"1\"><uncertainty><normalPDF numSigmas=\"1\"><bounds>0.1</bounds></normalPDF></uncertainty></variableDef>"
}
unc '<correlation varID="nope" corrCoef="0.5"/>' '' > uncmissing.dml
unc '<correlation varID="b" corrCoef="0.9"/><correlation varID="c" corrCoef="0.9"/>' '<correlation varID="c" corrCoef="-0.9"/>' > psd.dml
dml2 '<variableDef name="x" varID="x" units="nd"/>
<variableDef name="y" varID="y" units="nd"><calculation><math><apply><root/><degree><cn>0</cn></degree><ci>x</ci></apply></math></calculation></variableDef>' > rootdegree.dml
try DAVE-ML "ungridded table with too few points" 2 "fewpoints.dml:7: ungridded table 'U' has 2 point\\(s\\) but a 2-dimensional table needs at least 3" dml check fewpoints.dml
try DAVE-ML "ungridded table with duplicate points" 2 "duplicate.dml:7: ungridded table 'U' has duplicate points 2 and 4" dml check duplicate.dml
try DAVE-ML "uncertainty correlated with a non-existent variable" 2 "uncmissing.dml:4: uncertainty correlates with 'nope', which is not a defined variable or table" dml check uncmissing.dml
try DAVE-ML "correlation matrix not positive semidefinite" 2 "psd.dml:4: the correlation matrix is not positive semidefinite" dml check psd.dml
try DAVE-ML "root degree not positive" 2 "rootdegree.dml:5: the <degree> of <root> must be a positive number, not 0" dml check rootdegree.dml
try DAVE-ML "file over 64 MiB" 2 'huge.dml: 68157440 bytes is too large for a DAVE-ML file \(limit 64 MiB\)' dml check huge.dml
try DAVE-ML "table over 10 million points" 2 "points.dml:13: table 'f' \(4000 x 4000\) has more than 10000000 points" dml check points.dml
try DAVE-ML "missing file" 2 'absent.dml: cannot open the file' dml check absent.dml
try DAVE-ML "a folder" 2 '\.: is a directory' dml check .

# Case files.
good_case='[case]\ntitle = t\nend_time_s = 1\n[initial]\nlatitude_deg = 0\nlongitude_deg = 0\naltitude_ft = 1000\n[vehicle]\nfile = vehicles/brick.vehicle\naero_model = none\ninertia_model = brick_inertia.dml\n'
printf "$good_case" > good.case
"$GNOMON" run good.case -q -o out/good.csv || fail "the unbroken case file does not run"
rm -rf out
printf "$good_case" | sed 's/altitude_ft = 1000/altitude_ft = 1x/' > value.case
printf "$good_case" | sed 's/^title = t/title = t\nspeed = 3/' > unknown.case
printf "$good_case" | sed '/latitude_deg/d' > missing.case
printf "$good_case" | sed 's/^\[vehicle\]/[case]/' > twice.case
printf "$good_case" | sed 's/^altitude_ft/altitude_m = 300\naltitude_ft/' > units.case
printf "$good_case" | sed 's/latitude_deg = 0/latitude_deg = 91/' > latitude.case
printf "$good_case" | sed 's/brick_inertia/nothere/' > model.case
printf "$good_case" | sed 's/^title = t/title t/' > syntax.case
printf "${good_case}[environment]\natmosphere = us1962\n" > atmosphere.case
printf '[case]\ntitle = \0t\n' > binary.case
truncate -s 2M huge.case
try "case file" "value is not a number" 2 'value.case:7: altitude_ft: "1x" is not a finite number' run value.case
try "case file" "unknown key" 2 'unknown.case:3: speed: unknown key in \[case\]' run unknown.case
try "case file" "missing required key" 2 'missing.case: \[initial\]: missing required key latitude_deg' run missing.case
try "case file" "section given twice" 2 'twice.case:8: section \[case\] appears twice' run twice.case
try "case file" "a quantity in two units" 2 'units.case:7: altitude_m: the same quantity is also given on line 8' run units.case
try "case file" "line without '='" 2 "syntax.case:2: expected 'key = value', got \"title t\"" run syntax.case
try "case file" "latitude out of range" 2 'latitude.case: \[initial\]: latitude must be within' run latitude.case
try "case file" "model file missing" 2 'nothere.dml' run model.case
try "case file" "unknown atmosphere" 2 'atmosphere.case:13: atmosphere: "us1962" is not one of us1976' run atmosphere.case
try "case file" "binary data" 2 'binary.case:2: binary data in a case file' run binary.case
try "case file" "file over 1 MiB" 2 'huge.case: 2097152 bytes is too large for a case file \(limit 1 MiB\)' run huge.case

# Vehicle files (docs/vehicle-file.md): through a case, and through `gnomon vehicle check`.
printf "$good_case" | sed 's#vehicles/brick.vehicle#vehicles/nothere.vehicle#' > vehicle.case
inertia='[vehicle]\nname = t\n[model inertia]\nfile = cannonball_inertia.dml\n'
printf "${inertia}[model aero]\nfile = nothere.dml\n" > model.vehicle
printf "${inertia}[model prop]\nfile = F16_prop.dml\ninput.PWR = throttleLever\n" > signal.vehicle
printf "${inertia}[model a]\nfile = good.dml\ninput.x = b.y\n[model b]\nfile = good.dml\ninput.x = a.y\n" > cycle.vehicle
printf "${inertia}[model prop]\nfile = F16_prop.dml\ninput.RMACH = trueAirspeed\n" > unit.vehicle
printf "${inertia}[state staged]\nkind = discrete\n[event separation]\nset = state.staged 1\n" > trigger.vehicle
printf "${inertia}[model prop]\nfile = F16_prop.dml\n[event burnout]\nwhen = state.fuel >= 10\n" > state.vehicle
try "case file" "vehicle file missing" 2 'vehicle.case:9: file: .*vehicles/nothere.vehicle: no such vehicle file' run vehicle.case
try "vehicle file" "missing model file" 2 'model.vehicle:6: error: model aero: .*nothere.dml: cannot open the file' vehicle check model.vehicle
try "vehicle file" "wiring to an unknown signal" 2 'signal.vehicle:7: error: "throttleLever" is not a flight-condition signal' vehicle check signal.vehicle
try "vehicle file" "a cycle" 2 'cycle.vehicle:10: error: algebraic loop: a <- b <- a \(b reads a.y\)' vehicle check cycle.vehicle
try "vehicle file" "a unit mismatch" 2 'unit.vehicle:7: error: unit mismatch: prop.RMACH \(nd\) is dimensionless but trueAirspeed is speed' vehicle check unit.vehicle
try "vehicle file" "a stage with no trigger" 2 'trigger.vehicle:7: error: event separation has no trigger' vehicle check trigger.vehicle
try "vehicle file" "a trigger on an unknown state" 2 'state.vehicle:8: error: "state.fuel": no \[state fuel\]' vehicle check state.vehicle

# Trajectory CSV files for `gnomon validate --input`.
"$GNOMON" run atmos_01 -q --end 1 -o ok.csv
: > empty.csv
head -1 ok.csv > header_only.csv
{ head -3 ok.csv; head -3 ok.csv | tail -1 | cut -d, -f1-5; } > ragged.csv
{ head -2 ok.csv; head -3 ok.csv | tail -1 | sed 's/^\([^,]*\),[^,]*,/\1,nan,/'; } > nan.csv
{ head -2 ok.csv; head -3 ok.csv | tail -1 | sed 's/^\([^,]*\),[^,]*,/\1,1e999,/'; } > range.csv
{ head -2 ok.csv; head -3 ok.csv | tail -1 | sed 's/^\([^,]*\),[^,]*,/\1,12ft,/'; } > text.csv
{ head -1 ok.csv | sed 's/,eiPosition_ft_X,/,,/'; tail -n +2 ok.csv; } > blank_name.csv
truncate -s 300M huge.csv
try CSV "empty file" 2 'empty.csv:1: empty file: no header row' validate atmos_01 --input empty.csv
try CSV "header but no rows" 2 'header_only.csv:2: no data rows after the header' validate atmos_01 --input header_only.csv
try CSV "row with too few fields" 2 'ragged.csv:4: expected 37 fields \(as in the header\), found 5' validate atmos_01 --input ragged.csv
try CSV "NaN value" 2 "nan.csv:3: field 2 \(eiPosition_ft_X\) is not finite: 'nan'" validate atmos_01 --input nan.csv
try CSV "number out of double range" 2 "range.csv:3: field 2 \(eiPosition_ft_X\) is out of double range: '1e999'" validate atmos_01 --input range.csv
try CSV "text in a number field" 2 "text.csv:3: field 2 \(eiPosition_ft_X\) is not a number: '12ft'" validate atmos_01 --input text.csv
try CSV "empty column name" 2 'blank_name.csv:1: header field 2 is empty' validate atmos_01 --input blank_name.csv
try CSV "file over 256 MiB" 2 'huge.csv: 314572800 bytes is too large for a trajectory CSV \(limit 256 MiB\)' validate atmos_01 --input huge.csv
try CSV "a folder" 2 '\.: is a directory' validate atmos_01 --input .
try CSV "missing file" 2 'absent.csv: cannot open file for reading' validate atmos_01 --input absent.csv

# The command line.
touch blocker
mkdir adir
try "command line" "unknown command" 2 'unknown command "frobnicate"' frobnicate
try "command line" "unknown option" 2 "unrecognised option '--frobnicate'|unrecognized option '--frobnicate'" run atmos_01 --frobnicate
try "command line" "option value not a number" 2 "--rtol" run atmos_01 --rtol abc
try "command line" "tolerance not positive" 2 '--rtol must be a positive number' run atmos_01 --rtol 0
try "command line" "unknown solver" 2 'frob' run atmos_01 --solver frob
try "command line" "unknown Butcher table" 2 '--table: "ARKODE_NOPE" is not a table of arkode-erk' run atmos_01 --solver arkode-erk --table ARKODE_NOPE
try "command line" "unknown case" 2 'atmos_99: no bundled case of that name' run atmos_99
try "command line" "output over 2e7 rows" 2 'end time / output interval would write more than 2e7 rows' run atmos_01 --end 1e9
try "command line" "output folder is a regular file" 2 'blocker/x.csv: cannot write: blocker is not a directory' run atmos_01 -o blocker/x.csv
try "command line" "output path is a folder" 2 'adir: is a directory' run atmos_01 -o adir
try "command line" "event log folder is a regular file" 2 'blocker/e.csv: cannot write: blocker is not a directory' run atmos_01 -o out/ev.csv --events blocker/e.csv
try "command line" "tolerances no solver can meet" 1 'atmos_02: cvode-bdf: CVode failed at t = 0: .*CV_TOO_MUCH_ACC' run atmos_02 --rtol 1e-30 --atol 1e-30 -o out/acc.csv
rm -f out/acc.csv.partial
try "command line" "solver fails part of the way" 1 'atmos_02: arkode-erk: ERKStepEvolve failed at t = [0-9.]+: .*rows so far kept in out/two.csv.partial' run atmos_02 --solver arkode-erk --dt 20 -o out/two.csv
rm -f out/two.csv.partial

# The table in the doc: the rows after its header and separator, up to the first other line.
if [ -n "$doc" ]; then
  quoted=$(awk '/^\| input \| malformed how \|/ {on = 1; getline; next} on && !/^\|/ {exit} on' "$doc")
  if [ "$quoted" != "${rows%$'\n'}" ]; then
    fail "$doc: the malformed-input table differs from what this build answers (regenerate it with --markdown):"
    diff <(printf '%s\n' "$quoted") <(printf '%s' "$rows")
  else
    ok "$doc: the table matches"
  fi
fi
finish
