#!/usr/bin/env bash
# CI: the unit tests (the hostile-input, checkpoint and kill -9 tests among them) built with
# -fsanitize=address,undefined (CMake option DEM2D_SANITIZE) and run; any sanitizer report
# fails the run. Only unit_tests and the dem2d command they start are built, in a build
# directory of their own.
#   tools/ci/sanitize_test.sh [BUILD_DIR]   (default build_sanitize)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build_sanitize}
# relative to the repository (as the other CI scripts take it), or absolute
case $build in /*) ;; *) build="$(pwd)/$build" ;; esac
start=$(date +%s)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DDEM2D_SANITIZE=ON > /dev/null
cmake --build "$build" -j"${JOBS:-2}" --target unit_tests dem2d
built=$(date +%s)
# halt_on_error: the first report ends the process with an error; leaks are errors too. The
# children that the reliability tests start (DEM2D_EXE) inherit the same options.
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=0:detect_leaks=1:exitcode=86
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:exitcode=87
export DEM2D_EXE="$build/dem2d"
"$build/unit_tests" --report_level=short --log_level=message
end=$(date +%s)
echo "sanitize_test: build $((built - start)) s, unit tests $((end - built)) s"
