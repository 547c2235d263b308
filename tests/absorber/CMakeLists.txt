tmdfe_add_test(design_lumped_test design_lumped_test.cpp LIBS tmdfe::absorber)
tmdfe_add_test(design_gradient_test design_gradient_test.cpp LIBS tmdfe::absorber tmdfe::optimise)
tmdfe_add_test(design_optimum_test design_optimum_test.cpp LIBS tmdfe::absorber tmdfe::optimise)
tmdfe_add_test(reduced_design_test reduced_design_test.cpp LIBS tmdfe::absorber)
tmdfe_add_test(bar_absorber_tests bar_absorber_test.cpp bar_design_test.cpp
  LIBS tmdfe::bar_absorber)
