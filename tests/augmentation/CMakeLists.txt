lps_add_gtest(test_augmentation SOURCES test_scan_augmentation.cpp LIBS lps_model LABELS unit data)
