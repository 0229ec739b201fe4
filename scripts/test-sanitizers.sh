#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (docs/hardening.md).
# Configures ${SUPERION_ASAN_BUILD_DIR:-build-asan} with -DSUPERION_SANITIZE=address,undefined
# (RelWithDebInfo at -O1: fast enough to run, exact enough to read), builds everything, runs ctest.
# Exits non-zero when a test fails. Extra arguments go to ctest (e.g. -R transport).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${SUPERION_ASAN_BUILD_DIR:-$root/build-asan}
generator=()
if command -v ninja >/dev/null 2>&1 && [ ! -f "$build/CMakeCache.txt" ]; then generator=(-G Ninja); fi
cmake -S "$root" -B "$build" "${generator[@]}" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DSUPERION_SANITIZE=address,undefined \
  -DSUPERION_BUILD_TESTS=ON -DSUPERION_BUILD_BENCH=OFF
cmake --build "$build" --parallel "$(nproc)"

# The same options ctest gives each test (cmake/Sanitizers.cmake), for the tests that are scripts
# and start our programs themselves.
supp=$root/tests/sanitizers
export ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1
export LSAN_OPTIONS=suppressions=$supp/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=suppressions=$supp/ubsan.supp:print_stacktrace=1:halt_on_error=1
export OPENCV_VIDEOIO_PRIORITY_GPHOTO2=0  # libgphoto2's USB autodetection leaks (cmake/Sanitizers.cmake)
# DDS on loopback only: tests never inherit a deployment's configuration.
unset CYCLONEDDS_URI
# Instrumented code runs 2-4x slower: the default per-test timeout is twice the normal suite's.
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)" --timeout 600 "$@"
