#!/usr/bin/env bash
# Fails (and names the files) when a tracked C++ file differs from what clang-format makes of it
# with the repository's .clang-format. Fix with: git ls-files '*.cpp' '*.h' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/../.."
command -v clang-format >/dev/null || { echo "clang-format not found (app/scripts/install-deps.sh)"; exit 2; }
git ls-files '*.cpp' '*.h' | xargs clang-format --dry-run --Werror
