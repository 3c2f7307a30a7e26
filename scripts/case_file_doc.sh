#!/usr/bin/env bash
# docs/case-file.md is generated from the case-file schema (scenario/case_schema.cpp) by
# `gnomon help case-file --markdown`; never edit it by hand.
#
#   scripts/case_file_doc.sh [GNOMON]           rewrite docs/case-file.md (GNOMON: build/gnomon)
#   scripts/case_file_doc.sh --check [GNOMON]   exit 1 with the diff when it differs (CTest
#                                               docs.case_file)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
check=0
if [ "${1:-}" = "--check" ]; then
  check=1
  shift
fi
gnomon=${1:-$root/build/gnomon}
doc=$root/docs/case-file.md
tmp=$(mktemp "$root/docs/.case-file.md.XXXXXX")
trap 'rm -f "$tmp"' EXIT
"$gnomon" help case-file --markdown >"$tmp"
if [ "$check" -eq 1 ]; then
  if ! diff -u "$doc" "$tmp"; then
    echo "docs/case-file.md differs from 'gnomon help case-file --markdown';" \
      "regenerate it with scripts/case_file_doc.sh" >&2
    exit 1
  fi
  echo "docs/case-file.md matches the case-file schema"
else
  # Renamed into place, so an interrupted run leaves the old file whole.
  mv "$tmp" "$doc"
  trap - EXIT
  echo "wrote $doc"
fi
