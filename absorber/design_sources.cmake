# Absorber design core: lumped absorbers, harmonic/H2 objectives with adjoint gradients,
# the Ipopt adapter (the only Ipopt user) and the NLopt Nelder–Mead baseline.
add_library(tmdfe_absorber
  design_model.h design_result.h design_result.cpp classical_tuning.h
  lumped_absorber.cpp lumped_absorber.h
  adjoint.cpp adjoint.h
  h2_response.cpp h2_response.h
  objective.cpp objective.h
  ipopt_problem.cpp ipopt_problem.h
  nelder_mead.cpp nelder_mead.h
  reduced_design.cpp reduced_design.h)
add_library(tmdfe::absorber ALIAS tmdfe_absorber)
target_link_libraries(tmdfe_absorber
  PUBLIC tmdfe_absorber_interface tmdfe::solver
  PRIVATE PkgConfig::IPOPT NLopt::nlopt tmdfe_warnings)
