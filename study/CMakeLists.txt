include(read_case_sources.cmake)
add_library(tmdfe_study ${TMDFE_READ_CASE_SOURCES} build_model.cpp build_model_shells.cpp run_case.cpp
  run_harmonic.cpp run_static.cpp write_results.cpp
  run_simulate.cpp run_identify.cpp run_evaluate.cpp write_measure.cpp
  build_absorbers.cpp run_optimise.cpp absorber_design.cpp parameters.cpp
  run_update.cpp write_update.cpp
  run_sensitivity.cpp write_sensitivity.cpp
  optimise_setup.cpp optimise_reduction.cpp optimise_placement.cpp write_optimise_variants.cpp)
add_library(tmdfe::study ALIAS tmdfe_study)
target_include_directories(tmdfe_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tmdfe_study PUBLIC tmdfe::fem tmdfe::meshgen tmdfe::solver tmdfe::signal
  tmdfe::identification tmdfe::absorber tmdfe::bar_absorber tmdfe::model_updating
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json tmdfe_warnings)
target_compile_definitions(tmdfe_study PRIVATE TMDFE_VERSION="${PROJECT_VERSION}")
