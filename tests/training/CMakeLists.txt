if(TARGET lps_inference)
  lps_add_gtest(test_training_losses SOURCES test_losses.cpp test_instance_targets.cpp LIBS lps_inference)
  lps_add_gtest(test_trainer SOURCES test_trainer.cpp LIBS lps_inference)
endif()
