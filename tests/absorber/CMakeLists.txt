include(${CMAKE_CURRENT_SOURCE_DIR}/design_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/identification_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/bar_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/updating_tests.cmake OPTIONAL)
