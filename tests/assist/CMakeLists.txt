lps_add_gtest(test_assist
  SOURCES test_ground_segmentation.cpp test_object_clusters.cpp test_vertical_feet.cpp
    test_ground_consistency.cpp
  LIBS lps_model LABELS unit data)

# Runs the built `lps` binary.
lps_add_gtest(test_assist_cli
  SOURCES test_assist_cli.cpp test_carry_over_cli.cpp
  LIBS lps_model nlohmann_json::nlohmann_json LABELS unit data)
add_dependencies(test_assist_cli lps)

# "Label ground" in the window (run under xvfb-run; skips without a display).
if(TARGET lps_widgets)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
  lps_add_gtest(test_assist_gui
    SOURCES ../widgets/studio_test_main.cpp test_ground_labelling_gui.cpp
      test_click_segmenting_gui.cpp
    LIBS lps_studio_features lps_widgets Qt5::Test LABELS gui data)
  set_target_properties(test_assist_gui PROPERTIES AUTOMOC ON)
endif()

lps_add_gtest(test_carry_over
  SOURCES test_label_carry_over.cpp
  LIBS lps_model LABELS unit)

lps_add_gtest(test_click_segment
  SOURCES test_click_segmentation.cpp
  LIBS lps_model LABELS unit)

# "Carry labels from the previous scan" in the window (run under xvfb-run).
if(TARGET lps_widgets)
  lps_add_gtest(test_carry_over_gui
    SOURCES ../widgets/studio_test_main.cpp test_label_carrying_gui.cpp
    LIBS lps_studio_features lps_widgets Qt5::Test LABELS gui data)
  set_target_properties(test_carry_over_gui PROPERTIES AUTOMOC ON)
endif()
