# The README's table of the F-16's modes is what this build prints: scripts/linearize_modes.py
# --print against the rows between the linearize-modes markers, every cell compared.
set -u
root=${ROOT:?ROOT must be the source tree}
readme=$(sed -n '/^<!-- linearize-modes -->$/,/^<!-- \/linearize-modes -->$/p' "$root/README.md" | grep '^|')
printed=$(/usr/bin/python3 "$root/scripts/linearize_modes.py" --print --bin "$GNOMON") || { echo "FAIL: linearize_modes.py --print exited $?"; exit 1; }
if [ -z "$readme" ]; then echo "FAIL: README.md has no table between <!-- linearize-modes --> markers"; exit 1; fi
if [ "$readme" != "$printed" ]; then
  echo "FAIL: README.md's modes table differs from this build (regenerate: /usr/bin/python3 scripts/linearize_modes.py)"
  diff <(printf '%s\n' "$readme") <(printf '%s\n' "$printed")
  exit 1
fi
echo "ok: README.md's modes table matches this build"
