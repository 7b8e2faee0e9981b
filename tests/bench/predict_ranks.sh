#!/usr/bin/env bash
# Scans per second of `lps predict` with 1 and with 2 MPI ranks on this machine (issue #11).
# Usage: tests/bench/predict_ranks.sh BUILD_DIR [SCANS] [PRESET]
# Simulates SCANS scans (default 8), writes a random-weight model (default preset lite), then
# prints the JSON throughput fields of one process and of `mpirun -np 2`. Random weights cost
# the same forward pass as trained ones.
set -euo pipefail
build=${1:?usage: predict_ranks.sh BUILD_DIR [SCANS] [PRESET]}
scans=${2:-8}
preset=${3:-lite}
lps="$(cd "$build" && pwd)/app/lps"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$lps" simulate --out "$work/sim" --sequences 00 --scans "$scans" --seed 1 >/dev/null
"$lps" model-init --preset "$preset" --out "$work/model.h5" >/dev/null
fields='"(ranks|scans|wall_seconds|scans_per_second|ms_per_scan_mean|ms_network)"'
echo "1 process:"
"$lps" predict --model "$work/model.h5" --dataset "$work/sim" --out "$work/p1" --json 2>/dev/null |
  grep -E "$fields"
echo "mpirun -np 2:"
mpirun --allow-run-as-root --oversubscribe -np 2 "$lps" predict --model "$work/model.h5" \
  --dataset "$work/sim" --out "$work/p2" --json 2>/dev/null | grep -E "$fields"
cmp -s <(cd "$work/p1" && find . -type f -exec md5sum {} + | sort -k2) \
  <(cd "$work/p2" && find . -type f -exec md5sum {} + | sort -k2) &&
  echo "predictions byte-identical" || echo "PREDICTIONS DIFFER"
