tmdfe_add_test(bar_absorber_tests bar_absorber_test.cpp bar_design_test.cpp
  LIBS tmdfe::bar_absorber)
