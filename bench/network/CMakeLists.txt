# naoxcs-bench-network: probe and experiment between test hosts (network namespaces, root),
# per link condition. It reuses the test-host fixture, so it needs the tests built.
if(TARGET naoxcs_network_test_support)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json REQUIRED)
  add_executable(naoxcs-bench-network link_bench.cpp)
  target_link_libraries(naoxcs-bench-network PRIVATE naoxcs_network_test_support CLI11::CLI11
    nlohmann_json::nlohmann_json naoxcs_warnings)
  set_target_properties(naoxcs-bench-network PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
