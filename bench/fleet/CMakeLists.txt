# naoxcs-bench-fleet: the full evaluation fanned out over 1, 2, 4, ... sim servers (processes),
# wall time, steps per second per server, speed-up and efficiency against the first count.
find_package(nlohmann_json REQUIRED)
add_executable(naoxcs-bench-fleet fleet_bench.cpp)
target_link_libraries(naoxcs-bench-fleet PRIVATE naoxcs::dds naoxcs::cli naoxcs::core
  nlohmann_json::nlohmann_json naoxcs_warnings)
target_compile_definitions(naoxcs-bench-fleet PRIVATE
  NAOXCS_CYCLONEDDS_CONFIG="${NAOXCS_CYCLONEDDS_CONFIG}" NAOXCS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(naoxcs-bench-fleet PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_dependencies(naoxcs-bench-fleet naoxcs-server naoxcs-client)
