# Force identification from measured response spectra (identification.h).
add_library(tmdfe_identification identification.cpp identification.h)
add_library(tmdfe::identification ALIAS tmdfe_identification)
target_link_libraries(tmdfe_identification
  PUBLIC tmdfe_absorber_interface tmdfe::solver
  PRIVATE tmdfe_warnings)
