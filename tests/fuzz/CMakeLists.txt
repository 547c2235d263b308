# The fuzz targets in the main build: each target's seed corpus and its regression inputs (the
# inputs that once broke a reader, tests/fuzz/regressions/<target>/) replayed once by a plain
# driver (replay_main.cpp, no libFuzzer), and, when clang is installed, a short libFuzzer run
# of every target (scripts/fuzz.sh, its own clang build in <build>/fuzz).
set(TMDFE_FUZZ_SECONDS 10 CACHE STRING "seconds per target of the short fuzz run in ctest (0: none)")
set(fuzz_libs_case tmdfe::study_case)
set(fuzz_libs_spectrum tmdfe::study_case)
set(fuzz_libs_time_history tmdfe::signal)
set(fuzz_libs_gmsh tmdfe::meshgen)
foreach(target case time_history spectrum gmsh)
  add_executable(fuzz_replay_${target} fuzz_${target}.cpp replay_main.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE ${fuzz_libs_${target}} tmdfe_warnings)
  add_test(NAME fuzz_corpus_${target}
           COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  set_tests_properties(fuzz_corpus_${target} PROPERTIES LABELS fuzz_replay_${target})
endforeach()

find_program(TMDFE_CLANGXX clang++)
if(TMDFE_CLANGXX AND TMDFE_FUZZ_SECONDS GREATER 0)
  add_test(NAME fuzz_short
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh ${PROJECT_BINARY_DIR}/fuzz
                   ${TMDFE_FUZZ_SECONDS})
  set_tests_properties(fuzz_short PROPERTIES TIMEOUT 2400 PROCESSORS 2 LABELS fuzz_run)
endif()
