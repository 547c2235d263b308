# Result files (results.json, CSV, VTU) and the printed summary tables.
tmdfe_library(tmdfe_study_results tmdfe::study_results study/results
  SOURCES write_results.cpp write_measure.cpp write_sensitivity.cpp write_update.cpp
          write_optimise_variants.cpp
  PUBLIC tmdfe::study_analyses
  PRIVATE tmdfe::meshgen tmdfe::signal nlohmann_json::nlohmann_json)
target_compile_definitions(tmdfe_study_results PRIVATE TMDFE_VERSION="${PROJECT_VERSION}")
