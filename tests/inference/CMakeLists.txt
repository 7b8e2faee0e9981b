# One executable for the inference suite: each torch TU is slow to compile and link.
if(TARGET lps_inference)
  lps_add_gtest(test_inference
    SOURCES ProximityConvolutionTest.cpp RangeGuidedConvTest.cpp DetectionOpsTest.cpp
            PanopticFusionTest.cpp NetworkShapesTest.cpp WeightsFileTest.cpp PredictorTest.cpp
    LIBS lps_inference lps_model
    PROPERTIES TIMEOUT 300 LABELS unit data)
endif()
