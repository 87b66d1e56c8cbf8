include(backends/CMakeLists-sim.cmake)

# naoxcs::server_core — the DDS-free command core and the robot backends that need no DDS.
add_library(naoxcs_server_core STATIC
  backends/mock_backend.cpp
  command_executor.cpp
  command_validator.cpp)
add_library(naoxcs::server_core ALIAS naoxcs_server_core)
target_link_libraries(naoxcs_server_core PUBLIC naoxcs::core PRIVATE naoxcs_warnings)

# naoxcs::server — HeadServer, the DDS shell around the core; the naoqi-ros2 backend (which
# speaks DDS itself) and the registry of every backend.
add_library(naoxcs_server STATIC
  backend_registry.cpp
  backends/naoqi_backend.cpp
  backends/naoqi_dds_config.cpp
  backends/naoqi_doctor.cpp
  backends/naoqi_head_limits.cpp
  head_server.cpp)
add_library(naoxcs::server ALIAS naoxcs_server)
target_link_libraries(naoxcs_server PUBLIC naoxcs::server_core naoxcs::sim_backend naoxcs::dds
  PRIVATE naoxcs_warnings)

add_executable(naoxcs-server main.cpp)
target_link_libraries(naoxcs-server PRIVATE naoxcs::server naoxcs::cli naoxcs_warnings)
set_target_properties(naoxcs-server PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# naoxcs::fake_naoqi — a stand-in for naoqi_driver speaking its ROS 2 topics (tests, and the
# naoxcs-fake-naoqi program).
add_library(naoxcs_fake_naoqi STATIC fake_naoqi/fake_naoqi_driver.cpp)
add_library(naoxcs::fake_naoqi ALIAS naoxcs_fake_naoqi)
target_link_libraries(naoxcs_fake_naoqi PUBLIC naoxcs::server PRIVATE naoxcs_warnings)

add_executable(naoxcs-fake-naoqi fake_naoqi/fake_naoqi_main.cpp)
target_link_libraries(naoxcs-fake-naoqi PRIVATE naoxcs::fake_naoqi naoxcs::sim naoxcs::cli
  naoxcs_warnings)
set_target_properties(naoxcs-fake-naoqi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
