tmdfe_add_test(study_update_tests run_update_test.cpp LIBS tmdfe::study nlohmann_json::nlohmann_json)
