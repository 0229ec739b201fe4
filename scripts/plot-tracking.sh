#!/usr/bin/env bash
# The OTB-style success plot of docs/vision.md: runs `superion-eval track --json` with every tracker
# on otb_crossing and vot_bag of the data folder, then `superion-eval plot-success` on the JSON
# (one panel per sequence, one curve per tracker, AUC in the legend).
#
#   scripts/plot-tracking.sh [DATA_DIR]
#
# DATA_DIR: the data folder (default $SUPERION_DATA_DIR, else ../shared/data beside the repo); the
# sequences are looked for in DATA_DIR/vision/<name> and DATA_DIR/<name>. Without it the script
# says so and exits 0. The evaluator is $SUPERION_BUILD_DIR/bin/superion-eval (default build/):
# build it first (scripts/build.sh). Environment:
#   TRACKERS   comma-separated (default dat,dat-struck,kcf,bacf,struck,opencv-kcf,opencv-csrt)
#   PROTOCOL   ope (default), tre or sre: plot the plain runs or the robustness runs' mean curves
#   EVAL_ARGS  more track options, e.g. "--degrade noise" or "--keep-freed-memory"
#   OUTPUT     the PNG (default docs/img/tracking_success.png)
#   KEEP_JSON  a folder to keep the JSON in (default: a temporary folder, removed at the end)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
trackers=${TRACKERS:-dat,dat-struck,kcf,bacf,struck,opencv-kcf,opencv-csrt}
protocol=${PROTOCOL:-ope}
output=${OUTPUT:-$root/docs/img/tracking_success.png}
read -r -a extra <<<"${EVAL_ARGS:-}"

tool=plot-tracking
# shellcheck source=tracking-data.sh
source "$root/scripts/tracking-data.sh"
tracking_setup "$@"
case $protocol in
  ope) protocol_args=() ;;
  tre | sre) protocol_args=("--$protocol") ;;
  *) echo "plot-tracking: PROTOCOL must be ope, tre or sre (not '$protocol')" >&2; exit 1 ;;
esac

if [ -n "${KEEP_JSON:-}" ]; then
  json_dir=$KEEP_JSON
  mkdir -p "$json_dir"
else
  json_dir=$(mktemp -d)
  trap 'rm -rf "$json_dir"' EXIT
fi

inputs=()
for name in otb_crossing vot_bag; do
  seq=$(find_sequence "$name")
  if [ -z "$seq" ]; then
    echo "plot-tracking: $name not in $data; skipping it"
    continue
  fi
  gt=()
  if [ "$name" = vot_bag ]; then gt=(--gt "$seq/groundtruth_rect_derived.txt"); fi
  echo "plot-tracking: $name ($trackers) $(date -u +%FT%TZ), $(uptime | sed 's/.*load/load/')"
  "$eval_bin" track --sequence "$seq" "${gt[@]}" --tracker "$trackers" "${protocol_args[@]}" "${extra[@]}" --json \
    >"$json_dir/$name.json"
  inputs+=("$json_dir/$name.json")
done
if [ ${#inputs[@]} -eq 0 ]; then
  echo "plot-tracking: neither otb_crossing nor vot_bag in $data; nothing to plot"
  exit 0
fi
mkdir -p "$(dirname "$output")"
"$eval_bin" plot-success --input "${inputs[@]}" --protocol "$protocol" --output "$output"
echo "plot-tracking: done $(date -u +%FT%TZ), $(uptime | sed 's/.*load/load/')"
