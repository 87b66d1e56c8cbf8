add_executable(naoxcs_vision_bench red_grid_encoder_bench.cpp)
target_link_libraries(naoxcs_vision_bench PRIVATE naoxcs::vision naoxcs::sim benchmark::benchmark
  naoxcs_warnings)
set_source_files_properties(red_grid_encoder_bench.cpp PROPERTIES COMPILE_OPTIONS "-O3")
