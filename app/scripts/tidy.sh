#!/usr/bin/env bash
# clang-tidy with the repository's .clang-tidy (bugprone-*, performance-*) over the C++ files
# changed against a base (default: main), or every file with --all. Uses build/'s
# compile_commands.json (configure first: app/scripts/build.sh). Exit status 1 when it warns.
#   app/scripts/tidy.sh            # files changed since main
#   app/scripts/tidy.sh --all      # the whole tree (slow: about a minute per file with torch)
set -euo pipefail
cd "$(dirname "$0")/../.."
command -v clang-tidy >/dev/null || { echo "clang-tidy not found (apt-get install clang-tidy)"; exit 2; }
[[ -f build/compile_commands.json ]] || { echo "no build/compile_commands.json: run app/scripts/build.sh"; exit 2; }
if [[ "${1:-}" == "--all" ]]; then
  mapfile -t files < <(git ls-files '*.cpp')
else
  mapfile -t files < <(git diff --name-only --diff-filter=d "${1:-main}" -- '*.cpp')
fi
((${#files[@]})) || { echo "no changed .cpp files"; exit 0; }
log=$(mktemp)
clang-tidy -p build --quiet "${files[@]}" 2>/dev/null | tee "$log"
if grep -q "warning:" "$log"; then rm -f "$log"; exit 1; fi
rm -f "$log"
