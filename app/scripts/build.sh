#!/usr/bin/env bash
# Configures and builds LPS Studio (Release, ccache when present, -j2) into ./build.
set -euo pipefail
cd "$(dirname "$0")/../.."
# Paths relative to the checkout in ccache's keys, so every clone reuses the same cache.
export CCACHE_BASEDIR="$PWD"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j "${LPS_JOBS:-2}"
