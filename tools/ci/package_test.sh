#!/usr/bin/env bash
# CI: the Debian packages of an already-built tree. cpack makes the .deb files from build/ (no
# rebuild), the command's package is checked to depend on the runtime libraries, installed with
# apt-get (as root), and `dem2d verify` runs from PATH outside the source tree; then the engine's
# package is installed and examples/own_study is built and run against /usr. Both packages are
# removed at the end.
#   tools/ci/package_test.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
src=$(pwd)
build=$(cd "${1:-build}" && pwd)
sudo=""
if [ "$(id -u)" != 0 ]; then sudo=$(command -v sudo) || { echo "package_test: needs root or sudo" >&2; exit 1; }; fi
out=$(mktemp -d)
installed=""
cleanup() {
  if [ -n "$installed" ]; then $sudo apt-get remove -y $installed > /dev/null || true; fi
  rm -rf "$out"
}
trap cleanup EXIT
fail() { echo "package_test: FAIL: $*" >&2; exit 1; }

(cd "$build" && cpack -G DEB -B "$out" > "$out/cpack.log") || { cat "$out/cpack.log"; fail "cpack"; }
deb=$(ls "$out"/dem2d_*.deb) || fail "no dem2d_*.deb"
dev=$(ls "$out"/dem2d-dev_*.deb) || fail "no dem2d-dev_*.deb"
echo "package_test: built $(basename "$deb") $(basename "$dev")"
depends=$(dpkg-deb -f "$deb" Depends)
echo "package_test: Depends: $depends"
for lib in libhdf5 libgsl libfmt libgomp libstdc++ gnuplot; do
  grep -q "$lib" <<< "$depends" || fail "the package does not depend on $lib"
done

# Installed as a user would, the command is found on PATH and is the one that was built.
cd "$out"
$sudo apt-get install -y "./$(basename "$deb")" > "$out/apt.log" 2>&1 || { cat "$out/apt.log"; fail "apt-get install"; }
installed=dem2d
exe=$(command -v dem2d) || fail "dem2d is not on PATH"
[ "$exe" = /usr/bin/dem2d ] || fail "dem2d on PATH is $exe, not the package's /usr/bin/dem2d"
[ "$(dem2d --version)" = "$("$build/dem2d" --version)" ] || fail "the package's dem2d is not the build's"
dpkg -L dem2d | grep -q '/usr/share/man/man1/dem2d.1' || fail "no man page in the package"
ls /usr/share/dem2d/scenes/*.toml > /dev/null || fail "no scenes in /usr/share/dem2d/scenes"
echo "package_test: $(dem2d --version) at $exe"
dem2d verify

# The engine's package: a study configured against /usr alone.
$sudo apt-get install -y "./$(basename "$dev")" > "$out/apt-dev.log" 2>&1 || { cat "$out/apt-dev.log"; fail "apt-get install (dev)"; }
installed="dem2d-dev dem2d"
DEM2D_PREFIX=/usr bash "$src/tests/install/own_study.sh" "$build" "$src" || fail "the example against /usr"
echo "package_test: ok"
