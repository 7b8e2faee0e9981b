# The viewer's model pieces (no display needed) and the lps-studio window (run under xvfb-run;
# without a display the window tests skip).
lps_add_gtest(test_viewing_model SOURCES test_viewing_model.cpp test_editing_model.cpp
  LIBS lps_model LABELS unit data)

if(TARGET lps_widgets)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
  lps_add_gtest(test_studio_window
    SOURCES studio_test_main.cpp test_studio_window.cpp test_studio_pieces.cpp
      test_cloud_view_api.cpp test_studio_keymap.cpp test_action_table.cpp
    LIBS lps_studio_features lps_widgets Qt5::Test LABELS gui data)
  # Window tests start a QApplication and a VTK window per test: give them room.
  set_target_properties(test_studio_window PROPERTIES AUTOMOC ON)
  # Editing tools, saving, autosave recovery after SIGKILL (re-runs itself as the child).
  lps_add_gtest(test_studio_editing
    SOURCES studio_test_main.cpp test_studio_editing.cpp
    LIBS lps_studio_features lps_widgets Qt5::Test LABELS gui data)
  # Annotator safety (issue 19): export from PCD, the instance panel on a scan switch, brush
  # strokes along the mouse path, label files shared with the aggregation window or changed on
  # disk (and the question both windows ask then), the status bar and the navigator's marks,
  # accepting a prediction (ids, minimum size).
  lps_add_gtest(test_studio_safety
    SOURCES studio_test_main.cpp test_safety_export.cpp test_safety_instances.cpp
      test_safety_strokes.cpp test_safety_documents.cpp test_safety_hover.cpp
      test_safety_status.cpp test_safety_navigator.cpp test_safety_accept.cpp
      test_disk_change_question.cpp
    LIBS lps_studio_features lps_widgets Qt5::Test LABELS gui data)
  # Annotator work of issue 19 (items 6, 7, 12, 14): all raw classes in the palette, whole-pixel
  # range image with scrolling, provenance words and the minimum instance size, start-up.
  lps_add_gtest(test_studio_annotator
    SOURCES studio_test_main.cpp test_annotator_palette.cpp test_annotator_instances.cpp
      test_annotator_range.cpp test_annotator_startup.cpp
    LIBS lps_studio_features lps_widgets Qt5::Test LABELS gui data)
endif()
