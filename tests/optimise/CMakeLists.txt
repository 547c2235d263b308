tmdfe_add_test(optimise_tests candidates_test.cpp ipopt_adapter_test.cpp ipopt_tracking_test.cpp
  variable_transform_test.cpp binding_report_test.cpp multistart_test.cpp nelder_mead_test.cpp
  nlopt_global_test.cpp LIBS tmdfe::optimise)
