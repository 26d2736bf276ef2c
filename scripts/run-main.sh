#!/usr/bin/env bash
# Set-up command 1, the main job: install what is missing, build, run the
# default scenario (the forward walk) headless, and write into out/main/:
#   log.csv, summary.json   the run (kubir run)
#   video.mp4               offscreen video, 1280x720 at 30 fps (OSMesa)
#   no_balance/             the same walk with the balance loop off
#                           (walk_no_balance), for comparison
#   report.html, report/    plots and tables (kubir report), with the
#                           no-balance run beside it
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
out=${KUBIR_OUT:-out/main}
mkdir -p "$out"
./build/kubir model info
./build/kubir run --out "$out" --video "$out/video.mp4"
./build/kubir run walk_no_balance --out "$out/no_balance"
./build/kubir report "$out" --compare "$out/no_balance"
echo "main job done: $out/summary.json, $out/video.mp4, $out/report.html"
