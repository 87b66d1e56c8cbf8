# Process-level tests: naoxcs-server (and naoxcs-client) as separate processes, as a user runs
# them. ServerFixture (server_fixture.hpp) is the one way they start and stop the server.
find_package(nlohmann_json REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS imgcodecs)

add_library(naoxcs_integration_support STATIC server_fixture.cpp)
target_include_directories(naoxcs_integration_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(naoxcs_integration_support PRIVATE
  NAOXCS_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(naoxcs_integration_support PUBLIC GTest::gtest naoxcs_dds_test_support
  PRIVATE naoxcs_warnings)
add_dependencies(naoxcs_integration_support naoxcs-server naoxcs-client)

# naoxcs-server --backend mock and naoxcs-client: lockstep, failures, signals, bad flags.
naoxcs_add_test(NAME two_process_test
  SOURCES two_process_test.cpp
  LIBS naoxcs::client_link naoxcs::server_core naoxcs_integration_support
    nlohmann_json::nlohmann_json)

# naoxcs-server --backend sim and naoxcs-client: the two-left task and environment changes.
naoxcs_add_test(NAME sim_server_test
  SOURCES sim_server_test.cpp
  LIBS naoxcs::client_link naoxcs::vision naoxcs_integration_support nlohmann_json::nlohmann_json
    opencv_imgcodecs)

# naoxcs-server (sim backend) in its own process, the controller in the test process, over DDS.
naoxcs_add_test(NAME learning_over_dds_test
  SOURCES learning_over_dds_test.cpp
  LIBS naoxcs::experiment naoxcs::client_link naoxcs_integration_support)

# Several naoxcs-servers on one domain: names, choosing one, one controller per robot.
naoxcs_add_test(NAME fleet_test
  SOURCES fleet_test.cpp
  LIBS naoxcs::client_link naoxcs_integration_support nlohmann_json::nlohmann_json)

# A console watching a robot another client controls, and refused the head: three processes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib>=0.11)
naoxcs_add_test(NAME fleet_watch_test
  SOURCES fleet_watch_test.cpp
  LIBS naoxcs::client_link naoxcs_integration_support nlohmann_json::nlohmann_json
    PkgConfig::HTTPLIB)

# experiment --robots over several sim servers: same records as one server; a killed one's run
# is redone elsewhere.
naoxcs_add_test(NAME experiment_fanout_test
  SOURCES experiment_fanout_test.cpp
  LIBS naoxcs::client_link naoxcs_integration_support nlohmann_json::nlohmann_json)

# naoxcs-client experiment --jobs: the workers end with their parent.
# naoxcs-client experiment in-process: report line, world flags, a foreign --out refused.
naoxcs_add_test(NAME experiment_command_test
  SOURCES experiment_command_test.cpp
  LIBS naoxcs_integration_support naoxcs::core nlohmann_json::nlohmann_json)

naoxcs_add_test(NAME worker_death_test
  SOURCES worker_death_test.cpp
  LIBS naoxcs_integration_support naoxcs::core)

add_subdirectory(network)

# naoxcs-fake-naoqi, naoxcs-server --backend naoqi-ros2 and the controller: three processes.
naoxcs_add_test(NAME learning_through_fake_naoqi_test
  SOURCES learning_through_fake_naoqi_test.cpp
  LIBS naoxcs::experiment naoxcs::client_link naoxcs::in_process_link naoxcs::backends
    naoxcs_integration_support)
add_dependencies(learning_through_fake_naoqi_test naoxcs-fake-naoqi)

# naoxcs-client experiment through the fake NAO: --operator-command makes the changes.
naoxcs_add_test(NAME experiment_through_fake_naoqi_test
  SOURCES experiment_through_fake_naoqi_test.cpp
  LIBS naoxcs_integration_support naoxcs::core)
add_dependencies(experiment_through_fake_naoqi_test naoxcs-fake-naoqi)
