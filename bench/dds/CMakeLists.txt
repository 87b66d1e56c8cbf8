# naoxcs-bench-dds: lockstep over DDS beside ddsperf ping/pong, in one run.
add_executable(naoxcs-bench-dds lockstep_bench.cpp)
target_link_libraries(naoxcs-bench-dds PRIVATE naoxcs::client_link naoxcs::cli naoxcs_warnings)
target_compile_definitions(naoxcs-bench-dds PRIVATE
  NAOXCS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NAOXCS_SERVER_PATH="$<TARGET_FILE:naoxcs-server>")
add_dependencies(naoxcs-bench-dds naoxcs-server)
set_target_properties(naoxcs-bench-dds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# naoxcs-bench-dds-security: the same lockstep, unsecured and under DDS Security, side by side.
add_executable(naoxcs-bench-dds-security secure_lockstep_bench.cpp)
target_link_libraries(naoxcs-bench-dds-security PRIVATE naoxcs::client_link naoxcs::cli
  naoxcs_warnings)
target_compile_definitions(naoxcs-bench-dds-security PRIVATE
  NAOXCS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NAOXCS_SERVER_PATH="$<TARGET_FILE:naoxcs-server>")
add_dependencies(naoxcs-bench-dds-security naoxcs-server)
set_target_properties(naoxcs-bench-dds-security PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
