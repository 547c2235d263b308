tmdfe_add_test(app_cli_tests cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(app_cli_tests tmdfe)
target_compile_definitions(app_cli_tests PRIVATE TMDFE_EXE="$<TARGET_FILE:tmdfe>")
