#!/usr/bin/env bash
# Sets everything up and runs the main job on its built-in default.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
./build/apps/cli/fuzzygait fuzzy eval data/controllers/default/hip_swing.fll --grid 5
