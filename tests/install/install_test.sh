#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, then what a user does with it: a project of their own
# finds the package (find_package(vleader)), builds and loads a scenario through the installed
# library; the installed program lists the installed scenarios (found relative to itself, also
# after the whole prefix is moved) and validates one that includes an installed map; no installed
# header includes a third-party header other than Eigen's.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
p=$work/prefix
for f in bin/vleader lib/cmake/vleader/vleaderConfig.cmake lib/cmake/vleader/vleaderConfigVersion.cmake \
         lib/cmake/vleader/vleaderTargets.cmake include/vleader/scenarios/scenario_loader.hpp \
         share/vleader/scenarios/corridor.yaml share/vleader/maps/osrf_first_office.yaml \
         share/doc/vleader/LICENSE share/doc/vleader/CITATION.cff share/doc/vleader/outputs.md \
         share/doc/vleader/schemas/scenario.schema.json; do
  [ -e "$p/$f" ] || fail "not installed: $f"
done
for m in common scene results planner scenarios render importers; do
  [ -f "$p/lib/libvleader_$m.a" ] || fail "library vleader_$m not installed"
done

# Public headers: only the standard library, Eigen and vleader's own.
bad=$(grep -rhoE '^#include *[<"][^>"]+[>"]' "$p/include" | sed -E 's/^#include *[<"]([^>"]+)[>"]/\1/' |
      grep -vE '^(vleader/|Eigen/)' | grep -E '[./]' || true)
[ -z "$bad" ] || fail "installed headers include third-party headers: $bad"

# A consumer project against the install tree only.
cmake -S "$src/tests/install/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$p" > "$work/consumer.log" 2>&1 || { cat "$work/consumer.log"; fail "consumer configure"; }
cmake --build "$work/consumer" > "$work/consumer_build.log" 2>&1 || { cat "$work/consumer_build.log"; fail "consumer build"; }
out=$("$work/consumer/consumer" "$p/share/vleader/scenarios/corridor.yaml")
sha=$(sha256sum < "$p/share/vleader/scenarios/corridor.yaml" | cut -d' ' -f1)
version=$(sed -nE 's/^project\(vleader VERSION ([0-9.]+).*/\1/p' "$src/CMakeLists.txt")
case "$out" in
  "corridor "*" $sha sqp $version") ;;
  *) fail "consumer printed '$out' (want: corridor N $sha sqp $version)" ;;
esac

# The installed program lists the installed scenarios: a file only the install tree has shows up,
# also after the prefix is moved (nothing points back at the build or the source tree).
cp "$p/share/vleader/scenarios/corridor.yaml" "$p/share/vleader/scenarios/installed_only.yaml"
mv "$p" "$work/moved"
list=$("$work/moved/bin/vleader" scenarios)
for f in "$src"/scenarios/*.yaml; do
  echo "$list" | grep -q "^$(basename "$f" .yaml)	" || fail "vleader scenarios lacks $(basename "$f")"
done
echo "$list" | grep -q "^installed_only	" || fail "vleader scenarios did not read the installed directory: $list"
echo "$list" | grep -q "invalid" && fail "an installed scenario is invalid: $list"
"$work/moved/bin/vleader" -q validate "$work/moved/share/vleader/scenarios/office.yaml" ||
  fail "the installed office scenario (including ../maps) does not validate"
echo "install test: $(echo "$list" | wc -l) scenarios listed from the moved install tree; consumer: $out"
