#!/usr/bin/env bash
# Installs every Debian package fuzzygait needs to build, test and benchmark, then configures and builds.
# Idempotent: packages already present are not fetched again; apt-get update runs only when some are missing.
# Usage: scripts/setup.sh [BUILD_DIR] [extra cmake arguments...]
# FUZZYGAIT_SETUP_TARGETS="a b" builds only those targets (the demo builds the command line alone); default: all.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake ninja-build g++ pkg-config          # build
  libgtest-dev libgmock-dev                 # tests
  libbenchmark-dev                          # bench/
  libeigen3-dev                             # least squares in training
  nlohmann-json3-dev                        # scenes, body.json, metrics.json, reports
  libcli11-dev                              # the command line
  fuzzylite libfuzzylite-dev                # test oracle and benchmark peer only, never linked into the library
)
if [ -f scripts/packages-extra.txt ]; then
  mapfile -t extra < <(grep -v '^\s*#' scripts/packages-extra.txt | awk '{print $1}' | grep .)
  packages+=("${extra[@]}")
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build_dir="${1:-build}"
shift || true
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
targets=()
for t in ${FUZZYGAIT_SETUP_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build_dir" --parallel "${targets[@]}"
