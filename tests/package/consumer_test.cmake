# cmake -DTMDFE_SOURCE_DIR=.. -DTMDFE_BINARY_DIR=.. -DWORK_DIR=.. -DLIBDIR=lib -DBINDIR=bin
#       [-DCXX_COMPILER=..] [-DCCACHE=..] -P consumer_test.cmake
# 1. cmake --install of the build tree into WORK_DIR/prefix;
# 2. the installed files a user relies on are there (config, version file, headers, binary);
# 3. examples/consumer/ configured against the prefix only, built and run (it checks its
#    frequencies against the closed form and prints "ok: ..." on success);
# 4. the tmdfe project configures with BUILD_TESTING=OFF and GoogleTest made unfindable.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run(${CMAKE_COMMAND} --install "${TMDFE_BINARY_DIR}" --prefix "${prefix}")

foreach(f "${LIBDIR}/cmake/tmdfe/tmdfeConfig.cmake"
          "${LIBDIR}/cmake/tmdfe/tmdfeConfigVersion.cmake"
          "${LIBDIR}/cmake/tmdfe/tmdfeTargets.cmake"
          "include/tmdfe/fem/model.h" "include/tmdfe/solver/modal_solver.h"
          "include/tmdfe/common/error.h" "include/tmdfe/study/case/case.h"
          "${BINDIR}/tmdfe")
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${prefix}/${f}")
  endif()
endforeach()
run("${prefix}/${BINDIR}/tmdfe" --help)

set(launcher "")
if(CCACHE)
  set(launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE}")
endif()
set(compiler "")
if(CXX_COMPILER)
  set(compiler "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
run(${CMAKE_COMMAND} -S "${TMDFE_SOURCE_DIR}/examples/consumer" -B "${WORK_DIR}/build"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}" ${compiler} ${launcher})
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/cantilever_modes")
message(STATUS "consumer output:\n${run_output}")

# Configure only (no build): GoogleTest must not be needed without the tests.
run(${CMAKE_COMMAND} -S "${TMDFE_SOURCE_DIR}" -B "${WORK_DIR}/no-tests" -DBUILD_TESTING=OFF
    -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON ${compiler})
file(REMOVE_RECURSE "${WORK_DIR}/no-tests")
message(STATUS "configured with BUILD_TESTING=OFF and without GoogleTest")
