#!/usr/bin/env bash
# Set-up command 1, the main job: install what is missing, build, run the
# dynamic walk (walk_fast: 18 steps of 0.25 m at 0.6 s, ZMP preview control,
# about 0.46 m/s) headless, and write into out/main/:
#   log.csv, summary.json   the run (kubir run walk_fast)
#   video.mp4               offscreen video, 1280x720 at 30 fps (OSMesa)
#   no_stabilizer/          the same walk with the stabilizer off
#                           (walk_fast_no_stabilizer), for comparison
#   report.html, report/    plots and tables (kubir report), with the
#                           no-stabilizer run beside it
# (`kubir run` with no scenario runs the thesis's static walk, walk_forward.)
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
out=${KUBIR_OUT:-out/main}
mkdir -p "$out"
./build/kubir model info
./build/kubir run walk_fast --out "$out" --video "$out/video.mp4"
./build/kubir run walk_fast_no_stabilizer --out "$out/no_stabilizer"
./build/kubir report "$out" --compare "$out/no_stabilizer"
echo "main job done: $out/summary.json, $out/video.mp4, $out/report.html"
