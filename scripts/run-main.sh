#!/usr/bin/env bash
# Set-up command 1, the main job: install what is missing, build, and show
# the model. (Later this runs the default walking scenario and writes its
# log, summary, video and report into out/.)
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
./build/kubir model info
