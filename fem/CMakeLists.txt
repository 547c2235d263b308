add_library(tmdfe_fem
  section.cpp beam_element.cpp mass_element.cpp spring_element.cpp
  model.cpp assembly.cpp constraints.cpp shell_element.cpp loads.cpp parameters.cpp)
add_library(tmdfe::fem ALIAS tmdfe_fem)
target_link_libraries(tmdfe_fem PUBLIC tmdfe::mesh PRIVATE tmdfe_warnings)
