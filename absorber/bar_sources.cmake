# Cantilever-bar absorbers as FE components (bar_absorber.*) and their DesignModel
# (bar_absorber_design.*).
add_library(tmdfe_bar_absorber
  bar_absorber.cpp bar_absorber.h
  bar_absorber_design.cpp bar_absorber_design.h)
add_library(tmdfe::bar_absorber ALIAS tmdfe_bar_absorber)
target_link_libraries(tmdfe_bar_absorber
  PUBLIC tmdfe::fem tmdfe::solver tmdfe_absorber_interface
  PRIVATE tmdfe_warnings)
