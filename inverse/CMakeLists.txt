# Inverse problems: force identification from measured response spectra (identification.*)
# and model updating, a least-squares fit of parameters to measured frequencies solved through
# tmdfe::optimise (model_updating.*).
tmdfe_library(tmdfe_inverse tmdfe::inverse inverse
  SOURCES identification.cpp model_updating.cpp
  PUBLIC tmdfe::solver
  PRIVATE tmdfe::optimise)
