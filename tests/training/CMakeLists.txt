if(LPS_WITH_INFERENCE)
  # Tests of inference internals (tensors in, tensors out) link LibTorch themselves.
  lps_add_gtest(test_training_losses SOURCES test_losses.cpp test_instance_targets.cpp
    LIBS lps_inference lps_torch LABELS unit)
  lps_add_gtest(test_trainer SOURCES test_trainer.cpp LIBS lps_inference LABELS unit data)
  # Trains a tiny model to memorise one scan: about 3 minutes of CPU alone (see test_overfit.cpp);
  # the timeout leaves room for a 2-core machine that runs other work beside it.
  lps_add_gtest(test_trainer_overfit SOURCES test_overfit.cpp LIBS lps_inference
    LABELS slow PROPERTIES TIMEOUT 900)
  lps_add_gtest(test_bundled_model SOURCES test_bundled_model.cpp LIBS lps_inference
    LABELS slow data PROPERTIES TIMEOUT 900)
  lps_add_gtest(test_adaptation SOURCES test_adaptation.cpp LIBS lps_inference lps_torch
    LABELS unit data)
  # Runs app/scripts/adapt.sh (and lps) end to end: a few minutes on a loaded machine.
  lps_add_gtest(test_adapt_script SOURCES test_adapt_script.cpp LIBS lps_inference
    LABELS slow data PROPERTIES TIMEOUT 600)
endif()
