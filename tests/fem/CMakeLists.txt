tmdfe_add_test(fem_element_tests
  beam_element_test.cpp section_test.cpp mass_element_test.cpp spring_element_test.cpp
  LIBS tmdfe::fem)
