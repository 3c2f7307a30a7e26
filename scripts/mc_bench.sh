#!/usr/bin/env bash
# The Monte Carlo throughput figure of docs/montecarlo.md: N runs of case 13.1 at rtol = atol =
# 1e-6 under cases/dispersions/atmos_13p1.ini, on T threads and on one thread, each REPEAT times
# alternately. This 2-core virtual machine's speed drifts by tens of percent from one minute to
# the next, so each setting's best wall time is the figure, and the parallel efficiency is
# computed from the two best times. Last, 20 `gnomon run` processes of the nominal case at the
# same tolerances, for the cost of the process-per-run route beside a batch run.
#   scripts/mc_bench.sh [RUNS=1000] [THREADS=2] [REPEAT=3]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
gnomon=${GNOMON:-$root/build/gnomon}
runs=${1:-1000}
threads=${2:-2}
repeat=${3:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# The wall time gnomon mc reports for its runs ("...; 15.626 s, 640 runs/s on 2 threads").
wall_of() {
  "$gnomon" mc atmos_13p1 --runs "$runs" --threads "$1" --rtol 1e-6 --atol 1e-6 \
    --dispersions "$root/cases/dispersions/atmos_13p1.ini" --out "$out/bench_$1.h5" |
    sed -n 's/.* failed; \([0-9.]*\) s, .*/\1/p'
}

best_t="" best_1=""
for ((i = 0; i < repeat; ++i)); do
  for t in "$threads" 1; do
    w=$(wall_of "$t")
    [ -n "$w" ] || { echo "mc_bench: gnomon mc printed no wall time" >&2; exit 1; }
    if [ "$t" = "$threads" ]; then
      best_t=$(awk -v a="$w" -v b="$best_t" 'BEGIN { print (b == "" || a < b) ? a : b }')
    else
      best_1=$(awk -v a="$w" -v b="$best_1" 'BEGIN { print (b == "" || a < b) ? a : b }')
    fi
  done
done
start=$(date +%s.%N)
for ((i = 0; i < 20; ++i)); do
  "$gnomon" run atmos_13p1 --rtol 1e-6 --atol 1e-6 -q -o "$out/process.csv"
done
process_s=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print (b - a) / 20 }')
awk -v n="$runs" -v t="$threads" -v r="$repeat" -v wt="$best_t" -v w1="$best_1" \
    -v p="$process_s" 'BEGIN {
  printf "gnomon mc atmos_13p1 --runs %d, rtol = atol = 1e-6, best of %d:\n", n, r
  printf "| threads | wall time | runs/s | CPU per run |\n|---|---|---|---|\n"
  printf "| %d | %.1f s | %.0f | %.2f ms |\n", t, wt, n / wt, 1000 * wt * t / n
  printf "| 1 | %.1f s | %.0f | %.2f ms |\n", w1, n / w1, 1000 * w1 / n
  printf "parallel efficiency, 1 to %d threads: %.0f %%\n", t, 100 * w1 / (t * wt)
  printf "one gnomon run process, same case and tolerances: %.1f ms wall (mean of 20);", 1000 * p
  printf " a one-thread batch run costs %.2f of it\n", (w1 / n) / p
}'
