#!/usr/bin/env bash
# Recorder throughput on loopback: 1280x720 bgr8 images at 30 Hz and 640x480 organised clouds at
# 10 Hz, both reliable, for SECONDS (default 60), recorded by superion-record. Prints one JSON
# object: per stream the samples sent, recorded and lost (sent - recorded), what the recorder
# counted as lost by DDS and dropped by its queue, the recorder's CPU (percent of one core over
# the run), the disk rate, and the load average before and after. Extra arguments go to
# superion-record (e.g. --compress).
# usage: record_bench.sh BIN_DIR [SECONDS] [DOMAIN] [superion-record options...]
set -euo pipefail
bin=$1
secs=${2:-60}
domain=${3:-119}
shift $(($# < 3 ? $# : 3))
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
"$bin/superion-record" -d "$domain" -o "$work/bag" -q "$@" >"$work/rec.log" 2>&1 &
rec=$!
sleep 1
hz=$(getconf CLK_TCK)
ticks0=$(awk '{print $14 + $15}' "/proc/$rec/stat")
t0=$(date +%s.%N)
"$bin/superion-bus" -d "$domain" stream-publish --duration "$secs" --rate 30 --width 1280 --height 720 \
  --qos reliable --depth 90 --topic rt/superion/bench/image >"$work/image.json" &
img=$!
"$bin/superion-bus" -d "$domain" stream-publish --cloud --duration "$secs" --rate 10 --width 640 --height 480 \
  --qos reliable --depth 30 --topic rt/superion/bench/cloud >"$work/cloud.json" &
cld=$!
wait "$img" "$cld"
# The recorder's CPU time (user + system clock ticks, fields 14 and 15 of /proc/PID/stat) from
# the start of the streams to their end (the publishers wait for the recorder's acks).
ticks1=$(awk '{print $14 + $15}' "/proc/$rec/stat")
t1=$(date +%s.%N)
kill -INT "$rec"
wait "$rec" || true
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

field() { sed -n "s/.*\"$2\": \([0-9]*\).*/\1/p" "$1"; }
count() { sqlite3 "$work"/bag/*_0.db3 "SELECT count(*) FROM messages m JOIN topics t ON t.id = m.topic_id WHERE t.name = '$1'"; }
# "  rt/superion/bench/image   1800 msgs   4976.6 MB  lost 0  dropped 0"
rec_field() { sed -n "s|^ *$1 .* lost \([0-9]*\)  dropped \([0-9]*\)$|\\$2|p" "$work/rec.log"; }
sent_img=$(field "$work/image.json" sent)
sent_cld=$(field "$work/cloud.json" sent)
rec_img=$(count /superion/bench/image)
rec_cld=$(count /superion/bench/cloud)
bytes=$(du -sb "$work/bag" | cut -f1)
peak=$(sed -n 's/^recorded .* queue peak \([0-9.]*\) MB$/\1/p' "$work/rec.log")
awk -v s="$secs" -v si="${sent_img:-0}" -v ri="$rec_img" -v sc="${sent_cld:-0}" -v rc="$rec_cld" -v b="$bytes" \
    -v t="$((ticks1 - ticks0))" -v hz="$hz" -v t0="$t0" -v t1="$t1" \
    -v li="$(rec_field rt/superion/bench/image 1)" -v di="$(rec_field rt/superion/bench/image 2)" \
    -v lc="$(rec_field rt/superion/bench/cloud 1)" -v dc="$(rec_field rt/superion/bench/cloud 2)" \
    -v peak="${peak:-0}" -v lb="$load_before" -v la="$load_after" -v args="$*" 'BEGIN {
  wall = t1 - t0;
  ok = (si > 0 && sc > 0 && si == ri && sc == rc && li + di + lc + dc == 0) ? "true" : "false";
  printf "{\"benchmark\": \"record_throughput\", \"seconds\": %d, \"recorder_options\": \"%s\", ", s, args;
  printf "\"images\": {\"sent\": %d, \"recorded\": %d, \"lost\": %d, \"dds_lost\": %d, \"queue_dropped\": %d}, ", si, ri, si - ri, li, di;
  printf "\"clouds\": {\"sent\": %d, \"recorded\": %d, \"lost\": %d, \"dds_lost\": %d, \"queue_dropped\": %d}, ", sc, rc, sc - rc, lc, dc;
  # The streams last longer than SECONDS when reliable flow control slows the publishers down.
  printf "\"stream_wall_s\": %.1f, \"image_rate_hz\": %.1f, \"cloud_rate_hz\": %.1f, ", wall, si / wall, sc / wall;
  printf "\"recorder_cpu_percent\": %.1f, \"disk_MBps\": %.1f, \"bag_MB\": %.1f, \"queue_peak_MB\": %.1f, ", 100 * t / hz / wall, b / 1e6 / wall, b / 1e6, peak;
  printf "\"loadavg_before\": \"%s\", \"loadavg_after\": \"%s\", \"ok\": %s}\n", lb, la, ok;
}'
