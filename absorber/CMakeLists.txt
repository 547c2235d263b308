# Absorber design core: lumped absorbers, harmonic/H2 objectives with adjoint gradients and
# the DesignProblem they pose (an optimise::Problem), Craig–Bampton design models.
tmdfe_library(tmdfe_absorber tmdfe::absorber absorber
  SOURCES lumped_absorber.cpp adjoint.cpp h2_response.cpp objective.cpp reduced_design.cpp
  PUBLIC tmdfe::solver tmdfe::optimise
  PRIVATE ${LAPACK_LIBRARIES})
# Cantilever-bar absorbers as FE components (bar_absorber.*) and their DesignModel
# (bar_absorber_design.*).
tmdfe_library(tmdfe_bar_absorber tmdfe::bar_absorber absorber
  SOURCES bar_absorber.cpp bar_absorber_design.cpp
  PUBLIC tmdfe::fem tmdfe::solver)
