#!/usr/bin/env bash
# Every shipped scenario's results, byte for byte (timings aside), against the digests recorded in
# tests/data/output_digests.txt (scripts/output-digest says what is hashed). A change that is
# meant to change results regenerates the file:
#   scripts/output-digest build/cli/vleader > tests/data/output_digests.txt  (plus the machine line)
# The digests hold for the machine class they were recorded on: glibc picks its libm kernels
# (exp, sin, pow, ...) by CPU feature, and FMA kernels may round a last bit differently, so on a
# CPU with another feature set the test is skipped (exit 77), not failed.
set -uo pipefail
vleader=$1
src=$2
recorded=$src/tests/data/output_digests.txt
machine() {
  local f
  f=$(grep -m1 '^flags' /proc/cpuinfo 2>/dev/null)
  echo "# machine: $(uname -m) fma=$(grep -qw fma <<<"$f" && echo 1 || echo 0)" \
       "avx2=$(grep -qw avx2 <<<"$f" && echo 1 || echo 0)"
}
want=$(head -n 1 "$recorded")
have=$(machine)
if [ "$want" != "$have" ]; then
  echo "digests recorded on '$want', this is '$have': skipped"
  exit 77
fi
actual=$(mktemp)
trap 'rm -f "$actual"' EXIT
{ machine; "$src/scripts/output-digest" "$vleader"; } > "$actual"
if ! diff -u "$recorded" "$actual"; then
  echo "results differ from tests/data/output_digests.txt (lines above: - recorded, + now)"
  exit 1
fi
echo "$(($(wc -l < "$recorded") - 1)) result files byte-identical to the recorded digests"
