#!/usr/bin/env bash
# `cpack -G DEB` builds the Debian package, and it holds the program, the scenarios, the CMake
# package and the licence under /usr, with the runtime libraries as dependencies.
# Usage: package_test.sh BUILD_DIR
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
(cd "$build" && cpack -G DEB -B "$work" > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; fail "cpack -G DEB"; }
deb=$(ls "$work"/vleader_*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || fail "no .deb in $(ls "$work")"
files=$(dpkg-deb -c "$deb")
for f in ./usr/bin/vleader ./usr/share/vleader/scenarios/corridor.yaml ./usr/share/vleader/maps/aws_small_house.yaml \
         ./usr/lib/cmake/vleader/vleaderConfig.cmake ./usr/include/vleader/results/provenance.hpp \
         ./usr/share/doc/vleader/LICENSE; do
  echo "$files" | grep -q " $f\$" || fail "$deb lacks $f"
done
info=$(dpkg-deb -f "$deb" Package Version Depends)
echo "$info" | grep -q '^Package: vleader$' || fail "package name: $info"
echo "$info" | grep -q '^Depends:.*libipopt' || fail "no runtime dependencies found by dpkg-shlibdeps: $info"
echo "package test: $(basename "$deb"), $(echo "$files" | wc -l) entries"
