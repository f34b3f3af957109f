#!/usr/bin/env bash
# Sets everything up and runs what CI runs:
#   1. the whole suite, warnings as errors                         (folder build)
#   2. the whole suite again under address + undefined-behaviour sanitizers  (folder build-san)
#   3. every fuzz target, briefly, over its seed corpus (clang)    (folder build-fuzz)
# Usage: scripts/test.sh [--quick]        --quick: step 1 only
# FUZZYGAIT_BUILD_PREFIX=name renames the folders (name, name-san, name-fuzz), FUZZYGAIT_FUZZ_RUNS sets the
# executions per fuzz target (default 20000).
set -euo pipefail
cd "$(dirname "$0")/.."
prefix="${FUZZYGAIT_BUILD_PREFIX:-build}"
fuzz_runs="${FUZZYGAIT_FUZZ_RUNS:-20000}"
jobs="$(nproc)"
started=$SECONDS
stage() { echo "== $1 ($((SECONDS - started)) s so far)"; }

stage "normal build and suite: $prefix"
scripts/setup.sh "$prefix" -DFUZZYGAIT_WERROR=ON
ctest --test-dir "$prefix" --output-on-failure --parallel "$jobs"
[ "${1:-}" = "--quick" ] && exit 0

# Benchmarks measure nothing under the sanitizers, so that build leaves them out. A sanitizer report
# fails the test that triggered it (halt_on_error); the CLI tests' child processes inherit these options.
stage "sanitized build and suite: $prefix-san"
scripts/setup.sh "$prefix-san" -DFUZZYGAIT_WERROR=ON -DFUZZYGAIT_SANITIZE=ON -DFUZZYGAIT_BUILD_BENCH=OFF
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/hardening/lsan.supp:print_suppressions=0"
ctest --test-dir "$prefix-san" --output-on-failure --parallel "$jobs"
unset ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS

stage "fuzz targets: $prefix-fuzz, $fuzz_runs executions each"
cmake -S . -B "$prefix-fuzz" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_COMPILER=clang -DFUZZYGAIT_FUZZ=ON -DFUZZYGAIT_BUILD_TESTS=OFF -DFUZZYGAIT_BUILD_BENCH=OFF >/dev/null
cmake --build "$prefix-fuzz" --parallel "$jobs" --target fuzzers
fuzz/run.sh "$prefix-fuzz" "$fuzz_runs"
stage "done"
