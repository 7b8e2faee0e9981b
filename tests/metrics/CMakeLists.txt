lps_add_gtest(test_metrics
  SOURCES
    test_panoptic_evaluator.cpp
    test_reference_mean.cpp
    test_panoptic_real_data.cpp
    test_panoptic_raw_classes.cpp
    test_border_iou.cpp
    test_scan_scores.cpp
    test_benchmark_layout.cpp
    test_dataset_evaluation.cpp
  LIBS lps_model LABELS unit data)

# Runs the built `lps` binary.
lps_add_gtest(test_eval_cli
  SOURCES test_eval_cli.cpp
  LIBS lps_model nlohmann_json::nlohmann_json LABELS unit data)
add_dependencies(test_eval_cli lps)
