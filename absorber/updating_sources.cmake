# Model updating: least-squares fit of parameters to measured frequencies (Ipopt), with mode
# pairing and tracking by MAC. Needs only the solver layer (MAC) and Ipopt.
add_library(tmdfe_model_updating model_updating.cpp model_updating.h)
add_library(tmdfe::model_updating ALIAS tmdfe_model_updating)
target_link_libraries(tmdfe_model_updating
  PUBLIC tmdfe::solver
  PRIVATE PkgConfig::IPOPT tmdfe_warnings)
