add_library(tmdfe_mesh mesh.cpp vtu_writer.cpp)
add_library(tmdfe::mesh ALIAS tmdfe_mesh)
target_link_libraries(tmdfe_mesh PUBLIC tmdfe::common PRIVATE tmdfe_warnings)
