lps_add_gtest(test_statistics
  SOURCES
    test_quantile_histogram.cpp
    test_dataset_statistics.cpp
    test_dataset_measurement.cpp
    test_statistics_comparison.cpp
    test_statistics_plot.cpp
    test_statistics_real_data.cpp
  LIBS lps_model lps_opencv LABELS unit data)

# Runs the built `lps` binary.
lps_add_gtest(test_stats_cli
  SOURCES test_stats_cli.cpp
  LIBS lps_model lps_opencv nlohmann_json::nlohmann_json LABELS unit)
add_dependencies(test_stats_cli lps)
