# Debian 12 ships SuiteSparse 5.12 without a CMake config; this module finds CHOLMOD and
# UMFPACK (plus the AMD/COLAMD/CAMD/CCOLAMD/config pieces they link) and defines
#   SuiteSparse::CHOLMOD, SuiteSparse::UMFPACK
# Modelled on Eigen's cmake/FindCHOLMOD.cmake.
find_path(SuiteSparse_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
set(_ss_libs cholmod umfpack amd colamd camd ccolamd suitesparseconfig)
set(_ss_all_found TRUE)
foreach(_l IN LISTS _ss_libs)
  find_library(SuiteSparse_${_l}_LIBRARY NAMES ${_l})
  if(NOT SuiteSparse_${_l}_LIBRARY)
    set(_ss_all_found FALSE)
  endif()
endforeach()
find_package(BLAS QUIET)
find_package(LAPACK QUIET)
find_library(SuiteSparse_metis_LIBRARY NAMES metis)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparse
  REQUIRED_VARS SuiteSparse_INCLUDE_DIR _ss_all_found BLAS_FOUND LAPACK_FOUND)

if(SuiteSparse_FOUND AND NOT TARGET SuiteSparse::CHOLMOD)
  add_library(SuiteSparse::config UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::config PROPERTIES
    IMPORTED_LOCATION "${SuiteSparse_suitesparseconfig_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
  foreach(_l amd colamd camd ccolamd)
    add_library(SuiteSparse::${_l} UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::${_l} PROPERTIES
      IMPORTED_LOCATION "${SuiteSparse_${_l}_LIBRARY}"
      INTERFACE_LINK_LIBRARIES SuiteSparse::config)
  endforeach()
  add_library(SuiteSparse::CHOLMOD UNKNOWN IMPORTED)
  set(_chol_deps SuiteSparse::amd SuiteSparse::colamd SuiteSparse::camd SuiteSparse::ccolamd
                 ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES})
  if(SuiteSparse_metis_LIBRARY)
    list(APPEND _chol_deps ${SuiteSparse_metis_LIBRARY})
  endif()
  set_target_properties(SuiteSparse::CHOLMOD PROPERTIES
    IMPORTED_LOCATION "${SuiteSparse_cholmod_LIBRARY}"
    INTERFACE_LINK_LIBRARIES "${_chol_deps}")
  add_library(SuiteSparse::UMFPACK UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::UMFPACK PROPERTIES
    IMPORTED_LOCATION "${SuiteSparse_umfpack_LIBRARY}"
    INTERFACE_LINK_LIBRARIES "SuiteSparse::CHOLMOD;SuiteSparse::amd")
endif()
