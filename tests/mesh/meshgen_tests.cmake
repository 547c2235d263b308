tmdfe_add_test(mesh_meshgen_tests
  ${CMAKE_CURRENT_LIST_DIR}/gmsh_reader_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/select_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/platform_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gmsh_case_mesh_test.cpp
  LIBS tmdfe::meshgen)
