# study::read_case (case format v1): sources, absolute paths. Included by study/CMakeLists.txt.
set(TMDFE_READ_CASE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/read_case.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/read_case_absorbers.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/read_case_optimise.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/read_case_parameters.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/read_case_analyses.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/read_case_defs.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/read_case_links.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/read_case_loads.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/read_case_measure.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/read_case_names.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/read_case_shells.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/read_case_spectrum.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/read_case_update.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/read_case_yaml.cpp)
