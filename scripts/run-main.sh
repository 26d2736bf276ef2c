#!/usr/bin/env bash
# Set-up command 1, the main job: install what is missing, build, and run,
# headless, into out/main/:
#   log.csv, summary.json   KUBIR's fastest sustained walk within its drives
#                           (kubir run walk_drives: walk_fast's gait on the
#                           robot's DC-motor drives, 0.2 m steps at 2.83 x
#                           its step times, about 0.11 m/s)
#   video.mp4               its offscreen video, 1280x720 at 30 fps (OSMesa)
#   ideal/                  the same walk on ideal torque sources
#                           (walk_drives_ideal), for comparison
#   report.html, report/    plots and tables (kubir report), the ideal-drive
#                           run beside it, the leg motors on their
#                           torque-speed planes
#   dynamic_walk_ideal/     walk_fast_ideal, the 0.46 m/s dynamic walk, which
#                           needs ideal drives, with its report beside the same
#                           walk with the stabilizer off (no_stabilizer/,
#                           walk_fast_no_stabilizer_ideal)
# (`kubir run` with no scenario runs the thesis's static walk, walk_forward, on
# KUBIR's drives.)
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
out=${KUBIR_OUT:-out/main}
mkdir -p "$out"
./build/kubir model info
./build/kubir run walk_drives --out "$out" --video "$out/video.mp4"
./build/kubir run walk_drives_ideal --out "$out/ideal"
./build/kubir report "$out" --compare "$out/ideal"
fast="$out/dynamic_walk_ideal"
./build/kubir run walk_fast_ideal --out "$fast"
./build/kubir run walk_fast_no_stabilizer_ideal --out "$fast/no_stabilizer"
./build/kubir report "$fast" --compare "$fast/no_stabilizer"
echo "main job done: $out/summary.json, $out/video.mp4, $out/report.html" \
  "(and $fast/report.html)"
