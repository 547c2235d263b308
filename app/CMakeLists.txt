add_executable(tmdfe main.cpp dry_run.cpp)
target_link_libraries(tmdfe PRIVATE tmdfe::study CLI11::CLI11 tmdfe_warnings)
target_compile_definitions(tmdfe PRIVATE TMDFE_VERSION="${PROJECT_VERSION}")
