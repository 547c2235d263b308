# Absorber design core: lumped absorbers, harmonic/H2 objectives with adjoint gradients,
# the Ipopt adapter and the NLopt Nelder–Mead baseline, Craig–Bampton design models.
tmdfe_library(tmdfe_absorber tmdfe::absorber absorber
  SOURCES design_result.cpp lumped_absorber.cpp adjoint.cpp h2_response.cpp objective.cpp
          ipopt_problem.cpp nelder_mead.cpp reduced_design.cpp
  PUBLIC tmdfe::solver
  PRIVATE PkgConfig::IPOPT NLopt::nlopt)
# Cantilever-bar absorbers as FE components (bar_absorber.*) and their DesignModel
# (bar_absorber_design.*).
tmdfe_library(tmdfe_bar_absorber tmdfe::bar_absorber absorber
  SOURCES bar_absorber.cpp bar_absorber_design.cpp
  PUBLIC tmdfe::fem tmdfe::solver)
# Force identification from measured response spectra.
tmdfe_library(tmdfe_identification tmdfe::identification absorber
  SOURCES identification.cpp
  PUBLIC tmdfe::solver)
# Model updating: least-squares fit of parameters to measured frequencies (Ipopt).
tmdfe_library(tmdfe_model_updating tmdfe::model_updating absorber
  SOURCES model_updating.cpp
  PUBLIC tmdfe::solver
  PRIVATE PkgConfig::IPOPT)
