#!/usr/bin/env bash
# Regenerates tests/hardening/reference_walk.sha256 from the current build: run it ON PURPOSE when the
# motion is meant to change (a gait or controller change), and say so in the commit message.
# Usage: scripts/update-reference-hash.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${1:-build}"
cli="$build_dir/apps/cli/fuzzygait"
reference=tests/hardening/reference_walk.sha256
[ -x "$cli" ] || { echo "update-reference-hash: no $cli; build first (cmake --build $build_dir --target fuzzygait)" >&2; exit 2; }
arguments=$(grep -m1 '^args: ' "$reference" | sed 's/^args: //')
[ -n "$arguments" ] || { echo "update-reference-hash: $reference has no 'args:' line" >&2; exit 2; }

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# shellcheck disable=SC2086  # the arguments are words on purpose
"$cli" $arguments --out "$out/walk" >/dev/null
# The fixed files of the walk (DESIGN.md, "Files a walk writes"); a file a walk adds later is checked for
# run-to-run determinism by the test, and joins here when it is listed.
files=(motion.csv terrain.csv body.json motion.bvh motion3d.csv ground.obj metrics.json)
{
  grep '^#' "$reference"
  echo "args: $arguments"
  for f in "${files[@]}"; do (cd "$out/walk" && sha256sum "$f"); done
} >"$out/reference"
if cmp -s "$out/reference" "$reference"; then
  echo "update-reference-hash: unchanged"
else
  cp "$out/reference" "$reference"
  echo "update-reference-hash: $reference updated; commit it and say why the motion changed:"
  git --no-pager diff --stat -- "$reference" || true
fi
