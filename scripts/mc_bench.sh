#!/usr/bin/env bash
# The Monte Carlo throughput figure of docs/montecarlo.md and the README: N runs of case 13.1 at
# rtol = atol = 1e-6 under cases/dispersions/atmos_13p1.ini, on T threads, then the same on one
# thread for the parallel efficiency.
#   scripts/mc_bench.sh [RUNS=1000] [THREADS=2]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
gnomon=${GNOMON:-$root/build/gnomon}
runs=${1:-1000}
threads=${2:-2}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for t in "$threads" 1; do
  "$gnomon" mc atmos_13p1 --runs "$runs" --threads "$t" --rtol 1e-6 --atol 1e-6 \
    --dispersions "$root/cases/dispersions/atmos_13p1.ini" --out "$out/bench_$t.h5"
done
