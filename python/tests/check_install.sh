#!/usr/bin/env bash
# `import gnomon` from an install prefix, away from the build tree: installs the build into a
# scratch prefix and runs case 1 with the installed package.
# usage: check_install.sh BUILD_DIR WORK_DIR PYTHON SITE_DIR (SITE_DIR relative to the prefix)
set -euo pipefail
build=$1
work=$2
python=$3
site=$4
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
test -f "$work/prefix/$site/gnomon/__init__.py"
cd "$work"
PYTHONPATH="$work/prefix/$site" "$python" -c "
import gnomon, sys
assert gnomon.__file__.startswith('$work/prefix/'), gnomon.__file__
res = gnomon.run(gnomon.load_case('atmos_01'))
assert len(res) == 301 and res.time[-1] == 30.0, res
print('installed gnomon ran', res)
"
