# Pre-labelling: the prediction layer, acceptance rules and files (no display), and the window
# workflow with a small random-weight model (run under xvfb-run; without a display it skips).
lps_add_gtest(test_prelabel_model SOURCES test_prelabel_model.cpp LIBS lps_model LABELS unit)

if(TARGET lps_widgets AND LPS_WITH_INFERENCE)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
  lps_add_gtest(test_prelabel_window
    SOURCES ../widgets/studio_test_main.cpp test_prelabel_window.cpp
    LIBS lps_studio_features lps_widgets lps_inference Qt5::Test LABELS gui)
endif()
