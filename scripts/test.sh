#!/usr/bin/env bash
# README command 2: install what is missing, build, and run the whole test suite.
# Exits non-zero when any test fails.
# With --hardening (or SUPERION_HARDENING=1), as CI (.ci/run) runs it, it then runs the hardening
# checks of docs/hardening.md: every fuzz target for ${SUPERION_FUZZ_SECONDS:-60} s (scripts/fuzz.sh,
# build-fuzz/) and the whole suite again under AddressSanitizer + UBSan (scripts/test-sanitizers.sh,
# build-asan/); each part's time is printed at the end.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
hardening=false
if [ "${SUPERION_HARDENING:-}" = 1 ] || [ "${1:-}" = --hardening ]; then hardening=true; fi
if $hardening; then "$root/scripts/setup.sh" --hardening; else "$root/scripts/setup.sh"; fi
t0=$SECONDS
"$root/scripts/build.sh" -DSUPERION_BUILD_TESTS=ON
build=${SUPERION_BUILD_DIR:-$root/build}
# DDS on loopback only: tests never inherit a deployment's configuration.
unset CYCLONEDDS_URI
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)" --timeout 300
times="test suite: $((SECONDS - t0)) s"
if $hardening; then
  t1=$SECONDS
  "$root/scripts/fuzz.sh" "${SUPERION_FUZZ_SECONDS:-60}"
  times+=", fuzzing: $((SECONDS - t1)) s"
  t2=$SECONDS
  "$root/scripts/test-sanitizers.sh"
  times+=", sanitizer suite: $((SECONDS - t2)) s"
fi
echo "test: passed ($times)"
