# Matrices in, vectors out: factorisations (CHOLMOD, UMFPACK, MUMPS inertia), eigen
# (Spectra Lanczos, dense), harmonic response, sensitivities, Craig–Bampton.
tmdfe_library(tmdfe_solver tmdfe::solver solver
  SOURCES cholmod_solver.cpp modal_lanczos.cpp modal_solver.cpp dense_modal.cpp
          mumps_inertia.cpp umfpack_solver.cpp harmonic_solver.cpp harmonic_driver.cpp
          complex_modes.cpp frequency_grid.cpp modal_sensitivity.cpp craig_bampton.cpp
          self_checks.cpp
  PUBLIC tmdfe::common
  PRIVATE SuiteSparse::CHOLMOD SuiteSparse::UMFPACK Spectra::Spectra MUMPS::dmumps_seq)
