tmdfe_add_test(identification_tests
  identification_test.cpp identification_noise_test.cpp identification_tones_test.cpp
  LIBS tmdfe::identification tmdfe::fem)
