lps_add_gtest(test_lps_cli SOURCES test_info_project.cpp
  LIBS lps_model lps_opencv nlohmann_json::nlohmann_json LABELS unit data)
add_dependencies(test_lps_cli lps)
