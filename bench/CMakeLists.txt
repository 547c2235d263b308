add_executable(modal_bench modal_bench.cpp)
target_link_libraries(modal_bench PRIVATE tmdfe::fem tmdfe::solver tmdfe_warnings)
add_executable(harmonic_bench harmonic_bench.cpp)
target_link_libraries(harmonic_bench PRIVATE tmdfe::fem tmdfe::solver tmdfe_warnings)
