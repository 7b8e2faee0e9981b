#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (GUI tests under Xvfb).
set -euo pipefail
cd "$(dirname "$0")"
app/scripts/install-deps.sh
app/scripts/build.sh
cd build
# One X server for the whole run: GUI tests open real widgets and a real VTK render window.
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure -j "${LPS_TEST_JOBS:-2}" \
  --timeout 600 "$@"
