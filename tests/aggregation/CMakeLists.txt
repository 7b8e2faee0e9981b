lps_add_gtest(test_aggregation
  SOURCES
    test_window_registration.cpp
    test_voxel_display.cpp
    test_aggregate_editing.cpp
    test_instance_linking.cpp
    test_set_instance_id.cpp
  LIBS lps_model LABELS unit)

# The aggregated view under xvfb-run (skips without a display).
if(TARGET lps_widgets)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
  lps_add_gtest(test_aggregate_window
    SOURCES ${CMAKE_SOURCE_DIR}/tests/widgets/studio_test_main.cpp test_aggregate_window.cpp
      SimulatedSequenceFiles.cpp
    LIBS lps_studio_features lps_widgets Qt5::Test LABELS gui)
endif()
