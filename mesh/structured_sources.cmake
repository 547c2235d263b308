target_sources(tmdfe_mesh PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/structured.cpp)
