add_library(tmdfe_mesh mesh.cpp vtu_writer.cpp)
add_library(tmdfe::mesh ALIAS tmdfe_mesh)
target_link_libraries(tmdfe_mesh PUBLIC tmdfe::common PRIVATE tmdfe_warnings)
# Structured generators (plates, beam lines, cylindrical panels): structured_sources.cmake.
# Gmsh import, node selection, parametric platform: meshgen_sources.cmake (tmdfe::meshgen).
include(${CMAKE_CURRENT_SOURCE_DIR}/structured_sources.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/meshgen_sources.cmake OPTIONAL)
