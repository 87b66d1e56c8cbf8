# naoxcs-bench-controller: controller steps per second in-process and over DDS, and their ratio.
add_executable(naoxcs-bench-controller controller_bench.cpp)
target_link_libraries(naoxcs-bench-controller PRIVATE naoxcs::experiment naoxcs::in_process_link
  naoxcs::client_link naoxcs::server naoxcs::backends naoxcs::cli naoxcs_warnings)
target_compile_definitions(naoxcs-bench-controller PRIVATE
  NAOXCS_CYCLONEDDS_CONFIG="${NAOXCS_CYCLONEDDS_CONFIG}")
set_target_properties(naoxcs-bench-controller PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
