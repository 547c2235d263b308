# Reads and validates a case file (yaml-cpp, only here) into plain structs (case.h).
tmdfe_library(tmdfe_study_case tmdfe::study_case study/case
  SOURCES case_keys.cpp check_meshes.cpp read_case.cpp read_case_absorbers.cpp read_case_include.cpp read_case_analyses.cpp
          read_case_campbell.cpp read_case_defs.cpp read_case_links.cpp read_case_loads.cpp read_case_measure.cpp
          read_case_names.cpp
          read_case_optimise.cpp read_case_parameters.cpp read_case_shells.cpp
          read_case_spectrum.cpp read_case_update.cpp read_case_yaml.cpp
  PUBLIC tmdfe::meshgen
  PRIVATE tmdfe::signal yaml-cpp)
add_subdirectory(schema)
