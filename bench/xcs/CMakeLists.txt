add_executable(xcs_bench xcs_bench.cpp)
target_link_libraries(xcs_bench PRIVATE naoxcs::xcs benchmark::benchmark naoxcs_warnings)
target_compile_definitions(xcs_bench PRIVATE NAOXCS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(xcs_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
