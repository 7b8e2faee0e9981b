lps_add_gtest(test_lps_cli SOURCES test_info_project.cpp test_simulate_cli.cpp
  LIBS lps_model lps_opencv nlohmann_json::nlohmann_json LABELS unit data)
add_dependencies(test_lps_cli lps)
# README's Layout rules on the source tree's #include lines (which folder may include which).
lps_add_gtest(test_include_layering SOURCES test_include_layering.cpp LIBS lps_model LABELS unit)
