#!/usr/bin/env bash
# The whole test suite again on an ASan + UBSan build (clang), then the
# scenario-parser fuzzer for a bounded time on the committed seed corpus.
# Part of the README's test command (scripts/run-tests.sh); needs the
# packages of scripts/install-deps.sh (clang, libclang-rt-dev).
#   KUBIR_FUZZ_SECONDS   fuzzing time (default 60; 0 skips fuzzing)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
fuzz_seconds=${KUBIR_FUZZ_SECONDS:-60}

CC=clang CXX=clang++ cmake -S . -B build-asan -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKUBIR_SANITIZE=ON -DKUBIR_FUZZ=ON >/dev/null
cmake --build build-asan -j"$jobs"

# any report fails the run; leaks inside Mesa's own libraries are suppressed
# by library name (scripts/lsan.supp), ours are not
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
echo "run-sanitized-tests: ctest on the ASan + UBSan build"
ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 900

if [ "$fuzz_seconds" -gt 0 ]; then
  echo "run-sanitized-tests: fuzzing the scenario parser for ${fuzz_seconds} s"
  corpus=$(mktemp -d)
  trap 'rm -rf "$corpus"' EXIT
  set +e
  ./build-asan/scenario_fuzz -max_total_time="$fuzz_seconds" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 "$corpus" fuzz/corpus/scenario \
    2>&1 | tail -20
  # libFuzzer exits non-zero on a crash, leak, timeout or sanitizer report
  status=${PIPESTATUS[0]}
  set -e
  if [ "$status" -ne 0 ]; then
    echo "run-sanitized-tests: the fuzzer found a failing input (exit $status)" >&2
    exit "$status"
  fi
fi
echo "run-sanitized-tests: passed"
