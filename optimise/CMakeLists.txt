# Optimisers over one small problem interface (problem.h): the Ipopt adapter, NLopt's
# Nelder–Mead baseline, and the result / status / binding report they share. The only users of
# Ipopt and NLopt in the tree, hence both private.
tmdfe_library(tmdfe_optimise tmdfe::optimise optimise
  SOURCES problem.cpp design_result.cpp ipopt_adapter.cpp nelder_mead.cpp
  PUBLIC tmdfe::common
  PRIVATE PkgConfig::IPOPT NLopt::nlopt)
