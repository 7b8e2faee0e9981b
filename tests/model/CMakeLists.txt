lps_add_gtest(test_model_foundation
  SOURCES
    test_label_schema.cpp
    test_point_cloud_readers.cpp
    test_label_file.cpp
    test_dataset.cpp
    test_projection.cpp
    test_knn_backprojection.cpp
    test_projection_exactness.cpp
    test_knn_exactness.cpp
    test_result.cpp
    test_ratio.cpp
  LIBS lps_model LABELS unit data)

# PNG bytes from model/ (OpenCV is private to lps_model; the test decodes with OpenCV itself).
lps_add_gtest(test_rgb_png SOURCES test_rgb_png.cpp LIBS lps_model lps_opencv LABELS unit)
