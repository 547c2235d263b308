tmdfe_add_test(design_lumped_test design_lumped_test.cpp LIBS tmdfe::absorber)
