# Sequential MUMPS (symmetric-indefinite LDLᵀ for Sturm counts). No CMake config ships with
# Debian's libmumps-seq-dev: find the header and the four libraries, set MUMPS_FOUND and
# define MUMPS::dmumps_seq. Used by the build (TmdfeDependencies.cmake) and by the installed
# package (tmdfeConfig.cmake), which is why it does not stop on failure itself.
find_path(MUMPS_SEQ_INCLUDE_DIR mpi.h PATHS /usr/include/mumps_seq NO_DEFAULT_PATH)
find_path(MUMPS_INCLUDE_DIR dmumps_c.h)
find_library(MUMPS_DMUMPS_LIB dmumps_seq)
find_library(MUMPS_COMMON_LIB mumps_common_seq)
find_library(MUMPS_MPISEQ_LIB mpiseq_seq)
find_library(MUMPS_PORD_LIB pord_seq)
set(MUMPS_FOUND FALSE)
if(MUMPS_SEQ_INCLUDE_DIR AND MUMPS_INCLUDE_DIR AND MUMPS_DMUMPS_LIB AND MUMPS_COMMON_LIB
   AND MUMPS_MPISEQ_LIB AND MUMPS_PORD_LIB)
  set(MUMPS_FOUND TRUE)
  if(NOT TARGET MUMPS::dmumps_seq)
    add_library(MUMPS::dmumps_seq INTERFACE IMPORTED)
    set_target_properties(MUMPS::dmumps_seq PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${MUMPS_SEQ_INCLUDE_DIR};${MUMPS_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES
        "${MUMPS_DMUMPS_LIB};${MUMPS_COMMON_LIB};${MUMPS_MPISEQ_LIB};${MUMPS_PORD_LIB}")
  endif()
endif()
