add_executable(naoxcs_sim_bench render_bench.cpp)
target_link_libraries(naoxcs_sim_bench PRIVATE naoxcs::sim benchmark::benchmark naoxcs_warnings)
