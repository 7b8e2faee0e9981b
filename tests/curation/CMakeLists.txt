# Pseudo-label curation: thresholds, decisions, export; one end-to-end test runs `lps pseudo
# generate` with a random model (only where lps has the network commands).
set(LPS_CURATION_TESTS test_scan_curation.cpp test_curated_export.cpp)
if(LPS_WITH_INFERENCE)
  list(APPEND LPS_CURATION_TESTS test_curation_generate.cpp)
endif()
lps_add_gtest(test_curation
  SOURCES ${LPS_CURATION_TESTS}
  LIBS lps_model nlohmann_json::nlohmann_json LABELS unit)
add_dependencies(test_curation lps)

# The curation dock in the lps-studio window (run under xvfb-run; without a display it skips).
if(TARGET lps_widgets)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
  lps_add_gtest(test_curation_dock
    SOURCES ../widgets/studio_test_main.cpp test_curation_dock.cpp
    LIBS lps_studio_features lps_widgets Qt5::Test LABELS gui)
  add_dependencies(test_curation_dock lps)
endif()
