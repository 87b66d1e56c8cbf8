# Tests between test hosts: network namespaces joined by veth pairs (root only; they skip with a
# message otherwise), the link impaired by frame_relay where a test asks for it.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(frame_relay frame_relay.cpp)
target_link_libraries(frame_relay PRIVATE CLI11::CLI11 naoxcs_warnings)
set_target_properties(frame_relay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_library(naoxcs_network_test_support STATIC test_hosts.cpp host_session.cpp)
target_link_libraries(naoxcs_network_test_support PUBLIC naoxcs_integration_support naoxcs::core
  PRIVATE naoxcs_warnings)
target_compile_definitions(naoxcs_network_test_support PRIVATE
  NAOXCS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(naoxcs_network_test_support frame_relay)

naoxcs_add_test(NAME link_conditions_test
  SOURCES link_conditions_test.cpp
  LIBS naoxcs_network_test_support nlohmann_json::nlohmann_json)

naoxcs_add_test(NAME outage_test
  SOURCES outage_test.cpp
  LIBS naoxcs_network_test_support nlohmann_json::nlohmann_json)

find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib>=0.11)
naoxcs_add_test(NAME three_hosts_test
  SOURCES three_hosts_test.cpp
  LIBS naoxcs_network_test_support nlohmann_json::nlohmann_json PkgConfig::HTTPLIB)

naoxcs_add_test(NAME fleet_hosts_test
  SOURCES fleet_hosts_test.cpp
  LIBS naoxcs_network_test_support)
