# GoogleTest is needed only here (BUILD_TESTING on): a user building just the library and the
# tmdfe binary (-DBUILD_TESTING=OFF) need not install it.
find_package(GTest QUIET)
tmdfe_require(GTest_FOUND "libgtest-dev googletest")
include(GoogleTest)
# tmdfe_add_test(<name> <source...> LIBS <targets...>): one GoogleTest executable, each TEST
# registered with CTest on its own.
function(tmdfe_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main tmdfe_warnings)
  target_compile_definitions(${name} PRIVATE
    TMDFE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TMDFE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # Each test is labelled with its executable, so a subset build (make sanitize
  # SANITIZE_TARGETS=...) runs exactly the tests of the executables it built (ctest -L).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

# The suites mirror the source folders (model/: whole assembled models; app/: the CLI end to end;
# package/: the installed CMake package used by examples/consumer/; schema/: the case schema).
foreach(suite common mesh fem solver signal optimise inverse absorber study model app fuzz package schema)
  add_subdirectory(${suite})
endforeach()
if(TMDFE_HAVE_PETSC)
  add_subdirectory(petsc)
endif()
