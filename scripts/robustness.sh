#!/usr/bin/env bash
# The robustness measure of docs/vision.md: the mean success AUC of each tracker over many runs per
# development sequence, so that a change is judged by more than one draw of a single run. For
# otb_crossing and vot_bag, on the plain sequence and on each of the evaluator's degraded copies
# (noise, blur, dark, jpeg, half, gray, occlude, the reordered reverse and fast, edge, zoom and the
# chain reverse,zoom), it runs
# `superion-eval track --tre --sre --json` and averages 16 runs: the plain (OPE) run, TRE's 7 later
# starts and SRE's 8 perturbed boxes. A copy on which SRE cannot start (a box scaled below the 8 px
# DAT needs, as Crossing's at half size) is averaged over its OPE and TRE runs only, and the table
# says so.
#
#   scripts/robustness.sh [DATA_DIR]
#
# DATA_DIR as for scripts/plot-tracking.sh (default $SUPERION_DATA_DIR, else ../shared/data beside
# the repo; without it the script says so and exits 0). Environment:
#   TRACKERS    comma-separated (default dat)
#   CONDITIONS  space-separated copies (default
#               "none noise blur dark jpeg half gray occlude reverse fast edge zoom reverse,zoom";
#               none: the plain one; a comma chains kinds; `rotate`, the turning view, `spin`,
#               a full turn about the target, and `roll`, that turn within the middle third, are
#               not in the default so that the measure stays comparable with earlier sessions';
#               they judge the rotation filter, e.g.
#               TRACKERS=dat,dat+upright CONDITIONS="rotate spin roll")
#   JOBS        evaluator processes at once (default 1; AUCs do not depend on it, fps do)
# Prints one line per sequence, copy and tracker, then each tracker's mean per sequence and over
# both. Needs jq.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
trackers=${TRACKERS:-dat}
conditions=${CONDITIONS:-none noise blur dark jpeg half gray occlude reverse fast edge zoom reverse,zoom}
jobs=${JOBS:-1}

tool=robustness
# shellcheck source=tracking-data.sh
source "$root/scripts/tracking-data.sh"
tracking_setup "$@"
if ! command -v jq >/dev/null 2>&1; then
  echo "robustness: jq not found (scripts/setup.sh installs it)" >&2
  exit 1
fi

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# One evaluator run: sequence name, folder, copy -> $out/<name>.<copy>.json (and .nosre, the
# evaluator's error, when SRE could not start).
run_one() {
  local name=$1 seq=$2 copy=$3 gt=() degrade=()
  if [ "$name" = vot_bag ]; then gt=(--gt "$seq/groundtruth_rect_derived.txt"); fi
  if [ "$copy" != none ]; then degrade=(--degrade "$copy"); fi
  if ! "$eval_bin" track --sequence "$seq" "${gt[@]}" --tracker "$trackers" "${degrade[@]}" --threads 1 --tre --sre \
      --json >"$out/$name.$copy.json" 2>"$out/$name.$copy.err"; then
    tail -n 1 "$out/$name.$copy.err" >"$out/$name.$copy.nosre"
    "$eval_bin" track --sequence "$seq" "${gt[@]}" --tracker "$trackers" "${degrade[@]}" --threads 1 --tre \
      --json >"$out/$name.$copy.json" 2>"$out/$name.$copy.err" || {
      echo "robustness: $name ($copy) failed:" >&2
      cat "$out/$name.$copy.err" >&2
      return 1
    }
  fi
}

names=()
pids=()
for name in otb_crossing vot_bag; do
  seq=$(find_sequence "$name")
  if [ -z "$seq" ]; then
    echo "robustness: $name not in $data; skipping it"
    continue
  fi
  names+=("$name")
  for copy in $conditions; do
    run_one "$name" "$seq" "$copy" &
    pids+=($!)
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  done
done
failed=0
for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
if [ ${#names[@]} -eq 0 ]; then
  echo "robustness: neither otb_crossing nor vot_bag in $data; nothing to measure"
  exit 0
fi
# A run's 16 AUCs (OPE, TRE's later starts, SRE's): the first TRE run is the OPE run itself.
per_run='(.runs // [.])[] | [.tracker, ([.success_auc] + ((.tre.runs // [])[1:] | map(.success_auc))
  + ((.sre.runs // []) | map(.success_auc)))] | "\(.[0]) \(.[1] | length) \(.[1] | add / length)"'
echo "robustness: $(date -u +%FT%TZ), $(uptime | sed 's/.*load/load/'), trackers $trackers"
printf '%-13s %-8s %-14s %5s %s\n' sequence copy tracker runs "mean AUC"
summary=$out/summary.txt
for name in "${names[@]}"; do
  for copy in $conditions; do
    [ -s "$out/$name.$copy.json" ] || continue
    note=""
    [ -e "$out/$name.$copy.nosre" ] && note=" (no SRE: $(cat "$out/$name.$copy.nosre"))"
    jq -r "$per_run" "$out/$name.$copy.json" | while read -r tracker runs mean; do
      printf '%-13s %-8s %-14s %5s %.3f%s\n' "$name" "$copy" "$tracker" "$runs" "$mean" "$note"
      echo "$name $tracker $mean" >>"$summary"
    done
  done
done
echo "mean over the copies (each copy weighs the same):"
awk '{ s[$1" "$2] += $3; n[$1" "$2]++; t[$2] += $3; m[$2]++ }
     END { for (k in s) printf "  %-28s %.3f\n", k, s[k] / n[k];
           for (k in t) printf "  %-28s %.3f\n", "both " k, t[k] / m[k] }' "$summary" | sort
exit $failed
