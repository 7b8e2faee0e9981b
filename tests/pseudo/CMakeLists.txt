# The pseudo-label framework: search logic, regularisation, files, and the network paths.
if(LPS_WITH_INFERENCE)
  lps_add_gtest(test_pseudo
    SOURCES test_pseudo_logic.cpp test_pseudo_network.cpp
    LIBS lps_inference lps_model
    PROPERTIES TIMEOUT 300 LABELS slow data)
  # The end-to-end tests run the CLI.
  add_dependencies(test_pseudo lps)
endif()
