# The libFuzzer targets, a project of its own built by clang in its own folder (make fuzz:
# build-fuzz/), so the main build is unaffected. Only the reader sources are compiled, all of
# them instrumented (-fsanitize=fuzzer-no-link,address,undefined); yaml-cpp is the system's.
#   cmake -S tests/fuzz/clang -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
cmake_minimum_required(VERSION 3.20)
project(tmdfe_fuzz CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
find_program(CCACHE ccache)
if(CCACHE)
  # NOHASHDIR: the -g objects of two build folders (build-fuzz, build/fuzz) share cache entries.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_NOHASHDIR=1 ${CCACHE})
endif()
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

get_filename_component(TMDFE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
set(SAN -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(-O1 -g ${SAN})
add_link_options(${SAN})

# The readers and what they call, nothing else (no solvers, no FE: quick to build). The case
# reader's files are globbed so that a reader file added to study/case/ joins without an edit
# here (the main build lists its sources explicitly).
set(R ${TMDFE_ROOT})
file(GLOB CASE_SOURCES CONFIGURE_DEPENDS ${R}/study/case/*.cpp)
add_library(tmdfe_fuzz_readers STATIC
  ${R}/common/error.cpp ${R}/common/format.cpp
  ${R}/signal/csv_table.cpp ${R}/signal/csv_reader.cpp
  ${R}/mesh/mesh.cpp ${R}/mesh/gmsh_reader.cpp ${R}/mesh/platform.cpp
  ${CASE_SOURCES})
target_compile_options(tmdfe_fuzz_readers PRIVATE -fsanitize=fuzzer-no-link)
target_include_directories(tmdfe_fuzz_readers PUBLIC ${R})
target_link_libraries(tmdfe_fuzz_readers PUBLIC Eigen3::Eigen yaml-cpp)

foreach(target case time_history spectrum gmsh)
  add_executable(fuzz_${target} ${R}/tests/fuzz/fuzz_${target}.cpp)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE tmdfe_fuzz_readers)
endforeach()
