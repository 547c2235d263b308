# Optimisers over one small problem interface (problem.h): the Ipopt adapter (with best-point
# tracking and variable transforms), multi-start, NLopt's Nelder–Mead baseline and global
# methods, and the result / status / binding report they share. The only users of Ipopt and
# NLopt in the tree, hence both private.
tmdfe_library(tmdfe_optimise tmdfe::optimise optimise
  SOURCES problem.cpp variable_map.cpp candidates.cpp design_result.cpp ipopt_tnlp.cpp
          ipopt_adapter.cpp multistart.cpp nelder_mead.cpp nlopt_global.cpp
  PUBLIC tmdfe::common
  PRIVATE PkgConfig::IPOPT NLopt::nlopt)
