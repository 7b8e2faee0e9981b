# Failure review: figures equal `lps eval` (runs the built binary), per-point error maps, CSV.
lps_add_gtest(test_review
  SOURCES test_review_session.cpp test_point_error_map.cpp test_review_confusion.cpp
  LIBS lps_model nlohmann_json::nlohmann_json LABELS unit)
add_dependencies(test_review lps)

# The review dock in the lps-studio window (run under xvfb-run; without a display it skips).
if(TARGET lps_widgets)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
  lps_add_gtest(test_review_dock
    SOURCES ../widgets/studio_test_main.cpp test_review_dock.cpp test_review_window.cpp
    LIBS lps_studio_features lps_widgets Qt5::Test LABELS gui)
  add_dependencies(test_review_dock lps)
endif()
