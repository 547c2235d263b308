tmdfe_add_test(optimise_tests ipopt_adapter_test.cpp nelder_mead_test.cpp LIBS tmdfe::optimise)
