tmdfe_add_test(app_cli_tests cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(app_cli_tests tmdfe)
target_compile_definitions(app_cli_tests PRIVATE TMDFE_EXE="$<TARGET_FILE:tmdfe>")
tmdfe_add_test(app_measure_cli_tests measure_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(app_measure_cli_tests tmdfe)
target_compile_definitions(app_measure_cli_tests PRIVATE TMDFE_EXE="$<TARGET_FILE:tmdfe>")
tmdfe_add_test(app_rig_cli_tests rig_cli_test.cpp LIBS tmdfe::study nlohmann_json::nlohmann_json)
add_dependencies(app_rig_cli_tests tmdfe)
target_compile_definitions(app_rig_cli_tests PRIVATE TMDFE_EXE="$<TARGET_FILE:tmdfe>")
tmdfe_add_test(app_campbell_cli_tests campbell_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(app_campbell_cli_tests tmdfe)
target_compile_definitions(app_campbell_cli_tests PRIVATE TMDFE_EXE="$<TARGET_FILE:tmdfe>")
tmdfe_add_test(app_validation_cli_tests validation_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(app_validation_cli_tests tmdfe)
target_compile_definitions(app_validation_cli_tests PRIVATE TMDFE_EXE="$<TARGET_FILE:tmdfe>")
tmdfe_add_test(app_fault_cli_tests fault_cli_test.cpp)
add_dependencies(app_fault_cli_tests tmdfe)
target_compile_definitions(app_fault_cli_tests PRIVATE TMDFE_EXE="$<TARGET_FILE:tmdfe>")
tmdfe_add_test(app_conventions_cli_tests conventions_cli_test.cpp)
add_dependencies(app_conventions_cli_tests tmdfe)
target_compile_definitions(app_conventions_cli_tests PRIVATE TMDFE_EXE="$<TARGET_FILE:tmdfe>")
# The shipped cases' .vtu / .pvd files read back with meshio (Debian python3-meshio; Debian's
# own /usr/bin/python3, not a python3 first in PATH).
add_test(NAME app_vtu_meshio
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vtu_meshio_test.py $<TARGET_FILE:tmdfe>
          ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/vtu_meshio
          cantilever_beam platform_modal)
