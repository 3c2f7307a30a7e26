#!/bin/sh
# Instructions per DAVE-ML evaluation, counted by callgrind (steady where timings on a shared
# machine are not): runs one dml_bench benchmark under valgrind, collecting only inside
# Model::evaluate, and divides by the number of evaluate calls.
# usage: bench/dml_callgrind.sh build/bench/dml_bench LargeEvaluate|F16AeroDouble
set -eu
bench=$1
filter=$2
out=$(mktemp /tmp/dml_callgrind.XXXXXX)
trap 'rm -f "$out"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$out" --toggle-collect='*Model::evaluate*' \
  "$bench" --benchmark_filter="$filter" --benchmark_min_time=0.02 >/dev/null 2>&1
total=$(callgrind_annotate "$out" | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
calls=$(callgrind_annotate --tree=caller "$out" |
  sed -n 's/.*evaluate_impl<double, false>.*(\([0-9,]*\)x).*/\1/p' | head -n 1 | tr -d ,)
echo "$filter: $total instructions in $calls evaluations, $((total / calls)) per evaluation"
