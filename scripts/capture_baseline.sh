#!/usr/bin/env bash
# The final state and the validation r of every bundled case, as a baseline for a refactor that
# must not change results (tests/baseline/final_states_test.cpp compares against it).
#
#   bash scripts/capture_baseline.sh                 # with build/gnomon of this tree
#   bash scripts/capture_baseline.sh --rev main      # with the code and cases of another commit
#
# --rev builds that commit's `gnomon` in a temporary git worktree (ccache makes it quick) and
# runs the bundled cases of that commit, so the baseline can be regenerated from the code before
# a refactor after case files changed. Output: tests/baseline/final_states.csv (or --out FILE),
# one line per case and quantity:
#   case,quantity,value
# where quantity is an output column of the last row of `gnomon run CASE` (NASA units) or
# r:COLUMN, the r of that column in `gnomon validate --all --report`'s report.csv. Values are
# written as the shortest decimal that reads back to the same double.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
rev=""
out="$root/tests/baseline/final_states.csv"
gnomon="$root/build/gnomon"
keep=""  # --keep DIR: also keep each case's CSV there (to cmp against another build's)
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rev) rev=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --gnomon) gnomon=$2; shift 2 ;;
    --keep) keep=$2; shift 2 ;;
    *) echo "capture_baseline.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done

work=$(mktemp -d)
cleanup() {
  if [[ -n "$rev" && -d "$work/src" ]]; then git -C "$root" worktree remove --force "$work/src"; fi
  rm -rf "$work"
}
trap cleanup EXIT

data="$root"
if [[ -n "$rev" ]]; then
  git -C "$root" worktree add --detach "$work/src" "$rev" >/dev/null
  CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache \
    cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DGNOMON_BUILD_BENCH=OFF \
    >/dev/null
  cmake --build "$work/build" --target gnomon -j"${JOBS:-2}" >/dev/null
  gnomon="$work/build/gnomon"
  data="$work/src"
fi
[[ -x "$gnomon" ]] || { echo "capture_baseline.sh: $gnomon not built" >&2; exit 2; }
export GNOMON_DATA_DIR="$data"

tmp="$work/final_states.csv"
echo "case,quantity,value" >"$tmp"
for f in "$data"/cases/*.case "$data"/cases/examples/*.case; do
  id=$(basename "$f" .case)
  "$gnomon" run "$id" -q -o "$work/$id.csv"
  # Header and last row side by side: one (column, value) line each.
  paste -d, <(head -1 "$work/$id.csv" | tr , '\n') <(tail -1 "$work/$id.csv" | tr , '\n') |
    sed "s/^/$id,/" >>"$tmp"
done
if [[ -n "$keep" ]]; then mkdir -p "$keep" && cp "$work"/*.csv "$keep"/ && rm -f "$keep/final_states.csv"; fi
"$gnomon" validate --all --report "$work/report" -q >/dev/null || true
# report.csv: case,column,r,... ; cases without an r (errors) are skipped.
/usr/bin/python3 - "$work/report/report.csv" >>"$tmp" <<'PY'
import csv, sys
for row in csv.DictReader(open(sys.argv[1])):
    if row["column"] and row["r"] not in ("", "nan"):
        print(f'{row["case"]},r:{row["column"]},{row["r"]}')
PY
mkdir -p "$(dirname "$out")"
mv "$tmp" "$out"
echo "wrote $out ($(($(wc -l <"$out") - 1)) values)"
