#!/usr/bin/env bash
# Builds lps_model, the lps command line and the tests with AddressSanitizer and
# UndefinedBehaviorSanitizer (plus float-cast-overflow, which GCC leaves out of "undefined") in
# build-asan/, without the GUI and without LibTorch, then runs the `unit` tier there: the unit
# tests and the fuzz run over every parser (test_fuzz). Extra arguments go to ctest, e.g.
#   app/scripts/sanitize.sh -R Fuzz
# A memory error, leak or undefined behaviour fails the test that triggered it.
set -euo pipefail
cd "$(dirname "$0")/../.."
app/scripts/install-deps.sh
export CCACHE_BASEDIR="$PWD"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DLPS_BUILD_GUI=OFF -DLPS_WITH_INFERENCE=OFF \
  -DLPS_SANITIZE=address,undefined,float-cast-overflow >/dev/null
# Only the unit tier's executables (and what they run: lps, workflow_probe), not the benchmarks.
cmake --build build-asan -j "${LPS_JOBS:-2}" --target lps_unit_tests
cd build-asan
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"
ctest --output-on-failure -j "${LPS_TEST_JOBS:-2}" --timeout 900 -L unit "$@"
