# Sharded batch work: shard split, completeness checks, timing and tally exchange, the ordered
# pipeline (test_batch),
# and the `lps` commands end to end, with mpirun when it is installed (test_batch_cli).
lps_add_gtest(test_batch
  SOURCES test_shard_spec.cpp test_output_completeness.cpp test_scan_timings.cpp
          test_panoptic_tally_file.cpp test_ordered_pipeline.cpp
  LIBS lps_model LABELS unit)

# The CLI tests build a tiny random model (lps_inference) and run the built lps.
if(LPS_WITH_INFERENCE)
  find_program(LPS_MPIRUN_EXECUTABLE NAMES mpirun mpiexec)
  lps_add_gtest(test_batch_cli
    SOURCES test_batch_cli.cpp
    LIBS lps_inference lps_model nlohmann_json::nlohmann_json
    PROPERTIES TIMEOUT 300 LABELS slow)
  target_compile_definitions(test_batch_cli PRIVATE
    LPS_TEST_MPIRUN="${LPS_MPIRUN_EXECUTABLE}"
    LPS_TEST_LPS_WITH_MPI=$<BOOL:${LPS_WITH_MPI}>)
  add_dependencies(test_batch_cli lps)
  lps_add_gtest(test_pseudo_batch_cli SOURCES test_pseudo_batch_cli.cpp
    LIBS lps_inference lps_model nlohmann_json::nlohmann_json PROPERTIES TIMEOUT 300 LABELS slow)
  target_compile_definitions(test_pseudo_batch_cli PRIVATE LPS_TEST_MPIRUN="${LPS_MPIRUN_EXECUTABLE}"
    LPS_TEST_LPS_WITH_MPI=$<BOOL:${LPS_WITH_MPI}>)
  add_dependencies(test_pseudo_batch_cli lps)
  lps_add_gtest(test_pseudo_search_tallies SOURCES test_pseudo_search_tallies.cpp
    LIBS lps_inference lps_model LABELS unit)
endif()
