# The request and result files of a distributed solve, shared by the driver (tmdfe) and the
# ranks (tmdfe-petsc), which links no other solver code.
tmdfe_library(tmdfe_solver_job tmdfe::solver_job solver
  SOURCES distributed_job.cpp
  PUBLIC tmdfe::common)
# Matrices in, vectors out: factorisations (CHOLMOD, UMFPACK, MUMPS inertia), eigen
# (Spectra Lanczos, dense), harmonic response, sensitivities, Craig–Bampton.
tmdfe_library(tmdfe_solver tmdfe::solver solver
  SOURCES cholmod_solver.cpp modal_lanczos.cpp modal_solver.cpp dense_modal.cpp
          mumps_inertia.cpp umfpack_solver.cpp harmonic_solver.cpp harmonic_driver.cpp
          complex_modes.cpp frequency_grid.cpp modal_sensitivity.cpp craig_bampton.cpp
          self_checks.cpp petsc_client.cpp
  PUBLIC tmdfe::common tmdfe::solver_job
  PRIVATE SuiteSparse::CHOLMOD SuiteSparse::UMFPACK Spectra::Spectra MUMPS::dmumps_seq)

# The PETSc/SLEPc backend's ranks (cmake/TmdfePetsc.cmake): linked only into tmdfe-petsc,
# not installed as a library.
if(TMDFE_HAVE_PETSC)
  add_library(tmdfe_solver_petsc STATIC petsc/petsc_backend.cpp)
  set(_inc "${PROJECT_BINARY_DIR}/include/tmdfe_solver_petsc")
  file(MAKE_DIRECTORY "${_inc}/solver")
  if(NOT EXISTS "${_inc}/solver/petsc")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/solver/petsc" "${_inc}/solver/petsc" SYMBOLIC)
  endif()
  target_include_directories(tmdfe_solver_petsc PUBLIC "${_inc}")
  target_link_libraries(tmdfe_solver_petsc PUBLIC tmdfe::solver_job
                        PRIVATE PkgConfig::SLEPC PkgConfig::PETSC MPI::MPI_CXX tmdfe_warnings)
endif()
