# One run_X per analysis type; the optimise analysis has its own subfolder.
tmdfe_library(tmdfe_study_analyses tmdfe::study_analyses study/analyses
  SOURCES run_case.cpp run_modal.cpp run_harmonic.cpp run_static.cpp run_simulate.cpp
          run_identify.cpp run_evaluate.cpp run_sensitivity.cpp run_update.cpp run_campbell.cpp
          load_measurements.cpp
          optimise/run_optimise.cpp optimise/optimise_setup.cpp optimise/optimise_reduction.cpp
          optimise/optimise_placement.cpp
  PUBLIC tmdfe::study_build tmdfe::solver tmdfe::signal tmdfe::optimise tmdfe::absorber
         tmdfe::inverse)
