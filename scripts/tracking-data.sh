# Sourced by scripts/plot-tracking.sh and scripts/robustness.sh: finds the data folder and the
# evaluator, with `tool` (the script's name, for messages) set by the caller.
#   tracking_setup [DATA_DIR]  sets data and eval_bin; exits 0 without data, 1 without the evaluator
#   find_sequence NAME         prints DATA/vision/NAME or DATA/NAME (the one with img/), or nothing
# DATA_DIR defaults to $SUPERION_DATA_DIR, else ../shared/data beside the repo; the evaluator is
# $SUPERION_BUILD_DIR/bin/superion-eval (default build/).
tracking_setup() {
  local root
  root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  eval_bin=${SUPERION_BUILD_DIR:-$root/build}/bin/superion-eval
  if [ $# -ge 1 ]; then
    data=$1
  elif [ -n "${SUPERION_DATA_DIR:-}" ]; then
    data=$SUPERION_DATA_DIR
  else
    data=$root/../shared/data
  fi
  if [ ! -d "$data" ]; then
    echo "$tool: no data folder ($data; pass DATA_DIR or set SUPERION_DATA_DIR); skipping"
    exit 0
  fi
  if [ ! -x "$eval_bin" ]; then
    echo "$tool: $eval_bin not found: build it first (scripts/build.sh, or set SUPERION_BUILD_DIR)" >&2
    exit 1
  fi
}

find_sequence() {
  local dir
  for dir in "$data/vision/$1" "$data/$1"; do
    if [ -d "$dir/img" ]; then echo "$dir"; return; fi
  done
}
