tmdfe_add_test(identification_tests
  identification_test.cpp identification_noise_test.cpp identification_tones_test.cpp
  LIBS tmdfe::inverse tmdfe::fem)
tmdfe_add_test(model_updating_test model_updating_test.cpp LIBS tmdfe::inverse)
