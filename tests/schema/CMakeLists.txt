# The case schema (docs/case.schema.json): generated from the reader's key tables and equal to
# the committed file; every shipped case and every bad-key file judged alike by the reader
# (tmdfe check) and by a real validator (Debian python3-jsonschema, /usr/bin/python3).
find_program(TMDFE_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT TMDFE_SYSTEM_PYTHON)
  message(WARNING "tmdfe: /usr/bin/python3 not found; the case-schema tests are skipped")
  return()
endif()
set(schema ${PROJECT_SOURCE_DIR}/docs/case.schema.json)
add_test(NAME case_schema_up_to_date
         COMMAND ${TMDFE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py up-to-date
                 $<TARGET_FILE:tmdfe_case_schema> ${schema})
add_test(NAME case_schema_validates_cases
         COMMAND ${TMDFE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py validate
                 $<TARGET_FILE:tmdfe> ${schema} ${PROJECT_SOURCE_DIR})
set_tests_properties(case_schema_up_to_date case_schema_validates_cases PROPERTIES
                     TIMEOUT 120 LABELS schema)
