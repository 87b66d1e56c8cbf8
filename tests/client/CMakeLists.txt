find_package(nlohmann_json REQUIRED)

naoxcs_add_test(NAME in_process_link_test
  SOURCES link/in_process_robot_link_test.cpp
  LIBS naoxcs::in_process_link)

naoxcs_add_test(NAME dds_robot_link_test
  SOURCES link/dds_robot_link_test.cpp
  LIBS naoxcs::client_link naoxcs_dds_test_support)

# Starts naoxcs-server and naoxcs-client as separate processes.
naoxcs_add_test(NAME two_process_test
  SOURCES two_process_test.cpp
  LIBS naoxcs::client_link naoxcs::server_core naoxcs_dds_test_support nlohmann_json::nlohmann_json)
add_dependencies(two_process_test naoxcs-server naoxcs-client)

naoxcs_add_test(NAME link_options_test
  SOURCES commands/link_options_test.cpp
  LIBS naoxcs::client_commands)
