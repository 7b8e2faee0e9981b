lps_add_gtest(test_nuscenes
  SOURCES
    test_lidarseg_and_schema.cpp
    test_npy_npz.cpp
    test_panoptic_from_boxes.cpp
    test_challenge_numbering.cpp
  LIBS lps_model yaml-cpp nlohmann_json::nlohmann_json LABELS unit data)

# Runs the built `lps` binary (info/project on .pcd.bin, nuscenes-panoptic, nuscenes-export, eval).
lps_add_gtest(test_nuscenes_cli
  SOURCES test_nuscenes_cli.cpp
  LIBS lps_model lps_opencv nlohmann_json::nlohmann_json LABELS unit data)
add_dependencies(test_nuscenes_cli lps)
