# Two libraries, each with its own source list (design_sources.cmake: absorber components,
# objectives, gradients, Ipopt and NLopt; identification_sources.cmake: force identification).
add_library(tmdfe_absorber_interface INTERFACE)
target_link_libraries(tmdfe_absorber_interface INTERFACE tmdfe::solver)
include(${CMAKE_CURRENT_SOURCE_DIR}/design_sources.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/identification_sources.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/bar_sources.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/updating_sources.cmake OPTIONAL)
