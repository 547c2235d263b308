tmdfe_add_test(common_tests atomic_output_test.cpp format_test.cpp progress_test.cpp
  LIBS tmdfe::common)
