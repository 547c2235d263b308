tmdfe_add_test(mesh_structured_tests ${CMAKE_CURRENT_SOURCE_DIR}/structured_test.cpp LIBS tmdfe::mesh)
tmdfe_add_test(mesh_meshgen_tests
  ${CMAKE_CURRENT_LIST_DIR}/gmsh_reader_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/select_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/platform_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gmsh_case_mesh_test.cpp
  LIBS tmdfe::meshgen)
