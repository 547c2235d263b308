cmake_minimum_required(VERSION 3.20)
project(tmdfe VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# ccache when installed (scripts/install-deps.sh installs it): rebuilds of unchanged units, also
# across checkouts, since paths below the source folder are hashed relative to it.
find_program(TMDFE_CCACHE ccache)
if(TMDFE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      ${TMDFE_CCACHE})
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TmdfeDependencies)
include(TmdfePetsc)
include(GNUInstallDirs)
# Installed headers: include/tmdfe/<folder>/<file>.h (cmake/TmdfeLibrary.cmake).
set(TMDFE_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/tmdfe")

add_library(tmdfe_warnings INTERFACE)
target_compile_options(tmdfe_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
target_compile_features(tmdfe_warnings INTERFACE cxx_std_20)
include(TmdfeLibrary)

# One library per folder (study/: one per stage), lowest layer first.
add_subdirectory(common)
add_subdirectory(mesh)
add_subdirectory(fem)
add_subdirectory(solver)
add_subdirectory(signal)
add_subdirectory(optimise)
add_subdirectory(inverse)
add_subdirectory(absorber)
add_subdirectory(study)
add_subdirectory(app)
add_subdirectory(bench)
# cmake --install: libraries, headers, the tmdfe binary and find_package(tmdfe) (tmdfeConfig).
include(TmdfePackage)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
