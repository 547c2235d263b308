tmdfe_library(tmdfe_fem tmdfe::fem fem
  SOURCES section.cpp beam_element.cpp mass_element.cpp spring_element.cpp shell_element.cpp
          shell_mitc9.cpp shell_mitc6.cpp
          model.cpp assembly.cpp constraints.cpp loads.cpp parameters.cpp system.cpp
          base_motion.cpp model_io.cpp partition.cpp
  PUBLIC tmdfe::mesh)
