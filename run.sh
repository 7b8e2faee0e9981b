#!/usr/bin/env bash
# Installs what is missing, builds, and opens LPS Studio on the default data.
set -euo pipefail
cd "$(dirname "$0")"
app/scripts/install-deps.sh
app/scripts/build.sh
DATA=${LPS_DEFAULT_DATA:-"$PWD/build/default-data"}
if [[ -x build/app/lps && ! -d "$DATA/sequences" ]] && build/app/lps simulate --help >/dev/null 2>&1; then
  echo "Generating the default synthetic sequence in $DATA"
  build/app/lps simulate --out "$DATA" --sequences 00 --scans 20 --seed 1 >/dev/null
fi
if [[ ! -d "$DATA/sequences" ]]; then
  DATA="$PWD/../shared/data/semantickitti"
fi
exec build/app/lps-studio "$DATA" "$@"
