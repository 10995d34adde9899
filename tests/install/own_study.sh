#!/usr/bin/env bash
# The installed package works for a user: install the build into a temporary prefix, check the
# layout (command, man page, scenes, docs, engine headers without the program's internals),
# then configure, build and run examples/own_study against that prefix alone and check its
# measurement: at rest the walls carry the pile's weight, the bottom only part of it.
# With DEM2D_PREFIX set, the checks run against that prefix as it is (an installed package)
# instead of a fresh install.
#   [DEM2D_PREFIX=/usr] own_study.sh BUILD_DIR SOURCE_DIR [CMAKE] [CXX]
set -euo pipefail
build=$1 src=$2 cmake=${3:-cmake} cxx=${4:-c++}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "own_study: FAIL: $*" >&2; exit 1; }

prefix=${DEM2D_PREFIX:-}
if [ -z "$prefix" ]; then
  prefix=$tmp/prefix
  "$cmake" --install "$build" --prefix "$prefix" > "$tmp/install.log"
fi
for f in bin/dem2d share/man/man1/dem2d.1 share/dem2d/docs/install.md share/dem2d/src/aligned_heap.cpp \
         include/dem2d/world/step.hpp include/dem2d/core/simd.hpp lib/cmake/dem2d/dem2dConfig.cmake; do
  [ -e "$prefix/$f" ] || fail "$f is not installed"
done
ls "$prefix"/lib/libdem2d.a > /dev/null || fail "lib/libdem2d.a is not installed"
ls "$prefix"/share/dem2d/scenes/*.toml > /dev/null || fail "no scenes under share/dem2d/scenes"
for d in cli bench; do
  [ ! -e "$prefix/include/dem2d/$d" ] || fail "include/dem2d/$d is installed (internal)"
done

# The man page lists every subcommand the binary has.
version=$("$prefix/bin/dem2d" --version)
for sub in $("$prefix/bin/dem2d" --help | awk 'toupper($0) ~ /^SUBCOMMANDS:/ {on = 1; next} on && /^  +[a-z]/ {print $1} on && /^[^ ]/ {on = 0}'); do
  grep -q "^\.SS dem2d $sub\$" "$prefix/share/man/man1/dem2d.1" || fail "the man page has no section for '$sub'"
done
grep -qF "$version" "$prefix/share/man/man1/dem2d.1" || fail "the man page does not give the version '$version'"

# Only the installed prefix: CMAKE_FIND_USE_PACKAGE_REGISTRY off, the source tree not on any path.
"$cmake" -S "$src/examples/own_study" -B "$tmp/example" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  > "$tmp/configure.log" || { cat "$tmp/configure.log"; fail "the example does not configure"; }
"$cmake" --build "$tmp/example" -j2 > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "the example does not build"; }
grep -rq -- "$src/src" "$tmp/example/CMakeFiles" && fail "the example was compiled against the source tree"
"$tmp/example/own_study" > "$tmp/out.txt" || fail "the example exits with $?"
cat "$tmp/out.txt"

value() { awk -v k="$1" '$1 == k {print $2}' "$tmp/out.txt"; }
# The example was built from the same commit as the installed command.
[ "$(awk '$1 == "engine" {print $2 " (" $3 ")"}' "$tmp/out.txt")" = "$version" ] \
  || fail "the example's engine is not the installed command's ($version)"
[ "$(value grains)" = 300 ] || fail "the example has $(value grains) grains, not 300"
awk -v w="$(value weight_N_per_m)" -v c="$(value walls_carry_N_per_m)" -v b="$(value bottom_share)" \
    -v sw="$(value side_walls_share)" 'BEGIN {
  if (!(w > 0)) { print "own_study: FAIL: no weight"; exit 1 }
  # at rest the walls together carry the weight
  e = (c - w) / w; if (e < 0) e = -e
  if (!(e < 0.005)) { printf "own_study: FAIL: the walls carry %g of the weight %g\n", c, w; exit 1 }
  # the side walls hold up part of it through friction (a frictionless vertical wall cannot),
  # the bottom the rest
  if (!(sw > 0.005 && sw < 0.5)) { printf "own_study: FAIL: side walls share %g\n", sw; exit 1 }
  if (!(b > 0.5 && b < 1.0)) { printf "own_study: FAIL: bottom share %g\n", b; exit 1 }
}' >&2 || exit 1
echo "own_study: ok"
