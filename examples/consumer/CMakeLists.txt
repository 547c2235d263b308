# A project of its own that uses an installed tmdfe through its CMake package:
#   cmake --install build --prefix /opt/tmdfe
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=/opt/tmdfe
#   cmake --build build-consumer && build-consumer/cantilever_modes
# (tests/package/ does exactly this in ctest, with a temporary prefix).
cmake_minimum_required(VERSION 3.20)
project(tmdfe_consumer LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(tmdfe 0.1 REQUIRED)

add_executable(cantilever_modes cantilever_modes.cpp)
target_link_libraries(cantilever_modes PRIVATE tmdfe::fem tmdfe::solver)
