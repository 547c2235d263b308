# The optional PETSc/SLEPc backend (tmdfe run --backend petsc, docs/petsc-backend.md):
# Debian's libpetsc-real3.18-dev and libslepc-real3.18-dev (built with MUMPS, PT-Scotch and
# OpenMPI), found through pkg-config, with MPI's C interface. Without them the serial build
# and its tests are unchanged and --backend petsc says what to install.
option(TMDFE_WITH_PETSC "build the PETSc/SLEPc backend when PETSc, SLEPc and MPI are found" ON)
set(TMDFE_HAVE_PETSC FALSE)
if(TMDFE_WITH_PETSC)
  pkg_check_modules(PETSC QUIET IMPORTED_TARGET petsc)
  pkg_check_modules(SLEPC QUIET IMPORTED_TARGET slepc)
  find_package(MPI QUIET COMPONENTS CXX)
  find_program(TMDFE_MPIRUN NAMES mpirun mpiexec)
  if(PETSC_FOUND AND SLEPC_FOUND AND MPI_CXX_FOUND AND TMDFE_MPIRUN)
    set(TMDFE_HAVE_PETSC TRUE)
    message(STATUS "tmdfe: PETSc ${PETSC_VERSION} / SLEPc ${SLEPC_VERSION} backend (${TMDFE_MPIRUN})")
  else()
    message(STATUS "tmdfe: no PETSc/SLEPc/MPI found: the PETSc backend is not built")
  endif()
endif()
