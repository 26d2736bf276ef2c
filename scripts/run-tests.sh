#!/usr/bin/env bash
# Set-up command 2: install what is missing, check that the model is as
# generated and the sources are formatted, then build with clang under
# ASan + UBSan (warnings as errors), pass the whole test suite (ctest) on that
# build and fuzz the parsers (scripts/run-sanitized-tests.sh). Fails if any
# step fails. One build keeps CI inside its time (docs/FUZZING.md); the
# sanitized build's logs are bit-identical to the ordinary gcc build's.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/check-model.sh
./scripts/check-format.sh
./scripts/run-sanitized-tests.sh
