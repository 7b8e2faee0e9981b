#!/usr/bin/env bash
# libFuzzer + ASan + UBSan on the parsers that build from a few sources (clang; no CMake build
# needed): each target of tests/fuzz/targets with its parser's sources, started from the seed
# corpora test_fuzz writes. SECONDS per target (default 30). Needs build/tests/fuzz/test_fuzz.
#   app/scripts/fuzz-parsers.sh 60
set -uo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-30}
out=$(mktemp -d)
LPS_FUZZ_SEED_DIR="$out/seeds" build/tests/fuzz/test_fuzz >/dev/null
CXX=(clang++ -std=c++17 -O1 -g -DLPS_LIBFUZZER -fsanitize=fuzzer,address,undefined
     -fno-sanitize-recover=all -I. -I/usr/include/eigen3)
COMMON=(tests/fuzz/Mutations.cpp tests/fuzz/ScratchFiles.cpp model/io/AtomicFile.cpp)
status=0
run() {
  local name=$1 corpus=$2
  shift 2
  if ! "${CXX[@]}" "$@" "${COMMON[@]}" -o "$out/$name" >"$out/$name.build" 2>&1; then
    echo "$name: build failed ($out/$name.build)"; status=1; return
  fi
  "$out/$name" "$out/seeds/$corpus" -max_total_time="$seconds" -malloc_limit_mb=256 -artifact_prefix="$out/$name-" \
    >"$out/$name.log" 2>&1
  local rc=$?
  echo "$name: rc $rc, $(grep -o 'Done [0-9]* runs' "$out/$name.log")" \
       "$(grep -m1 'SUMMARY' "$out/$name.log")"
  ((rc == 0)) || status=1
}
run kitti KittiBin tests/fuzz/targets/fuzz_kitti_bin.cpp model/io/PointCloudReaders.cpp
run nuscenes NuScenesPcdBin tests/fuzz/targets/fuzz_nuscenes_bin.cpp model/io/PointCloudReaders.cpp
run pcd Pcd tests/fuzz/targets/fuzz_pcd.cpp model/io/PointCloudReaders.cpp
run npy Npy tests/fuzz/targets/fuzz_npy.cpp model/nuscenes/NpyArray.cpp
run candidates CandidateTable tests/fuzz/targets/fuzz_candidate_table.cpp \
  model/curation/CandidateTable.cpp
run poses PosesTxt tests/fuzz/targets/fuzz_poses.cpp model/io/SensorPoses.cpp
run calib CalibTxt tests/fuzz/targets/fuzz_calib.cpp model/io/SensorPoses.cpp
run journal EditJournal tests/fuzz/targets/fuzz_edit_journal.cpp model/annotation/EditJournal.cpp \
  model/annotation/LabelDiff.cpp model/annotation/JournalChecksum.cpp
run label LabelFile tests/fuzz/targets/fuzz_label_file.cpp model/io/LabelFile.cpp
run lidarseg LidarsegBin tests/fuzz/targets/fuzz_lidarseg.cpp model/nuscenes/LidarsegFile.cpp
run schema SchemaYaml tests/fuzz/targets/fuzz_schema_yaml.cpp model/schema/LabelSchema.cpp \
  model/io/ResourcePaths.cpp -lyaml-cpp
run zip ZipMember tests/fuzz/targets/fuzz_zip_member.cpp model/nuscenes/ZipArchive.cpp \
  model/nuscenes/NpyArray.cpp -lzip
echo "logs and crash inputs in $out"
exit $status
