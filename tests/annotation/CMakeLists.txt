lps_add_gtest(test_annotation
  SOURCES
    test_document_operations.cpp
    test_undo_property.cpp
    test_point_components.cpp
    test_range_selection.cpp
    test_edit_journal.cpp
    test_document_saving.cpp
    test_history_and_classes.cpp
    test_scan_export.cpp
    test_provenance_file.cpp
    test_small_instances.cpp
    test_document_disk_changes.cpp
    test_annotation_registry.cpp
    test_split_plane.cpp
    test_point_bounds.cpp
    test_instance_confidence.cpp
  LIBS lps_model LABELS unit data)
