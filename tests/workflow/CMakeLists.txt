lps_add_gtest(test_workflow
  SOURCES
    test_voxel_neighbourhood.cpp
    test_scan_consistency.cpp
    test_sequence_consistency.cpp
    test_dataset_consistency.cpp
    test_quick_fix.cpp
  LIBS lps_model LABELS unit data)

# Runs the built `lps` binary.
lps_add_gtest(test_check_cli
  SOURCES test_check_cli.cpp
  LIBS lps_model nlohmann_json::nlohmann_json LABELS unit)
add_dependencies(test_check_cli lps)

# The Problems dock in the studio window (run under xvfb-run).
if(TARGET lps_widgets)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
  lps_add_gtest(test_problems_dock
    SOURCES ../widgets/studio_test_main.cpp test_problems_dock.cpp
    LIBS lps_studio_features lps_widgets Qt5::Test LABELS gui data)
  set_target_properties(test_problems_dock PROPERTIES AUTOMOC ON)
endif()

# The project database (review state, scan locks); the process tests drive workflow_probe.
add_executable(workflow_probe workflow_probe.cpp)
target_link_libraries(workflow_probe PRIVATE lps_model)
lps_add_gtest(test_project_database
  SOURCES test_project_database.cpp test_database_processes.cpp test_held_scan_locks.cpp
  LIBS lps_model LABELS unit)
add_dependencies(test_project_database workflow_probe)

lps_add_gtest(test_status_cli
  SOURCES test_status_cli.cpp
  LIBS lps_model nlohmann_json::nlohmann_json LABELS unit)
add_dependencies(test_status_cli lps)

# The project database in the studio window (run under xvfb-run).
if(TARGET lps_widgets)
  lps_add_gtest(test_project_review
    SOURCES ../widgets/studio_test_main.cpp test_project_review.cpp
    LIBS lps_studio_features lps_widgets Qt5::Test LABELS gui)
  set_target_properties(test_project_review PROPERTIES AUTOMOC ON)
  add_dependencies(test_project_review workflow_probe)
  if(TARGET lps-studio)
    add_dependencies(test_project_review lps-studio)  # the second studio process
  endif()
endif()
