tmdfe_add_test(mesh_structured_tests ${CMAKE_CURRENT_SOURCE_DIR}/structured_test.cpp LIBS tmdfe::mesh)
