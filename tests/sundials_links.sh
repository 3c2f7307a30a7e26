# Every executable given links CVODES and IDAS and neither CVODE nor IDA: they export the same
# symbols, so a binary that loaded both would call whichever the loader found first.
set -u
fail=0
for bin in "$@"; do
  libs=$(ldd "$bin" | awk '{print $1}')
  for want in libsundials_cvodes.so libsundials_idas.so; do
    printf '%s\n' "$libs" | grep -q "^$want" || { echo "FAIL: $bin does not link $want"; fail=1; }
  done
  for banned in libsundials_cvode.so libsundials_ida.so; do
    if printf '%s\n' "$libs" | grep -q "^$banned"; then echo "FAIL: $bin links $banned"; fail=1; fi
  done
done
[ $fail -eq 0 ] && echo "ok: $# binaries link CVODES and IDAS only"
exit $fail
