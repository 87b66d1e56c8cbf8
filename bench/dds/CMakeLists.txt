# naoxcs_bench_lockstep: one timed lockstep run against naoxcs-server, shared by the DDS benchmarks.
add_library(naoxcs_bench_lockstep STATIC lockstep_run.cpp)
target_include_directories(naoxcs_bench_lockstep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(naoxcs_bench_lockstep PUBLIC naoxcs::client_link naoxcs::cli
  PRIVATE naoxcs_warnings)
target_compile_definitions(naoxcs_bench_lockstep PUBLIC
  NAOXCS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NAOXCS_SERVER_PATH="$<TARGET_FILE:naoxcs-server>")

# naoxcs-bench-dds: lockstep over DDS beside ddsperf ping/pong, in one run.
add_executable(naoxcs-bench-dds lockstep_bench.cpp)
target_link_libraries(naoxcs-bench-dds PRIVATE naoxcs_bench_lockstep naoxcs_warnings)
add_dependencies(naoxcs-bench-dds naoxcs-server)
set_target_properties(naoxcs-bench-dds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# naoxcs-bench-dds-security: the same lockstep, unsecured and under DDS Security, side by side.
add_executable(naoxcs-bench-dds-security secure_lockstep_bench.cpp)
target_link_libraries(naoxcs-bench-dds-security PRIVATE naoxcs_bench_lockstep naoxcs_warnings)
add_dependencies(naoxcs-bench-dds-security naoxcs-server)
set_target_properties(naoxcs-bench-dds-security PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
