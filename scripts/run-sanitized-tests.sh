#!/usr/bin/env bash
# The whole test suite on an ASan + UBSan build (clang, warnings as errors),
# then the scenario and sweep parsers' fuzzers for a bounded time each on
# their committed seed corpora.
# The last part of the README's test command (scripts/run-tests.sh); needs
# the packages of scripts/install-deps.sh (clang, libclang-rt-dev).
#   KUBIR_FUZZ_SECONDS   fuzzing time per fuzzer (default 30; 0 skips fuzzing)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
fuzz_seconds=${KUBIR_FUZZ_SECONDS:-30}

# line tables only: reports keep file:line, the build is ~15 % faster
CC=clang CXX=clang++ cmake -S . -B build-asan -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKUBIR_SANITIZE=ON -DKUBIR_FUZZ=ON \
  -DKUBIR_WERROR=ON \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" \
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" >/dev/null
cmake --build build-asan -j"$jobs"

# any report fails the run; leaks inside Mesa's own libraries are suppressed
# by library name (scripts/lsan.supp), ours are not
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
echo "run-sanitized-tests: ctest on the ASan + UBSan build"
ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 900

# each parser's fuzzer on its seed corpus (a fresh working corpus per run)
fuzz() {
  local name=$1 seeds=$2 corpus status
  echo "run-sanitized-tests: fuzzing with $name for ${fuzz_seconds} s"
  corpus=$(mktemp -d)
  set +e
  # a fixed seed: the same mutations on every run (how many fit in the time
  # depends on the machine)
  "./build-asan/$name" -seed=1 -max_total_time="$fuzz_seconds" -timeout=30 \
    -rss_limit_mb=2048 -print_final_stats=1 "$corpus" "$seeds" 2>&1 | tail -12
  status=${PIPESTATUS[0]}
  set -e
  rm -rf "$corpus"
  # libFuzzer exits non-zero on a crash, leak, timeout or sanitizer report
  if [ "$status" -ne 0 ]; then
    echo "run-sanitized-tests: $name found a failing input (exit $status)" >&2
    exit "$status"
  fi
}
if [ "$fuzz_seconds" -gt 0 ]; then
  fuzz scenario_fuzz fuzz/corpus/scenario
  fuzz sweep_fuzz fuzz/corpus/sweep
fi
echo "run-sanitized-tests: passed"
