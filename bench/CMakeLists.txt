add_executable(modal_bench modal_bench.cpp)
target_link_libraries(modal_bench PRIVATE tmdfe::fem tmdfe::solver tmdfe_warnings)
