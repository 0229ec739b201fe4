#!/usr/bin/env bash
# libFuzzer run of every target in tests/fuzz (docs/hardening.md).
#   scripts/fuzz.sh [SECONDS] [TARGET...]   each target SECONDS (default 60) on a copy of its corpus
#   scripts/fuzz.sh --make-corpus           regenerate tests/fuzz/corpus/ (then commit it)
# Builds ${SUPERION_FUZZ_BUILD_DIR:-build-fuzz} with clang (-DSUPERION_FUZZ=ON: fuzzer, address,
# undefined), runs ${SUPERION_FUZZ_JOBS:-nproc} targets at a time with -max_total_time,
# -rss_limit_mb=2048 and -timeout=10, and fails when any target finds a crash, leak, timeout or OOM.
# An input that failed is copied to tests/fuzz/regressions/<target>/ (under CI=true only into the
# build folder's findings/), where the ordinary test suite replays it once it is committed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${SUPERION_FUZZ_BUILD_DIR:-$root/build-fuzz}
fuzz_src=$root/tests/fuzz
all_targets=(image_msg compressed_image cloud_msg cdr operator_command engine_config servo_config
             recognizer_config model_metadata pcd ply cloud_io bag_metadata bag_reader)

make_corpus=false
seconds=60
targets=()
for a in "$@"; do
  case $a in
    --make-corpus) make_corpus=true ;;
    ''|*[!0-9]*) targets+=("$a") ;;
    *) seconds=$a ;;
  esac
done
((${#targets[@]})) || targets=("${all_targets[@]}")

generator=()
if command -v ninja >/dev/null 2>&1 && [ ! -f "$build/CMakeCache.txt" ]; then generator=(-G Ninja); fi
cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DSUPERION_FUZZ=ON -DSUPERION_BUILD_TESTS=OFF -DSUPERION_BUILD_BENCH=OFF >/dev/null

supp=$root/tests/sanitizers
export ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1
export LSAN_OPTIONS=suppressions=$supp/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=suppressions=$supp/ubsan.supp:print_stacktrace=1:halt_on_error=1

if $make_corpus; then
  cmake --build "$build" --parallel "$(nproc)" --target superion-fuzz-make-corpus
  rm -rf "$fuzz_src/corpus"
  "$build/bin/superion-fuzz-make-corpus" "$fuzz_src/corpus" "$root"
  du -sh "$fuzz_src"/corpus/* 
  exit 0
fi

build_targets=()
for t in "${targets[@]}"; do build_targets+=("superion_fuzz_$t"); done
cmake --build "$build" --parallel "$(nproc)" --target "${build_targets[@]}"

work=$build/fuzz-work
findings=$build/findings
rm -rf "$work"
mkdir -p "$work" "$findings"

run_one() {
  local t=$1 dir=$work/$1
  mkdir -p "$dir/corpus" "$dir/artifacts"
  cp -r "$fuzz_src/corpus/$t/." "$dir/corpus/" 2>/dev/null || true
  cp -r "$fuzz_src/regressions/$t/." "$dir/corpus/" 2>/dev/null || true
  rm -f "$dir/corpus/.gitkeep"
  local rc=0
  (cd "$dir" && "$build/bin/superion_fuzz_$t" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
     -print_final_stats=1 -artifact_prefix="$dir/artifacts/" corpus >"$dir/log" 2>&1) || rc=$?
  echo "$rc" >"$dir/rc"
}

jobs=${SUPERION_FUZZ_JOBS:-$(nproc)}
start=$SECONDS
for t in "${targets[@]}"; do
  while (($(jobs -rp | wc -l) >= jobs)); do wait -n || true; done
  echo "fuzz: $t (${seconds}s)"
  run_one "$t" &
done
wait

failed=()
printf '%-18s %10s %8s %8s %8s  %s\n' target execs exec/s cov ft result
for t in "${targets[@]}"; do
  dir=$work/$t
  rc=$(cat "$dir/rc")
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$dir/log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$dir/log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$dir/log" | tail -1 | cut -d' ' -f2)
  result=ok
  if [ "$rc" != 0 ] || compgen -G "$dir/artifacts/*" >/dev/null; then
    result="FAILED (rc $rc, log $dir/log)"
    failed+=("$t")
    mkdir -p "$findings/$t"
    cp "$dir"/artifacts/* "$findings/$t/" 2>/dev/null || true
    if [ "${CI:-}" != true ]; then
      mkdir -p "$fuzz_src/regressions/$t"
      cp "$dir"/artifacts/* "$fuzz_src/regressions/$t/" 2>/dev/null || true
    fi
  fi
  printf '%-18s %10s %8s %8s %8s  %s\n' "$t" "${execs:--}" "${rate:--}" "${cov:--}" "${ft:--}" "$result"
done
echo "fuzz: ${#targets[@]} targets, ${seconds}s each, $((SECONDS - start))s"
if ((${#failed[@]})); then
  echo "fuzz: FAILED: ${failed[*]} (inputs in $findings; tail of each log:)" >&2
  for t in "${failed[@]}"; do tail -40 "$work/$t/log" >&2; done
  exit 1
fi
