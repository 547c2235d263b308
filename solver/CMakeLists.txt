add_library(tmdfe_solver
  cholmod_solver.cpp cholmod_solver.h
  cholmod_shift_invert_op.h
  modal_lanczos.cpp modal_lanczos.h
  modal_solver.cpp modal_solver.h)
add_library(tmdfe::solver ALIAS tmdfe_solver)
target_link_libraries(tmdfe_solver
  PUBLIC tmdfe::common
  PRIVATE SuiteSparse::CHOLMOD Spectra::Spectra tmdfe_warnings)
target_sources(tmdfe_solver PRIVATE umfpack_solver.cpp harmonic_solver.cpp complex_modes.cpp frequency_grid.cpp)
target_link_libraries(tmdfe_solver PRIVATE SuiteSparse::UMFPACK)
target_sources(tmdfe_solver PRIVATE dense_modal.cpp)
target_sources(tmdfe_solver PRIVATE mumps_inertia.cpp)
target_link_libraries(tmdfe_solver PRIVATE MUMPS::dmumps_seq)
target_sources(tmdfe_solver PRIVATE modal_sensitivity.cpp)
target_sources(tmdfe_solver PRIVATE craig_bampton.cpp)
