tmdfe_add_test(study_read_case_tests read_case_test.cpp read_case_errors_test.cpp
  read_case_harmonic_test.cpp read_case_shell_test.cpp read_case_absorbers_test.cpp
  read_case_include_test.cpp
  LIBS tmdfe::study)
tmdfe_add_test(study_run_tests run_static_test.cpp LIBS tmdfe::study)
tmdfe_add_test(study_measure_tests identify_roundtrip_test.cpp measure_errors_test.cpp
  evaluate_test.cpp LIBS tmdfe::study)
tmdfe_add_test(study_optimise_tests run_optimise_test.cpp robust_design_test.cpp
  designed_snippet_test.cpp LIBS tmdfe::study)
tmdfe_add_test(study_update_tests run_update_test.cpp LIBS tmdfe::study nlohmann_json::nlohmann_json)
tmdfe_add_test(study_sensitivity_tests sensitivity_analysis_test.cpp
  LIBS tmdfe::study nlohmann_json::nlohmann_json)
tmdfe_add_test(study_reduced_design_tests reduced_design_loop_test.cpp
  read_case_reduction_test.cpp LIBS tmdfe::study)
tmdfe_add_test(study_campbell_tests campbell_test.cpp read_case_campbell_test.cpp
  LIBS tmdfe::study)
tmdfe_add_test(study_loop_tests study_loop_test.cpp LIBS tmdfe::study)
tmdfe_add_test(study_validation_tests validation_test.cpp LIBS tmdfe::study nlohmann_json::nlohmann_json)
tmdfe_add_test(study_report_tests svg_plot_test.cpp report_page_test.cpp LIBS tmdfe::study)
# report.html in headless Chromium (report_browser_test.py: DOM curve/point counts against
# results.json, no console message, standalone SVG files, byte-identical reruns, a screenshot
# report_<case>.png kept here). Skipped (exit 77) only when no chromium is installed.
find_program(TMDFE_PYTHON3 python3 HINTS /usr/bin)
foreach(report_case tests/cases/report_small.yaml cases/rotor_campbell.yaml
                    cases/study_rig/evaluate.yaml cases/study_rig/identify.yaml)
  get_filename_component(stem ${report_case} NAME_WE)
  add_test(NAME study_report_browser_${stem}
    COMMAND ${TMDFE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py
            $<TARGET_FILE:tmdfe> ${PROJECT_SOURCE_DIR}/${report_case} ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(study_report_browser_${stem} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
tmdfe_add_test(study_base_motion_tests base_motion_study_test.cpp LIBS tmdfe::study)
tmdfe_add_test(study_export_tests export_test.cpp LIBS tmdfe::study)
# tmdfe export read by the programs it is for (export_peer_test.py): scipy loads the Matrix
# Market K, M and finds tmdfe's frequencies; ccx runs the CalculiX decks (plate, beam) within
# 0.5 %. Skipped (exit 77, not a pass) without python3-scipy / calculix-ccx
# (scripts/install-bench-deps.sh).
foreach(peer scipy calculix)
  add_test(NAME study_export_peer_${peer}
    COMMAND ${TMDFE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/export_peer_test.py $<TARGET_FILE:tmdfe>
            ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR} ${peer})
  set_tests_properties(study_export_peer_${peer} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()
tmdfe_add_test(study_mitc6_mesh_tests mitc6_mesh_test.cpp LIBS tmdfe::study)
# The model's bytes and parts for the PETSc backend's ranks (no MPI needed).
tmdfe_add_test(study_partition_tests partition_test.cpp LIBS tmdfe::study)
