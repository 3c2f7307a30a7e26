#!/usr/bin/env bash
# Runs clang-tidy 14 (checks in .clang-tidy) over the tracked C++ sources with the compile
# database of a build (default build/, which every preset's configure writes). Exits 1 when
# it reports anything.
# usage: scripts/tidy.sh [-p BUILD_DIR] [-j JOBS] [FILE ...]
set -uo pipefail
cd "$(dirname "$0")/.."
build=build
jobs=2
while getopts "p:j:" opt; do
  case $opt in
    p) build=$OPTARG ;;
    j) jobs=$OPTARG ;;
    *) echo "usage: scripts/tidy.sh [-p BUILD_DIR] [-j JOBS] [FILE ...]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if [ ! -f "$build/compile_commands.json" ]; then
  echo "tidy: $build/compile_commands.json missing; configure first (cmake --preset release)" >&2
  exit 2
fi
files=("$@")
[ ${#files[@]} -eq 0 ] && mapfile -t files < <(git ls-files -- '*.cpp' | grep -v '^fuzz/')
log=$(mktemp)
trap 'rm -f "$log"' EXIT
printf '%s\n' "${files[@]}" |
  # -Wno-sign-conversion: clang's -Wconversion includes it, GCC's does not, and with -Werror in
  # the compile database it would come out as an error that .clang-tidy's Checks cannot turn off.
  # -Wno-unknown-warning-option: GCC-only flags in the database (-Wno-restrict) are not clang's.
  xargs -P "$jobs" -I{} clang-tidy-14 -p "$build" --quiet --extra-arg=-Wno-sign-conversion \
    --extra-arg=-Wno-unknown-warning-option {} \
    >"$log" 2>/dev/null
findings=$(grep -c -E ': (warning|error): ' "$log")
grep -E ': (warning|error): ' "$log" | sort -u
echo "tidy: $findings findings in ${#files[@]} files"
[ "$findings" -eq 0 ]
