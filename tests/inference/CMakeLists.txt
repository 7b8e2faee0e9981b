# One executable for the inference suite: each torch TU is slow to compile and link. These tests
# reach inside lps_inference (modules, ops, weights IO), so they link LibTorch themselves.
if(LPS_WITH_INFERENCE)
  lps_add_gtest(test_inference
    SOURCES test_proximity_convolution.cpp test_range_guided_conv.cpp test_detection_ops.cpp
            test_panoptic_fusion.cpp test_network_shapes.cpp test_weights_file.cpp
            test_predictor.cpp
    LIBS lps_inference lps_torch lps_model
    PROPERTIES TIMEOUT 300 LABELS unit data)
endif()
