# tmdfe_case_schema: prints the JSON Schema of the case format from the reader's key tables
# (study/case/case_keys.*). docs/case.schema.json is its output; tests/schema/ checks that.
add_executable(tmdfe_case_schema case_schema_main.cpp case_schema.cpp)
target_link_libraries(tmdfe_case_schema PRIVATE tmdfe::study_case nlohmann_json::nlohmann_json
                      tmdfe_warnings)
