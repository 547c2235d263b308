# Finds every dependency as an imported target. A missing one stops configure with the
# apt-get line that fixes it (scripts/install-deps.sh installs them all).
macro(tmdfe_require found pkg)
  if(NOT ${found})
    message(FATAL_ERROR "tmdfe: missing dependency. Fix with: sudo apt-get install ${pkg}"
                        "  (or run scripts/install-deps.sh)")
  endif()
endmacro()

find_package(Eigen3 3.4 QUIET NO_MODULE)
tmdfe_require(Eigen3_FOUND libeigen3-dev)
find_package(spectra QUIET)
tmdfe_require(spectra_FOUND libspectra-dev)
find_package(SuiteSparse QUIET)
tmdfe_require(SuiteSparse_FOUND "libsuitesparse-dev libopenblas-dev libmetis-dev")
find_package(yaml-cpp QUIET)
tmdfe_require(yaml-cpp_FOUND libyaml-cpp-dev)
find_package(nlohmann_json 3 QUIET)
tmdfe_require(nlohmann_json_FOUND nlohmann-json3-dev)
find_package(CLI11 QUIET)
if(NOT CLI11_FOUND)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp)
  tmdfe_require(CLI11_INCLUDE_DIR libcli11-dev)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  set_target_properties(CLI11::CLI11 PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${CLI11_INCLUDE_DIR}")
endif()
find_package(PkgConfig QUIET)
tmdfe_require(PkgConfig_FOUND pkg-config)
pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
tmdfe_require(IPOPT_FOUND coinor-libipopt-dev)
find_package(GTest QUIET)
tmdfe_require(GTest_FOUND "libgtest-dev googletest")
pkg_check_modules(FFTW3 QUIET IMPORTED_TARGET fftw3)
tmdfe_require(FFTW3_FOUND libfftw3-dev)
find_package(NLopt QUIET)
tmdfe_require(NLopt_FOUND libnlopt-cxx-dev)
# Sequential MUMPS (symmetric-indefinite LDLᵀ for Sturm counts). No CMake config ships with
# Debian's libmumps-seq-dev: find the header and the four libraries.
find_path(MUMPS_SEQ_INCLUDE_DIR mpi.h PATHS /usr/include/mumps_seq NO_DEFAULT_PATH)
find_path(MUMPS_INCLUDE_DIR dmumps_c.h)
find_library(MUMPS_DMUMPS_LIB dmumps_seq)
find_library(MUMPS_COMMON_LIB mumps_common_seq)
find_library(MUMPS_MPISEQ_LIB mpiseq_seq)
find_library(MUMPS_PORD_LIB pord_seq)
if(MUMPS_SEQ_INCLUDE_DIR AND MUMPS_INCLUDE_DIR AND MUMPS_DMUMPS_LIB AND MUMPS_COMMON_LIB
   AND MUMPS_MPISEQ_LIB AND MUMPS_PORD_LIB)
  set(MUMPS_FOUND TRUE)
endif()
tmdfe_require(MUMPS_FOUND libmumps-seq-dev)
add_library(MUMPS::dmumps_seq INTERFACE IMPORTED)
set_target_properties(MUMPS::dmumps_seq PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${MUMPS_SEQ_INCLUDE_DIR};${MUMPS_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES
    "${MUMPS_DMUMPS_LIB};${MUMPS_COMMON_LIB};${MUMPS_MPISEQ_LIB};${MUMPS_PORD_LIB}")
