#!/usr/bin/env bash
# Sets everything up and runs the whole test suite with warnings as errors (what CI runs).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build -DFUZZYGAIT_WERROR=ON
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
