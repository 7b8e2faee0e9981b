lps_add_gtest(test_workflow
  SOURCES
    test_voxel_neighbourhood.cpp
    test_scan_consistency.cpp
    test_sequence_consistency.cpp
    test_dataset_consistency.cpp
  LIBS lps_model LABELS unit data)

# Runs the built `lps` binary.
lps_add_gtest(test_check_cli
  SOURCES test_check_cli.cpp
  LIBS lps_model nlohmann_json::nlohmann_json LABELS unit)
add_dependencies(test_check_cli lps)
