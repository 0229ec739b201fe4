#!/usr/bin/env bash
# README command 2: install what is missing, build, and run the whole test suite.
# Exits non-zero when any test fails.
# Then the hardening checks of docs/hardening.md: every fuzz target for ${SUPERION_FUZZ_SECONDS:-60} s
# (scripts/fuzz.sh, build-fuzz/) and the whole suite again under AddressSanitizer + UBSan
# (scripts/test-sanitizers.sh, build-asan/); each part's time is printed at the end. They run in
# CI (CI=true), with --hardening, or with SUPERION_HARDENING=1; SUPERION_HARDENING=0 or --quick
# skips them.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
hardening=false
if [ "${CI:-}" = true ]; then hardening=true; fi
case "${SUPERION_HARDENING:-}" in 1) hardening=true ;; 0) hardening=false ;; esac
case "${1:-}" in --hardening) hardening=true ;; --quick) hardening=false ;; esac
"$root/scripts/setup.sh"
t0=$SECONDS
"$root/scripts/build.sh" -DSUPERION_BUILD_TESTS=ON
build=${SUPERION_BUILD_DIR:-$root/build}
# DDS on loopback only: tests never inherit a deployment's configuration.
unset CYCLONEDDS_URI
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)" --timeout 300
times="test suite: $((SECONDS - t0)) s"
if $hardening && [ "${CI:-}" = true ] && ((SECONDS > ${SUPERION_HARDENING_START_LIMIT_S:-2400})); then
  # CI must end well inside 90 minutes: with warm compiler caches the normal part takes ~10 min
  # and the hardening ~35 min; a normal part past 40 min means cold caches, whose hardening
  # builds would not fit. Said loudly, not hidden: run scripts/test.sh --hardening separately.
  echo "test: HARDENING SKIPPED: the normal build and suite took $SECONDS s (> ${SUPERION_HARDENING_START_LIMIT_S:-2400} s)" >&2
  hardening=false
fi
if $hardening; then
  t1=$SECONDS
  "$root/scripts/fuzz.sh" "${SUPERION_FUZZ_SECONDS:-60}"
  times+=", fuzzing: $((SECONDS - t1)) s"
  t2=$SECONDS
  "$root/scripts/test-sanitizers.sh"
  times+=", sanitizer suite: $((SECONDS - t2)) s"
fi
echo "test: passed ($times)"
