lps_add_gtest(test_assist
  SOURCES test_ground_segmentation.cpp test_object_clusters.cpp
  LIBS lps_model LABELS unit data)

# Runs the built `lps` binary.
lps_add_gtest(test_assist_cli
  SOURCES test_assist_cli.cpp
  LIBS lps_model nlohmann_json::nlohmann_json LABELS unit data)
add_dependencies(test_assist_cli lps)
