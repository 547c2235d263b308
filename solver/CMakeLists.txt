add_library(tmdfe_solver cholmod_solver.cpp modal_solver.cpp)
add_library(tmdfe::solver ALIAS tmdfe_solver)
target_link_libraries(tmdfe_solver PUBLIC tmdfe::common PRIVATE SuiteSparse::CHOLMOD Spectra::Spectra tmdfe_warnings)
