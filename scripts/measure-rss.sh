#!/bin/sh
# Resident memory of one long headless run, sampled from /proc every second
# (docs/PERFORMANCE.md): prints "wall_s rss_kib" lines, then the first,
# last and largest sample. Usage: scripts/measure-rss.sh [SCENARIO] [SIM_S] [OUT]
set -eu
scenario=${1:-walk_forward_ideal}
sim_s=${2:-600}
out=${3:-/tmp/kubir_rss_run}
bin=$(dirname "$0")/../build/kubir
"$bin" run "$scenario" --duration "$sim_s" --out "$out" 2>/dev/null &
pid=$!
start=$(date +%s)
samples=$(mktemp)
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  [ -n "$rss" ] && echo "$(($(date +%s) - start)) $rss" | tee -a "$samples"
  sleep 1
done
wait "$pid"
awk 'NR == 1 {first = $2} {last = $2; if ($2 > max) max = $2}
     END {printf "rss first %d KiB, last %d KiB, max %d KiB over %d samples\n",
          first, last, max, NR}' "$samples"
rm -f "$samples"
