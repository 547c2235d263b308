# Case → fem model (members, platforms, meshes, bodies, mounts, absorbers), model parameters,
# and the assembled, constrained system.
tmdfe_library(tmdfe_study_build tmdfe::study_build study/build
  SOURCES build_model.cpp build_model_shells.cpp build_model_loads.cpp build_absorbers.cpp
          parameters.cpp system.cpp validate.cpp
  PUBLIC tmdfe::study_case tmdfe::fem tmdfe::bar_absorber tmdfe::solver
  PRIVATE tmdfe::meshgen)
