include(${CMAKE_CURRENT_SOURCE_DIR}/structured_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/meshgen_tests.cmake OPTIONAL)
