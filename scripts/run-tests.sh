#!/usr/bin/env bash
# Set-up command 2: install what is missing, build, and run the whole test
# suite (ctest); then the same suite on a clang ASan + UBSan build and the
# parsers' fuzzers (scripts/run-sanitized-tests.sh). Fails if any step fails.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
./scripts/check-model.sh
./scripts/check-format.sh
jobs=$(nproc 2>/dev/null || echo 2)
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 900
./scripts/run-sanitized-tests.sh
