# Gmsh MSH 4.1 import, node selection and the parametric cantilevered-platform generator.
add_library(tmdfe_meshgen
  ${CMAKE_CURRENT_LIST_DIR}/gmsh_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/select.cpp
  ${CMAKE_CURRENT_LIST_DIR}/platform.cpp)
add_library(tmdfe::meshgen ALIAS tmdfe_meshgen)
target_link_libraries(tmdfe_meshgen PUBLIC tmdfe::mesh PRIVATE tmdfe_warnings)
