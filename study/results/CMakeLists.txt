# Result files (results.json, CSV, VTU) and the printed summary tables: write_<kind>.cpp and
# print_<kind>.cpp per kind of analysis; report.html (write_report, report_sections) with its
# SVG plots (svg_plot).
tmdfe_library(tmdfe_study_results tmdfe::study_results study/results
  SOURCES write_results.cpp result_json.cpp write_records.cpp write_measure.cpp write_optimise.cpp
          write_designed.cpp write_sensitivity.cpp write_update.cpp write_campbell.cpp
          print_summary.cpp print_measure.cpp print_optimise.cpp print_sensitivity.cpp
          print_update.cpp print_campbell.cpp write_vtu.cpp
          svg_plot.cpp report_page.cpp write_report.cpp report_sections.cpp
  PUBLIC tmdfe::study_analyses
  PRIVATE tmdfe::mesh tmdfe::signal nlohmann_json::nlohmann_json)
target_compile_definitions(tmdfe_study_results PRIVATE TMDFE_VERSION="${PROJECT_VERSION}")
