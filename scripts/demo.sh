#!/usr/bin/env bash
# Sets everything up and runs the main job on its built-in default: a level adult walk with the default
# controller set, written to out/walk (motion.csv, terrain.csv, body.json, motion.bvh, motion.glb,
# metrics.json), with its joint curves plotted against the references and a filmstrip of its poses.
set -euo pipefail
cd "$(dirname "$0")/.."
# Only the command line is built here (a few minutes on two cores; ninja shows its progress): the tests,
# benchmarks and the viewer are built by scripts/test.sh, in the same folder.
FUZZYGAIT_SETUP_TARGETS=fuzzygait scripts/setup.sh build
fuzzygait=./build/apps/cli/fuzzygait
$fuzzygait walk --out out/walk
$fuzzygait plot curves out/walk --out out/walk/curves.png
$fuzzygait render out/walk --out out/walk/filmstrip.png
echo "open out/walk/motion.bvh or out/walk/motion.glb in Blender; see out/walk/curves.png and out/walk/metrics.json"
